// Objective rotation of stored contact-plane vectors, doc/model.md §6.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/frame_rotation.h"

namespace {

using softbond::kPi;

// Unit-size vectors through a handful of rotations: 1e-14 absolute is ~50 ulp.
constexpr double kTol = 1e-14;

void rotate_exact(const double axis[3], double angle, const double in[3], double out[3]) {
  softbond::copy3(in, out);
  softbond::rotate_about_axis(out, axis, std::cos(angle), std::sin(angle));
}

TEST(FrameRotation, UnchangedNormalAndZeroSpinIsNoOp) {
  const double n[3] = {0.0, 0.0, 1.0};
  double v[3] = {0.3, -0.4, 0.0};
  softbond::rotate_into_plane(v, n, n, 0.0);
  EXPECT_EQ(v[0], 0.3);
  EXPECT_EQ(v[1], -0.4);
  EXPECT_EQ(v[2], 0.0);
}

TEST(FrameRotation, SpinAloneRotatesAboutNormal) {
  const double n[3] = {0.0, 0.0, 1.0};
  double v[3] = {1.0, 0.0, 0.0};
  softbond::rotate_into_plane(v, n, n, kPi / 2.0);
  EXPECT_NEAR(v[0], 0.0, kTol);
  EXPECT_NEAR(v[1], 1.0, kTol);
  EXPECT_NEAR(v[2], 0.0, kTol);
}

TEST(FrameRotation, TiltCarriesVectorIntoNewPlaneWithMinimalRotation) {
  const double n_old[3] = {1.0, 0.0, 0.0};
  const double n_new[3] = {std::cos(0.1), std::sin(0.1), 0.0};  // turned about z by 0.1 rad
  double v[3] = {0.0, 2.0, 1.0};
  softbond::rotate_into_plane(v, n_old, n_new, 0.0);
  EXPECT_NEAR(v[0], -2.0 * std::sin(0.1), kTol);
  EXPECT_NEAR(v[1], 2.0 * std::cos(0.1), kTol);
  EXPECT_NEAR(v[2], 1.0, kTol);  // component along the tilt axis untouched
}

TEST(FrameRotation, TumbleAboutInPlaneAxisReturnsVectorAfterFullTurn) {
  const double axis[3] = {0.0, 0.0, 1.0};
  const double n0[3] = {1.0, 0.0, 0.0};
  double v[3] = {0.0, 0.6, 0.8};
  double n_old[3] = {1.0, 0.0, 0.0};
  const int steps = 3600;
  for (int i = 1; i <= steps; ++i) {
    double n_new[3];
    rotate_exact(axis, 2.0 * kPi * i / steps, n0, n_new);
    softbond::rotate_into_plane(v, n_old, n_new, 0.0);
    softbond::copy3(n_new, n_old);
  }
  // 3600 rotations, each exact to a few ulp: the error random-walks to ~1e-14; 1e-12 is safe.
  EXPECT_NEAR(v[0], 0.0, 1e-12);
  EXPECT_NEAR(v[1], 0.6, 1e-12);
  EXPECT_NEAR(v[2], 0.8, 1e-12);
}

TEST(FrameRotation, RigidRotationAboutGeneralAxisKeepsMagnitudeAndPlane) {
  const double len = std::sqrt(14.0);
  const double axis[3] = {1.0 / len, 2.0 / len, 3.0 / len};
  const double n0[3] = {1.0, 0.0, 0.0};
  double v[3] = {0.0, -1.5, 2.0};
  double n_old[3] = {1.0, 0.0, 0.0};
  const int steps = 3600;
  const double dphi = 2.0 * kPi / steps;
  for (int i = 1; i <= steps; ++i) {
    double n_new[3];
    rotate_exact(axis, dphi * i, n0, n_new);
    const double spin = softbond::dot3(axis, n_new) * dphi;  // (w . n) dt
    softbond::rotate_into_plane(v, n_old, n_new, spin);
    softbond::copy3(n_new, n_old);
  }
  // Each step is an exact rotation plus a projection removing O(eps) off-plane round-off, so
  // |v| drifts only by accumulated round-off (~1e-14 after 3600 steps); 1e-12 relative is safe.
  EXPECT_NEAR(softbond::norm3(v), 2.5, 1e-12 * 2.5);
  EXPECT_NEAR(softbond::dot3(v, n_old), 0.0, 1e-12 * 2.5);
}

TEST(FrameRotation, AntiparallelNormalsLeaveAFiniteInPlaneVector) {
  const double n_old[3] = {1.0, 0.0, 0.0};
  const double n_new[3] = {-1.0, 0.0, 0.0};
  double v[3] = {0.0, 1.0, 0.0};
  softbond::rotate_into_plane(v, n_old, n_new, 0.0);
  EXPECT_TRUE(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]));
  EXPECT_NEAR(softbond::norm3(v), 1.0, kTol);
}

}  // namespace
