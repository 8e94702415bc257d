#include "fix_addtorque_atom.h"

#include <cmath>
#include <sstream>

#include "atom.h"
#include "error.h"
#include "fix_args.h"

namespace softbond {
namespace {

constexpr const char *kStyle = "fix addtorque/atom";

}  // namespace

FixAddTorqueAtom::FixAddTorqueAtom(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg) {
  if (narg != 6) {
    std::ostringstream s;
    s << kStyle << ": expects 3 values Tx Ty Tz [N m], got " << narg - 3
      << " (syntax: fix ID group addtorque/atom Tx Ty Tz)";
    error->all(FLERR, s.str().c_str());
  }
  const char *names[3] = {"Tx", "Ty", "Tz"};
  for (int d = 0; d < 3; ++d) {
    torque_[d] = parse_number(error, kStyle, names[d], arg[3 + d]);
    if (!std::isfinite(torque_[d]))
      out_of_range(error, kStyle, names[d], torque_[d], "finite [N m]");
  }
  if (!atom->torque_flag)
    error->all(FLERR,
               "fix addtorque/atom: the atom style has no per-atom torque; accepted "
               "atom styles: granular, sphere");
}

int FixAddTorqueAtom::setmask() { return LAMMPS_NS::FixConst::POST_FORCE; }

void FixAddTorqueAtom::setup(int vflag) { post_force(vflag); }

void FixAddTorqueAtom::post_force(int) {
  const int *mask = atom->mask;
  double **torque = atom->torque;
  for (int i = 0; i < atom->nlocal; ++i)
    if (mask[i] & groupbit)
      for (int d = 0; d < 3; ++d) torque[i][d] += torque_[d];
}

}  // namespace softbond
