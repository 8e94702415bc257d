// Objectivity of the packaged point-contact friction (issue 10 item 6): a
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

Forces rotate_pair(const char *ax, const char *az) {
  const SceneRun run = run_scene("friction_rotate.in", {{"ax", ax}, {"az", az}});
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
