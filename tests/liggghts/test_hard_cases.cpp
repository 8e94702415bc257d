// Hard cases stay numerically stable, on two
// bonded spheres: extreme softening coefficients, extreme strength ratios and
// a 1:10 radius pair.  Each run must end with the bond broken in the
// expected mode and recorded (it never vanishes silently), no NaN anywhere.
// The same matrix, and the undamped bonded block, also run at the time-step
// fraction of every preset of examples/accuracy-cost/presets.csv.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>

#include "scene_runner.h"

using softbond_test::num;
using softbond_test::read_csv;
using softbond_test::read_table;
using softbond_test::run_scene;
using softbond_test::SceneRun;
using softbond_test::Vars;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double Eb = 20e9, sigma_c = 15e6, dt = 1e-7;

struct Outcome {
  SceneRun run;
  std::vector<std::vector<double>> rows;  // motion.txt
  int n_cracks = 0;
  int mode = 0;  // of the first crack
};

Outcome run_case(Vars vars) {
  Outcome o;
  o.run = run_scene("two_particle.in", vars);
  EXPECT_EQ(o.run.exit_code, 0) << o.run.screen;
  o.rows = read_table(o.run.file("motion.txt"));
  const auto cracks = read_csv(o.run.file("cracks.csv"));
  o.n_cracks = static_cast<int>(cracks.rows.size());
  if (!cracks.rows.empty()) o.mode = static_cast<int>(cracks.rows[0][cracks.col("mode")]);
  return o;
}

bool all_finite(const std::vector<std::vector<double>> &rows) {
  for (const auto &r : rows)
    for (double v : r)
      if (!std::isfinite(v)) return false;
  return !rows.empty();
}

// Pull speed [m/s] that reaches delta_c = sigma_c (1+chi)(R1+R2)/Eb in ~10^4 steps.
double pull_rate(double chi, double r1, double r2) {
  return sigma_c * (1 + chi) * (r1 + r2) / Eb / (1e4 * dt);
}

double envelope(double delta, double chi, double kl, double fmax) {
  const double d1 = fmax / kl, dc = d1 * (1 + chi);
  if (delta >= dc) return 0.0;  // broken (for chi = 0 at the peak itself)
  if (delta <= d1) return kl * delta;
  return fmax * (dc - delta) / (dc - d1);
}

}  // namespace

class SofteningCoefficient : public ::testing::TestWithParam<double> {};

TEST_P(SofteningCoefficient, PullBreaksInTensionOnTheEnvelopeWithoutNaN) {
  const double chi = GetParam(), R = 1e-3;
  const Outcome o = run_case({{"motion", "pull"},
                              {"chi", num(chi)},
                              {"rate", num(pull_rate(chi, R, R))},
                              {"steps", "12000"}});
  ASSERT_TRUE(all_finite(o.rows));
  EXPECT_EQ(o.n_cracks, 1) << "exactly one recorded break";
  EXPECT_EQ(o.mode, 1) << "tensile (Eq. 1)";
  const double A = kPi * R * R, kl = Eb / (2 * R) * A, fmax = sigma_c * A;
  const double dc = fmax / kl * (1 + chi);
  for (const auto &r : o.rows) {
    const double delta = r[1] - 2 * R;
    // For chi = 0 the envelope jumps from F_max to 0 at delta_c; a stretch
    // within 1e-15 m of it (positions ~1e-3 m carry ~1e-18 m of rounding)
    // may fall on either side.
    if (std::fabs(delta - dc) < 1e-15) continue;
    // 1e-6 F_max: the required bound on the force-stretch curve
    EXPECT_NEAR(-r[2], envelope(delta, chi, kl, fmax), 1e-6 * fmax) << "step " << r[0];
  }
}

INSTANTIATE_TEST_SUITE_P(HardCases, SofteningCoefficient,
                         ::testing::Values(0.0, 1e-3, 100.0, 1000.0));

TEST(HardCases, TinyShearToNormalStrengthRatioBreaksInShearWithoutNaN) {
  // tau_c / sigma_c = 0.01: shear sliding breaks the bond almost at once.
  const Outcome o =
      run_case({{"motion", "shear"}, {"tau", "1.5e5"}, {"steps", "2000"}, {"rate", "0.01"}});
  ASSERT_TRUE(all_finite(o.rows));
  EXPECT_EQ(o.n_cracks, 1);
  EXPECT_EQ(o.mode, 2) << "shear (Eq. 2)";
}

TEST(HardCases, HugeShearToNormalStrengthRatioShearedPairBreaksInTensionWithoutNaN) {
  // tau_c / sigma_c = 1000: sliding 0.2 mm stretches the bond (d^2 = d0^2 + u^2)
  // to delta_c long before the shear strength is reached; the contact plane
  // turns by ~0.1 rad on the way.
  const Outcome o =
      run_case({{"motion", "shear"}, {"tau", "1.5e10"}, {"steps", "30000"}, {"rate", "0.1"}});
  ASSERT_TRUE(all_finite(o.rows));
  EXPECT_EQ(o.n_cracks, 1);
  EXPECT_EQ(o.mode, 1);
}

TEST(HardCases, OneToTenRadiusPairFollowsItsEnvelopeAndBreaksInTension) {
  const double r1 = 1e-3, r2 = 1e-4, chi = 6.67;
  const Outcome o = run_case({{"motion", "pull"},
                              {"r2", "1e-4"},
                              {"steps", "12000"},
                              {"extra", "dtSafetyAction warn"},  // dt = 0.805 of the critical step
                              {"rate", num(pull_rate(chi, r1, r2))}});
  ASSERT_TRUE(all_finite(o.rows));
  EXPECT_EQ(o.n_cracks, 1);
  EXPECT_EQ(o.mode, 1);
  const double Rb = r2, A = kPi * Rb * Rb, kl = Eb / (r1 + r2) * A, fmax = sigma_c * A;
  for (const auto &r : o.rows)
    EXPECT_NEAR(-r[2], envelope(r[1] - r1 - r2, chi, kl, fmax), 1e-6 * fmax) << "step " << r[0];
}

// ---------------------------------------------------------------------------
// The presets' edges: the matrix above and the undamped block at each preset's
// time-step fraction of the printed critical step.
// ---------------------------------------------------------------------------

namespace {

struct Preset {
  std::string name;  // presets sharing a time-step fraction and rotation: "a_b"
  double dt_fraction = 0.0;
  std::string rotation;
  std::string error;  // why presets.csv could not be read (the test then fails)
};

void PrintTo(const Preset &p, std::ostream *os) {
  *os << p.name << " (dt fraction " << p.dt_fraction << ", rotation " << p.rotation << ")";
}

// Distinct (time-step fraction, rotation) settings of presets.csv.
std::vector<Preset> presets() {
  const std::string path = std::string(SOFTBOND_REPO_DIR) + "/examples/accuracy-cost/presets.csv";
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line) || line != "name,rate_per_s,dt_fraction,alpha,rotation")
    return {{"unreadable", 0.0, "",
             path + ": missing or not 'name,rate_per_s,dt_fraction,"
                    "alpha,rotation'"}};
  std::vector<Preset> out;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string name, rate, frac, alpha, rotation;
    if (!std::getline(row, name, ',') || !std::getline(row, rate, ',') ||
        !std::getline(row, frac, ',') || !std::getline(row, alpha, ',') ||
        !std::getline(row, rotation))
      return {{"unreadable", 0.0, "", path + ": bad row '" + line + "'"}};
    const double f = std::stod(frac);
    auto same = std::find_if(out.begin(), out.end(), [&](const Preset &p) {
      return p.dt_fraction == f && p.rotation == rotation;
    });
    if (same != out.end())
      same->name += "_" + name;
    else
      out.push_back({name, f, rotation, ""});
  }
  return out;
}

double printed_critical_step(const std::string &screen) {
  std::smatch m;
  const std::regex re("critical time step ([0-9.eE+-]+) s .*timestep");
  std::string::const_iterator from = screen.begin();
  double last = -1.0;
  // the last report before the motion starts: the bonded pair's own
  while (std::regex_search(from, screen.end(), m, re)) {
    last = std::stod(m[1]);
    from = m[0].second;
  }
  return last;
}

// Undamped block energy drift per 1e5 steps [-] measured at the presets'
// time-step fractions (exact rotation, Release build, 2026-12-15).
double measured_block_drift(double dt_fraction) {
  if (dt_fraction == 0.46) return 0.0121285;
  if (dt_fraction == 0.7) return 0.121426;
  return -1.0;
}

Vars with_rotation(Vars vars, const Preset &p) {
  if (p.rotation != "exact") vars.push_back({"extra", "rotation " + p.rotation});
  return vars;
}

// The preset's time step for a pair of radii r1, r2 [m]: its fraction of the
// critical step the model prints for that pair.
double preset_dt(const Preset &p, double r1, double r2) {
  const SceneRun probe = run_scene(
      "two_particle.in",
      with_rotation({{"motion", "hold"}, {"steps", "0"}, {"r1", num(r1)}, {"r2", num(r2)}}, p));
  const double crit = printed_critical_step(probe.screen);
  EXPECT_GT(crit, 0.0) << probe.screen.substr(0, 3000);
  return p.dt_fraction * crit;
}

}  // namespace

class AtPresetTimeStep : public ::testing::TestWithParam<Preset> {
 protected:
  void SetUp() override { ASSERT_TRUE(GetParam().error.empty()) << GetParam().error; }
};

TEST_P(AtPresetTimeStep, PullsBreakInTensionOnTheEnvelopeForEverySofteningCoefficient) {
  const Preset &p = GetParam();
  const double R = 1e-3, step = preset_dt(p, R, R);
  const double A = kPi * R * R, kl = Eb / (2 * R) * A, fmax = sigma_c * A;
  for (double chi : {0.0, 1e-3, 100.0, 1000.0}) {
    SCOPED_TRACE("chi = " + num(chi) + ", dt = " + num(step) + " s");
    // delta_c is reached in ~1e4 steps, whatever the step
    const double rate = pull_rate(chi, R, R) * dt / step;
    const Outcome o = run_case(with_rotation({{"motion", "pull"},
                                              {"chi", num(chi)},
                                              {"dt", num(step)},
                                              {"rate", num(rate)},
                                              {"steps", "12000"}},
                                             p));
    ASSERT_TRUE(all_finite(o.rows));
    EXPECT_EQ(o.n_cracks, 1) << "exactly one recorded break";
    EXPECT_EQ(o.mode, 1) << "tensile (Eq. 1)";
    const double dc = fmax / kl * (1 + chi);
    for (const auto &r : o.rows) {
      const double delta = r[1] - 2 * R;
      if (std::fabs(delta - dc) < 1e-15) continue;  // chi = 0: either side of the jump
      // 1e-6 F_max, as at the fixed step above: the pull is prescribed, so
      // the force-stretch curve does not depend on the step
      EXPECT_NEAR(-r[2], envelope(delta, chi, kl, fmax), 1e-6 * fmax) << "step " << r[0];
    }
  }
}

TEST_P(AtPresetTimeStep, ExtremeStrengthRatiosBreakInTheirModesWithoutNaN) {
  const Preset &p = GetParam();
  const double step = preset_dt(p, 1e-3, 1e-3);
  // the same sliding distances as the fixed-step cases above (rate x steps x 1e-7 s)
  const auto steps = [&](double n) { return num(std::ceil(n * dt / step)); };
  const Outcome tiny = run_case(with_rotation({{"motion", "shear"},
                                               {"tau", "1.5e5"},
                                               {"dt", num(step)},
                                               {"steps", steps(2000)},
                                               {"rate", "0.01"}},
                                              p));
  ASSERT_TRUE(all_finite(tiny.rows));
  EXPECT_EQ(tiny.n_cracks, 1);
  EXPECT_EQ(tiny.mode, 2) << "tau/sigma = 0.01: shear (Eq. 2)";
  const Outcome huge = run_case(with_rotation({{"motion", "shear"},
                                               {"tau", "1.5e10"},
                                               {"dt", num(step)},
                                               {"steps", steps(30000)},
                                               {"rate", "0.1"}},
                                              p));
  ASSERT_TRUE(all_finite(huge.rows));
  EXPECT_EQ(huge.n_cracks, 1);
  EXPECT_EQ(huge.mode, 1) << "tau/sigma = 1000: tension";
}

TEST_P(AtPresetTimeStep, OneToTenRadiusPairFollowsItsEnvelopeAndBreaksInTension) {
  const Preset &p = GetParam();
  const double r1 = 1e-3, r2 = 1e-4, chi = 6.67, step = preset_dt(p, r1, r2);
  const Outcome o = run_case(with_rotation({{"motion", "pull"},
                                            {"r2", "1e-4"},
                                            {"dt", num(step)},
                                            {"steps", "12000"},
                                            {"rate", num(pull_rate(chi, r1, r2) * dt / step)}},
                                           p));
  ASSERT_TRUE(all_finite(o.rows));
  EXPECT_EQ(o.n_cracks, 1);
  EXPECT_EQ(o.mode, 1);
  const double A = kPi * r2 * r2, kl = Eb / (r1 + r2) * A, fmax = sigma_c * A;
  for (const auto &r : o.rows)
    EXPECT_NEAR(-r[2], envelope(r[1] - r1 - r2, chi, kl, fmax), 1e-6 * fmax) << "step " << r[0];
}

TEST_P(AtPresetTimeStep, UndampedBlockEnergyDriftPer1e5StepsIsBoundedAndReported) {
  const Preset &p = GetParam();
  const Vars base = with_rotation({{"mode", "vibrate"}, {"mu", "0"}}, p);
  Vars probe_vars = base;
  probe_vars.push_back({"steps", "0"});
  const SceneRun probe = run_scene("block.in", probe_vars);
  const double crit = printed_critical_step(probe.screen);
  ASSERT_GT(crit, 0.0) << probe.screen.substr(0, 3000);
  Vars vars = base;
  vars.insert(vars.end(), {{"steps", "100000"}, {"dt", num(p.dt_fraction * crit)}});
  const SceneRun run = run_scene("block.in", vars);
  ASSERT_EQ(run.exit_code, 0) << run.screen.substr(0, 3000);
  const auto rows = read_table(run.file("energy.txt"));
  ASSERT_GT(rows.size(), 90u);
  double drift = 0.0;
  for (const auto &r : rows) {
    for (double v : r) ASSERT_TRUE(std::isfinite(v));
    drift = std::max(drift, std::fabs(r[5] / rows[0][5] - 1.0));
  }
  RecordProperty("energy_drift_per_1e5_steps", num(drift));
  std::cout << "[ preset " << p.name << " ] dt = " << p.dt_fraction << " of the critical step "
            << crit << " s: undamped block energy drift " << 100 * drift << " % per 1e5 steps\n";
  // Bounded at 1.25 x the drift measured at this fraction (deterministic on one
  // rank; the 25 % leave room for a compiler's different rounding order over
  // 1e5 steps of 500 spheres).  The drift grows steeply with the step: the
  // incremental shear and bending springs are not exactly energy conserving.
  const double measured = measured_block_drift(p.dt_fraction);
  ASSERT_GT(measured, 0.0) << "no measured drift for the time-step fraction " << p.dt_fraction
                           << ": run this test, then add the printed drift to "
                              "measured_block_drift()";
  EXPECT_LT(drift, 1.25 * measured);
}

INSTANTIATE_TEST_SUITE_P(Presets, AtPresetTimeStep, ::testing::ValuesIn(presets()),
                         [](const ::testing::TestParamInfo<Preset> &info) {
                           return info.param.name;
                         });
