#include "fix_softbond_guard.h"

#include <mpi.h>

#include <cmath>
#include <sstream>
#include <string>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "output.h"
#include "softbond_private_access.h"
#include "thermo.h"
#include "fix_softbond_bonds.h"
#include "update.h"

namespace softbond {
namespace {

constexpr const char *kStyle = "fix softbond/guard";

bool finite3(const double *v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

}  // namespace

FixSoftbondGuard::FixSoftbondGuard(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg) {
  if (narg != 3)
    error->all(FLERR,
               "fix softbond/guard: takes no arguments (it is created by 'cohesion softbond')");
}

int FixSoftbondGuard::setmask() { return LAMMPS_NS::FixConst::END_OF_STEP; }

void FixSoftbondGuard::setup(int) {
  if (FixSoftbondBonds *store = FixSoftbondBonds::find(lmp)) store->timestep_estimator().check(lmp);
  atoms_ = -1;
  check_atoms();
}

// Checks are due every kEvery steps and at thermo steps (thermo's lost-atom
// count would otherwise hide a loss: it resets atom->natoms).
void FixSoftbondGuard::end_of_step() {
  const long long step = update->ntimestep;
  if (step % kEvery == 0 || step == output->next_thermo) check_atoms();
}

void FixSoftbondGuard::check_atoms() {
  const double *const *x = atom->x, *const *f = atom->f;
  const int *tag = atom->tag;
  double local[3] = {double(atom->nlocal), 0.0, HUGE_VAL}, global[3];
  for (int i = 0; i < atom->nlocal; ++i) {
    if (finite3(x[i]) && finite3(f[i])) continue;
    local[1] += 1.0;
    local[2] = std::min(local[2], double(tag[i]));
  }
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, world);
  const long long step = update->ntimestep;
  const std::string since = atoms_ < 0 ? " (set-up of the run)"
                                       : " (previous check: step " + std::to_string(checked_) + ")";
  if (global[1] > 0.0) {
    MPI_Allreduce(&local[2], &global[2], 1, MPI_DOUBLE, MPI_MIN, world);
    std::ostringstream s;
    s << kStyle << ": step " << step << since << ": " << global[1]
      << " atom(s) with a NaN or infinite position or force (lowest atom ID " << global[2]
      << "); the run has diverged: reduce the timestep or check the loading";
    error->all(FLERR, s.str().c_str());
  }
  // LIGGGHTS lowers atom->natoms when atoms leave a fixed boundary, so the
  // reference is this fix's own count (insertion only raises it).
  const double expected = atoms_ < 0 ? global[0] : atoms_;
  const int lost = access::thermo_lost_flag(*output->thermo);  // 0 ignore, 1 warn, 2 error
  if (global[0] < expected && lost > 0) {
    std::ostringstream s;
    s << kStyle << ": step " << step << since << ": " << expected - global[0] << " of "
      << expected << " atoms lost (they left a fixed boundary); the run has diverged or the "
      << "box is too small: reduce the timestep or check the loading (or 'thermo_modify lost "
      << "warn' or 'ignore' to go on)";
    if (lost == 2) error->all(FLERR, s.str().c_str());
    if (comm->me == 0) error->warning(FLERR, s.str().c_str());
  }
  atoms_ = global[0];
  checked_ = step;
}

}  // namespace softbond
