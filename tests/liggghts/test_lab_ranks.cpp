// A notched lab scene on several MPI ranks reproduces 1 rank: the semi-circular bend test
// (examples/lab/in.scb) on a tiny disc (D = 24 mm, B = 12 mm, 644 particles before the half
// disc is cut, 323 after; tests/liggghts/data/lab-tiny-disc, made by examples/genesis/
// make-sample --shape disc --seed 1 and committed) on 2 ranks (grid 1x1x2) and 4 (2x1x2).
//
// The relaxed specimen holds friction springs in its point contacts, and material.in grows
// the box after the relaxation (change_box), which moves atoms between ranks. Without fix
// softbond/bonds copying the springs to their atoms at the end of every run, the specimen
// started loading with up to 2 N of unbalanced force per particle on 2 ranks: the loader
// then first touched it 200 to 7,600 steps early and the first crack came up to 578 steps
// early. Measured with the copy, over 2 and 4 ranks against 1: the loader's first loaded row
// is the same row, its load there within 0.13 %, the same bonds break first in the same
// order, the first crack within 22 steps, the peak nominal stress within 0.04 %. Up to the
// first contact the runs differ by the order of floating-point sums only; a rigid roller
// touching a particle then amplifies it, so the tolerances below are about twice the
// measured deviations or more.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <regex>
#include <string>
#include <vector>

#include "scene_runner.h"

namespace {

using softbond_test::json_number;
using softbond_test::read_cracks;
using softbond_test::read_csv;
using softbond_test::read_text;
using softbond_test::run_scene;
using softbond_test::SceneRun;
using softbond_test::Vars;

const std::string kRepo = SOFTBOND_REPO_DIR;
const std::string kLab = kRepo + "/examples/lab";
const std::string kSample = kRepo + "/tests/liggghts/data/lab-tiny-disc";

struct ScbRun {
  double first_load_step = NAN, first_load_n = NAN, peak_pa = NAN;
  std::vector<softbond_test::Crack> cracks;
};

ScbRun scb(int np) {
  const Vars vars = {{"labdir", kLab},           {"sampledir", kSample},    {"outdir", "out"},
                     {"np", std::to_string(np)}, {"D0", "0.024"},           {"rate", "2"},
                     {"progsec", "0"},           {"vtkevery", "1000000000"}};
  const SceneRun run = run_scene(kLab + "/in.scb", vars, np);
  EXPECT_EQ(run.exit_code, 0) << run.screen.substr(0, 4000);
  ScbRun r;
  const auto curve = read_csv(run.file("out/stress_strain.csv"));
  const int step = curve.col("step"), load = curve.col("load_n");
  EXPECT_GE(load, 0);
  for (const auto &row : curve.rows)
    if (row[load] > 0.0) {
      r.first_load_step = row[step];
      r.first_load_n = row[load];
      break;
    }
  const std::string stop = read_text(run.file("out/stop.json"));
  EXPECT_NE(stop.find("\"reason\": \"post_peak\""), std::string::npos) << stop;
  r.peak_pa = json_number(stop, "peak_stress_pa");
  r.cracks = read_cracks(run.file("out/cracks.csv"));
  return r;
}

class ScbOnSeveralRanks : public ::testing::TestWithParam<int> {
 protected:
  static void SetUpTestSuite() { one_ = new ScbRun(scb(1)); }
  static void TearDownTestSuite() { delete one_; }
  static ScbRun *one_;
};
ScbRun *ScbOnSeveralRanks::one_ = nullptr;

TEST_P(ScbOnSeveralRanks, LoaderTouchesAtTheStepOfOneRankAndThePeakMatches) {
  const ScbRun &a = *one_;
  const ScbRun b = scb(GetParam());
  ASSERT_FALSE(std::isnan(a.first_load_step)) << "the loader never touched the specimen";
  EXPECT_EQ(b.first_load_step, a.first_load_step) << "first loaded row (every 200 steps)";
  EXPECT_NEAR(b.first_load_n / a.first_load_n, 1.0, 4e-3) << "measured within 0.13 %";
  EXPECT_NEAR(b.peak_pa / a.peak_pa, 1.0, 1.5e-3) << "measured within 0.04 %";
  ASSERT_GE(a.cracks.size(), 4u);
  ASSERT_GE(b.cracks.size(), 4u);
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(std::get<1>(b.cracks[k]), std::get<1>(a.cracks[k])) << "crack " << k;
    EXPECT_EQ(std::get<2>(b.cracks[k]), std::get<2>(a.cracks[k])) << "crack " << k;
    EXPECT_NEAR(std::get<0>(b.cracks[k]), std::get<0>(a.cracks[k]), 40) << "crack " << k;
  }
  std::printf("[ lab np ] scb np %d: first load row %g (%g), load %.4g of 1 rank, peak %.5g\n",
              GetParam(), b.first_load_step, a.first_load_step, b.first_load_n / a.first_load_n,
              b.peak_pa / a.peak_pa);
}

std::string ranks_name(const ::testing::TestParamInfo<int> &info) {
  return "np" + std::to_string(info.param);
}

INSTANTIATE_TEST_SUITE_P(MpiLayouts, ScbOnSeveralRanks, ::testing::Values(2, 4), ranks_name);

}  // namespace
