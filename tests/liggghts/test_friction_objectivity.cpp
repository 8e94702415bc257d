// Objectivity of the packaged point-contact friction: a
// touching, UNbonded pair whose tangential spring (LIGGGHTS 'tangential
// history') is loaded by a shear u0 is rotated rigidly, spins included,
// through 90 degrees in 2000 steps (scenes/friction_rotate.in).  An
// objective spring turns with the pair: F2 after = Rot(90 deg) F2 before.
//
// Measured (this test pins it): a tilt of the pair (about z, normal in the
// rotation plane) is followed, since the history is re-projected onto the
// new tangent plane each step: direction within 1e-3 rad, magnitude -0.06 %.
// A spin about the pair axis is NOT followed: the relative velocity at the
// contact is zero, the spring keeps its global direction and after 90
// degrees points 90 degrees away from where the pair carried it (error
// = sqrt(2) |F_t|).  So the packaged friction is not objective under spin
// about the contact normal: its direction error equals the pair's rigid spin
// about the normal accumulated while the contact lasts.
//
// This project's 'tangential history/objective' (physics/tangential_spring.h) turns the spring
// with the pair's mean spin about the normal and keeps its length when it is projected onto
// the new contact plane: it follows both rotations.
#include <gtest/gtest.h>

#include <cmath>

#include "scene_runner.h"

using softbond_test::read_table;
using softbond_test::run_scene;
using softbond_test::SceneRun;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Forces {
  double before[3], after[3];  // F2 after the shear and after the rotation [N]
};

Forces rotate_pair(const char *ax, const char *az, const char *tangential = "history") {
  const SceneRun run =
      run_scene("friction_rotate.in", {{"ax", ax}, {"az", az}, {"tangential", tangential}});
  EXPECT_EQ(run.exit_code, 0) << run.screen.substr(0, 4000);
  const auto rows = read_table(run.file("friction.txt"));  // step fx fy fz
  Forces f{};
  for (const auto &r : rows) {
    if (r[0] == 100)
      for (int a = 0; a < 3; ++a) f.before[a] = r[1 + a];
    if (r[0] == 2100)
      for (int a = 0; a < 3; ++a) f.after[a] = r[1 + a];
  }
  return f;
}

double angle(const double *a, const double *b) {
  const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  return std::acos(dot / (std::hypot(a[0], a[1], a[2]) * std::hypot(b[0], b[1], b[2])));
}

}  // namespace

TEST(FrictionObjectivity, PackagedTangentialHistoryFollowsATiltOfThePair) {
  const Forces f = rotate_pair("0", "1");
  // Before: normal +x, tangential along y (ks u0 = 1.57 N).  Rot_z(90): (0, t, 0) -> (-t, 0, 0).
  const double ft0[3] = {0.0, f.before[1], 0.0};
  const double expected[3] = {-ft0[1], 0.0, 0.0};
  const double ft[3] = {f.after[0], 0.0, f.after[2]};  // normal is now +y
  ASSERT_GT(std::fabs(ft0[1]), 1.0);
  EXPECT_LT(angle(ft, expected), 1e-3) << "direction turned with the pair";
  // Magnitude: measured -0.06 % (re-projection of 2000 small rotations).
  EXPECT_NEAR(std::hypot(ft[0], ft[2]) / std::fabs(ft0[1]), 1.0, 1e-3);
}

TEST(FrictionObjectivity, PackagedTangentialHistoryDoesNotSpinWithThePairAboutItsAxis) {
  const Forces f = rotate_pair("1", "0");
  const double ft0[3] = {0.0, f.before[1], f.before[2]};
  const double expected[3] = {0.0, -ft0[2], ft0[1]};  // Rot_x(90): (y, z) -> (-z, y)
  const double ft[3] = {0.0, f.after[1], f.after[2]};
  ASSERT_GT(std::fabs(ft0[1]), 1.0);
  // Measured: 90 degrees off (the spring kept its global direction); pinned
  // to 0.5 degree.  An objective model would give 0.
  EXPECT_NEAR(angle(ft, expected), kPi / 2, 0.5 * kPi / 180);
  EXPECT_NEAR(angle(ft, ft0), 0.0, 0.5 * kPi / 180) << "it still points where it did";
}

TEST(FrictionObjectivity, ObjectiveSpringLoadsAsThePackagedOneUpToItsKeptLength) {
  // The shear stage (no rotation): both models integrate u += v_t dt, but the normal turns by
  // dtheta = (u0/100)/(2R) = 1e-6 rad per step as particle 2 moves, and the packaged projection
  // shortens u by dtheta^2/2 of its length per step where the objective one keeps it. Summed
  // over the 100 steps of a linearly growing u: |F| larger by 100 dtheta^2/4 = 2.5e-11.
  const Forces packaged = rotate_pair("1", "0");
  const Forces objective = rotate_pair("1", "0", "history/objective");
  const double rel = objective.before[1] / packaged.before[1] - 1.0;
  EXPECT_NEAR(rel, 2.5e-11, 0.3e-11) << "0.3e-11: the sum's discreteness (k/N weights)";
  // F_x: the normal force plus the tilted spring's 1.6e-4 N, which differs by 2.5e-11 of it.
  EXPECT_NEAR(objective.before[0], packaged.before[0], 1e-12);
  EXPECT_EQ(objective.before[2], 0.0);
}

TEST(FrictionObjectivity, ObjectiveSpringSpinsWithThePairAboutItsAxis) {
  const Forces f = rotate_pair("1", "0", "history/objective");
  const double ft0[3] = {0.0, f.before[1], f.before[2]};
  const double expected[3] = {0.0, -ft0[2], ft0[1]};  // Rot_x(90): (y, z) -> (-z, y)
  const double ft[3] = {0.0, f.after[1], f.after[2]};
  ASSERT_GT(std::fabs(ft0[1]), 1.0);
  // The spin is applied as a first-order turn per step (atan(phi) for phi): with
  // phi = 7.9e-4 rad the lag is 2000 phi^3/3 = 3e-7 rad; 1e-6 rad bounds it.
  EXPECT_LT(angle(ft, expected), 1e-6);
  // Length kept by the projection step to round-off over 2000 steps.
  EXPECT_NEAR(std::hypot(ft[1], ft[2]) / std::fabs(ft0[1]), 1.0, 1e-12);
}

TEST(FrictionObjectivity, ObjectiveSpringFollowsATiltOfThePairWithItsLength) {
  const Forces f = rotate_pair("0", "1", "history/objective");
  const double ft0[3] = {0.0, f.before[1], 0.0};
  const double expected[3] = {-ft0[1], 0.0, 0.0};  // Rot_z(90): (0, t, 0) -> (-t, 0, 0)
  const double ft[3] = {f.after[0], 0.0, f.after[2]};
  ASSERT_GT(std::fabs(ft0[1]), 1.0);
  // A spring along the tilt direction is turned exactly by the projection (frame_projection.h);
  // what remains is the lag of the sampled normal, below 1e-6 rad measured.
  EXPECT_LT(angle(ft, expected), 1e-6);
  // The packaged model loses 0.06 % here; the objective one keeps the length.
  EXPECT_NEAR(std::hypot(ft[0], ft[2]) / std::fabs(ft0[1]), 1.0, 1e-12);
}
