// The bonded block (tests/liggghts/scenes/block.in, 500 spheres, 2430 bonds) on 1 to 8 MPI
// ranks and on 1-D, 2-D and 3-D processor grids, in tension and in compression: every bond is
// intact or broken exactly once, and the crack table (pairs, steps, modes), the bond counts
// and the top platen force are those of the 1-rank run. A pull written to a restart file on
// 2 ranks in the middle of the failure and continued on other rank counts and grids goes on
// as the uninterrupted run, and a block drifting across the subdomains breaks the bonds of
// the still block. LIGGGHTS 3.8 as Debian packages it has no `balance` command and
// no `fix balance`; a user evens the ranks' atoms by continuing from a restart file on a grid
// chosen for the specimen, which the last tests do for the block and for a column.
//
// All runs read block.data written on one rank (mode make), so atom IDs do not depend on the
// layout. Several grids leave ranks without atoms (e.g. 1x1x4: the box reaches 6 lattice
// units above the block), which the model must also handle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "scene_runner.h"

using softbond_test::Crack;
using softbond_test::CsvTable;
using softbond_test::error_line;
using softbond_test::read_cracks;
using softbond_test::read_csv;
using softbond_test::read_table;
using softbond_test::run_scene;
using softbond_test::run_scene_in;
using softbond_test::SceneRun;
using softbond_test::sibling_dir;
using softbond_test::Vars;

namespace {

struct Grid {
  int x, y, z;
  int ranks() const { return x * y * z; }
  std::string name() const {
    return std::to_string(x) + "x" + std::to_string(y) + "x" + std::to_string(z);
  }
  // What LIGGGHTS prints for the grid it uses.
  std::string banner() const {
    return std::to_string(x) + " by " + std::to_string(y) + " by " + std::to_string(z) +
           " MPI processor grid";
  }
  Vars vars() const {
    return {{"px", std::to_string(x)}, {"py", std::to_string(y)}, {"pz", std::to_string(z)}};
  }
};

void PrintTo(const Grid &grid, std::ostream *os) { *os << grid.name(); }

std::string grid_name(const ::testing::TestParamInfo<Grid> &info) { return info.param.name(); }

// The columns of pull.txt (block_pull_outputs.in): step ftop fbot intact tensile shear
// installed ties, printed every 100 steps.
enum PullColumn { kStep = 0, kTopForce = 1, kIntact = 3, kTensile = 4, kShear = 5, kInstalled = 6 };

// Tension: the top layer moves up at 0.8 m/s; 409 bonds break between steps 1951 and 2520
// (all tensile).
const Vars kTension = {{"mode", "pull"}, {"steps", "2600"}, {"v", "0.8"}};
// Compression at 0.8 m/s with a shear strength of 20 MPa: 1281 bonds break by step 3000,
// 277 tensile and 1004 shear, so both criteria and the point contacts of touching bonded
// spheres are exercised.
const Vars kCompression = {{"mode", "pull"}, {"steps", "3000"}, {"v", "-0.8"}, {"tau", "20e6"}};
// The tension with the whole block drifting along x at 40 m/s: in 2600 steps every atom moves
// 5.2 mm (1.84 lattice constants), across one or two boundaries of the 8x1x1 grid's slabs
// (1.125 lattice constants wide) or the middle plane of 2x2x2, and takes its bonds along.
const Vars kDriftingTension = {{"mode", "pull"}, {"steps", "2600"}, {"v", "0.8"}, {"vx", "40"}};
// A 3 x 3 x 12-cell column (432 spheres, 1980 bonds) pulled at 1.6 m/s: 180 tensile cracks
// between steps 2246 and 3196.
const Vars kColumn = {{"cells", "3"}, {"zcells", "12"}};
const Vars kColumnTension = {{"mode", "pull"}, {"steps", "3200"}, {"v", "1.6"}};

Vars operator+(Vars a, const Vars &b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::string value_of(const Vars &vars, const std::string &name) {
  for (const auto &v : vars)
    if (v.first == name) return v.second;
  return "";
}

// The block (or column, with `geometry`) written to block.data on one rank.
SceneRun make_block(const Vars &geometry) {
  SceneRun made = run_scene("block.in", Vars{{"mode", "make"}} + geometry);
  EXPECT_EQ(made.exit_code, 0) << made.screen.substr(0, 3000);
  return made;
}

void expect_ran_on(const SceneRun &run, const Grid &grid) {
  EXPECT_EQ(run.exit_code, 0) << run.screen.substr(0, 3000);
  EXPECT_NE(run.screen.find(grid.banner()), std::string::npos) << grid.name();
}

// block.in with `vars` on `grid`, reading the block written by `made`.
SceneRun run_on(const SceneRun &made, const Grid &grid, const Vars &vars,
                const std::string &suffix) {
  const SceneRun run = run_scene_in(sibling_dir(made, suffix), "block.in",
                                    vars + Vars{{"fromdata", "1"}} + grid.vars(), grid.ranks());
  expect_ran_on(run, grid);
  return run;
}

std::vector<Crack> cracks_of(const SceneRun &run) { return read_cracks(run.file("cracks.csv")); }

std::vector<std::vector<double>> pull_rows(const SceneRun &run) {
  return read_table(run.file("pull.txt"));
}

size_t distinct_pairs(const std::vector<Crack> &cracks) {
  std::set<std::pair<int, int>> pairs;
  for (const auto &c : cracks) pairs.emplace(std::get<1>(c), std::get<2>(c));
  return pairs.size();
}

// No bond is recorded twice, and at the end every installed bond is intact or in the table.
void expect_every_bond_once(const SceneRun &run, double installed) {
  const auto cracks = cracks_of(run);
  const auto rows = pull_rows(run);
  ASSERT_FALSE(rows.empty()) << run.dir;
  const auto &last = rows.back();
  EXPECT_EQ(distinct_pairs(cracks), cracks.size()) << "a bond recorded twice, " << run.dir;
  EXPECT_EQ(last[kTensile] + last[kShear], double(cracks.size())) << "counts = table rows";
  EXPECT_EQ(last[kIntact] + double(cracks.size()), installed) << "intact + broken = installed";
}

// Same rows (step, id1, id2, mode), in the same order, at the same simulation times.
void expect_same_crack_table(const SceneRun &expected, const SceneRun &actual) {
  EXPECT_EQ(cracks_of(expected), cracks_of(actual)) << actual.dir;
  const CsvTable a = read_csv(expected.file("cracks.csv"));
  const CsvTable b = read_csv(actual.file("cracks.csv"));
  const int time = a.col("time_s");
  ASSERT_GE(time, 0);
  for (size_t k = 0; k < a.rows.size() && k < b.rows.size(); ++k)
    EXPECT_DOUBLE_EQ(a.rows[k][time], b.rows[k][time]) << "row " << k;
}

double peak_top_force(const std::vector<std::vector<double>> &rows) {
  double peak = 0.0;
  for (const auto &r : rows) peak = std::max(peak, std::fabs(r[kTopForce]));
  return peak;
}

// The intact, tensile and shear counts of every printed step are equal; the top platen force
// agrees to 1e-7 of its peak. Other layouts and restarted runs add the same pair forces in
// another order (each atom's neighbour order, and the MPI sum over the top group in fcm), so
// the forces differ by round-off that the failing block amplifies. Measured with these loads:
// at most 2.5e-6 N (compression on 4x2x1, peak 3.2e4 N: 7.8e-11 of it), 2.8e-7 N in tension
// (peak 1.7e4 N: 1.6e-11) and 7.8e-9 N after a restart; the largest of any load tried was
// 1.0e-8 of the peak (compression at 0.4 m/s for 6000 steps). 1e-7 of the peak (3e-3 N,
// 2e-3 N) is 10x that and 1/15000 of the force at which one bond fails in tension (sigma pi
// R^2 = 47 N), so a lost, doubled or missing bond force would exceed it.
void expect_same_counts_and_force(const SceneRun &expected, const SceneRun &actual) {
  const auto a = pull_rows(expected), b = pull_rows(actual);
  ASSERT_EQ(a.size(), b.size()) << actual.dir;
  const double tolerance = 1e-7 * peak_top_force(a);
  for (size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k][kStep], b[k][kStep]);
    EXPECT_EQ(a[k][kIntact], b[k][kIntact]) << "intact bonds, step " << a[k][kStep];
    EXPECT_EQ(a[k][kTensile], b[k][kTensile]) << "tensile cracks, step " << a[k][kStep];
    EXPECT_EQ(a[k][kShear], b[k][kShear]) << "shear cracks, step " << a[k][kStep];
    EXPECT_NEAR(a[k][kTopForce], b[k][kTopForce], tolerance) << "step " << a[k][kStep];
  }
}

double installed_bonds(const SceneRun &run) {
  const auto rows = pull_rows(run);
  return rows.empty() ? -1.0 : rows.front()[kInstalled];
}

int cracks_of_mode(const std::vector<Crack> &cracks, int mode) {
  return int(std::count_if(cracks.begin(), cracks.end(),
                           [mode](const Crack &c) { return std::get<3>(c) == mode; }));
}

// The 1-rank run of `load` and the run on `grid`: both record every bond once and they agree.
std::pair<SceneRun, SceneRun> on_one_rank_and_on(const SceneRun &made, const Grid &grid,
                                                 const Vars &load) {
  SceneRun one = run_on(made, Grid{1, 1, 1}, load, "-1x1x1");
  SceneRun many = run_on(made, grid, load, "-" + grid.name());
  const double installed = installed_bonds(one);
  EXPECT_EQ(installed, 2430.0) << "every touching pair of the 500 spheres is bonded";
  EXPECT_EQ(installed_bonds(many), installed) << "installation does not depend on the layout";
  expect_every_bond_once(one, installed);
  expect_every_bond_once(many, installed);
  expect_same_crack_table(one, many);
  expect_same_counts_and_force(one, many);
  return {one, many};
}

// A pull uninterrupted on `first`, and the same pull stopped at step `split` on `first`
// (block.restart, by write_restart after the run) and continued from the restart file on
// `next`.
struct RestartedPull {
  SceneRun whole, stopped, continued;
  long split = 0;
};

RestartedPull restart_on(const Grid &first, const Grid &next, const Vars &geometry,
                         const Vars &load, long split) {
  const SceneRun made = make_block(geometry);
  RestartedPull p;
  p.split = split;
  p.whole = run_on(made, first, geometry + load, "-whole");
  p.stopped =
      run_on(made, first, geometry + load + Vars{{"split", std::to_string(split)}}, "-stopped");
  const long rest = std::stol(value_of(load, "steps")) - split;
  p.continued =
      run_scene_in(p.stopped.dir, "block_continue_on_grid.in",
                   Vars{{"steps", std::to_string(rest)}, {"v", value_of(load, "v")}} + next.vars(),
                   next.ranks());
  expect_ran_on(p.continued, next);
  return p;
}

// The same with a periodic restart file (restart N, -var rstevery): the first run goes on past
// `split` writing block_<split>.restart on the way, and the continuation starts from that file
// in a directory of its own holding the rows of pull.txt up to `split`, as a killed run would
// have left them.
RestartedPull periodic_restart_on(const Grid &first, const Grid &next, const Vars &load,
                                  long split) {
  const SceneRun made = make_block({});
  RestartedPull p;
  p.split = split;
  p.whole = run_on(made, first, load, "-whole");
  p.stopped = run_on(made, first, load + Vars{{"rstevery", std::to_string(split)}}, "-periodic");
  const std::string dir = sibling_dir(p.stopped, "-continued");
  const std::string file = "block_" + std::to_string(split) + ".restart";
  std::filesystem::copy(p.stopped.file(file), dir + "/" + file);
  std::ofstream rows(dir + "/pull.txt");
  for (const auto &r : pull_rows(p.stopped)) {
    if (r[kStep] > split) break;
    for (size_t c = 0; c < r.size(); ++c) rows << (c ? " " : "") << softbond_test::num(r[c]);
    rows << "\n";
  }
  rows.close();
  const long rest = std::stol(value_of(load, "steps")) - split;
  p.continued = run_scene_in(
      dir, "block_continue_on_grid.in",
      Vars{{"steps", std::to_string(rest)}, {"v", value_of(load, "v")}, {"restartfile", file}} +
          next.vars(),
      next.ranks());
  expect_ran_on(p.continued, next);
  return p;
}

// The continued run's crack table is the uninterrupted run's (with cracks on both sides of
// the restart step), its bond counts and force follow it, and every bond is counted once.
void expect_continues_the_uninterrupted_run(const RestartedPull &p) {
  const auto cracks = cracks_of(p.whole);
  const auto before = std::count_if(cracks.begin(), cracks.end(),
                                    [&](const Crack &c) { return std::get<0>(c) <= p.split; });
  EXPECT_GT(before, 0) << "bonds break before the restart";
  EXPECT_LT(size_t(before), cracks.size()) << "and after it";
  expect_same_crack_table(p.whole, p.continued);
  expect_same_counts_and_force(p.whole, p.continued);
  // f_cracks[6] counts this process's installation, none after read_restart: the
  // uninterrupted run's count is the reference.
  expect_every_bond_once(p.continued, installed_bonds(p.whole));
}

// The largest number of atoms a rank owns at the end of the last run ("Nlocal: A ave B max
// C min" in LIGGGHTS's run summary).
int max_atoms_per_rank(const SceneRun &run) {
  const std::regex re("Nlocal: +[0-9.]+ ave ([0-9]+) max");
  int max = -1;
  for (auto it = std::sregex_iterator(run.screen.begin(), run.screen.end(), re);
       it != std::sregex_iterator(); ++it)
    max = std::stoi((*it)[1]);
  return max;
}

// The drifting block's cracks are the still block's (pairs, steps, modes), with the contact
// points moved by vx t along x: the drift changes nothing else. The points are printed with 12
// digits (1e-14 m at 1 cm); measured differences at most 1.0e-13 m. 1e-11 m is 100x that and
// 5e-6 of the drift in one step (2 um), so a step of drift lost or added would show.
void expect_cracks_moved_by_the_drift(const SceneRun &still, const SceneRun &drifting, double vx) {
  EXPECT_EQ(cracks_of(still), cracks_of(drifting));
  const CsvTable a = read_csv(still.file("cracks.csv"));
  const CsvTable b = read_csv(drifting.file("cracks.csv"));
  ASSERT_EQ(a.rows.size(), b.rows.size());
  const int x = a.col("x_m"), y = a.col("y_m"), z = a.col("z_m"), t = a.col("time_s");
  for (size_t k = 0; k < a.rows.size(); ++k) {
    EXPECT_NEAR(b.rows[k][x] - vx * b.rows[k][t], a.rows[k][x], 1e-11) << "row " << k;
    EXPECT_NEAR(b.rows[k][y], a.rows[k][y], 1e-11) << "row " << k;
    EXPECT_NEAR(b.rows[k][z], a.rows[k][z], 1e-11) << "row " << k;
  }
}

class BlockOnProcessorGrid : public ::testing::TestWithParam<Grid> {};

class DriftingBlockOnProcessorGrid : public ::testing::TestWithParam<Grid> {};

class RestartFromTwoRanks : public ::testing::TestWithParam<Grid> {};

}  // namespace

TEST_P(BlockOnProcessorGrid, TensionBreaksEveryBondOnceAtTheStepsOfTheOneRankRun) {
  const auto [one, many] = on_one_rank_and_on(make_block({}), GetParam(), kTension);
  const auto cracks = cracks_of(one);
  EXPECT_GT(cracks.size(), 350u) << "the block fails in tension (409 cracks measured)";
  EXPECT_EQ(cracks_of_mode(cracks, 1), int(cracks.size())) << "all tensile";
}

TEST_P(BlockOnProcessorGrid, CompressionBreaksEveryBondOnceAtTheStepsOfTheOneRankRun) {
  const auto [one, many] = on_one_rank_and_on(make_block({}), GetParam(), kCompression);
  const auto cracks = cracks_of(one);
  EXPECT_GT(cracks.size(), 1000u) << "the block fails in compression (1281 cracks measured)";
  EXPECT_GT(cracks_of_mode(cracks, 1), 200) << "tensile cracks (277 measured)";
  EXPECT_GT(cracks_of_mode(cracks, 2), 800) << "shear cracks (1004 measured)";
}

// 1-D grids along z (the pull axis) and x, 2-D and 3-D grids, on 2, 4 and 8 ranks.
INSTANTIATE_TEST_SUITE_P(MpiLayouts, BlockOnProcessorGrid,
                         ::testing::Values(Grid{1, 1, 2}, Grid{1, 1, 4}, Grid{8, 1, 1},
                                           Grid{2, 2, 1}, Grid{4, 2, 1}, Grid{2, 2, 2}),
                         grid_name);

TEST_P(DriftingBlockOnProcessorGrid,
       CarriesItsBondsAcrossSubdomainsAndBreaksThemAtTheOneRankSteps) {
  const SceneRun made = make_block({});
  const auto [one, many] = on_one_rank_and_on(made, GetParam(), kDriftingTension);
  EXPECT_GT(cracks_of(one).size(), 350u) << "the drifting block fails (409 cracks measured)";
  expect_cracks_moved_by_the_drift(run_on(made, Grid{1, 1, 1}, kTension, "-still"), one,
                                   std::stod(value_of(kDriftingTension, "vx")));
}

// Split along the drift (8x1x1) and on a 3-D grid (2x2x2).
INSTANTIATE_TEST_SUITE_P(MpiLayouts, DriftingBlockOnProcessorGrid,
                         ::testing::Values(Grid{8, 1, 1}, Grid{2, 2, 2}), grid_name);

TEST_P(RestartFromTwoRanks, ContinuesOnThisGridWithTheCracksAndBondCountsOfTheUninterruptedRun) {
  // Stopped at step 2000, with 76 of the 409 cracks recorded.
  expect_continues_the_uninterrupted_run(restart_on(Grid{1, 1, 2}, GetParam(), {}, kTension, 2000));
}

// LIGGGHTS writes a periodic file without storing the friction history of the touching pairs
// with their atoms first; the bond store does that at the end of such a step.
TEST(RestartFromTwoRanks, PeriodicRestartFileContinuesTheRunAsAWriteRestartFileDoes) {
  const RestartedPull p = periodic_restart_on(Grid{1, 1, 2}, Grid{2, 1, 1}, kTension, 2000);
  expect_continues_the_uninterrupted_run(p);
  // Friction history of the last neighbour-list rebuild instead of the restart step's moves the
  // platen force by up to 8.3e-4 N in the 600 steps after the restart (measured); with the
  // current history the difference is round-off, 1.3e-8 N. 1e-5 N lies between them.
  const auto a = pull_rows(p.whole), b = pull_rows(p.continued);
  for (size_t k = 0; k < a.size() && k < b.size(); ++k) {
    if (a[k][kStep] > p.split) {
      EXPECT_NEAR(a[k][kTopForce], b[k][kTopForce], 1e-5) << "step " << a[k][kStep];
    }
  }
}

// Fewer ranks (1), more ranks on a 1-D (1x1x4), a 2-D (2x2x1) and a 3-D grid (2x2x2).
INSTANTIATE_TEST_SUITE_P(MpiLayouts, RestartFromTwoRanks,
                         ::testing::Values(Grid{1, 1, 1}, Grid{1, 1, 4}, Grid{2, 2, 1},
                                           Grid{2, 2, 2}),
                         grid_name);

TEST(Rebalancing, LiggghtsHasNeitherTheBalanceCommandNorFixBalance) {
  // If a later LIGGGHTS accepts either, the advice of the tests below (continue from a
  // restart file on another grid) has an alternative worth testing.
  const std::pair<const char *, const char *> tries[] = {
      {"balance", "Unknown command: balance "}, {"fixbalance", "Invalid fix style: \"balance\""}};
  for (const auto &[mode, error] : tries) {
    const SceneRun run = run_scene("block.in", {{"mode", mode}}, 2);
    EXPECT_NE(run.exit_code, 0) << mode;
    // LIGGGHTS's own ERROR line (a misspelt fix style gets a line naming the closest first)
    EXPECT_NE(run.screen.find("ERROR: " + std::string(error)), std::string::npos)
        << run.screen.substr(0, 3000);
  }
}

TEST(Rebalancing, BlockContinuedOnTwoRanksSplitAlongXEvensTheAtomsAndKeepsTheCracks) {
  // On 2 ranks LIGGGHTS chooses 1x1x2 (processors * * *: the box is tallest along z). The
  // box's room above the block puts the boundary on the top layer, which the pull moves up:
  // 450 atoms on one rank, 50 on the other. On 2x1x1 the boundary is the plane x = 2.5 a of
  // 50 atoms, which go to either side as they move: 250 + 50 at most (264 measured).
  const RestartedPull p = restart_on(Grid{1, 1, 2}, Grid{2, 1, 1}, {}, kTension, 2000);
  expect_continues_the_uninterrupted_run(p);
  EXPECT_EQ(max_atoms_per_rank(p.stopped), 450);
  EXPECT_LE(max_atoms_per_rank(p.continued), 300);
}

TEST(Rebalancing, ColumnContinuedOnFourRanksAlongItsAxisKeepsTheCracks) {
  // The 12-cell column on 2 ranks (1x1x2) holds 288 and 144 atoms; continued from a restart
  // stopped at step 2600 (94 of 180 cracks) on processors 1 1 4 it holds at most 180 atoms
  // per rank (one of the 4 slabs of the box lies above the column and is empty). The layers
  // on slab boundaries (z = 3 a, 8 a) move up in the pull, to the slab above: fixed counts.
  const RestartedPull p = restart_on(Grid{1, 1, 2}, Grid{1, 1, 4}, kColumn, kColumnTension, 2600);
  expect_continues_the_uninterrupted_run(p);
  EXPECT_EQ(installed_bonds(p.whole), 1980.0) << "every touching pair of the 432 spheres";
  EXPECT_EQ(max_atoms_per_rank(p.stopped), 288);
  EXPECT_EQ(max_atoms_per_rank(p.continued), 180);
}

// LIGGGHTS keeps the point contacts' friction springs in the neighbour list between runs and
// copies them to the atoms at the next set-up by local index; change_box moves atoms between
// ranks in between. Fix softbond/bonds copies them at the end of every run, so they travel
// with their atoms (block_moveafter.in). Without that copy the sum of |f| at the set-up after
// the box change differs by 3.5e-4 of itself on 2 ranks (measured); with it the two sums are
// the same forces summed in another order (1e-12: 500 terms of round-off 1e-16).
TEST(AtomsMovedBetweenRuns, BoxChangeOnRanksSplitAlongZKeepsTheFrictionSprings) {
  for (const int np : {1, 2}) {
    const SceneRun run =
        run_scene("block.in", {{"mode", "moveafter"}, {"pz", np == 1 ? "*" : "2"}}, np);
    ASSERT_EQ(run.exit_code, 0) << run.screen.substr(0, 3000);
    std::vector<double> sums;
    for (const std::string &line : softbond_test::thermo_lines(run.screen)) {
      std::istringstream s(line);
      double step = 0.0, atoms = 0.0, fsum = 0.0;
      if (s >> step >> atoms >> fsum && step == 400.0) sums.push_back(fsum);
    }
    ASSERT_EQ(sums.size(), 2u) << "end of the first run, set-up of the second";
    EXPECT_GT(sums[0], 1.0) << "the contacts and bonds carry load";
    EXPECT_NEAR(sums[1] / sums[0], 1.0, 1e-12) << np << " rank(s)";
  }
}
