// The time-step guard and fix softbond/guard (contact_models/
// softbond_timestep_guard.h, fixes/fix_softbond_guard.cpp): a time step
// above dtSafety x the critical step stops the run before its first step
// (34 x the critical step must not just print a WARNING and finish with
// exit code 0); the estimate includes wall contacts and is redone at
// every run; a diverged run (lost atoms, NaN or infinite values) stops with
// an error naming the step.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>

#include "scene_runner.h"

using softbond_test::count_lines_starting_with;
using softbond_test::error_line;
using softbond_test::num;
using softbond_test::run_scene;
using softbond_test::SceneRun;
using softbond_test::Vars;

namespace {

constexpr double kPi = 3.14159265358979323846;

double printed_critical_step(const std::string &screen) {
  std::smatch m;
  if (!std::regex_search(screen, m, std::regex("critical time step ([0-9.eE+-]+) s"))) return -1;
  return std::stod(m[1]);
}

void expect_error_naming(const SceneRun &run, std::initializer_list<std::string> parts) {
  EXPECT_NE(run.exit_code, 0) << run.screen.substr(0, 4000);
  const std::string line = error_line(run.screen);
  ASSERT_FALSE(line.empty()) << "no ERROR line:\n" << run.screen.substr(0, 4000);
  for (const std::string &part : parts)
    EXPECT_NE(line.find(part), std::string::npos) << "'" << part << "' not in: " << line;
  std::cout << "[ message  ] " << line << "\n";
}

// 3x3x3-cell block (108 spheres): its critical step, probed with dt = 0.
double block_critical_step() {
  const SceneRun probe =
      run_scene("block.in", {{"mode", "pull"}, {"cells", "3"}, {"steps", "0"}, {"dt", "0"}});
  EXPECT_EQ(probe.exit_code, 0) << probe.screen.substr(0, 4000);
  return printed_critical_step(probe.screen);
}

}  // namespace

TEST(Guard, TimestepOfThirtyFourCriticalStepsStopsBeforeTheFirstStepNamingStepsAndKeyword) {
  const double crit = block_critical_step();
  ASSERT_GT(crit, 0.0);
  const SceneRun run = run_scene(
      "block.in", {{"mode", "pull"}, {"cells", "3"}, {"steps", "2000"}, {"dt", num(34 * crit)}});
  expect_error_naming(run, {"cohesion softbond: timestep", "exceeds dtSafety = 0.8",
                            "critical time step", "34 x", "dtSafetyAction warn"});
  // The bond-installing run 0 is the first run: nothing ran, nothing was recorded.
  EXPECT_EQ(count_lines_starting_with(run.screen, "Loop time"), 0) << run.screen;
  EXPECT_FALSE(std::filesystem::exists(run.file("cracks.csv")));
}

TEST(Guard, DtSafetyActionWarnRunsOnAndTheDivergedRunStopsNamingTheStepOfTheLoss) {
  const double crit = block_critical_step();
  ASSERT_GT(crit, 0.0);
  // thermo_modify lost error (LAMMPS's default): LIGGGHTS deletes atoms that
  // leave the fixed box and lowers its own count, so only the guard stops it.
  const SceneRun run = run_scene("block.in", {{"mode", "pull"},
                                              {"cells", "3"},
                                              {"steps", "2000"},
                                              {"dt", num(34 * crit)},
                                              {"extra", "dtSafetyAction warn"}});
  EXPECT_NE(run.screen.find("WARNING: cohesion softbond: timestep"), std::string::npos);
  // Measured: the block flies apart within the first 100 steps (72 of 108 lost).
  expect_error_naming(
      run, {"fix softbond/guard: step 100", "atoms lost", "of 108", "thermo_modify lost"});
  EXPECT_EQ(count_lines_starting_with(run.screen, "Loop time"), 1) << "only run 0 finished";
}

TEST(Guard, ThermoModifyLostWarnReportsTheLossAndGoesOn) {
  const double crit = block_critical_step();
  ASSERT_GT(crit, 0.0);
  const SceneRun run = run_scene("block.in", {{"mode", "pull"},
                                              {"cells", "3"},
                                              {"steps", "200"},
                                              {"dt", num(34 * crit)},
                                              {"extra", "dtSafetyAction warn"},
                                              {"lost", "warn"}});
  EXPECT_EQ(run.exit_code, 0) << run.screen.substr(0, 4000);
  EXPECT_NE(run.screen.find("WARNING: fix softbond/guard: step 100"), std::string::npos)
      << run.screen.substr(0, 4000);
}

TEST(Guard, WallContactEntersTheCriticalTimestepAsPiREc) {
  const double R = 1e-3, Ec = 20e9, rho = 2630;
  const double m = 4.0 / 3.0 * kPi * R * R * R * rho;
  const double expected = std::sqrt(m / (kPi * R * Ec));  // wall kn = pi R E_c, nothing else
  const SceneRun run = run_scene("guard_wall.in", {});
  ASSERT_EQ(run.exit_code, 0) << run.screen.substr(0, 4000);
  // Printed with 6 significant digits: relative 1e-5 covers the rounding.
  EXPECT_NEAR(printed_critical_step(run.screen), expected, 1e-5 * expected);
  EXPECT_EQ(count_lines_starting_with(run.screen, "Loop time"), 2);
}

TEST(Guard, CheckIsRedoneAtEveryRunAndCountsAWallDefinedAfterTheFirstRun) {
  const double R = 1e-3, Ec = 20e9, rho = 2630;
  const double crit = std::sqrt(4.0 / 3.0 * kPi * R * R * R * rho / (kPi * R * Ec));
  // 0.9 x crit: above dtSafety 0.8 only with the wall's stiffness counted.
  const SceneRun run = run_scene("guard_wall.in", {{"dt2", num(0.9 * crit)}});
  expect_error_naming(
      run, {"timestep", "exceeds dtSafety = 0.8", "critical time step", "dtSafetyAction warn"});
  EXPECT_EQ(count_lines_starting_with(run.screen, "Loop time"), 1) << "the second run never ran";
  const SceneRun raised =
      run_scene("guard_wall.in", {{"dt2", num(0.9 * crit)}, {"extra", "dtSafety 1.0"}});
  EXPECT_EQ(raised.exit_code, 0) << "dtSafety 1.0 accepts 0.9 of it:\n" << raised.screen;
}

TEST(Guard, InfiniteForceStopsTheRunNamingTheStepAndTheAtom) {
  const SceneRun run = run_scene("guard_wall.in", {{"blowup", "1"}});
  expect_error_naming(run, {"fix softbond/guard: step 10", "NaN or infinite", "atom ID 1"});
  EXPECT_EQ(count_lines_starting_with(run.screen, "Loop time"), 1);
}

TEST(Guard, UnknownDtSafetyActionIsRejectedNamingTheAcceptedValues) {
  const SceneRun run = run_scene("guard_wall.in", {{"extra", "dtSafetyAction maybe"}});
  expect_error_naming(run, {"dtSafetyAction = 'maybe'", "accepted values: error warn"});
  EXPECT_EQ(count_lines_starting_with(run.screen, "Loop time"), 0);
}
