// fix ID all softbond/energy
//
// Sums, at every force evaluation, the elastic energy stored in the softbond
// bonds and in the point-contact normal springs, for energy-balance checks
// (model-spec.md §8).  Global vector (thermo: f_ID[k]):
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
  ~FixSoftbondEnergy() override;
  int setmask() override { return 0; }
  double compute_vector(int n) override;
};

}  // namespace softbond

#endif
