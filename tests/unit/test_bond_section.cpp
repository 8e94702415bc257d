// Bond section and stiffnesses (PFC pb_deformability), doc/model.md §3.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/bond_section.h"

namespace {

using softbond::kPi;

// A handful of products and one tan(); 1e-14 relative covers their round-off.
constexpr double kRelTol = 1e-14;

void expect_rel(double actual, double expected) {
  EXPECT_NEAR(actual, expected, kRelTol * std::abs(expected));
}

TEST(BondSection, BondConstantsMatchParallelBondFormulas) {
  const double r1 = 1.2e-3, r2 = 0.8e-3, lambda = 0.9, e = 15.0e9, kappa = 2.5;
  const auto c = softbond::bond_constants(r1, r2, lambda, e, kappa, 0.7, 6.67, 0.0);
  const double rbar = lambda * r2;
  const double area = kPi * rbar * rbar;
  const double inertia = kPi * std::pow(rbar, 4) / 4.0;
  const double knbar = e / (r1 + r2);
  expect_rel(c.radius_m, rbar);
  expect_rel(c.area_m2, area);
  expect_rel(c.inertia_m4, inertia);
  expect_rel(c.polar_m4, 2.0 * inertia);
  expect_rel(c.kn_N_per_m, knbar * area);
  expect_rel(c.ks_N_per_m, knbar / kappa * area);
  expect_rel(c.bend_Nm_per_rad, knbar * inertia);
  expect_rel(c.twist_Nm_per_rad, knbar / kappa * 2.0 * inertia);
  EXPECT_EQ(c.beta, 0.7);
  EXPECT_EQ(c.chi, 6.67);
  EXPECT_EQ(c.tan_phi, 0.0);
}

TEST(BondSection, BondRadiusFollowsSmallerSphereForRadiusRatioOneToTen) {
  const auto c = softbond::bond_constants(1.0e-3, 1.0e-4, 1.0, 1.0e9, 1.0, 1.0, 0.0, 0.0);
  expect_rel(c.radius_m, 1.0e-4);
  expect_rel(c.kn_N_per_m, 1.0e9 / 1.1e-3 * kPi * 1.0e-8);
}

TEST(BondSection, FrictionAngleIsStoredAsItsTangent) {
  const auto c = softbond::bond_constants(1.0e-3, 1.0e-3, 1.0, 1.0e9, 1.0, 1.0, 0.0, kPi / 6.0);
  expect_rel(c.tan_phi, 1.0 / std::sqrt(3.0));
}

TEST(BondSection, BallWallBondUsesBallRadiusAsLength) {
  const auto c = softbond::bond_constants_ball_wall(2.0e-3, 0.5, 1.0e9, 1.0, 1.0, 0.0, 0.0);
  expect_rel(c.radius_m, 1.0e-3);
  expect_rel(c.kn_N_per_m, 1.0e9 / 2.0e-3 * kPi * 1.0e-6);
}

}  // namespace
