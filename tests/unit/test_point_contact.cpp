// Point-contact stiffness (PFC deformability) and no-tension normal force, doc/model.md §2.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/point_contact.h"

namespace {

using softbond::kPi;

// All formulas are a few products; 1e-14 relative covers their round-off.
constexpr double kRelTol = 1e-14;

TEST(PointContact, BallBallStiffnessIsPiMinRadiusSquaredModulusOverRadiusSum) {
  const auto k = softbond::point_stiffness_ball_ball(1.0e-3, 1.5e-3, 20.0e9, 2.5);
  const double kn = kPi * 1.0e-6 * 20.0e9 / 2.5e-3;
  EXPECT_NEAR(k.kn_N_per_m, kn, kRelTol * kn);
  EXPECT_NEAR(k.ks_N_per_m, kn / 2.5, kRelTol * kn);
}

TEST(PointContact, BallBallStiffnessUsesSmallerRadiusForRadiusRatioOneToTen) {
  const auto a = softbond::point_stiffness_ball_ball(1.0e-4, 1.0e-3, 1.0e9, 1.0);
  const auto b = softbond::point_stiffness_ball_ball(1.0e-3, 1.0e-4, 1.0e9, 1.0);
  const double kn = kPi * 1.0e-8 * 1.0e9 / 1.1e-3;
  EXPECT_NEAR(a.kn_N_per_m, kn, kRelTol * kn);
  EXPECT_EQ(a.kn_N_per_m, b.kn_N_per_m);  // symmetric in (R1, R2): same operations, bitwise
}

TEST(PointContact, BallWallStiffnessIsPiRadiusModulus) {
  const auto k = softbond::point_stiffness_ball_wall(2.0e-3, 5.0e9, 4.0);
  const double kn = kPi * 2.0e-3 * 5.0e9;
  EXPECT_NEAR(k.kn_N_per_m, kn, kRelTol * kn);
  EXPECT_NEAR(k.ks_N_per_m, kn / 4.0, kRelTol * kn);
}

TEST(PointContact, NormalForceIsLinearInOverlapAndCarriesNoTension) {
  EXPECT_DOUBLE_EQ(softbond::point_normal_force_N(1.0e6, 2.0e-6), 2.0);
  EXPECT_EQ(softbond::point_normal_force_N(1.0e6, -3.0e-6), 0.0);
  EXPECT_EQ(softbond::point_normal_force_N(1.0e6, 0.0), 0.0);
}

}  // namespace
