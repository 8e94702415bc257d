// A 500-sphere bonded FCC block (tests/liggghts/scenes/block.in):
// undamped elastic vibration, stability at 0.9 of the printed critical time
// step, exactly-once crack recording on 1 and 2 ranks and across a restart,
// and the VTK crack series read back with VTK's own reader.
#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <regex>
#include <set>
#include <tuple>
#include <utility>

#include "scene_runner.h"

using softbond_test::Crack;
using softbond_test::CsvTable;
using softbond_test::num;
using softbond_test::read_cracks;
using softbond_test::read_csv;
using softbond_test::read_table;
using softbond_test::read_text;
using softbond_test::run_scene;
using softbond_test::run_scene_in;
using softbond_test::SceneRun;
using softbond_test::sibling_dir;
using softbond_test::Vars;

namespace {

std::vector<Crack> cracks_of(const SceneRun &run) { return read_cracks(run.file("cracks.csv")); }

std::set<std::tuple<int, int, int>> pairs_and_modes(const std::vector<Crack> &cracks) {
  std::set<std::tuple<int, int, int>> s;
  for (const auto &c : cracks) s.emplace(std::get<1>(c), std::get<2>(c), std::get<3>(c));
  return s;
}

SceneRun block(const Vars &vars, int np = 1) {
  SceneRun run = run_scene("block.in", vars, np);
  EXPECT_EQ(run.exit_code, 0) << run.screen.substr(0, 4000);
  return run;
}

double printed_critical_step(const std::string &screen) {
  std::smatch m;
  const std::regex re("critical time step ([0-9.eE+-]+) s");
  return std::regex_search(screen, m, re) ? std::stod(m[1]) : -1.0;
}

// The block run with `vars` on 1 and on 2 ranks. create_atoms numbers atoms by MPI layout, so
// both runs read one data file (mode make).
std::pair<SceneRun, SceneRun> on_one_and_two_ranks(Vars vars) {
  const SceneRun made = block({{"mode", "make"}});
  vars.push_back({"fromdata", "1"});
  SceneRun one = run_scene_in(sibling_dir(made, "-np1"), "block.in", vars, 1);
  SceneRun two = run_scene_in(sibling_dir(made, "-np2"), "block.in", vars, 2);
  EXPECT_EQ(one.exit_code, 0) << one.screen.substr(0, 3000);
  EXPECT_EQ(two.exit_code, 0) << two.screen.substr(0, 3000);
  return {one, two};
}

double max_relative_drift(const std::vector<std::vector<double>> &rows, int col) {
  double worst = 0.0;
  for (const auto &r : rows) worst = std::max(worst, std::fabs(r[col] / rows[0][col] - 1.0));
  return worst;
}

}  // namespace

TEST(BondedBlock, VibratesWithoutDampingFor1e5StepsWithEnergyDriftBelowOnePercent) {
  // mu = 0: no friction work, so kinetic + rotational + bond + point-contact
  // elastic energy is conserved up to the integrator's O(dt^2) error.
  const SceneRun run = block({{"mode", "vibrate"}, {"steps", "100000"}, {"mu", "0"}});
  const auto rows = read_table(run.file("energy.txt"));
  ASSERT_GT(rows.size(), 90u);
  double peak_bond = 0.0;
  for (const auto &r : rows) peak_bond = std::max(peak_bond, r[3]);
  EXPECT_GT(peak_bond, 0.2 * rows[0][5]) << "the block deforms (bond energy is exchanged)";
  EXPECT_LT(max_relative_drift(rows, 5), 0.01);  // the required 1 % bound
}

TEST(BondedBlock, StaysStableAtNinetyPercentOfThePrintedCriticalTimestep) {
  const SceneRun probe = block({{"mode", "vibrate"}, {"steps", "0"}, {"mu", "0"}});
  const double crit = printed_critical_step(probe.screen);
  ASSERT_GT(crit, 0.0) << probe.screen.substr(0, 3000);
  const SceneRun run = block({{"mode", "vibrate"},
                              {"steps", "20000"},
                              {"mu", "0"},
                              {"dt", num(0.9 * crit)},
                              {"every", "200"},
                              {"extra", "dtSafetyAction warn"}});
  const auto rows = read_table(run.file("energy.txt"));
  ASSERT_GT(rows.size(), 90u);
  for (const auto &r : rows)
    for (double v : r) ASSERT_TRUE(std::isfinite(v));
  // Bounded within 10 %.  Measured: +5.5 % over these 20,000 steps.  The
  // incremental shear and bending springs (integrated with half-step
  // velocities) are not exactly energy conserving; their drift grows about as
  // dt^3-4 (0.17 % per 1e5 steps at 0.39 of the critical step, +3 % per 1e4
  // steps at 1.0, +9 % at 1.4), and no run up to 1.4 of it diverged.
  EXPECT_LT(max_relative_drift(rows, 5), 0.10);
  EXPECT_NE(run.screen.find("exceeds dtSafety"), std::string::npos)
      << "0.9 > dtSafety = 0.8 with dtSafetyAction warn: the run is warned about";
}

TEST(BondedBlock, PullRecordsTheSameCracksExactlyOnceOnOneAndTwoRanks) {
  const auto [one, two] =
      on_one_and_two_ranks({{"mode", "pull"}, {"steps", "10000"}, {"sigsd", "1.5e6"}});
  const auto c1 = cracks_of(one), c2 = cracks_of(two);
  ASSERT_GT(c1.size(), 50u) << "the block failed";
  EXPECT_EQ(pairs_and_modes(c1).size(), c1.size()) << "no bond recorded twice (1 rank)";
  EXPECT_EQ(pairs_and_modes(c2).size(), c2.size()) << "no bond recorded twice (2 ranks)";
  EXPECT_EQ(pairs_and_modes(c1), pairs_and_modes(c2));
  EXPECT_EQ(c1, c2) << "also the same steps";
  const auto thermo = read_table(one.file("pull.txt"));
  EXPECT_EQ(thermo.back()[4] + thermo.back()[5], double(c1.size())) << "counts match the table";
}

TEST(BondedBlock, CompressionBreaksTheSameBondsAtTheSameStepsOnOneAndTwoRanks) {
  // In compression the bonded neighbours touch: the bond store computes their bond and
  // LIGGGHTS's pair loop their point contact and friction, also for pairs whose partner is a
  // ghost atom on 2 ranks (its bond loads return to the owner by reverse communication).
  const auto [one, two] =
      on_one_and_two_ranks({{"mode", "pull"}, {"steps", "10000"}, {"v", "-0.2"}});
  const auto c1 = cracks_of(one), c2 = cracks_of(two);
  ASSERT_GT(c1.size(), 5u) << "some bonds must break in compression";
  EXPECT_EQ(pairs_and_modes(c2).size(), c2.size()) << "no bond recorded twice (2 ranks)";
  EXPECT_EQ(c1, c2) << "same bonds, modes and steps";
}

TEST(BondedBlock, RestartMidRunNeitherLosesNorRepeatsCracksAndKeepsForces) {
  const Vars vars = {{"mode", "pull"}, {"steps", "10000"}};
  const SceneRun whole = block(vars);
  Vars first = vars;
  first.push_back({"split", "6000"});
  const SceneRun split = block(first);
  const SceneRun rest = run_scene_in(split.dir, "block_continue.in", {{"steps", "4000"}});
  ASSERT_EQ(rest.exit_code, 0) << rest.screen.substr(0, 4000);
  const auto a = cracks_of(whole), b = cracks_of(rest);
  ASSERT_GT(a.size(), 50u);
  EXPECT_EQ(a, b) << "same cracks, same steps";
  const CsvTable ta = read_csv(whole.file("cracks.csv")), tb = read_csv(rest.file("cracks.csv"));
  const int time = ta.col("time_s");
  for (size_t k = 0; k < ta.rows.size() && k < tb.rows.size(); ++k)
    EXPECT_DOUBLE_EQ(ta.rows[k][time], tb.rows[k][time]) << "crack time survives the restart";
  const auto fa = read_table(whole.file("pull.txt")), fb = read_table(rest.file("pull.txt"));
  ASSERT_EQ(fa.size(), fb.size());
  for (size_t k = 0; k < fa.size(); ++k) {
    ASSERT_EQ(fa[k][0], fb[k][0]);
    // Platen force: the restarted run sums pair forces in another neighbour
    // order, so round-off (~1e-15 relative per step) grows; 1e-6 of the peak
    // force bounds it over 4000 steps of a failing block.
    EXPECT_NEAR(fa[k][1], fb[k][1], 1e-6 * 1e4) << "step " << fa[k][0];
    EXPECT_EQ(fa[k][3], fb[k][3]) << "intact bonds, step " << fa[k][0];
  }
}

// The pinned tables of tests/liggghts/data/block-pull-reference (README.md there): the bond
// store breaks the same bonds at the same steps in the same modes as the implementation in
// LIGGGHTS's contact history did, in compression (bonded neighbours touch: bond, point contact
// and friction spring on one pair) and in tension (bonds only), with the same platen force.
TEST(BondedBlock, PullBreaksTheSameBondsAtTheSameStepsAsTheReferenceInCompressionAndTension) {
  const std::string ref =
      std::string(SOFTBOND_REPO_DIR) + "/tests/liggghts/data/block-pull-reference/";
  for (const char *name : {"compression", "tension"}) {
    const char *v = std::string(name) == "tension" ? "0.2" : "-0.2";
    const SceneRun run = block({{"mode", "pull"}, {"steps", "10000"}, {"v", v}});
    const auto expected = read_cracks(ref + name + "-cracks.csv");
    ASSERT_GT(expected.size(), 5u) << name;
    EXPECT_EQ(cracks_of(run), expected) << name << ": same cracks at the same steps";
    const auto fa = read_table(ref + name + "-pull.txt"), fb = read_table(run.file("pull.txt"));
    ASSERT_EQ(fa.size(), fb.size()) << name;
    for (size_t k = 0; k < fa.size(); ++k) {
      ASSERT_EQ(fa[k][0], fb[k][0]);
      // The two implementations add the bond, contact and friction forces of a pair to the
      // atoms in another order, so they differ by round-off (~1e-16 relative per step), which
      // the failing block amplifies. Measured over these 10,000 steps: at most 4.7e-7 N
      // (compression, forces up to 6.0e4 N) and 2.0e-5 N (tension, up to 1.4e4 N); 1e-3 N is
      // 50x that and still 1e-7 of the force, far below any missing or doubled force term.
      EXPECT_NEAR(fa[k][1], fb[k][1], 1e-3) << name << ", step " << fa[k][0];
      EXPECT_EQ(fa[k][3], fb[k][3]) << name << ": intact bonds, step " << fa[k][0];
    }
  }
}

TEST(BondedBlock, LowShearStrengthProducesShearCracks) {
  const SceneRun run = block({{"mode", "pull"}, {"steps", "8000"}, {"tau", "3e6"}});
  int shear = 0;
  for (const auto &c : cracks_of(run)) shear += std::get<3>(c) == 2;
  EXPECT_GT(shear, 0);
}

TEST(BondedBlock, CrackVtkSeriesReadsBackWithVtkReaderMatchingTheTable) {
  const SceneRun run = block({{"mode", "pull"}, {"steps", "10000"}, {"every", "2000"}});
  const auto cracks = cracks_of(run);
  ASSERT_GT(cracks.size(), 50u);
  const std::string pvd = read_text(run.file("cracks.pvd"));
  for (int step = 2000; step <= 10000; step += 2000)
    EXPECT_NE(pvd.find("cracks_" + std::to_string(step) + ".vtp"), std::string::npos);
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(run.file("cracks_10000.vtp").c_str());
  reader->Update();
  vtkPolyData *poly = reader->GetOutput();
  ASSERT_EQ(poly->GetNumberOfPoints(), static_cast<vtkIdType>(cracks.size()));
  ASSERT_EQ(poly->GetNumberOfVerts(), static_cast<vtkIdType>(cracks.size()));
  vtkPointData *pd = poly->GetPointData();
  for (const char *name : {"mode", "normal", "radius", "step"})
    ASSERT_NE(pd->GetArray(name), nullptr) << name;
  EXPECT_EQ(pd->GetArray("normal")->GetNumberOfComponents(), 3);
  for (vtkIdType k = 0; k < poly->GetNumberOfPoints(); ++k) {
    EXPECT_EQ(pd->GetArray("mode")->GetTuple1(k), std::get<3>(cracks[k]));
    EXPECT_EQ(pd->GetArray("step")->GetTuple1(k), std::get<0>(cracks[k]));
    double *n = pd->GetArray("normal")->GetTuple3(k);
    EXPECT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0, 1e-12);  // unit
    EXPECT_NEAR(pd->GetArray("radius")->GetTuple1(k), 1e-3, 1e-15);  // lambda min(R1,R2)
  }
}

TEST(BondedBlock, BondNetworkVtkHoldsTheIntactBondsAsLinesWithDamage) {
  const SceneRun run = block(
      {{"mode", "pull"}, {"steps", "8000"}, {"every", "2000"}, {"bondopt", "bonds bonds 2000"}});
  const auto rows = read_table(run.file("pull.txt"));  // step ftop fbot intact tensile shear
  for (int step : {0, 4000, 8000}) {
    double intact = -1;
    for (const auto &r : rows)
      if (r[0] == step) intact = r[3];
    if (step == 0) {  // before loading all installed bonds are intact (pull.txt starts at 100)
      std::smatch m;
      ASSERT_TRUE(std::regex_search(run.screen, m, std::regex("installed ([0-9]+) bonds")));
      intact = std::stod(m[1]);
    }
    ASSERT_GE(intact, 0) << step;
    auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName(run.file("bonds_" + std::to_string(step) + ".vtp").c_str());
    reader->Update();
    vtkPolyData *poly = reader->GetOutput();
    EXPECT_EQ(poly->GetNumberOfLines(), static_cast<vtkIdType>(intact)) << "step " << step;
    vtkDataArray *damage = poly->GetCellData()->GetArray("damage");
    ASSERT_NE(damage, nullptr);
    ASSERT_NE(poly->GetCellData()->GetArray("softened"), nullptr);
    for (vtkIdType k = 0; k < damage->GetNumberOfTuples(); ++k) {
      EXPECT_GE(damage->GetTuple1(k), 0.0);
      EXPECT_LT(damage->GetTuple1(k), 1.0);
    }
  }
  EXPECT_NE(read_text(run.file("bonds.pvd")).find("bonds_8000.vtp"), std::string::npos);
}
