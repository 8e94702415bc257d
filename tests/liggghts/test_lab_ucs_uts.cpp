// CI-sized lab tests (examples/lab/in.ucs, in.uts): a tiny bonded cylinder
// (D = 12 mm, H = 24 mm, 322 particles; tests/liggghts/data/lab-tiny-cylinder,
// made by examples/genesis/make-sample --seed 3 and committed, so that a
// change of genesis does not move the pinned values) is compressed between
// moving platens and pulled by gripped ends.  Each scene must run end to end,
// stop itself at 80 % of the peak past the peak, write its peak and stop
// frames, and reproduce the pinned strengths; post/analyze-run must produce
// a summary.json.  At chi = 100 the material-derived hard stop lets direct
// tension reach its peak and 80 % post-peak.  A short compression on 2 MPI
// ranks must reproduce 1 rank (both read the same sample.data, so atom IDs
// and bond strengths match).
//
// Pinned values: measured serially on this sample at rate 5 /s (serial runs
// are bitwise reproducible).  The tolerance is 2 % for strengths and moduli:
// the bond kernel may be rewritten for speed with results within 0.5 %, and
// a strength moved by more than 2 % is a change of the model, not round-off.
// Peak strains get 3 %: the peak is located at a check every 200 steps
// (6e-5 of strain in compression, 1.2e-5 in tension, 1-1.5 % of the peak
// strain).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "scene_runner.h"

using softbond_test::json_number;
using softbond_test::json_string;
using softbond_test::read_text;
using softbond_test::run_scene;
using softbond_test::SceneRun;
using softbond_test::Vars;

namespace fs = std::filesystem;

namespace {

const std::string kRepo = SOFTBOND_REPO_DIR;
const std::string kLab = kRepo + "/examples/lab";
constexpr double kDiameter = 0.012, kHeight = 0.024;

struct Curve {
  std::vector<double> step, strain, stress, lateral, tensile, shear;
};

// stress_strain.csv: header row, then comma-separated numbers.
Curve read_curve(const std::string &path) {
  Curve c;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "step,time_s,strain_axial,stress_axial_pa,strain_lateral,n_tensile,n_shear");
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<double> v;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) v.push_back(std::stod(cell));
    if (v.size() != 7) continue;
    c.step.push_back(v[0]);
    c.strain.push_back(v[2]);
    c.stress.push_back(v[3]);
    c.lateral.push_back(v[4]);
    c.tensile.push_back(v[5]);
    c.shear.push_back(v[6]);
  }
  return c;
}

class LabTest : public ::testing::Test {
 protected:
  static std::string sample_dir_;

  static void SetUpTestSuite() { sample_dir_ = kRepo + "/tests/liggghts/data/lab-tiny-cylinder"; }

  // Runs examples/lab/in.<test> with outputs in RUN/out.
  SceneRun lab(const std::string &test, Vars vars, int np = 1) {
    if (!fs::exists(sample_dir_ + "/sample.data")) ADD_FAILURE() << "no tiny sample";
    vars.insert(vars.begin(), {{"labdir", kLab},
                               {"sampledir", sample_dir_},
                               {"outdir", "out"},
                               {"D0", std::to_string(kDiameter)},
                               {"np", std::to_string(np)}});
    SceneRun run = run_scene(kLab + "/in." + test, vars, np);
    EXPECT_EQ(run.exit_code, 0) << run.screen.substr(0, 4000);
    return run;
  }

  // post/analyze-run on RUN/out; returns summary.json.
  std::string analyze(const SceneRun &run) {
    const std::string out = run.dir + "/out";
    const std::string cmd = kRepo + "/post/analyze-run " + out + " > " + out + "/analyze.txt 2> " +
                            out + "/analyze.log";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << read_text(out + "/analyze.log");
    return read_text(out + "/summary.json");
  }

  // Shared checks of a complete test: stopped itself past the peak at 80 %.
  void expect_stopped_at_80_percent(const SceneRun &run, const std::string &test) {
    const std::string stop = read_text(run.file("out/stop.json"));
    EXPECT_EQ(json_string(stop, "stop_reason"), "post_peak") << stop;
    EXPECT_EQ(json_number(stop, "n_lost"), 0.0) << "no particle left the box";
    const Curve c = read_curve(run.file("out/stress_strain.csv"));
    ASSERT_GE(c.stress.size(), 5u);
    size_t ipk = 0;
    for (size_t i = 0; i < c.stress.size(); ++i)
      if (c.stress[i] > c.stress[ipk]) ipk = i;
    const double peak = c.stress[ipk];
    EXPECT_GT(peak, 0.0);
    EXPECT_LT(ipk, c.stress.size() - 1) << "no row after the peak";
    // The last row is the first check below 80 % of the peak.
    EXPECT_LT(c.stress.back(), 0.8 * peak);
    for (size_t i = ipk; i + 1 < c.stress.size(); ++i) EXPECT_GE(c.stress[i], 0.8 * peak);
    EXPECT_NEAR(json_number(stop, "peak_stress_pa"), peak, 1e-6 * peak);
    EXPECT_GT(c.tensile.back() + c.shear.back(), 0.0) << "no cracks at all";
    // Monotonic loading: strain increases row by row.
    for (size_t i = 1; i < c.strain.size(); ++i) EXPECT_GT(c.strain[i], c.strain[i - 1]);
    const std::string tj = read_text(run.file("out/test.json"));
    EXPECT_EQ(json_string(tj, "test"), test);
    EXPECT_NEAR(json_number(tj, "chi"), 6.67, 1e-12);
    EXPECT_TRUE(fs::exists(run.file("out/cracks.csv")));
    EXPECT_TRUE(fs::exists(run.file("out/cracks.pvd")));
    EXPECT_TRUE(fs::exists(run.file("out/particles")));
    // frames at the peak check, the 80 % post-peak check (= the stop) and the stop
    EXPECT_NE(stop.find("\"reached_peak\": true"), std::string::npos) << stop;
    EXPECT_EQ(json_number(stop, "peak_step"), c.step[ipk]);
    EXPECT_EQ(json_number(stop, "final_step"), c.step.back());
    const std::regex frames(
        "\"frames\": \\{\"peak\": (\\d+), \"peak_particles\": (\\d+), "
        "\"post80\": (\\d+), \"stop\": (\\d+)\\}");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(stop, m, frames)) << stop;
    EXPECT_EQ(std::stod(m[1]), c.step[ipk]);
    EXPECT_EQ(std::stod(m[2]), c.step[ipk]) << "particle frame of the peak step";
    EXPECT_EQ(std::stod(m[3]), c.step.back());
    EXPECT_EQ(std::stod(m[4]), c.step.back());
    for (const char *f :
         {"peak_particles.vtk", "peak_cracks.vtp", "stop_particles.vtk", "stop_cracks.vtp"})
      EXPECT_TRUE(fs::exists(run.file(std::string("out/frames/") + f))) << f;
    // the stop crack frame holds every crack of the table
    const std::string vtp = read_text(run.file("out/frames/stop_cracks.vtp"));
    const int ncracks = int(c.tensile.back() + c.shear.back());
    EXPECT_NE(vtp.find("NumberOfPoints=\"" + std::to_string(ncracks) + "\""), std::string::npos)
        << ncracks << " cracks";
    // the peak crack frame holds the cracks of the table up to the peak step
    const auto cracks = softbond_test::read_cracks(run.file("out/cracks.csv"));
    long upto_peak = 0;
    for (const auto &k : cracks) upto_peak += std::get<0>(k) <= long(c.step[ipk]) ? 1 : 0;
    const std::string pvtp = read_text(run.file("out/frames/peak_cracks.vtp"));
    EXPECT_NE(pvtp.find("NumberOfPoints=\"" + std::to_string(upto_peak) + "\""), std::string::npos)
        << upto_peak << " cracks up to the peak";
    // the periodic crack series ends with the stop state
    const std::string pvd = read_text(run.file("out/cracks.pvd"));
    const std::string last_set = pvd.substr(pvd.rfind("<DataSet"));
    EXPECT_NE(last_set.find("file=\"cracks_" + std::to_string(long(c.step.back())) + ".vtp\""),
              std::string::npos)
        << pvd;
  }
};
std::string LabTest::sample_dir_;

TEST_F(LabTest, UcsStopsAtEightyPercentPostPeakAndAnalyzes) {
  const SceneRun run = lab("ucs", {{"rate", "5"}});
  expect_stopped_at_80_percent(run, "ucs");
  const std::string stop = read_text(run.file("out/stop.json"));
  std::printf("[ lab pin ] ucs peak %.12g Pa at strain %.12g\n",
              json_number(stop, "peak_stress_pa"), json_number(stop, "peak_strain"));
  EXPECT_NEAR(json_number(stop, "peak_stress_pa") / 47425560.79, 1.0, 0.02) << stop;
  EXPECT_NEAR(json_number(stop, "peak_strain") / 0.006904268, 1.0, 0.03) << stop;
  const std::string summary = analyze(run);
  const double ucs = json_number(summary, "ucs_mpa");
  EXPECT_NEAR(ucs, json_number(stop, "peak_stress_pa") / 1e6, 1e-9 * ucs) << summary;
  EXPECT_NE(summary.find("\"reached_80_post_peak\": true"), std::string::npos) << summary;
  // Compression: the shell bulges, so nu > 0 (analyze-run's sign rule).
  EXPECT_GT(json_number(summary, "poisson"), 0.0) << summary;
  EXPECT_GT(json_number(summary, "young_gpa"), 1.0) << summary;
}

TEST_F(LabTest, UtsStopsAtEightyPercentPostPeakAndAnalyzes) {
  const SceneRun run = lab("uts", {{"rate", "5"}});
  expect_stopped_at_80_percent(run, "uts");
  const std::string summary = analyze(run);
  const double uts = json_number(summary, "uts_mpa");
  const std::string stop = read_text(run.file("out/stop.json"));
  std::printf("[ lab pin ] uts peak %.12g Pa at strain %.12g, E %.12g GPa\n",
              json_number(stop, "peak_stress_pa"), json_number(stop, "peak_strain"),
              json_number(summary, "young_gpa"));
  EXPECT_NEAR(uts / 7.22678475743597, 1.0, 0.02) << summary;
  EXPECT_NEAR(json_number(stop, "peak_strain") / 0.00199860378, 1.0, 0.03) << stop;
  EXPECT_NEAR(json_number(summary, "young_gpa") / 5.89806497331567, 1.0, 0.02) << summary;
  EXPECT_NE(summary.find("\"reached_80_post_peak\": true"), std::string::npos) << summary;
  // Tension: grips hold their z speed, so the strain is exactly 2 v t / L0.
  const std::string tj = read_text(run.file("out/test.json"));
  EXPECT_GT(json_number(tj, "n_grip_bottom"), 10.0);
  EXPECT_GT(json_number(tj, "n_grip_top"), 10.0);
}

// The reported case on the tiny specimen: chi = 100, tau = 150 MPa.  The old
// fixed hard stop at 1 % strain stopped before the peak (at 15.7 MPa here);
// the hard stop from the material, 3 sigma (1 + chi) / Eb = 0.227, lets the
// test reach its peak (measured 19.15 MPa at 2.54 % strain) and 80 % of it
// after the peak.
TEST_F(LabTest, UtsAtChi100ReachesPeakAndEightyPercentPostPeak) {
  const SceneRun run =
      lab("uts", {{"rate", "5"}, {"chi", "100"}, {"tau", "150e6"}, {"progsec", "0"}});
  const std::string stop = read_text(run.file("out/stop.json"));
  EXPECT_EQ(json_string(stop, "reason"), "post_peak") << stop;
  EXPECT_NEAR(json_number(stop, "max_strain"), 3 * 15e6 * 101 / 20e9, 1e-12) << stop;
  EXPECT_GT(json_number(stop, "peak_strain"), 0.01) << "beyond the old fixed stop";
  EXPECT_NEAR(json_number(stop, "peak_stress_pa") / 19147706.66, 1.0, 0.02) << stop;
}

// Compression to 0.25 % strain (pre-peak) on 1 and 2 ranks.
//  * alpha = 0: the dynamics is smooth; the runs differ only by the order
//    of floating-point sums (measured 3e-12 of the peak stress), so 1e-8.
//  * alpha = 0.7 (default): local damping applies -alpha |F| sign(v) per
//    component, which is discontinuous at v = 0; round-off flips the sign
//    for particles at rest and the runs drift apart (measured 1e-4 of the
//    stress on this specimen).  Tolerance 2e-3 of the largest stress, and
//    the same crack counts.
TEST_F(LabTest, CompressionOnTwoRanksMatchesOneRank) {
  for (const char *alpha : {"0", "0.7"}) {
    const Vars vars = {{"rate", "5"}, {"maxstrain", "0.0025"}, {"alpha", alpha}};
    const SceneRun one = lab("ucs", vars, 1);
    const SceneRun two = lab("ucs", vars, 2);
    const Curve a = read_curve(one.file("out/stress_strain.csv"));
    const Curve b = read_curve(two.file("out/stress_strain.csv"));
    ASSERT_EQ(a.stress.size(), b.stress.size());
    ASSERT_GE(a.stress.size(), 10u);
    double smax = 0.0, dmax = 0.0, lmax = 0.0, dlat = 0.0;
    for (size_t i = 0; i < a.stress.size(); ++i) {
      EXPECT_EQ(a.step[i], b.step[i]);
      smax = std::max(smax, std::fabs(a.stress[i]));
      dmax = std::max(dmax, std::fabs(a.stress[i] - b.stress[i]));
      lmax = std::max(lmax, std::fabs(a.lateral[i]));
      dlat = std::max(dlat, std::fabs(a.lateral[i] - b.lateral[i]));
      EXPECT_EQ(a.tensile[i], b.tensile[i]) << "row " << i;
      EXPECT_EQ(a.shear[i], b.shear[i]) << "row " << i;
    }
    const double tol = std::string(alpha) == "0" ? 1e-8 : 2e-3;
    EXPECT_GT(smax, 1e6);
    EXPECT_LE(dmax, tol * smax) << "alpha " << alpha;
    EXPECT_LE(dlat, tol * lmax + 1e-12) << "alpha " << alpha;
    std::printf("[ lab np ] alpha %s: max |stress(np2) - stress(np1)| = %.3g of max stress\n",
                alpha, dmax / smax);
  }
}

}  // namespace

namespace {

// Rows of a CSV file after its header, as text (bitwise comparison).
std::vector<std::string> data_rows(const std::string &path) {
  std::ifstream in(path);
  std::vector<std::string> rows;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) rows.push_back(line);
  return rows;
}

}  // namespace

// Checkpoint and resume: a UCS run stopped by a step budget at 13,000 steps
// (about half of the 24,800 of the whole test), then resumed from its
// checkpoint at 12,000 with -var resume 1, gives exactly the stress-strain
// rows and crack table of an uninterrupted run with the same checkpoints
// (serial; the chunk after a checkpoint is set up afresh in both runs).
TEST_F(LabTest, UcsStoppedAtHalfAndResumedEqualsUninterruptedRun) {
  const Vars common = {{"rate", "5"}, {"restartevery", "12000"}, {"progsec", "0"}};
  const SceneRun whole = lab("ucs", common);
  Vars first = common;
  first.push_back({"maxsteps", "13000"});
  const SceneRun part = lab("ucs", first);
  EXPECT_NE(read_text(part.file("out/stop.json")).find("\"reason\": \"step_budget\""),
            std::string::npos);
  ASSERT_TRUE(fs::exists(part.file("out/restart/lab.restart")));
  Vars again = common;
  again.insert(again.begin(), {{"labdir", kLab},
                               {"sampledir", sample_dir_},
                               {"outdir", "out"},
                               {"D0", std::to_string(kDiameter)},
                               {"np", "1"},
                               {"resume", "1"}});
  const SceneRun rest = softbond_test::run_scene_in(part.dir, kLab + "/in.ucs", again, 1);
  ASSERT_EQ(rest.exit_code, 0) << rest.screen.substr(0, 4000);
  const std::string stop = read_text(part.file("out/stop.json"));
  EXPECT_EQ(json_string(stop, "reason"), "post_peak") << stop;
  const auto a = data_rows(whole.file("out/stress_strain.csv"));
  const auto b = data_rows(part.file("out/stress_strain.csv"));
  ASSERT_GT(a.size(), 100u);
  EXPECT_EQ(a, b) << "stress-strain rows";
  const auto ca = data_rows(whole.file("out/cracks.csv"));
  const auto cb = data_rows(part.file("out/cracks.csv"));
  ASSERT_GT(ca.size(), 50u);
  EXPECT_EQ(ca, cb) << "crack table";
  EXPECT_EQ(read_text(whole.file("out/stop.json")), stop);
}
