#include "fix_softbond_energy.h"

#include <mpi.h>

#include <cstring>

#include "error.h"
#include "modify.h"
#include "fix_softbond_bonds.h"

namespace softbond {

FixSoftbondEnergy::FixSoftbondEnergy(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg) {
  if (narg != 3)
    error->all(FLERR,
               "fix softbond/energy: takes no keywords (syntax: fix ID group softbond/energy)");
  for (int f = 0; f < modify->nfix; ++f)
    if (modify->fix[f] != this && strcmp(modify->fix[f]->style, "softbond/energy") == 0)
      error->all(FLERR, "fix softbond/energy: only one such fix may be defined (found another)");
  vector_flag = 1;
  size_vector = 2;
  global_freq = 1;
  extvector = 1;
}

// The bond store sums the energies while a fix of this style exists (FixSoftbondBonds::init).
void FixSoftbondEnergy::init() {
  store_ = FixSoftbondBonds::require(lmp, "fix softbond/energy");
}

double FixSoftbondEnergy::compute_vector(int k) {
  const double local = k == 0 ? store_->bond_energy_J() : store_->point_energy_J();
  double global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, world);
  return global;
}

}  // namespace softbond
