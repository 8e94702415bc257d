// CI-sized lab tests of examples/lab/in.triaxial, in.extension and
// in.brazilian on tiny make-sample specimens (a 12 x 24 mm cylinder of about
// 330 particles and a 12 x 6 mm disc of about 640 half-size particles,
// Berea parameters):
//  * the membrane (fix softbond/membrane) holds the confining stress within
//    +-2 % of the target over the whole loading phase (the recorded
//    stress_lateral_pa), and sigma1 starts at the confining stress;
//  * triaxial compression, triaxial extension and the Brazilian test run end
//    to end, stop after the peak, and post/analyze-run writes summary.json;
//  * the membrane applies the same loads on 1 and 2 MPI ranks.
// The loading rate is raised (4 /s) to keep each run short; these are
// machinery tests, not strength predictions (examples/envelope/RESULTS.md).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "scene_runner.h"

using softbond_test::json_number;
using softbond_test::read_text;
using softbond_test::run_scene_in;
using softbond_test::SceneRun;
using softbond_test::Vars;

namespace fs = std::filesystem;

namespace {

const std::string kRepo = SOFTBOND_REPO_DIR;
const std::string kLab = kRepo + "/examples/lab";

// Header + numeric rows of a CSV; lines starting with '#' are skipped.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int col(const std::string &n) const {
    for (size_t c = 0; c < header.size(); ++c)
      if (header[c] == n) return int(c);
    return -1;
  }
};

Csv read_csv_skip_comments(const std::string &path) {
  Csv t;
  std::ifstream in(path);
  std::string line, cell;
  if (!std::getline(in, line)) return t;
  std::istringstream h(line);
  while (std::getline(h, cell, ',')) t.header.push_back(cell);
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::vector<double> row;
    while (std::getline(s, cell, ',')) row.push_back(std::strtod(cell.c_str(), nullptr));
    t.rows.push_back(row);
  }
  return t;
}

std::string work_dir(const std::string &name) {
  const fs::path d = fs::path(SOFTBOND_TEST_WORK_DIR) / ("LabTriaxial." + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

// make-sample once per test binary run; returns the sample directory.  ctest
// runs each test in its own process, possibly in parallel, so the directory
// is per process.
std::string sample(const std::string &name, const std::string &args) {
  static std::vector<std::string> made;
  const std::string dir = std::string(SOFTBOND_TEST_WORK_DIR) + "/LabTriaxial.samples-" +
                          std::to_string(::getpid()) + "/" + name;
  for (const auto &m : made)
    if (m == dir) return dir;
  fs::remove_all(dir);
  fs::create_directories(fs::path(dir).parent_path());
  const std::string cmd = "'" + kRepo + "/bin/softbond' sample " + args + " --seed 1 --out '" +
                          dir + "' --exe '" + SOFTBOND_EXECUTABLE + "' > '" + dir + ".log' 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << read_text(dir + ".log");
  made.push_back(dir);
  return dir;
}

std::string cylinder() {
  return sample("cylinder", "--shape cylinder --diameter 0.012 --height 0.024");
}
// Half-size particles: with the standard radii a disc this small has too few
// particles at the platen contacts and its load drops by rearrangement.
std::string disc() {
  return sample("disc",
                "--shape disc --diameter 0.012 --thickness 0.006 --rmin 0.0004 --rmax 0.000664");
}

SceneRun lab(const std::string &scene, const std::string &dir, Vars vars, int np = 1) {
  vars.push_back({"labdir", kLab});
  vars.push_back({"outdir", dir + "/run"});
  vars.push_back({"np", std::to_string(np)});
  SceneRun r = run_scene_in(dir, kLab + "/" + scene, vars, np);
  EXPECT_EQ(r.exit_code, 0) << r.screen.substr(r.screen.size() > 4000 ? r.screen.size() - 4000 : 0);
  return r;
}

bool analyze(const std::string &run_dir) {
  const std::string cmd =
      "'" + kRepo + "/bin/softbond' analyze '" + run_dir + "' > '" + run_dir + "/analyze.txt' 2>&1";
  return std::system(cmd.c_str()) == 0 && fs::exists(run_dir + "/summary.json");
}

}  // namespace

TEST(LabTriaxial, MembraneHoldsConfinementWithinTwoPercentAndTestRunsToPostPeak) {
  const double target = 10e6;
  const std::string dir = work_dir("triaxial");
  const SceneRun r =
      lab("in.triaxial", dir, {{"sampledir", cylinder()}, {"confining", "10e6"}, {"rate", "4.0"}});
  const Csv t = read_csv_skip_comments(dir + "/run/stress_strain.csv");
  const int cl = t.col("stress_lateral_pa"), ca = t.col("stress_axial_pa"), cs = t.col("step");
  ASSERT_GE(cl, 0);
  ASSERT_GE(ca, 0);
  ASSERT_GT(t.rows.size(), 20u);
  double worst = 0.0, peak = 0.0;
  for (const auto &row : t.rows) {
    worst = std::max(worst, std::fabs(row[cl] / target - 1.0));
    peak = std::max(peak, row[ca]);
  }
  EXPECT_LT(worst, 0.02) << "largest relative deviation of stress_lateral_pa from " << target;
  // sigma1 starts at the confining stress (isotropic consolidation) ...
  EXPECT_NEAR(t.rows.front()[ca] / target, 1.0, 0.1) << "step " << t.rows.front()[cs];
  // ... and its peak is well above it.
  EXPECT_GT(peak, 2.0 * target);
  EXPECT_NE(r.screen.find("TRIAXIAL_DONE reason post_peak"), std::string::npos);
  ASSERT_TRUE(analyze(dir + "/run")) << read_text(dir + "/run/analyze.txt");
  const std::string summary = read_text(dir + "/run/summary.json");
  EXPECT_NE(summary.find("\"test\": \"triaxial\""), std::string::npos) << summary;
  EXPECT_NEAR(json_number(summary, "ucs_mpa"), peak / 1e6, 1e-6 * peak);
  EXPECT_NE(read_text(dir + "/run/test.json").find("\"confining_pa\": 10e6"), std::string::npos);
}

TEST(LabTriaxial, ExtensionFailsInAxialTensionUnderLateralConfinement) {
  const double target = 5e6;
  const std::string dir = work_dir("extension");
  const SceneRun r =
      lab("in.extension", dir, {{"sampledir", cylinder()}, {"confining", "5e6"}, {"rate", "4.0"}});
  const Csv t = read_csv_skip_comments(dir + "/run/stress_strain.csv");
  const int cl = t.col("stress_lateral_pa"), cx = t.col("sigma_axial_pa");
  ASSERT_GE(cl, 0);
  ASSERT_GE(cx, 0);
  ASSERT_GT(t.rows.size(), 10u);
  double worst = 0.0, sigma3 = 1e30;
  for (const auto &row : t.rows) {
    worst = std::max(worst, std::fabs(row[cl] / target - 1.0));
    sigma3 = std::min(sigma3, row[cx]);
  }
  EXPECT_LT(worst, 0.02);
  EXPECT_NEAR(t.rows.front()[cx] / target, 1.0, 0.2);  // starts near sigma1
  EXPECT_LT(sigma3, -1e6);  // axial tension at failure (tension cut-off range)
  EXPECT_NE(r.screen.find("EXTENSION_DONE reason post_peak"), std::string::npos);
  ASSERT_TRUE(analyze(dir + "/run")) << read_text(dir + "/run/analyze.txt");
  const std::string summary = read_text(dir + "/run/summary.json");
  EXPECT_NE(summary.find("\"test\": \"extension\""), std::string::npos) << summary;
  EXPECT_NEAR(json_number(summary, "ucs_mpa"), -sigma3 / 1e6, 1e-6 * std::fabs(sigma3));
}

TEST(LabTriaxial, BrazilianDiscRunsToPostPeakAndReportsSigmaT) {
  const std::string dir = work_dir("brazilian");
  const SceneRun r = lab("in.brazilian", dir, {{"sampledir", disc()}, {"rate", "4.0"}});
  const Csv t = read_csv_skip_comments(dir + "/run/stress_strain.csv");
  const int ca = t.col("stress_axial_pa"), cp = t.col("load_n");
  ASSERT_GE(ca, 0);
  ASSERT_GE(cp, 0);
  const std::string tj = read_text(dir + "/run/test.json");
  const double D = json_number(tj, "diameter_m"), th = json_number(tj, "thickness_m");
  EXPECT_NEAR(D, 0.012, 0.0004);
  EXPECT_NEAR(th, 0.006, 0.0004);
  double peak = 0.0;
  for (const auto &row : t.rows) {
    peak = std::max(peak, row[ca]);
    EXPECT_NEAR(row[ca], 2.0 * row[cp] / (M_PI * D * th), 1e-6 * std::fabs(row[ca]) + 1e-3);
  }
  EXPECT_GT(peak, 1e6);
  EXPECT_NE(r.screen.find("BRAZILIAN_DONE reason post_peak"), std::string::npos);
  ASSERT_TRUE(analyze(dir + "/run")) << read_text(dir + "/run/analyze.txt");
  const std::string summary = read_text(dir + "/run/summary.json");
  EXPECT_NE(summary.find("\"test\": \"brazilian\""), std::string::npos) << summary;
  EXPECT_NEAR(json_number(summary, "uts_mpa"), peak / 1e6, 1e-6 * peak);
}

// The scene that ends doc/write-your-own-scene.md (the code block after its "tested scene"
// marker), run as written on the test disc: it reaches its peak and stops post-peak, and
// post/analyze-run reads its run directory.
TEST(LabTriaxial, WriteYourOwnSceneBrazilianReachesItsPeakAndStopsPostPeak) {
  const std::string doc = read_text(kRepo + "/doc/write-your-own-scene.md");
  const size_t marker = doc.find("<!-- tested scene: own.in -->");
  ASSERT_NE(marker, std::string::npos);
  const size_t begin = doc.find("```\n", marker) + 4, end = doc.find("```", begin);
  ASSERT_LT(end, doc.size());
  const std::string scene = doc.substr(begin, end - begin);
  int lines = 0;
  for (char ch : scene) lines += ch == '\n';
  EXPECT_LT(lines, 40) << "the doc promises a scene of under 40 lines";
  const std::string dir = work_dir("own-scene");
  std::ofstream(dir + "/own.in") << scene;
  const SceneRun r = run_scene_in(
      dir, dir + "/own.in", {{"labdir", kLab}, {"sampledir", disc()}, {"outdir", dir + "/run"}});
  EXPECT_EQ(r.exit_code, 0) << r.screen.substr(r.screen.size() > 4000 ? r.screen.size() - 4000 : 0);
  const std::string stop = read_text(dir + "/run/stop.json");
  EXPECT_NE(stop.find("\"reason\": \"post_peak\""), std::string::npos) << stop;
  EXPECT_NE(stop.find("\"reached_peak\": true"), std::string::npos) << stop;
  EXPECT_GT(json_number(stop, "peak_stress_pa"), 0.0) << stop;
  EXPECT_GT(json_number(stop, "final_step"), json_number(stop, "peak_step")) << stop;
  EXPECT_TRUE(analyze(dir + "/run")) << read_text(dir + "/run/analyze.txt");
}

TEST(LabTriaxial, MembraneLoadsAgreeOnOneAndTwoRanks) {
  // Consolidation only (tiny maxstrain: fix softbond/labtest stops at its first check).
  std::vector<double> applied, radius;
  for (int np : {1, 2}) {
    const std::string dir = work_dir("ranks" + std::to_string(np));
    const SceneRun r = lab("in.triaxial", dir,
                           {{"sampledir", cylinder()},
                            {"confining", "10e6"},
                            {"nramp", "1000"},
                            {"nhold", "0"},
                            {"maxstrain", "1e-9"}},
                           np);
    std::smatch m;
    const std::regex re(
        "CONFINE_DONE sigma3_pa \\S+ lateral_applied_pa (\\S+) membrane_radius_m (\\S+)");
    ASSERT_TRUE(std::regex_search(r.screen, m, re)) << r.screen.substr(0, 2000);
    applied.push_back(std::stod(m[1]));
    radius.push_back(std::stod(m[2]));
  }
  EXPECT_NEAR(applied[0] / 10e6, 1.0, 0.02);
  EXPECT_NEAR(applied[1] / applied[0], 1.0, 1e-6);
  EXPECT_NEAR(radius[1] / radius[0], 1.0, 1e-6);
}

// With vtkevery 0 the crack frames of in.triaxial (confine.in) come every vtkstrain (2.5e-4)
// of loading strain, as in in.ucs: every ceil(vtkstrain / rate / dt / every) x every steps,
// not at every check (a frame every 200 steps was 132 MB at quick size). Every frame's step
// in cracks.pvd is a multiple of that interval.
TEST(LabTriaxial, CrackFramesAreSpacedByTheStrainIntervalNotByTheChecks) {
  const std::string dir = work_dir("vtkinterval");
  const SceneRun r = lab("in.triaxial", dir,
                         {{"sampledir", cylinder()},
                          {"confining", "1e6"},
                          {"nramp", "100"},
                          {"nhold", "0"},
                          {"nseat", "0"},
                          {"maxsteps", "600"}});
  const std::string tj = read_text(dir + "/run/test.json");
  const double rate = json_number(tj, "strain_rate_per_s");
  const double dt = json_number(tj, "timestep_s"), every = 200;  // material.in default
  ASSERT_GT(rate * dt, 0.0) << tj;
  const long interval = std::lround(std::ceil(2.5e-4 / rate / dt / every) * every);
  ASSERT_GT(interval, 800) << "the run (700 steps) must be shorter than one interval";
  const std::string pvd = read_text(dir + "/run/cracks.pvd");
  const std::regex step_re("file=\"cracks_([0-9]+)\\.vtp\"");
  // the series closes with the stop state (fix softbond/labtest), at the stop step
  const long stop_step = std::lround(json_number(read_text(dir + "/run/stop.json"), "final_step"));
  int frames = 0;
  for (std::sregex_iterator m(pvd.begin(), pvd.end(), step_re), end; m != end; ++m) {
    const long step = std::stol((*m)[1]);
    if (step == stop_step) continue;
    ++frames;
    EXPECT_EQ(step % interval, 0) << pvd;
  }
  EXPECT_LE(frames, 1) << pvd;
}
