// fix addtorque/atom run through build/liggghts-softbond (scene
// tests/liggghts/scenes/addtorque_sphere.in, doc/fix_addtorque_atom.md).
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <string>

#include "scene_runner.h"

using softbond_test::error_line;
using softbond_test::read_table;
using softbond_test::run_scene;
using softbond_test::SceneRun;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double R = 1e-3;                                // radius [m]
constexpr double m = 4.0 / 3.0 * kPi * R * R * R * 2630;  // mass [kg]
constexpr double I = 0.4 * m * R * R;                     // moment of inertia [kg m^2]
constexpr double dt = 1e-6;                               // [s]

// Expects the scene to stop at the fix command with an ERROR line holding every part.
void expect_rejected(const std::string &torque, std::initializer_list<std::string> parts,
                     const std::string &atomstyle = "granular") {
  const SceneRun run =
      run_scene("addtorque_sphere.in", {{"torque", torque}, {"atomstyle", atomstyle}});
  EXPECT_NE(run.exit_code, 0) << run.screen;
  const std::string line = error_line(run.screen);
  for (const std::string &part : parts)
    EXPECT_NE(line.find(part), std::string::npos) << "'" << part << "' not in: " << line;
}

}  // namespace

TEST(AddTorqueAtom, ConstantTorqueSpinsUpTheGroupsSphereAtTOverIFromTheFirstStep) {
  const SceneRun run = run_scene("addtorque_sphere.in", {{"torque", "1e-6 -2e-6 3e-6"}});
  ASSERT_EQ(run.exit_code, 0) << run.screen;
  const auto rows = read_table(run.file("spin.txt"));
  ASSERT_EQ(rows.size(), 10u);
  const double T[3] = {1e-6, -2e-6, 3e-6};
  for (const auto &r : rows)
    for (int d = 0; d < 3; ++d) {
      // omega = T n dt / I exactly when the set-up force evaluation has the torque too
      // (else n - 1/2 steps); 1e-12 is round-off of n additions.
      const double expected = T[d] * r[0] * dt / I;
      EXPECT_NEAR(r[1 + d], expected, 1e-12 * std::fabs(expected)) << r[0];
      EXPECT_EQ(r[4 + d], 0.0) << "sphere 2 is not in the group";
    }
}

TEST(AddTorqueAtom, BadArgumentsStopNamingTheStyleTheValueAndTheAcceptedRange) {
  expect_rejected("1 2", {"fix addtorque/atom", "expects 3 values Tx Ty Tz [N m], got 2"});
  expect_rejected("1 2 3 4", {"fix addtorque/atom", "got 4"});
  expect_rejected("1 x 2", {"fix addtorque/atom", "'Ty'", "expects a number, got 'x'"});
  expect_rejected("1 2 inf", {"fix addtorque/atom", "Tz = inf", "accepted range finite"});
  expect_rejected("1 2 3", {"fix addtorque/atom", "no per-atom torque", "granular"}, "atomic");
}
