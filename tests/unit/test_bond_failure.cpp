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
