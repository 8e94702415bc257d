// Sample genesis (issue 4 item 1; model-spec.md §7.2): examples/genesis/make-sample
// run through build/liggghts-softbond on CI-sized vessels (about 500
// particles, 10-20 s each on one rank).  Checked: the outputs exist with the
// keys the lab-test scenes read; the expansion reaches the target porosity
// exactly; the locked-in mean wall stress is within the servo tolerance (5 %)
// of sigma0 and every wall within +-10 %; the floater fraction is below 1 %;
// the bond-count dry run agrees with the contacts of sample.data; the same
// seed gives a bitwise identical sample.data; bad options stop with a message
// naming the option, the value and the accepted range.
//
// The final porosity is NOT the target: a frictionless packing jams at its
// own porosity, which in a small vessel is raised by the walls (0.41 for
// D = 14 mm, 0.383 for D = 30 mm, 0.378 for D = 40 mm; examples/genesis/README.md).
// The test checks the band [target, target + 0.07] for the tiny vessels.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>

#include "scene_runner.h"

using softbond_test::read_text;

namespace fs = std::filesystem;

namespace {

const std::string kMakeSample = std::string(SOFTBOND_REPO_DIR) + "/examples/genesis/make-sample";

struct Genesis {
  int exit_code = -1;
  std::string dir;     // --out directory
  std::string screen;  // stdout + stderr of make-sample
  std::string json;    // DIR/sample.json
};

std::string test_dir(const std::string &tag) {
  const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(SOFTBOND_TEST_WORK_DIR) /
                       (std::string(info->test_suite_name()) + "." + info->name() + "-" + tag);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

Genesis make_sample(const std::string &tag, const std::string &args) {
  Genesis g;
  g.dir = test_dir(tag);
  const std::string cmd = "SOFTBOND_EXECUTABLE='" + std::string(SOFTBOND_EXECUTABLE) + "' '" +
                          kMakeSample + "' " + args + " --out '" + g.dir + "/sample' > '" +
                          g.dir + "/screen.txt' 2>&1";
  const int status = std::system(cmd.c_str());
  g.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  g.screen = read_text(g.dir + "/screen.txt");
  g.json = read_text(g.dir + "/sample/sample.json");
  return g;
}

// A number of the flat top level of sample.json, or NaN if absent / null.
double num(const std::string &json, const std::string &key) {
  const std::regex re("\"" + key + "\": (-?[0-9.eE+-]+)");
  std::smatch m;
  if (!std::regex_search(json, m, re)) return std::nan("");
  return std::stod(m[1]);
}

// A number inside the "wall_stress_pa" object.
double wall(const std::string &json, const std::string &name) {
  const auto at = json.find("\"wall_stress_pa\"");
  if (at == std::string::npos) return std::nan("");
  return num(json.substr(at, json.find('}', at) - at), name);
}

// Checks shared by all shapes.  sigma0 = 1 MPa, porosity target 0.36.
void expect_valid_sample(const Genesis &g, std::initializer_list<const char *> walls) {
  ASSERT_EQ(g.exit_code, 0) << g.screen;
  ASSERT_TRUE(fs::exists(g.dir + "/sample/sample.data"));
  ASSERT_TRUE(fs::exists(g.dir + "/sample/genesis.log"));
  const std::string &j = g.json;
  for (const char *key : {"diameter_m", "height_m", "thickness_m"})  // present (may be null)
    EXPECT_NE(j.find("\"" + std::string(key) + "\":"), std::string::npos) << key;
  EXPECT_EQ(num(j, "rmin"), 0.8e-3);
  EXPECT_EQ(num(j, "rmax"), 1.328e-3);
  EXPECT_EQ(num(j, "seed"), 7);
  EXPECT_EQ(num(j, "porosity_target"), 0.36);
  EXPECT_NEAR(num(j, "porosity_after_expansion"), 0.36, 1e-9);
  const double n = num(j, "porosity");
  EXPECT_GE(n, 0.36);
  EXPECT_LE(n, 0.43);
  const double np = num(j, "n_particles");
  EXPECT_GE(np, 300);
  EXPECT_LE(np, 700);
  // isostatic frictionless packings: about 4.5-6 ball-ball contacts
  EXPECT_GT(num(j, "coordination"), 4.0);
  EXPECT_LT(num(j, "coordination"), 6.5);
  // every contact (overlap) is bonded; a gap of 1e-6 mean radii adds none or few
  const double contacts = num(j, "n_ball_contacts");
  EXPECT_GE(num(j, "n_bonds"), contacts);
  EXPECT_LE(num(j, "n_bonds"), contacts + 5);
  EXPECT_NEAR(num(j, "n_bonds"), num(j, "coordination") * np / 2.0, 5.0);
  EXPECT_EQ(num(j, "sigma0_pa"), 1e6);
  EXPECT_NEAR(num(j, "locked_in_stress_pa"), 1e6, 0.05e6);
  for (const char *w : walls) EXPECT_NEAR(wall(j, w), 1e6, 0.1e6) << w;
  EXPECT_LT(num(j, "floater_fraction"), 0.01);
  EXPECT_LT(num(j, "floater_fraction_liggghts"), 0.01);
  EXPECT_GT(num(j, "runtime_s"), 0.0);
  EXPECT_LT(num(j, "runtime_s"), 60.0);
}

}  // namespace

TEST(Genesis, TinyCylinderMeetsTargetsAndIsDeterministic) {
  const std::string args =
      "--shape cylinder --diameter 0.014 --height 0.028 --porosity 0.36 --sigma0 1e6 --seed 7";
  const Genesis a = make_sample("a", args);
  expect_valid_sample(a, {"lateral", "bottom", "top"});
  EXPECT_EQ(num(a.json, "diameter_m"), 0.014);
  EXPECT_EQ(num(a.json, "height_m"), 0.028);
  const Genesis b = make_sample("b", args);
  ASSERT_EQ(b.exit_code, 0) << b.screen;
  const std::string da = read_text(a.dir + "/sample/sample.data");
  EXPECT_FALSE(da.empty());
  EXPECT_TRUE(da == read_text(b.dir + "/sample/sample.data"))
      << "same seed, same layout: sample.data must be identical";
  // another seed gives another sample
  const Genesis c = make_sample(
      "c", "--shape cylinder --diameter 0.014 --height 0.028 --seed 8");
  ASSERT_EQ(c.exit_code, 0) << c.screen;
  EXPECT_FALSE(da == read_text(c.dir + "/sample/sample.data"));
}

TEST(Genesis, TinyDisc) {
  const Genesis g = make_sample("disc", "--shape disc --diameter 0.02 --thickness 0.012 --seed 7");
  expect_valid_sample(g, {"lateral", "front", "back"});
  EXPECT_EQ(num(g.json, "thickness_m"), 0.012);
  EXPECT_NE(g.json.find("\"axis\": \"y\""), std::string::npos);
}

TEST(Genesis, TinyPrism) {
  const Genesis g = make_sample(
      "prism", "--shape prism --width 0.012 --depth 0.012 --height 0.024 --seed 7");
  expect_valid_sample(g, {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"});
}

TEST(Genesis, BadOptionsNameOptionValueAndRange) {
  struct Case {
    std::string args, expected;
  };
  const Case cases[] = {
      {"--shape sphere --diameter 0.01 --height 0.02 --seed 1", "--shape sphere"},
      {"--shape cylinder --diameter 0.01 --height 0.02 --seed 1 --porosity 0.9",
       "--porosity 0.9 is outside the accepted range [0.25, 0.7]"},
      {"--shape cylinder --diameter 0.004 --height 0.02 --seed 1",
       "--diameter 0.004 is outside the accepted range [0.005312, 10]"},
      {"--shape cylinder --height 0.02 --seed 1", "--diameter is required for --shape cylinder"},
      {"--shape disc --diameter 0.02 --thickness 0.01 --height 0.02 --seed 1",
       "--height 0.02 is not used by --shape disc"},
      {"--shape cylinder --diameter 0.01 --height 0.02 --seed 0",
       "--seed 0 is outside the accepted range [1, 2147483647]"},
      {"--shape cylinder --diameter 0.01 --height 0.02 --seed 1 --rmax 0.0005",
       "--rmax 0.0005 is outside the accepted range [0.0008, 1]"},
      {"--shape cylinder --diameter 0.01 --height 0.02 --seed 1 --sigma0 -1",
       "--sigma0 -1 is outside the accepted range (0, 1e+09]"},
  };
  int k = 0;
  for (const Case &c : cases) {
    const Genesis g = make_sample("bad" + std::to_string(++k), c.args);
    EXPECT_EQ(g.exit_code, 2) << c.args << "\n" << g.screen;
    EXPECT_NE(g.screen.find(c.expected), std::string::npos) << c.args << "\n" << g.screen;
    EXPECT_FALSE(fs::exists(g.dir + "/sample/sample.data")) << c.args;
  }
}
