// Normal softening law (Ma & Huang Fig. 1 / Eq. 3, doc/model.md §4, §5, §9) in isolation.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/normal_softening.h"

namespace {

using softbond::NormalState;
using softbond::Unloading;

constexpr double kFmax_N = 60.0;     // F_max [N]
constexpr double kKn_N_per_m = 3e7;  // k_l [N/m]
constexpr double kChi = 4.0;         // softening coefficient [-]
constexpr double kDelta1_m = kFmax_N / kKn_N_per_m;
constexpr double kDeltaC_m = kDelta1_m * (1.0 + kChi);
// Closed-form quantities of a few operations: 1e-13 relative covers round-off.
constexpr double kRelTol = 1e-13;

double env(double delta_m, double chi = kChi) {
  return softbond::normal_envelope_N(delta_m, kFmax_N, kKn_N_per_m, chi);
}

double force(double delta_m, NormalState &s, Unloading rule) {
  return softbond::normal_bond_force_N(delta_m, kFmax_N, kKn_N_per_m, kChi, rule, s);
}

TEST(NormalSoftening, CriticalStretchIsEq3) {
  const double dc = softbond::critical_stretch_m(kFmax_N, kKn_N_per_m, kChi);
  EXPECT_NEAR(dc, kFmax_N * (1.0 + kChi) / kKn_N_per_m, kRelTol * dc);
  EXPECT_NEAR(softbond::softening_peak_stretch_m(kFmax_N, kKn_N_per_m), kDelta1_m,
              kRelTol * kDelta1_m);
}

TEST(NormalSoftening, EnvelopeIsElasticToPeakThenLinearToZeroAtCriticalStretch) {
  EXPECT_NEAR(env(0.5 * kDelta1_m), 0.5 * kFmax_N, kRelTol * kFmax_N);
  EXPECT_NEAR(env(kDelta1_m), kFmax_N, kRelTol * kFmax_N);
  const double mid_m = 0.5 * (kDelta1_m + kDeltaC_m);
  EXPECT_NEAR(env(mid_m), 0.5 * kFmax_N, kRelTol * kFmax_N);
  EXPECT_EQ(env(softbond::critical_stretch_m(kFmax_N, kKn_N_per_m, kChi)), 0.0);
  // kDeltaC_m is formed in another order and may sit an ulp below: 1e-12 F_max is ~1000 ulp.
  EXPECT_NEAR(env(kDeltaC_m), 0.0, 1e-12 * kFmax_N);
  EXPECT_EQ(env(2.0 * kDeltaC_m), 0.0);
  EXPECT_NEAR(env(-kDelta1_m), -kFmax_N, kRelTol * kFmax_N);
}

TEST(NormalSoftening, ChiZeroEnvelopeDropsToZeroAfterPeakWithoutNaN) {
  EXPECT_NEAR(env(kDelta1_m, 0.0), kFmax_N, kRelTol * kFmax_N);
  EXPECT_EQ(env(std::nextafter(kDelta1_m, 1.0), 0.0), 0.0);
  EXPECT_EQ(softbond::softening_work_J(2.0 * kDelta1_m, kFmax_N, kKn_N_per_m, 0.0),
            0.5 * kFmax_N * kDelta1_m);
}

TEST(NormalSoftening, SofteningWorkAtSeparationIsHalfFmaxTimesCriticalStretch) {
  const double w = softbond::softening_work_J(kDeltaC_m, kFmax_N, kKn_N_per_m, kChi);
  EXPECT_NEAR(w, 0.5 * kFmax_N * kDeltaC_m, kRelTol * w);
}

TEST(NormalSoftening, SofteningWorkMatchesFineMidpointSumInsideSofteningBranch) {
  const double dmax = kDelta1_m + 0.3 * (kDeltaC_m - kDelta1_m);
  const int n = 200000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += env((i + 0.5) * dmax / n) * dmax / n;
  // Midpoint rule is exact on linear pieces; only the kink cell errs, by < h^2 (kn + ku) / 8,
  // about 1e-11 of the total here. 1e-9 leaves margin for summation round-off.
  EXPECT_NEAR(softbond::softening_work_J(dmax, kFmax_N, kKn_N_per_m, kChi), sum, 1e-9 * sum);
}

TEST(NormalSoftening, SecantUnloadingReturnsToOriginAndReloadsToEnvelope) {
  NormalState s{};
  const double dmax = kDelta1_m + 0.5 * (kDeltaC_m - kDelta1_m);
  EXPECT_NEAR(force(dmax, s, Unloading::Secant), 0.5 * kFmax_N, kRelTol * kFmax_N);
  EXPECT_TRUE(s.softened);
  EXPECT_NEAR(force(0.5 * dmax, s, Unloading::Secant), 0.25 * kFmax_N, kRelTol * kFmax_N);
  EXPECT_EQ(force(0.0, s, Unloading::Secant), 0.0);
  EXPECT_NEAR(force(-kDelta1_m, s, Unloading::Secant), -kFmax_N, kRelTol * kFmax_N);
  EXPECT_EQ(s.delta_max_m, dmax);
  EXPECT_EQ(s.plastic_m, 0.0);
}

TEST(NormalSoftening, ElasticUnloadingLeavesSlackPlasticOpening) {
  NormalState s{};
  const double dmax = kDelta1_m + 0.5 * (kDeltaC_m - kDelta1_m);
  force(dmax, s, Unloading::Elastic);
  const double dp = dmax - 0.5 * kFmax_N / kKn_N_per_m;
  EXPECT_NEAR(s.plastic_m, dp, kRelTol * dp);
  const double d = 0.5 * (dp + dmax);
  EXPECT_NEAR(force(d, s, Unloading::Elastic), kKn_N_per_m * (d - dp), kRelTol * kFmax_N);
  EXPECT_EQ(force(0.5 * dp, s, Unloading::Elastic), 0.0);
  EXPECT_NEAR(force(-kDelta1_m, s, Unloading::Elastic), -kFmax_N, kRelTol * kFmax_N);
}

TEST(NormalSoftening, DissipationGrowsWithDeltaMaxAndEqualsSeparationWorkForBothRules) {
  for (Unloading rule : {Unloading::Secant, Unloading::Elastic}) {
    double last = 0.0;
    for (int i = 0; i <= 1000; ++i) {
      const double dmax = 1.2 * kDeltaC_m * i / 1000.0;
      const double w = softbond::softening_dissipated_J(dmax, kFmax_N, kKn_N_per_m, kChi, rule);
      EXPECT_GE(w, last - 1e-15 * kFmax_N * kDeltaC_m);  // round-off floor of the difference
      last = w;
      if (dmax <= kDelta1_m) {
        EXPECT_NEAR(w, 0.0, 1e-14 * kFmax_N * kDeltaC_m);
      }
    }
    EXPECT_NEAR(last, 0.5 * kFmax_N * kDeltaC_m, kRelTol * last);
  }
}

TEST(NormalSoftening, CompressionNeverSoftens) {
  NormalState s{};
  EXPECT_NEAR(force(-1.0e3 * kDeltaC_m, s, Unloading::Secant), -1.0e3 * kDeltaC_m * kKn_N_per_m,
              kRelTol * 1.0e3 * kDeltaC_m * kKn_N_per_m);
  EXPECT_FALSE(s.softened);
  EXPECT_EQ(s.delta_max_m, 0.0);
}

}  // namespace
