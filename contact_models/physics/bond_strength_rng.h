// Per-bond strengths drawn from a truncated Gaussian (Ma & Huang Sec. 3: "Both the shear and
// normal bond strengths follow Gaussian distributions"), doc/model.md §8.
//
// Counter-based: the draw depends only on (seed, atom-ID pair, stream), not on the order in
// which bonds are created, the number of MPI ranks or the platform's std:: random engines.
// The integer stream is bit-exact everywhere; the Box-Muller transform uses std::log, std::sqrt
// and std::cos, so results agree to the last bit wherever those are correctly rounded and to
// within an ulp elsewhere.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "math_util.h"

namespace softbond {

constexpr double kMaxStrengthSigmas = 6.0;  // draws above mean + 6 sd are redrawn [-]
constexpr int kMaxStrengthAttempts = 1000;  // redraw limit; then the mean is returned [-]
constexpr int kStreamTensile = 0;           // stream id of the normal (tensile) strength
constexpr int kStreamShear = 1;             // stream id of the shear strength (cohesion)

// splitmix64 finaliser (Steele, Lea & Flood 2014).
inline uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// Hash of the draw counter; the IDs are ordered so (i, j) and (j, i) give the same bond.
inline uint64_t bond_hash(uint64_t seed, int id_a, int id_b, int stream, int attempt, int half) {
  const auto lo = static_cast<uint64_t>(static_cast<uint32_t>(std::min(id_a, id_b)));
  const auto hi = static_cast<uint64_t>(static_cast<uint32_t>(std::max(id_a, id_b)));
  uint64_t h = splitmix64(seed);
  h = splitmix64(h ^ lo);
  h = splitmix64(h ^ hi);
  h = splitmix64(h ^ static_cast<uint64_t>(static_cast<uint32_t>(stream)));
  const uint64_t counter = (static_cast<uint64_t>(static_cast<uint32_t>(attempt)) << 1) |
                           static_cast<uint64_t>(half & 1);
  return splitmix64(h ^ counter);
}

// Uniform in (0, 1] from the top 53 bits.
inline double unit_open_low(uint64_t bits) {
  return 1.0 - static_cast<double>(bits >> 11) * (1.0 / 9007199254740992.0);
}

// Standard normal from two hashed uniforms (Box-Muller).
inline double standard_normal(uint64_t seed, int id_a, int id_b, int stream, int attempt) {
  const double u1 = unit_open_low(bond_hash(seed, id_a, id_b, stream, attempt, 0));
  const double u2 = unit_open_low(bond_hash(seed, id_a, id_b, stream, attempt, 1));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

// Strength [same unit as mean] ~ N(mean, sd) truncated to (0, mean + 6 sd] by redrawing
// (attempt + 1). sd <= 0 returns mean exactly. The caller must ensure mean > 0.
inline double bond_gaussian_draw(uint64_t seed, int id_low, int id_high, int stream, double mean,
                                 double sd) {
  if (!(sd > 0.0)) return mean;
  const double upper = mean + kMaxStrengthSigmas * sd;
  for (int attempt = 0; attempt < kMaxStrengthAttempts; ++attempt) {
    const double x = mean + sd * standard_normal(seed, id_low, id_high, stream, attempt);
    if (x > 0.0 && x <= upper) return x;
  }
  return mean;
}

}  // namespace softbond
