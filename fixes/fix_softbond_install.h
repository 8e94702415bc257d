// fix ID group softbond/install [gap g] [seed s] [allowNone yes|no]
//
// Installs softbond parallel bonds in the set-up of the next run between
// every pair of atoms of the group whose surface gap is at most g (R1 + R2)/2
// (PFC's parallel-bond installation), into the bond store
// (fixes/fix_softbond_bonds.h).  Pairs that come into contact later are never
// bonded; a pair that has a bond keeps it.  Strengths are drawn per bond from
// the Gaussians of the cohesion softbond properties, seeded from
// (seed, lower atom ID, higher atom ID).
//   gap  g [-]  default 1e-6, accepted range [0, 1]
//   seed s [-]  default 4711, accepted range >= 0 (integer)
//   allowNone   default no: installing 0 bonds stops the run with an error
//               naming the smallest surface gap found; yes accepts it
// Usage: define the fix, `run 0`, then unfix (or leave it: it acts once).
#ifndef SOFTBOND_FIX_SOFTBOND_INSTALL_H
#define SOFTBOND_FIX_SOFTBOND_INSTALL_H

#include "fix.h"

namespace softbond {

class FixSoftbondInstall : public LAMMPS_NS::Fix {
 public:
  FixSoftbondInstall(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);
  int setmask() override;
  void init() override;
  void setup_pre_neighbor() override;
  void setup(int vflag) override;
  double compute_scalar() override;

 private:
  void check_installed_any();

  double gap_factor_ = 1e-6;
  long long seed_ = 4711;
  bool done_ = false;
  bool allow_none_ = false;
  bool installed_checked_ = false;
  double installed_ = 0.0;  // bonds this fix installed, all ranks
  double min_gap_ratio_ = 0.0;  // smallest gap / ((R1 + R2)/2) of the group's pairs seen
};

}  // namespace softbond

#endif
