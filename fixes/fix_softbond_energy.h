// fix ID all softbond/energy
//
// Sums, at every force evaluation, the elastic energy stored in the softbond
// bonds and in the point-contact normal springs, for energy-balance checks
// (doc/model.md, "Energy").  Global vector (thermo: f_ID[k]):
//   1 bond elastic energy [J]: normal, shear, bending and twist springs of intact bonds
//   2 point-contact normal elastic energy kn overlap^2/2 [J]
// Costs nothing when the fix is not defined.
#ifndef SOFTBOND_FIX_SOFTBOND_ENERGY_H
#define SOFTBOND_FIX_SOFTBOND_ENERGY_H

#include "fix.h"

namespace softbond {

class FixSoftbondEnergy : public LAMMPS_NS::Fix {
 public:
  FixSoftbondEnergy(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);
  int setmask() override { return 0; }
  void init() override;
  double compute_vector(int n) override;

 private:
  class FixSoftbondBonds *store_ = nullptr;  // the bond store, found at init
};

}  // namespace softbond

#endif
