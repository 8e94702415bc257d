// Approximate objective rotation 'rotation project' (physics/frame_projection.h): closed forms
// of single steps, and the error of a loaded rigid rotation through 360 degrees against the
// exact rotation, next to the exact quaternion update of frame_rotation.h.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/frame_projection.h"
#include "physics/frame_rotation.h"

namespace {

using softbond::kPi;

// Unit-size vectors through one step: 1e-15 absolute is a few ulp.
constexpr double kTol = 1e-15;

void rotate_exact(const double axis[3], double angle, const double in[3], double out[3]) {
  softbond::copy3(in, out);
  softbond::rotate_about_axis(out, axis, std::cos(angle), std::sin(angle));
}

TEST(FrameProjection, SpinAloneTurnsByArctangentOfTheSpinAngleAndKeepsMagnitude) {
  const double n[3] = {0.0, 0.0, 1.0};
  const double phi = 0.3;  // large, so atan(phi) and phi differ clearly
  double v[3] = {2.0, 0.0, 0.0};
  softbond::project_into_plane(v, n, n, phi);
  EXPECT_NEAR(v[0], 2.0 * std::cos(std::atan(phi)), kTol);
  EXPECT_NEAR(v[1], 2.0 * std::sin(std::atan(phi)), kTol);
  EXPECT_EQ(v[2], 0.0);
}

TEST(FrameProjection, TiltAlongTheTiltDirectionIsExact) {
  // n turns about z by theta; v lies along the tilt direction (in the plane of both normals).
  const double theta = 0.2;
  const double n_old[3] = {1.0, 0.0, 0.0};
  const double n_new[3] = {std::cos(theta), std::sin(theta), 0.0};
  double v[3] = {0.0, 3.0, 0.0};
  softbond::project_into_plane(v, n_old, n_new, 0.0);
  EXPECT_NEAR(v[0], -3.0 * std::sin(theta), 4 * kTol);
  EXPECT_NEAR(v[1], 3.0 * std::cos(theta), 4 * kTol);
  EXPECT_EQ(v[2], 0.0);
}

TEST(FrameProjection, ComponentAlongTheTiltAxisIsUntouched) {
  const double theta = 0.2;
  const double n_old[3] = {1.0, 0.0, 0.0};
  const double n_new[3] = {std::cos(theta), std::sin(theta), 0.0};
  double v[3] = {0.0, 0.0, -1.5};
  softbond::project_into_plane(v, n_old, n_new, 0.0);
  EXPECT_EQ(v[0], 0.0);
  EXPECT_EQ(v[1], 0.0);
  EXPECT_EQ(v[2], -1.5);
}

TEST(FrameProjection, ZeroVectorAndVectorAlongTheNewNormalBecomeZero) {
  const double n[3] = {0.0, 1.0, 0.0};
  double zero[3] = {0.0, 0.0, 0.0};
  softbond::project_into_plane(zero, n, n, 0.1);
  EXPECT_EQ(softbond::norm3(zero), 0.0);
  double along[3] = {0.0, 2.0, 0.0};
  softbond::project_into_plane(along, n, n, 0.0);
  EXPECT_EQ(softbond::norm3(along), 0.0);
}

struct TurnError {
  double magnitude;  // largest | |v| - |v_exact| | / |v_exact| over the turn [-]
  double direction;  // largest angle between v and v_exact over the turn [rad]
};

// A loaded bond (stored in-plane vector v0 = (0, -1.5, 2) at n0 = x) turned rigidly through
// 360 degrees about the unit axis in steps of inc_rad, with the spin (w . n) dt of each step.
template <typename Update>
TurnError full_turn_error(const double axis[3], double inc_rad, Update update) {
  const double n0[3] = {1.0, 0.0, 0.0}, v0[3] = {0.0, -1.5, 2.0};
  double v[3], n_old[3];
  softbond::copy3(v0, v);
  softbond::copy3(n0, n_old);
  const int steps = static_cast<int>(std::lround(2.0 * kPi / inc_rad));
  const double d = 2.0 * kPi / steps;
  TurnError e{0.0, 0.0};
  for (int i = 1; i <= steps; ++i) {
    double n_new[3], v_exact[3], c[3];
    rotate_exact(axis, d * i, n0, n_new);
    update(v, n_old, n_new, softbond::dot3(axis, n_new) * d);
    softbond::copy3(n_new, n_old);
    rotate_exact(axis, d * i, v0, v_exact);
    softbond::cross3(v, v_exact, c);
    e.magnitude = std::fmax(e.magnitude, std::fabs(softbond::norm3(v) - 2.5) / 2.5);
    e.direction =
        std::fmax(e.direction, std::atan2(softbond::norm3(c), softbond::dot3(v, v_exact)));
  }
  return e;
}

// Three axes: normal to the bond (tilt only), and two oblique ones (tilt and spin).
const double kAxes[3][3] = {{0.0, 0.0, 1.0},
                            {1.0 / std::sqrt(14.0), 2.0 / std::sqrt(14.0), 3.0 / std::sqrt(14.0)},
                            {std::sqrt(0.5), 0.0, std::sqrt(0.5)}};
const double kIncrementsDeg[4] = {0.01, 0.1, 1.0, 10.0};

TEST(FrameProjection, RigidTurnKeepsMagnitudeAndDirectionErrorIsBelowOneAndAHalfIncrements) {
  for (const auto &axis : kAxes) {
    for (double deg : kIncrementsDeg) {
      const double inc = deg * kPi / 180.0;
      const TurnError e = full_turn_error(axis, inc, softbond::project_into_plane);
      // Rescaling keeps |v| to round-off: 36,000 steps of a few ulp each gave <= 1.3e-12.
      EXPECT_LT(e.magnitude, 1e-11) << "increment " << deg << " deg";
      // O(inc^2) per step over 2 pi / inc steps: measured 1.51 inc at 0.01 deg (normal axis,
      // largest), 1.35 inc at 10 deg; 1.6 inc bounds every case.
      EXPECT_LT(e.direction, 1.6 * inc) << "increment " << deg << " deg";
    }
  }
}

TEST(FrameProjection, DirectionErrorOfAFullTurnIsFirstOrderInTheIncrement) {
  // Ten times smaller steps, ten times smaller error (measured ratio 10.0 +- 0.2).
  for (const auto &axis : kAxes) {
    const double coarse = full_turn_error(axis, 1e-2, softbond::project_into_plane).direction;
    const double fine = full_turn_error(axis, 1e-3, softbond::project_into_plane).direction;
    EXPECT_NEAR(coarse / fine, 10.0, 0.5);
  }
}

TEST(FrameProjection, ExactQuaternionUpdateIsFarMoreAccurateOnTheSameTurn) {
  // Reference for the doc table: the exact update is limited by its spin angle (w . n_new) dt
  // only (5.6e-5 rad at 1 deg, measured), the projection by its O(inc^2) tilt (1.3e-2 rad).
  for (const auto &axis : kAxes) {
    const double inc = kPi / 180.0;
    const TurnError exact = full_turn_error(axis, inc, softbond::rotate_into_plane);
    const TurnError proj = full_turn_error(axis, inc, softbond::project_into_plane);
    EXPECT_LT(exact.direction, 1e-4);
    EXPECT_LT(exact.magnitude, 1e-13);
    EXPECT_GT(proj.direction, 100 * exact.direction);
  }
}

}  // namespace
