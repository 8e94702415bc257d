// Two bonded spheres under prescribed motion, run through
// build/liggghts-softbond.  The expected curves are
// written out here from the paper's formulas, independently of the law's code.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "scene_runner.h"

using softbond_test::read_table;
using softbond_test::run_scene;
using softbond_test::SceneRun;
using softbond_test::Vars;

namespace {

constexpr double kPi = 3.14159265358979323846;
// Scene defaults (tests/liggghts/scenes/bond_properties.in, two_particle.in).
constexpr double R = 1e-3;         // both radii [m]
constexpr double Eb = 20e9;        // bond modulus [Pa]
constexpr double kappab = 4.0;     // bond stiffness ratio [-]
constexpr double sigma_c = 15e6;   // normal bond strength [Pa]
constexpr double chi = 6.67;       // softening coefficient [-]
constexpr double dt = 1e-7;        // time step [s]
constexpr double A = kPi * R * R;  // bond area [m^2]
constexpr double I = kPi * R * R * R * R / 4.0;
constexpr double J = 2.0 * I;
constexpr double knbar = Eb / (2 * R);         // [Pa/m]
constexpr double kl = knbar * A;               // k_l [N/m]
constexpr double Fmax = sigma_c * A;           // [N]
constexpr double delta1 = Fmax / kl;           // [m]
constexpr double deltac = delta1 * (1 + chi);  // Ma & Huang Eq. 3 [m]

// Columns of two_particle.in's output.
enum Col { kStep = 0, kDist, kFx, kFy, kFz, kTx, kTy, kTz };

double envelope(double delta, double c = chi) {
  const double dc = delta1 * (1 + c);
  if (delta <= delta1) return kl * delta;
  if (delta >= dc) return 0.0;
  return Fmax * (dc - delta) / (dc - delta1);
}

SceneRun two_particle(const Vars &vars, int np = 1) {
  SceneRun run = run_scene("two_particle.in", vars, np);
  EXPECT_EQ(run.exit_code, 0) << run.screen;
  return run;
}

// First output step at which the force and torque on particle 2 vanish.
double first_zero_step(const std::vector<std::vector<double>> &rows) {
  for (const auto &r : rows)
    if (r[kFx] == 0.0 && r[kFy] == 0.0 && r[kFz] == 0.0 && r[kTx] == 0.0 && r[kTy] == 0.0 &&
        r[kTz] == 0.0)
      return r[kStep];
  return -1;
}

}  // namespace

TEST(TwoParticleBond, PullToFailureFollowsAnalyticSofteningEnvelope) {
  const SceneRun run = two_particle({{"motion", "pull"}, {"steps", "12000"}});
  const auto rows = read_table(run.file("motion.txt"));
  ASSERT_GT(rows.size(), 1000u);
  double max_err = 0.0;
  for (const auto &r : rows) {
    const double delta = r[kDist] - 2 * R;
    max_err = std::max(max_err, std::fabs(-r[kFx] - envelope(delta)));
  }
  // 1e-6 F_max: the required bound; printed values carry 15 digits, the
  // stretch is exact to ~1e-19 m (1e-12 of delta1).
  EXPECT_LT(max_err, 1e-6 * Fmax);
  EXPECT_NEAR(first_zero_step(rows), std::ceil(deltac / (0.01 * dt) / 10) * 10, 10.0)
      << "breaks within one output interval of delta_c";
}

TEST(TwoParticleBond, BrittleBondWithZeroChiBreaksAtPeakForce) {
  const SceneRun run =
      two_particle({{"motion", "pull"}, {"chi", "0"}, {"steps", "3000"}, {"every", "1"}});
  const auto rows = read_table(run.file("motion.txt"));
  double peak = 0.0;
  for (const auto &r : rows) peak = std::max(peak, -r[kFx]);
  // The last intact step is within one step (1e-9 m of stretch) below F_max.
  EXPECT_LE(peak, Fmax * (1 + 1e-12));
  EXPECT_GE(peak, Fmax - 1.001 * kl * 1e-9);
  EXPECT_NEAR(first_zero_step(rows), delta1 / (0.01 * dt), 1.0);
}

TEST(TwoParticleBond, ShearGrowsElasticallyThenBreaksAtShearStrength) {
  const double tau_c = 5e6;
  const SceneRun run =
      two_particle({{"motion", "shear"}, {"tau", "5e6"}, {"steps", "3000"}, {"every", "1"}});
  const auto rows = read_table(run.file("motion.txt"));
  const double ksA = kl / kappab;
  const double u_break = tau_c * A / ksA;  // Eq. 2 with Mt = 0 [m]
  for (const auto &r : rows) {
    const double u = r[kStep] * 0.01 * dt;
    if (u >= u_break * 0.999) break;
    // (u/d)^2 ~ 1e-6: tilt of the contact plane and the small stretch.
    EXPECT_NEAR(std::hypot(r[kFx], r[kFy]), ksA * u, 1e-4 * ksA * u + 1e-12) << r[kStep];
  }
  EXPECT_NEAR(first_zero_step(rows), u_break / (0.01 * dt), 2.0);
}

TEST(TwoParticleBond, BendingBreaksWhenEdgeStretchReachesCriticalStretch) {
  const SceneRun run =
      two_particle({{"motion", "bend"}, {"rate", "10"}, {"steps", "13000"}, {"every", "1"}});
  const auto rows = read_table(run.file("motion.txt"));
  const double knI = knbar * I;
  const double theta_break = deltac / R;  // Eq. 1 with delta_n = 0, beta = 1 [rad]
  for (const auto &r : rows) {
    const double theta = r[kStep] * 10 * dt;
    if (theta >= theta_break * 0.999) break;
    // Pure bending: moment k_n I theta, no force (equal radii, no sliding).
    EXPECT_NEAR(-r[kTz], knI * theta, 1e-9 * knI * theta_break) << r[kStep];
    EXPECT_LT(std::fabs(r[kFy]), 1e-9 * Fmax);
  }
  EXPECT_NEAR(first_zero_step(rows), theta_break / (10 * dt), 2.0);
}

TEST(TwoParticleBond, TwistBreaksWhenTorsionalShearStressReachesShearStrength) {
  const double tau_c = 5e6;
  const SceneRun run = two_particle(
      {{"motion", "twist"}, {"rate", "10"}, {"tau", "5e6"}, {"steps", "3000"}, {"every", "1"}});
  const auto rows = read_table(run.file("motion.txt"));
  const double ksJ = knbar / kappab * J;
  const double theta_break = tau_c * J / (R * ksJ);  // Eq. 2 with Fs = 0 [rad]
  for (const auto &r : rows) {
    const double theta = r[kStep] * 10 * dt;
    if (theta >= theta_break * 0.999) break;
    EXPECT_NEAR(-r[kTx], ksJ * theta, 1e-9 * ksJ * theta_break) << r[kStep];
  }
  EXPECT_NEAR(first_zero_step(rows), theta_break / (10 * dt), 2.0);
}

TEST(TwoParticleBond, RigidRotationThrough360DegreesProducesNoBondForce) {
  // omega = 100 rad/s, dt = 1e-7 s: 2 pi / (100 dt) = 628,319 steps per turn.
  const SceneRun run =
      two_particle({{"motion", "rotate"}, {"rate", "100"}, {"steps", "630000"}, {"every", "1000"}});
  const auto rows = read_table(run.file("motion.txt"));
  ASSERT_GT(rows.size(), 600u);
  double worst_force = 0.0, worst_torque = 0.0;
  for (const auto &r : rows) {
    worst_force = std::max({worst_force, std::fabs(r[kFx]), std::fabs(r[kFy]), std::fabs(r[kFz])});
    worst_torque =
        std::max({worst_torque, std::fabs(r[kTx]), std::fabs(r[kTy]), std::fabs(r[kTz])});
  }
  // Round-off: positions ~1e-3 m carry ~2e-19 m of rounding, times k_l ~ 3e7 N/m
  // gives ~1e-11 N; 1e-9 of F_max (4.7e-8 N) bounds that with margin.
  EXPECT_LT(worst_force, 1e-9 * Fmax);
  EXPECT_LT(worst_torque, 1e-9 * Fmax * R);
}

TEST(TwoParticleBond, BondPersistsWhileSeparatedAcrossForcedNeighbourRebuilds) {
  // Pull to 0.9 delta_c (into the softening branch, surfaces apart) with a
  // neighbour rebuild on every step; the force must keep following the envelope.
  const int steps = static_cast<int>(0.9 * deltac / (0.01 * dt));
  const SceneRun run =
      two_particle({{"motion", "pull"}, {"steps", std::to_string(steps)}, {"rebuild", "1"}});
  const auto rows = read_table(run.file("motion.txt"));
  ASSERT_FALSE(rows.empty());
  const auto &last = rows.back();
  const double delta = last[kDist] - 2 * R;
  EXPECT_GT(delta, 0.85 * deltac);
  EXPECT_NEAR(-last[kFx], envelope(delta), 1e-6 * Fmax);
  EXPECT_NE(run.screen.find("Neighbor list builds = " + std::to_string(steps)), std::string::npos)
      << "a rebuild on every step";
}

TEST(TwoParticleBond, BreakStepIsTheSameOnTwoRanksWithThePairCrossingTheBoundary) {
  // The pair starts left of x = 0 (the 2-rank boundary) and drifts right while
  // being pulled, so both particles migrate between ranks before the break.
  Vars vars = {
      {"motion", "pull"}, {"steps", "12000"}, {"every", "1"}, {"shift", "-0.003"}, {"drift", "3"}};
  const SceneRun one = two_particle(vars, 1);
  vars.insert(vars.end(), {{"px", "2"}, {"py", "1"}, {"pz", "1"}});
  const SceneRun two = two_particle(vars, 2);
  const auto rows1 = read_table(one.file("motion.txt"));
  const auto rows2 = read_table(two.file("motion.txt"));
  ASSERT_EQ(rows1.size(), rows2.size());
  EXPECT_GT(first_zero_step(rows1), 0);
  EXPECT_EQ(first_zero_step(rows1), first_zero_step(rows2));
  EXPECT_NE(two.screen.find("2 by 1 by 1"), std::string::npos) << two.screen.substr(0, 2000);
}

// Itasca's own examples bond grains across gaps of about 12 % of their mean radius. Such a
// bond measures its stretch from the installed distance 2R + g and its stiffness from the
// radii (L = R1 + R2), so the pull follows the same envelope; the gap is wider than the
// neighbour skin (1e-4 m), so the bond does not depend on LIGGGHTS's neighbour list. On 2 ranks
// the pair drifts across the boundary and breaks at the same step.
TEST(TwoParticleBond, PairBondedAcrossTwelvePercentOfTheMeanRadiusFollowsTheEnvelope) {
  const double gap = 0.12 * R;
  Vars vars = {{"motion", "pull"},      {"steps", "12000"},
               {"every", "1"},          {"gap0", softbond_test::num(gap)},
               {"install", "gap 0.13"}, {"shift", "-0.003"},
               {"drift", "3"}};
  const SceneRun one = two_particle(vars, 1);
  EXPECT_NE(one.screen.find("installed 1 bonds"), std::string::npos) << one.screen;
  const auto rows = read_table(one.file("motion.txt"));
  ASSERT_GT(rows.size(), 10000u);
  double max_err = 0.0;
  for (const auto &r : rows)
    max_err = std::max(max_err, std::fabs(-r[kFx] - envelope(r[kDist] - 2 * R - gap)));
  // 1e-6 F_max as for the touching pair: the printed distance carries 15 digits.
  EXPECT_LT(max_err, 1e-6 * Fmax);
  vars.insert(vars.end(), {{"px", "2"}, {"py", "1"}, {"pz", "1"}});
  const SceneRun two = two_particle(vars, 2);
  EXPECT_GT(first_zero_step(rows), 0);
  EXPECT_EQ(first_zero_step(rows), first_zero_step(read_table(two.file("motion.txt"))));
}

TEST(TwoParticleBond, PairThatTouchesOnlyAfterInstallationGetsNoBond) {
  // 1 um apart at installation (tolerance 1e-6 (R1+R2)/2 = 1 nm), then pushed
  // 1 um into overlap and pulled back: only the point contact acts.
  const SceneRun run = two_particle({{"motion", "approach"},
                                     {"install", "allowNone yes"},
                                     {"gap0", "1e-6"},
                                     {"rate", "0.01"},
                                     {"steps", "4000"},
                                     {"every", "1"}});
  EXPECT_NE(run.screen.find("installed 0 bonds"), std::string::npos);
  const auto rows = read_table(run.file("motion.txt"));
  ASSERT_GT(rows.size(), 3000u);
  const double kn = kPi * R * R * 20e9 / (2 * R);  // point contact, E_c = 20 GPa
  int touching = 0;
  for (const auto &r : rows) {
    const double overlap = 2 * R - r[kDist];
    // kn equals k_l here, so a bond would double the compressive force.
    // 1e-9 of the largest force: printed digits and position round-off.
    EXPECT_NEAR(r[kFx], overlap > 0 ? kn * overlap : 0.0, 1e-9 * kn * 1e-6) << r[kStep];
    touching += overlap > 0;
  }
  EXPECT_GT(touching, 1000);
}

TEST(TwoParticleBond, MomentsOffCarriesNoBendingMomentAndNeverBreaksInBending) {
  const SceneRun run =
      two_particle({{"motion", "bend"}, {"rate", "10"}, {"steps", "13000"}, {"moments", "off"}});
  const auto rows = read_table(run.file("motion.txt"));
  for (const auto &r : rows) EXPECT_EQ(r[kTz], 0.0) << r[kStep];
  EXPECT_EQ(first_zero_step(rows), rows.front()[kStep]) << "nothing ever acts";
  EXPECT_EQ(softbond_test::read_csv(run.file("cracks.csv")).rows.size(), 0u);
}

TEST(TwoParticleBond, ShearFailureOffLetsShearGrowPastTheShearStrength) {
  const SceneRun run =
      two_particle({{"motion", "shear"}, {"tau", "5e6"}, {"steps", "3000"}, {"shear", "off"}});
  const auto rows = read_table(run.file("motion.txt"));
  const double ksA = kl / kappab, u = rows.back()[kStep] * 0.01 * dt;
  EXPECT_GT(u, 1.4 * 5e6 * A / ksA) << "well past the shear strength";
  // (u/d)^2 ~ 1e-6 geometric effects, as in the shear test
  EXPECT_NEAR(std::hypot(rows.back()[kFx], rows.back()[kFy]), ksA * u, 1e-4 * ksA * u);
  EXPECT_EQ(softbond_test::read_csv(run.file("cracks.csv")).rows.size(), 0u);
}

TEST(TwoParticleBond, SofteningOffMakesTheBondBrittleWhateverChi) {
  const SceneRun run =
      two_particle({{"motion", "pull"}, {"soft", "off"}, {"steps", "3000"}, {"every", "1"}});
  const auto rows = read_table(run.file("motion.txt"));
  EXPECT_NEAR(first_zero_step(rows), delta1 / (0.01 * dt), 1.0) << "breaks at F_max";
  const auto cracks = softbond_test::read_csv(run.file("cracks.csv"));
  ASSERT_EQ(cracks.rows.size(), 1u);
  EXPECT_EQ(cracks.rows[0][cracks.col("mode")], 1.0);
  EXPECT_EQ(cracks.rows[0][cracks.col("softened")], 0.0);
}

TEST(TwoParticleBond, PullAndShearBreaksAreRecordedAsTensileAndShearCracks) {
  const SceneRun pull = two_particle({{"motion", "pull"}, {"steps", "12000"}});
  const SceneRun shear = two_particle({{"motion", "shear"}, {"tau", "5e6"}, {"steps", "3000"}});
  const auto a = softbond_test::read_csv(pull.file("cracks.csv"));
  const auto b = softbond_test::read_csv(shear.file("cracks.csv"));
  ASSERT_EQ(a.rows.size(), 1u);
  ASSERT_EQ(b.rows.size(), 1u);
  EXPECT_EQ(a.rows[0][a.col("mode")], 1.0);
  EXPECT_EQ(a.rows[0][a.col("softened")], 1.0);
  EXPECT_EQ(b.rows[0][b.col("mode")], 2.0);
  EXPECT_EQ(a.rows[0][a.col("id1")], 1.0);
  EXPECT_EQ(a.rows[0][a.col("id2")], 2.0);
  // Work of separation on the envelope: 1/2 F_max delta_c (doc/model.md §9), split into
  // dissipated + released; the break step overshoots delta_c by < 1e-9 m.
  const double w = a.rows[0][a.col("dissipated_J")] + a.rows[0][a.col("released_J")];
  EXPECT_NEAR(w, 0.5 * Fmax * deltac, 1e-6 * 0.5 * Fmax * deltac);
}

namespace {

// Largest angle [rad] between the force on particle 2 and the first row's force turned rigidly
// with the pair (Rodrigues about the unit axis by rate dt per step), over a full turn.
double loaded_turn_direction_error(const std::string &rotation, const double axis[3],
                                   double increment_rad) {
  const double rate = increment_rad / dt;
  const int steps = static_cast<int>(std::lround(2 * kPi / increment_rad));
  const SceneRun run = two_particle({{"motion", "load_rotate"},
                                     {"rate", std::to_string(rate)},
                                     {"ax", std::to_string(axis[0])},
                                     {"ay", std::to_string(axis[1])},
                                     {"az", std::to_string(axis[2])},
                                     {"steps", std::to_string(steps)},
                                     {"every", "1"},
                                     {"extra", "rotation " + rotation}});
  const auto rows = read_table(run.file("motion.txt"));
  EXPECT_EQ(rows.size(), static_cast<size_t>(steps));
  if (rows.empty()) return HUGE_VAL;
  const double f0[3] = {rows[0][kFx], rows[0][kFy], rows[0][kFz]};
  // The shear phase left |F| = ks A u = 7.85 N on the bond (u = 1e-6 m).
  EXPECT_NEAR(std::hypot(f0[0], f0[1], f0[2]), kl / kappab * 1e-6, 1e-3 * kl / kappab * 1e-6);
  double worst = 0.0;
  for (const auto &r : rows) {
    const double th = (r[kStep] - rows[0][kStep]) * increment_rad;
    const double c = std::cos(th), s = std::sin(th);
    const double ad = axis[0] * f0[0] + axis[1] * f0[1] + axis[2] * f0[2];
    const double axf[3] = {axis[1] * f0[2] - axis[2] * f0[1], axis[2] * f0[0] - axis[0] * f0[2],
                           axis[0] * f0[1] - axis[1] * f0[0]};
    double e[3], f[3] = {r[kFx], r[kFy], r[kFz]};
    for (int a = 0; a < 3; ++a) e[a] = f0[a] * c + axf[a] * s + axis[a] * ad * (1 - c);
    const double cx = f[1] * e[2] - f[2] * e[1], cy = f[2] * e[0] - f[0] * e[2],
                 cz = f[0] * e[1] - f[1] * e[0];
    worst = std::max(worst,
                     std::atan2(std::hypot(cx, cy, cz), f[0] * e[0] + f[1] * e[1] + f[2] * e[2]));
  }
  std::printf("loaded turn: rotation %s, axis (%g, %g, %g), %g rad per step: %.3g rad\n",
              rotation.c_str(), axis[0], axis[1], axis[2], increment_rad, worst);
  return worst;
}

const double kAxisZ[3] = {0.0, 0.0, 1.0};  // normal to the bond: tilt only
const double kAxisXZ[3] = {0.70710678118654752, 0.0, 0.70710678118654752};  // tilt and spin

}  // namespace

TEST(TwoParticleBond, ProjectRotationTurnsALoadedBondWithinOneAndAHalfIncrementsPerTurn) {
  // Rigid turn of a sheared bond at 1 and 10 degrees per step. The unit test of the update
  // (test_frame_projection.cpp) measured at most 1.51 increments of direction error per turn.
  for (const double *axis : {kAxisZ, kAxisXZ}) {
    for (double deg : {1.0, 10.0}) {
      const double inc = deg * kPi / 180;
      const double err = loaded_turn_direction_error("project", axis, inc);
      EXPECT_LT(err, 1.6 * inc) << deg << " deg per step";
      // An O(inc) error shows the approximate update is the one in effect.
      EXPECT_GT(err, 0.1 * inc) << deg << " deg per step";
    }
  }
}

TEST(TwoParticleBond, ExactRotationTurnsALoadedBondWithTheSpinAsOnlyError) {
  // 1 degree per step. About z the shear phase has tilted the bond 8e-4 rad out of the plane
  // of rotation, so the spin (w . n) dt is not zero and the quaternion update's spin-after-tilt
  // differs from the rigid turn at second order: measured 6.4e-8 rad, bounded by 2e-7. About
  // the oblique axis the spin leaves 5.6e-5 rad (unit test of the same turn), bounded by 1e-4.
  EXPECT_LT(loaded_turn_direction_error("exact", kAxisZ, kPi / 180), 2e-7);
  EXPECT_LT(loaded_turn_direction_error("exact", kAxisXZ, kPi / 180), 1e-4);
}

TEST(TwoParticleBond, UnknownRotationChoiceStopsWithTheAcceptedChoices) {
  const SceneRun run = run_scene("two_particle.in", {{"extra", "rotation quaternion"}}, 1);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.screen.find("cohesion softbond: rotation = 'quaternion' is not accepted; "
                            "accepted: exact project"),
            std::string::npos)
      << run.screen;
}
