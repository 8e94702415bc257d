// fix ID group addtorque/atom Tx Ty Tz
//
// Adds the constant torque (Tx, Ty, Tz) [N m], global frame, to every atom of
// the group in post_force (and in the set-up force evaluation of each run), as
// fix addforce does for forces.  Values: finite numbers.  Needs per-atom torque
// (atom_style granular or sphere).  Define it before fix damping/local, so that
// the damping sees the torque (doc/fix_addtorque_atom.md).
#ifndef SOFTBOND_FIX_ADDTORQUE_ATOM_H
#define SOFTBOND_FIX_ADDTORQUE_ATOM_H

#include "fix.h"

namespace softbond {

class FixAddTorqueAtom : public LAMMPS_NS::Fix {
 public:
  FixAddTorqueAtom(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);
  int setmask() override;
  void setup(int vflag) override;
  void post_force(int vflag) override;

 private:
  double torque_[3] = {0.0, 0.0, 0.0};  // added to each atom of the group [N m]
};

}  // namespace softbond

#endif
