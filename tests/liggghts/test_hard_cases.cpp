// Hard cases stay numerically stable (issue: verification 7c), on two
// bonded spheres: extreme softening coefficients, extreme strength ratios and
// a 1:10 radius pair.  Each run must end with the bond broken in the
// expected mode and recorded (it never vanishes silently), no NaN anywhere.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "scene_runner.h"

using softbond_test::read_csv;
using softbond_test::num;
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
    // 1e-6 F_max: the bound on the force-stretch curve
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
