// Failure criteria, Ma & Huang Eqs. 1 and 2, doc/model.md §7.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/bond_failure.h"

namespace {

using softbond::BondBreak;

// Each expression is a few operations on O(1) numbers; 1e-14 relative covers round-off.
constexpr double kRelTol = 1e-14;

TEST(BondFailure, TensileCriterionEq1IncludesBendingEdgeStretch) {
  // delta_c = 1, Rbar = 0.5, beta = 1: edge stretch = delta_n + 0.5 |theta|.
  EXPECT_FALSE(softbond::tensile_failure(0.5, 0.99, 0.5, 1.0, 1.0));
  EXPECT_TRUE(softbond::tensile_failure(0.5, 1.0, 0.5, 1.0, 1.0));
  EXPECT_TRUE(softbond::tensile_failure(0.5, -1.0, 0.5, 1.0, 1.0));  // |theta|
  EXPECT_FALSE(softbond::tensile_failure(0.5, 1.0, 0.5, 0.0, 1.0));  // beta = 0 drops bending
  EXPECT_TRUE(softbond::tensile_failure(1.0, 0.0, 0.5, 1.0, 1.0));   // ">=" at equality
}

TEST(BondFailure, ShearStressEq2AddsTwistTerm) {
  const double area = 2.0, radius = 0.5, polar = 0.25;
  EXPECT_DOUBLE_EQ(softbond::shear_stress_Pa(-4.0, 0.0, area, radius, polar, 1.0), 2.0);
  const double tau = softbond::shear_stress_Pa(4.0, -1.0, area, radius, polar, 1.0);
  EXPECT_NEAR(tau, 2.0 + 1.0 * 0.5 / 0.25, kRelTol * tau);
  EXPECT_DOUBLE_EQ(softbond::shear_stress_Pa(4.0, 1.0, area, radius, polar, 0.0), 2.0);
}

TEST(BondFailure, CoulombStrengthFallsInTensionAndRisesInCompression) {
  const double tau_c = 10.0, area = 2.0, tan_phi = 0.5, sigma_c = 100.0;
  EXPECT_DOUBLE_EQ(softbond::shear_strength_Pa(tau_c, 8.0, area, tan_phi, sigma_c), 8.0);
  EXPECT_DOUBLE_EQ(softbond::shear_strength_Pa(tau_c, -8.0, area, tan_phi, sigma_c), 12.0);
}

TEST(BondFailure, CoulombStrengthCapsTensileStressAtSigmaC) {
  EXPECT_DOUBLE_EQ(softbond::shear_strength_Pa(10.0, 1.0e6, 1.0, 0.5, 4.0), 8.0);
}

TEST(BondFailure, ZeroFrictionStrengthIsTauCExactly) {
  EXPECT_EQ(softbond::shear_strength_Pa(10.0, 1.0e300, 0.0, 0.0, 4.0), 10.0);
}

TEST(BondFailure, SimultaneousCriteriaAreClassifiedTensile) {
  EXPECT_EQ(softbond::classify_failure(true, true), BondBreak::Tensile);
  EXPECT_EQ(softbond::classify_failure(false, true), BondBreak::Shear);
  EXPECT_EQ(softbond::classify_failure(false, false), BondBreak::None);
}

}  // namespace

// The division-free forms decide as the forms above on either side of the threshold; the
// inputs are a bond of the quick specimens' size (Rbar 1 mm, k_l 1e7 N/m) 1 % inside and 1 %
// beyond each threshold, far from rounding (1e-16).
TEST(BondFailure, MultipliedFormsDecideAsEq1AndEq2) {
  const double kn = 1e7, kb = 2.5, radius = 1e-3, beta = 1.0, f_max = 40.0, chi = 2.0;
  const double delta_c = f_max * (1.0 + chi) / kn;  // Eq. 3
  for (const double frac : {0.99, 1.01}) {
    const double delta_n = 0.5 * frac * delta_c, theta = 0.5 * frac * delta_c / radius;
    EXPECT_EQ(softbond::tensile_failure_multiplied(kn * delta_n, kb * theta, kn, kb, radius, beta,
                                                   f_max, chi),
              softbond::tensile_failure(delta_n, theta, radius, beta, delta_c))
        << frac;
  }
  const double area = 3.1e-6, polar = 1.6e-12, tau_c = 20e6, tan_phi = 0.6, sigma_c = 12e6;
  for (const double force_n : {-30.0, 10.0, 1e3}) {  // compression, tension, beyond sigma_c A
    const double strength = softbond::shear_strength_Pa(tau_c, force_n, area, tan_phi, sigma_c);
    const double strength_a =
        softbond::shear_strength_times_area_N(tau_c, force_n, area, tan_phi, sigma_c * area);
    EXPECT_NEAR(strength_a, strength * area, kRelTol * std::fabs(strength * area));
    for (const double frac : {0.99, 1.01}) {
      const double fs = 0.5 * frac * strength * area;
      const double mt = 0.5 * frac * strength * polar / radius;
      EXPECT_EQ(softbond::shear_failure_multiplied(fs, mt, area, radius, polar, beta, strength_a),
                softbond::shear_stress_Pa(fs, mt, area, radius, polar, beta) >= strength)
          << force_n << " " << frac;
    }
  }
}
