// The rules of fix softbond/labtest (physics/lab_test_rule.h): the running peak, the post-peak
// stop without a stress floor, the hard stops, the bond loss share, the ETA and the progress
// line.  Inputs are exact binary fractions or small integers where a comparison is exact;
// the closed forms are evaluated with the same operations, so EXPECT_DOUBLE_EQ (4 ulp) only
// absorbs the compiler's freedom to contract a product and a sum.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "physics/lab_test_rule.h"

namespace softbond {
namespace {

struct Point {
  double strain, stress;
};

// Runs the checks of a curve (every 200 steps from step 0, start stress s0 at strain 0)
// and returns the stop and the check at which it came (0: none).
std::pair<LabStop, size_t> run_curve(const LabStopRule &rule, double s0,
                                     const std::vector<Point> &curve, LabState *out = nullptr) {
  LabState s;
  s.start_stress = s0;
  for (size_t i = 0; i < curve.size(); ++i) {
    LabCheck c;
    c.step = long(200 * (i + 1));
    c.strain = curve[i].strain;
    c.stress = curve[i].stress;
    lab_update_peak(s, c);
    const LabStop r = lab_decide(rule, s, c);
    if (r != LabStop::kNone) {
      if (out) *out = s;
      return {r, i + 1};
    }
  }
  if (out) *out = s;
  return {LabStop::kNone, 0};
}

LabStopRule rule_with_hard_stop(double maxstrain) {
  LabStopRule r;
  r.maxstrain = maxstrain;
  return r;
}

TEST(LabTestRule, PeakIsTheFirstMaximumOfTheCheckedStress) {
  LabState s;
  const std::vector<Point> c = {{1, 2}, {2, 5}, {3, 5}, {4, 3}};
  for (size_t i = 0; i < c.size(); ++i) {
    LabCheck k;
    k.step = long(i);
    k.strain = c[i].strain;
    k.stress = c[i].stress;
    lab_update_peak(s, k);
  }
  EXPECT_EQ(s.peak, 5.0);
  EXPECT_EQ(s.peak_strain, 2.0);
  EXPECT_EQ(s.peak_step, 1);
  EXPECT_EQ(s.peak_check, 2);
  EXPECT_EQ(s.checks, 4);
}

// The stop is the first check below 0.8 x peak after the peak: 40 -> 31.9 (0.7975 of it).
TEST(LabTestRule, StopsAtTheFirstCheckBelowStopfracOfThePeak) {
  const auto [r, at] = run_curve(rule_with_hard_stop(100), 0,
                                 {{1, 10}, {2, 20}, {3, 30}, {4, 40}, {5, 33}, {6, 32}, {7, 31.9}});
  EXPECT_EQ(r, LabStop::kPostPeak);
  EXPECT_EQ(at, 7u);
}

// No stress floor: a rock of 0.3 MPa strength stops post-peak like a strong one.
TEST(LabTestRule, WeakRockFarBelowOneMegapascalStopsPostPeak) {
  const auto [r, at] = run_curve(rule_with_hard_stop(100), 0,
                                 {{1, 1e5}, {2, 2e5}, {3, 3e5}, {4, 2.5e5}, {5, 2.3e5}});
  EXPECT_EQ(r, LabStop::kPostPeak);
  EXPECT_EQ(at, 5u);
}

// A maximum at check 2 (minchecks 3) followed by a drop does not count; the real peak does.
TEST(LabTestRule, TinyMaximumInTheFirstChecksDoesNotStopTheTest) {
  const auto [r, at] = run_curve(rule_with_hard_stop(100), 0,
                                 {{1, 100}, {2, 1000}, {3, 500}, {4, 700}, {5, 2000}, {6, 1500}});
  EXPECT_EQ(r, LabStop::kPostPeak);
  EXPECT_EQ(at, 6u) << "the drop after check 2 (500 < 800) is ignored";
}

// sigma1 of a triaxial test starts at sigma3 = 10 MPa: a wiggle to 11 MPa and back to 8.7 MPa
// (below 0.8 x 11) is not a peak (11 - 10 < 0.2 x 11); a peak at 50 MPa is.
TEST(LabTestRule, PeakMustRiseAboveTheStartStress) {
  const double mpa = 1e6;
  const auto [r, at] = run_curve(rule_with_hard_stop(100), 10 * mpa,
                                 {{1, 10 * mpa},
                                  {2, 10.5 * mpa},
                                  {3, 11 * mpa},
                                  {4, 8.7 * mpa},
                                  {5, 50 * mpa},
                                  {6, 39 * mpa}});
  EXPECT_EQ(r, LabStop::kPostPeak);
  EXPECT_EQ(at, 6u);
}

// Confined extension past the corner of the envelope: -sigma3 starts at -sigma1 = -80 MPa and
// peaks below zero (-3.55 MPa: sigma3 compressive at failure). The peak counts (it rose by
// 76.45 >= 0.2 x 80 MPa) and the stop level is start + 0.8 (peak - start) = -19.16 MPa: the
// check at -12 MPa is above it, the one at -20 MPa below.
TEST(LabTestRule, NegativePeakOfExtensionPastTheCornerStopsBelowEightyPercentOfItsRise) {
  const double mpa = 1e6;
  LabState s;
  const auto [r, at] = run_curve(rule_with_hard_stop(100), -80 * mpa,
                                 {{1, -70 * mpa},
                                  {2, -40 * mpa},
                                  {3, -10 * mpa},
                                  {4, -3.55 * mpa},
                                  {5, -12 * mpa},
                                  {6, -20 * mpa}},
                                 &s);
  EXPECT_EQ(r, LabStop::kPostPeak);
  EXPECT_EQ(at, 6u);
  EXPECT_DOUBLE_EQ(lab_stop_level(rule_with_hard_stop(100), s), -80 * mpa + 0.8 * (76.45 * mpa));
}

// A negative peak from a start at or above zero never counts (no rise to measure it by).
TEST(LabTestRule, NegativePeakWithoutANegativeStartDoesNotCount) {
  const auto [r, at] = run_curve(rule_with_hard_stop(100), 0, {{1, -1}, {2, -2}, {3, -3}, {4, -9}});
  EXPECT_EQ(r, LabStop::kNone);
  EXPECT_EQ(at, 0u);
}

// margin 0.5: the strain must pass the peak strain 4 by 0.5 x 4 = 2 before the stop.
TEST(LabTestRule, StopWaitsUntilTheStrainHasPassedThePeakByTheMargin) {
  LabStopRule rule = rule_with_hard_stop(100);
  rule.margin = 0.5;
  const auto [r, at] =
      run_curve(rule, 0, {{1, 1}, {2, 2}, {3, 3}, {4, 4}, {5, 3}, {5.5, 3}, {6, 3}});
  EXPECT_EQ(r, LabStop::kPostPeak);
  EXPECT_EQ(at, 7u);
}

// A state whose peak 4 (stress = strain = 1, 2, 3, 4) counts, and a check well below it.
std::pair<LabState, LabCheck> peak_then_drop() {
  LabState s;
  for (double stress : {1.0, 2.0, 3.0, 4.0}) {
    LabCheck c;
    c.stress = c.strain = stress;
    lab_update_peak(s, c);
  }
  LabCheck below;
  below.strain = 5;
  below.stress = 1;
  return {s, below};
}

TEST(LabTestRule, StopNeedsTheCracksOfTheRule) {
  LabStopRule rule = rule_with_hard_stop(100);
  rule.mincracks = 1;
  auto [s, below] = peak_then_drop();
  EXPECT_FALSE(lab_past_peak(rule, s, below));
  below.cracks = 1;
  EXPECT_TRUE(lab_past_peak(rule, s, below));
}

// A notched specimen: a load drop with cracks elsewhere (at a support) is not the stop; the
// stop waits for a crack inside the zone ahead of the notch tip.
TEST(LabTestRule, StopNeedsTheZoneCracksOfTheRule) {
  LabStopRule rule = rule_with_hard_stop(100);
  rule.mincracks = 1;
  rule.zonecracks = 1;
  auto [s, below] = peak_then_drop();
  below.cracks = 3;
  EXPECT_FALSE(lab_past_peak(rule, s, below));
  below.zone_cracks = 1;
  EXPECT_TRUE(lab_past_peak(rule, s, below));
  EXPECT_EQ(lab_decide(rule, s, below), LabStop::kPostPeak);
}

TEST(LabTestRule, HardStopsInTheirOrderWithTheirReasons) {
  LabStopRule rule = rule_with_hard_stop(0.01);
  rule.maxsteps = 1000;
  rule.minatoms = 100;
  LabState s;
  LabCheck c;
  c.atoms = 99;
  c.strain = 0.02;
  c.step = 1000;
  EXPECT_EQ(lab_decide(rule, s, c), LabStop::kLostAtoms);
  c.atoms = 100;
  EXPECT_EQ(lab_decide(rule, s, c), LabStop::kMaxStrain);
  c.strain = 0.005;
  EXPECT_EQ(lab_decide(rule, s, c), LabStop::kStepBudget);
  c.step = 999;
  EXPECT_EQ(lab_decide(rule, s, c), LabStop::kNone);
  EXPECT_STREQ(lab_stop_name(LabStop::kStepBudget), "step_budget");
  EXPECT_STREQ(lab_stop_name(LabStop::kPostPeak), "post_peak");
}

// Table 1: tension 3 x 15e6 x 7.67 / 20e9 = 0.0173, shear 3 x 320e6 x 4 / 20e9 = 0.192.
TEST(LabTestRule, HardStopStrainIsTheLargestOfBaseTensionAndShear) {
  const LabHardStop table1 = lab_hard_stop(0.03, 3, 15e6, 6.67, 320e6, 20e9, 4);
  EXPECT_DOUBLE_EQ(table1.strain, 3 * 320e6 * 4 / 20e9);
  EXPECT_STREQ(table1.source, "shear");
  const LabHardStop chi100 = lab_hard_stop(0.01, 3, 15e6, 100, 150e6, 20e9, 4);
  EXPECT_DOUBLE_EQ(chi100.strain, 3 * 15e6 * (1 + 100) / 20e9);
  EXPECT_STREQ(chi100.source, "tension");
  const LabHardStop base = lab_hard_stop(0.5, 3, 15e6, 6.67, 320e6, 20e9, 4);
  EXPECT_EQ(base.strain, 0.5);
  EXPECT_STREQ(base.source, "base");
}

TEST(LabTestRule, BondLossShareIsTheBrokenOverTheInstalled) {
  EXPECT_DOUBLE_EQ(lab_loss_share(6732, 6732 - 6141), 6141.0 / 6732.0);
  EXPECT_EQ(lab_loss_share(0, 0), 0.0);
}

// 0.025 of strain left at 1e-7 per step and 2000 steps/s: 0.025 / 2e-4 = 125 s.
TEST(LabTestRule, EtaIsTheStrainLeftOverTheStrainRate) {
  EXPECT_DOUBLE_EQ(lab_eta_s(0.025, 1e-7, 2000), 0.025 / (1e-7 * 2000));
  EXPECT_TRUE(std::isinf(lab_eta_s(0.025, 0, 2000)));
  EXPECT_EQ(lab_eta_s(-1, 1e-7, 2000), 0.0);
}

// The format the lab README shows and the lab tests read.
TEST(LabTestRule, ProgressLineKeepsItsFormat) {
  EXPECT_EQ(
      lab_progress_line("ucs", 14600, 0.004421, 0.03, 40.34e6, 40.34e6, 0.8, 16, 0, 1710, 10, 49),
      "in.ucs: step 14600  strain 0.004421 / stop 0.03  stress 40.34 MPa  peak 40.34 MPa "
      "(stops below 80 % of it)  cracks t 16 s 0  1710 steps/s  elapsed 10 s  ETA <= 49 "
      "s\n");
}

}  // namespace
}  // namespace softbond
