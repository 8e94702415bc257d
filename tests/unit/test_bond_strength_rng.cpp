// Deterministic per-bond strength draws, doc/model.md §8.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/bond_strength_rng.h"

namespace {

using softbond::bond_gaussian_draw;

TEST(BondStrengthRng, Splitmix64MatchesPublishedFirstOutput) {
  // splitmix64 seeded with 0 yields 0xE220A8397B1DCDAF first (Vigna's reference code).
  EXPECT_EQ(softbond::splitmix64(0), 0xE220A8397B1DCDAFULL);
}

TEST(BondStrengthRng, CounterHashIsPinnedAcrossBuilds) {
  // Integer-only, so bit-exact on every platform; value recorded when the hash was written.
  // A change here changes every bond strength of every seeded run.
  EXPECT_EQ(softbond::bond_hash(42, 7, 19, 0, 0, 0), 0xF426BD96F90D201EULL);
}

TEST(BondStrengthRng, SameInputsGiveBitwiseSameDraw) {
  const double a = bond_gaussian_draw(42, 7, 19, 0, 20e6, 4e6);
  const double b = bond_gaussian_draw(42, 7, 19, 0, 20e6, 4e6);
  EXPECT_EQ(a, b);
}

TEST(BondStrengthRng, AtomIdOrderDoesNotMatter) {
  EXPECT_EQ(bond_gaussian_draw(42, 7, 19, 1, 20e6, 4e6),
            bond_gaussian_draw(42, 19, 7, 1, 20e6, 4e6));
}

TEST(BondStrengthRng, SeedPairAndStreamEachChangeTheDraw) {
  const double base = bond_gaussian_draw(42, 7, 19, 0, 1.0, 0.1);
  EXPECT_NE(base, bond_gaussian_draw(43, 7, 19, 0, 1.0, 0.1));
  EXPECT_NE(base, bond_gaussian_draw(42, 7, 20, 0, 1.0, 0.1));
  EXPECT_NE(base, bond_gaussian_draw(42, 7, 19, 1, 1.0, 0.1));
}

TEST(BondStrengthRng, ZeroStandardDeviationReturnsMeanExactly) {
  EXPECT_EQ(bond_gaussian_draw(1, 2, 3, 0, 20.0e6, 0.0), 20.0e6);
}

TEST(BondStrengthRng, MeanAndSdOfManyDrawsMatchTargets) {
  const int n = 100000;
  const double mean = 20.0e6, sd = 4.0e6;  // truncation at 0 is 5 sd away: negligible bias
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = bond_gaussian_draw(2024, i, i + 1, 0, mean, sd);
    sum += x;
    sum2 += x * x;
  }
  const double m = sum / n;
  const double s = std::sqrt(sum2 / n - m * m);
  // Standard errors: sd/sqrt(n) = 1.3e4 Pa for the mean, sd/sqrt(2n) = 8.9e3 Pa for the sd.
  // 5 standard errors: a false failure has probability < 1e-6.
  EXPECT_NEAR(m, mean, 5.0 * sd / std::sqrt(n));
  EXPECT_NEAR(s, sd, 5.0 * sd / std::sqrt(2.0 * n));
}

TEST(BondStrengthRng, DrawsAreAlwaysPositiveAndBelowSixSigma) {
  const double mean = 1.0, sd = 1.0;  // about 16 % of raw draws are <= 0 and must be redrawn
  for (int i = 0; i < 100000; ++i) {
    const double x = bond_gaussian_draw(5, i, 2 * i + 1, 1, mean, sd);
    ASSERT_GT(x, 0.0);
    ASSERT_LE(x, mean + softbond::kMaxStrengthSigmas * sd);
  }
}

}  // namespace
