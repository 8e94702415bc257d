// Bending share of the failure stretch of a bond at its break:
// s = Rbar |theta| / (delta_n + Rbar |theta|), the two terms of the left side
// of Ma & Huang Eq. 1 (without the moment factor beta).
#ifndef SOFTBOND_PHYSICS_BENDING_SHARE_H
#define SOFTBOND_PHYSICS_BENDING_SHARE_H

#include <cmath>

namespace softbond {

// [-]; 0 when delta_n + Rbar |theta| <= 0 (no tensile stretch: both terms
// zero, or a shear break in net compression).  Exceeds 1 when delta_n < 0.
inline double bending_share(double delta_n_m, double radius_m, double theta_rad) {
  const double bend_m = radius_m * std::abs(theta_rad);
  const double total_m = delta_n_m + bend_m;
  return total_m > 0.0 ? bend_m / total_m : 0.0;
}

}  // namespace softbond

#endif
