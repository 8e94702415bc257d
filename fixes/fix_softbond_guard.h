// fix softbond_guard all softbond/guard
//
// Created by the cohesion softbond model at every init (never defined by
// hand; documented in doc/cohesion_softbond.md, "Time step").  It keeps a
// run from finishing quietly when it has gone wrong:
//  - setup (before the first step): the critical-time-step check of
//    contact_models/softbond_timestep_guard.h (bonds, contacts and walls);
//  - every kEvery steps and at every thermo step: one MPI_Allreduce of the
//    atom count and of the number of non-finite positions and forces; an
//    error names the step when a value is NaN or infinite, or when atoms
//    were lost (LIGGGHTS deletes atoms leaving a fixed boundary without a
//    word; the guard applies 'thermo_modify lost error|warn|ignore' to them).
#ifndef SOFTBOND_FIX_SOFTBOND_GUARD_H
#define SOFTBOND_FIX_SOFTBOND_GUARD_H

#include "fix.h"

namespace softbond {

class FixSoftbondGuard : public LAMMPS_NS::Fix {
 public:
  static constexpr int kEvery = 100;  // steps between checks [-]

  FixSoftbondGuard(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);
  int setmask() override;
  void setup(int vflag) override;
  void end_of_step() override;

 private:
  void check_atoms();
  double atoms_ = -1;      // atoms at the last check (or setup)
  long long checked_ = 0;  // step of the last check
};

}  // namespace softbond

#endif
