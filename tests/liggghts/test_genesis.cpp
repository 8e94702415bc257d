// Sample genesis: examples/genesis/make-sample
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
// `--servo porosity` holds the vessel porosity at the target instead (tested
// below, with the locked-in stress it costs), and the network keys of
// sample.json (Z ball-ball, Z bonded, Z without floaters) are checked against
// a count of this file's own from sample.data.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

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
                          kMakeSample + "' " + args + " --out '" + g.dir + "/sample' > '" + g.dir +
                          "/screen.txt' 2>&1";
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

struct Sphere {
  double r, x, y, z;
};

// The Atoms section of a granular data file: id type diameter density x y z.
std::vector<Sphere> read_spheres(const std::string &path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line) && line.rfind("Atoms", 0) != 0) {
  }
  std::getline(in, line);  // blank line after the section title
  std::vector<Sphere> out;
  while (std::getline(in, line) && !line.empty()) {
    std::istringstream w(line);
    double id, type, d, rho;
    Sphere s{};
    w >> id >> type >> d >> rho >> s.x >> s.y >> s.z;
    s.r = 0.5 * d;
    out.push_back(s);
  }
  return out;
}

// Contacts counted here, independently of make-sample (all pairs, O(N^2)).
struct Network {
  int n = 0;
  int contacts = 0;          // ball-ball pairs with d < R1 + R2
  int near_pairs = 0;        // pairs with d - (R1 + R2) <= gap (R1 + R2)/2
  double z_no_floaters = 0;  // Z among particles with >= 3 contacts (ball + wall)
};

// Cylinder vessel of radius Rv, z in [-H/2, H/2]: wall contacts where the
// sphere crosses the wall.
Network count_network(const std::vector<Sphere> &p, double Rv, double H, double gap) {
  Network net;
  net.n = static_cast<int>(p.size());
  std::vector<std::vector<int>> nbr(p.size());
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = i + 1; j < p.size(); ++j) {
      const double d = std::hypot(p[i].x - p[j].x, p[i].y - p[j].y, p[i].z - p[j].z);
      const double sum = p[i].r + p[j].r;
      if (d < sum) {
        ++net.contacts;
        nbr[i].push_back(static_cast<int>(j));
        nbr[j].push_back(static_cast<int>(i));
      }
      if (d - sum <= gap * 0.5 * sum) ++net.near_pairs;
    }
  std::vector<bool> keep(p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    const int walls = (Rv - std::hypot(p[i].x, p[i].y) < p[i].r) + (p[i].z + 0.5 * H < p[i].r) +
                      (0.5 * H - p[i].z < p[i].r);
    keep[i] = static_cast<int>(nbr[i].size()) + walls >= 3;
  }
  int kept = 0, ends = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (!keep[i]) continue;
    ++kept;
    for (int j : nbr[i]) ends += keep[j] ? 1 : 0;
  }
  net.z_no_floaters = kept ? static_cast<double>(ends) / kept : 0.0;
  return net;
}

// Seconds of the "[   12.3 s]" stamps of genesis.log lines that contain tag.
std::vector<double> stamps(const std::string &log, const std::string &tag) {
  std::vector<double> t;
  std::istringstream in(log);
  std::string line;
  while (std::getline(in, line))
    if (line.find(tag) != std::string::npos && line.size() > 10 && line[0] == '[')
      t.push_back(std::stod(line.substr(1)));
  return t;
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
  const Genesis c = make_sample("c", "--shape cylinder --diameter 0.014 --height 0.028 --seed 8");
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
  const Genesis g =
      make_sample("prism", "--shape prism --width 0.012 --depth 0.012 --height 0.024 --seed 7");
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
      {"--shape cylinder --diameter 0.01 --height 0.02 --seed 1 --servo volume",
       "--servo volume is not accepted; accepted values: stress | porosity"},
      {"--shape cylinder --diameter 0.01 --height 0.02 --seed 1 --carve 0.001",
       "--carve 0.001 is outside the accepted range [0.002656, 1]"},
      {"--shape cylinder --diameter 0.01 --height 0.02 --seed 1 --expand-friction -0.5",
       "--expand-friction -0.5 is outside the accepted range [0, 2]"},
      {"--shape cylinder --diameter 0.01 --height 0.02 --seed 1 --porosity-tol 0",
       "--porosity-tol 0 is outside the accepted range (0, 0.05]"},
      {"--shape cylinder --diameter 0.01 --height 0.02 --seed 1 --residual-limit 0",
       "--residual-limit 0 is outside the accepted range (0, 1e+15]"},
  };
  int k = 0;
  for (const Case &c : cases) {
    const Genesis g = make_sample("bad" + std::to_string(++k), c.args);
    EXPECT_EQ(g.exit_code, 2) << c.args << "\n" << g.screen;
    EXPECT_NE(g.screen.find(c.expected), std::string::npos) << c.args << "\n" << g.screen;
    EXPECT_FALSE(fs::exists(g.dir + "/sample/sample.data")) << c.args;
  }
}

// The network keys of sample.json against an independent count from
// sample.data, the Love contact stress against the wall stress LIGGGHTS
// measured, the residual stress after bonding, and live progress lines.
TEST(Genesis, ReportsNetworkCountedFromSampleDataAndProgressAsItHappens) {
  const Genesis g = make_sample("net", "--shape cylinder --diameter 0.014 --height 0.028 --seed 9");
  ASSERT_EQ(g.exit_code, 0) << g.screen;
  const std::string &j = g.json;
  const auto p = read_spheres(g.dir + "/sample/sample.data");
  ASSERT_EQ(static_cast<double>(p.size()), num(j, "n_particles"));
  const Network net = count_network(p, 0.007, 0.028, 1e-6);
  const double n = net.n;
  // counts are integers: the reported Z must be exactly 2 C / N (to print precision)
  EXPECT_NEAR(num(j, "coordination_ball_ball"), 2.0 * net.contacts / n, 1e-12);
  EXPECT_EQ(num(j, "n_ball_contacts"), net.contacts);
  // Z bonded is LIGGGHTS's bond count (fix softbond/install, gap 1e-6): it must
  // equal the pairs within the same gap counted here
  EXPECT_NEAR(num(j, "coordination_bonded"), 2.0 * net.near_pairs / n, 1e-12);
  EXPECT_NEAR(num(j, "coordination_no_floaters"), net.z_no_floaters, 1e-12);
  EXPECT_GE(num(j, "coordination_no_floaters"), num(j, "coordination_ball_ball"));
  // the interior (3 rmax from every wall) has no wall layer: more contacts
  EXPECT_GT(num(j, "coordination_interior"), num(j, "coordination_ball_ball"));
  // Love stress of the contacts = boundary traction (equilibrium): the only
  // differences are the residual unbalanced forces of a damped packing at
  // rest (measured 0.04 % on the seed-7 cylinder); 1 % leaves room
  EXPECT_NEAR(num(j, "contact_stress_pa"), num(j, "locked_in_stress_pa"),
              0.01 * num(j, "locked_in_stress_pa"));
  // after bonding and the wall-free relaxation the contacts keep part of the
  // locked-in stress (the bonds hold it); below the 1.5 MPa limit, no bond broken
  const double res = num(j, "residual_stress_pa");
  EXPECT_GT(res, 0.0);
  EXPECT_LT(res, num(j, "contact_stress_pa"));
  EXPECT_LT(res, 1.5e6);
  EXPECT_EQ(num(j, "n_bonds_broken_in_relaxation"), 0.0);
  // live progress: the 30 expansion increments and the servo iterations are
  // logged while LIGGGHTS runs, so their time stamps increase (a log written
  // after the run would stamp them all alike)
  const std::string log = read_text(g.dir + "/sample/genesis.log");
  const auto te = stamps(log, "expansion ");
  const auto ts = stamps(log, "servo iteration ");
  ASSERT_EQ(te.size(), 30u) << log;
  ASSERT_GE(ts.size(), 2u) << log;
  EXPECT_LT(te.front(), ts.back()) << log;
  EXPECT_LT(ts.front(), ts.back()) << log;
  EXPECT_NE(log.find("ETA"), std::string::npos);
}

// --servo porosity holds the porosity at the target: within +-0.005 (the
// servo's acceptance band of examples/genesis/README.md) measured from sample.data with overlaps
// subtracted, and within the servo's own --porosity-tol (0.002) on the sphere volume alone. A
// frictionless packing that dense carries hundreds of MPa: when the bonded specimen is released,
// its bonds break, and make-sample says so (exit 4).
TEST(Genesis, PorosityServoReachesTargetOnTinyCylinder) {
  const Genesis g = make_sample("por",
                                "--shape cylinder --diameter 0.014 --height 0.028 "
                                "--seed 7 --servo porosity --porosity 0.37");
  ASSERT_EQ(g.exit_code, 4) << g.screen;
  EXPECT_NE(g.screen.find("broke while the bonded specimen relaxed"), std::string::npos)
      << g.screen;
  const std::string &j = g.json;
  EXPECT_NE(j.find("\"servo\": \"porosity\""), std::string::npos);
  EXPECT_NEAR(num(j, "porosity"), 0.37, 0.005);
  EXPECT_NEAR(num(j, "porosity_no_overlap_correction"), 0.37, 0.002);
  // the stress servo jams this vessel at 0.41 with 1 MPa: 0.37 costs > 10 MPa
  EXPECT_GT(num(j, "locked_in_stress_pa"), 1e7);
  EXPECT_LT(num(j, "floater_fraction"), 0.01);
}

// --carve: genesis in a vessel wider by 2 x margin, then only the particles
// whose centres lie inside the requested cylinder are kept.
TEST(Genesis, CarvedSpecimenKeepsParticlesInsideTheVessel) {
  const Genesis g = make_sample(
      "carve", "--shape cylinder --diameter 0.012 --height 0.02 --seed 3 --carve 0.003");
  ASSERT_EQ(g.exit_code, 0) << g.screen;
  const std::string &j = g.json;
  const auto p = read_spheres(g.dir + "/sample/sample.data");
  ASSERT_EQ(static_cast<double>(p.size()), num(j, "n_particles"));
  EXPECT_LT(num(j, "n_particles"), num(j, "n_particles_genesis"));
  for (const Sphere &s : p) {
    EXPECT_LT(std::hypot(s.x, s.y), 0.006);
    // the end walls stay walls: a sphere crosses them only by its wall overlap,
    // h = F/(pi R E_c); at 1 MPa the mean wall force ~ sigma pi R^2/0.6 gives
    // h ~ 8e-5 R, and 1e-3 R allows 12 times that force (measured: 3e-4 R)
    EXPECT_LE(std::fabs(s.z) + s.r, 0.01 + 1e-3 * s.r);
  }
  EXPECT_EQ(num(j, "carve_margin_m"), 0.003);
  EXPECT_EQ(num(j, "diameter_m"), 0.012);
}
