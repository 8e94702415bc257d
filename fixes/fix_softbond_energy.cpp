#include "fix_softbond_energy.h"

#include <mpi.h>

#include <cstring>

#include "error.h"
#include "modify.h"
#include "softbond_runtime.h"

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
  SoftbondRuntime::instance().sum_energy = true;
}

FixSoftbondEnergy::~FixSoftbondEnergy() { SoftbondRuntime::instance().sum_energy = false; }

double FixSoftbondEnergy::compute_vector(int k) {
  const SoftbondRuntime &rt = SoftbondRuntime::instance();
  const double local = k == 0 ? rt.bond_elastic_J : rt.point_elastic_J;
  double global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, world);
  return global;
}

}  // namespace softbond
