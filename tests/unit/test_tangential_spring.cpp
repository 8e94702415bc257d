// Objective tangential spring of the point contact (physics/tangential_spring.h): the Coulomb
// limit in closed form, and the spring carried through rigid rotations of the contact.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/tangential_spring.h"

namespace {

using softbond::kPi;

// Values of order 1 through a few operations: 1e-15 absolute is a few ulp.
constexpr double kTol = 1e-15;

double length(const double v[3]) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

TEST(TangentialSpring, BelowTheCoulombLimitTheForceIsSpringPlusDamping) {
  double u[3] = {1e-6, -2e-6, 0.0};
  const double vt[3] = {0.01, 0.02, 0.0};
  const auto t = softbond::coulomb_tangential_force(u, vt, 1e6, 10.0, 100.0);
  EXPECT_FALSE(t.sliding);
  EXPECT_NEAR(t.force_N[0], -1e6 * 1e-6 - 10.0 * 0.01, kTol);  // F = -kt u - gt vt
  EXPECT_NEAR(t.force_N[1], -1e6 * -2e-6 - 10.0 * 0.02, kTol);
  EXPECT_EQ(t.force_N[2], 0.0);
  EXPECT_EQ(u[0], 1e-6) << "the spring is kept below the limit";
}

TEST(TangentialSpring, SlidingCapsTheForceAtMuFnAndCutsTheSpringBack) {
  double u[3] = {3e-6, 4e-6, 0.0};  // |kt u| = 5 N
  const double vt[3] = {1.0, 0.0, 0.0};
  const auto t = softbond::coulomb_tangential_force(u, vt, 1e6, 10.0, 2.0);  // mu Fn = 2 N
  EXPECT_TRUE(t.sliding);
  EXPECT_NEAR(length(t.force_N), 2.0, kTol);
  EXPECT_NEAR(t.force_N[0], -2.0 * 0.6, kTol) << "along -u, no damping while sliding";
  EXPECT_NEAR(t.force_N[1], -2.0 * 0.8, kTol);
  EXPECT_NEAR(length(u) * 1e6, 2.0, 1e-9) << "u = |F| / kt (1e-9: kt u is 1e6 x u)";
}

TEST(TangentialSpring, TheLimitIsCheckedOnTheSpringAloneAsInThePackagedModel) {
  // Like 'tangential history', the Coulomb test compares kt |u| (not the damped force) with
  // mu Fn: an unloaded spring keeps its damping force even at Fn = 0.
  double u[3] = {0.0, 0.0, 0.0};
  const double vt[3] = {1.0, 0.0, 0.0};
  const auto t = softbond::coulomb_tangential_force(u, vt, 1e6, 10.0, 0.0);
  EXPECT_FALSE(t.sliding);
  EXPECT_NEAR(t.force_N[0], -10.0, kTol);
}

TEST(TangentialSpring, TurnsWithTheSpinOfARigidPairThroughAFullTurn) {
  // A pair spinning about its axis n = z: the contact velocity is 0 and the spring must turn
  // with the pair. 2000 steps of phi: each turns by atan(phi), a lag of phi^3/3 per step.
  const int steps = 2000;
  const double phi = 2.0 * kPi / steps, n[3] = {0.0, 0.0, 1.0}, vt[3] = {0.0, 0.0, 0.0};
  double u[3] = {1.0, 0.0, 0.0};
  for (int k = 0; k < steps; ++k) softbond::advance_tangential_spring(u, n, phi, vt, 1.0);
  const double lag = steps * (phi - std::atan(phi));
  EXPECT_NEAR(std::atan2(u[1], u[0]), -lag, 1e-12) << "lag = steps (phi - atan phi)";
  EXPECT_NEAR(length(u), 1.0, 1e-13) << "length kept (2000 rescalings, 1e-13)";
}

TEST(TangentialSpring, FollowsATiltOfTheContactKeepingItsLength) {
  // The normal turns from x to y in 1000 steps; a spring along the tilt direction (y) must
  // end along -x with its length.
  const int steps = 1000;
  const double vt[3] = {0.0, 0.0, 0.0};
  double u[3] = {0.0, 2.0, 0.0};
  for (int k = 1; k <= steps; ++k) {
    const double a = 0.5 * kPi * k / steps;
    const double n[3] = {std::cos(a), std::sin(a), 0.0};
    softbond::advance_tangential_spring(u, n, 0.0, vt, 1.0);
  }
  EXPECT_NEAR(u[0], -2.0, 1e-12) << "1e-12: 1000 steps of round-off";
  EXPECT_NEAR(u[1], 0.0, 1e-12);
}

TEST(TangentialSpring, AddsTheTangentialIncrementAfterTurning) {
  const double n[3] = {0.0, 0.0, 1.0}, vt[3] = {0.5, -1.0, 0.0};
  double u[3] = {1.0, 0.0, 0.0};
  softbond::advance_tangential_spring(u, n, 0.0, vt, 2.0);  // u += vt dt
  EXPECT_NEAR(u[0], 2.0, kTol);
  EXPECT_NEAR(u[1], -2.0, kTol);
}

}  // namespace
