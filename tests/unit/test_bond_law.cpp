// Combined per-step bond law (Ma & Huang Sec. 2, doc/model.md §4, §7, §9).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "bond_test_helpers.h"
#include "physics/bond_law.h"

namespace {

using softbond::BondBreak;
using softbond::BondForces;
using softbond::BondHistory;
using softbond::BondKinematics;
using softbond::Unloading;
using namespace softbond_test;

constexpr double kChi = 6.67;  // Berea baseline of Ma & Huang Table 1 [-]
// The law and the analytic envelope evaluate the same piecewise-linear formula in different
// algebraic forms; they agree to a few ulp of F_max, 1e-12 relative is ample.
constexpr double kForceRelTol = 1e-12;

TEST(BondLaw, MonotonicStretchFollowsEnvelopeAndBreaksTensileAtCriticalStretch) {
  const auto c = make_constants(kChi);
  BondHistory h = make_bond();
  const int n = 20000;
  const double dc = delta_c_m(c), ddelta = 1.1 * dc / n;
  double peak = 0.0, prev_delta = 0.0;
  for (int i = 1; i <= n; ++i) {
    const double delta = i * ddelta;
    const BondForces f = step(c, h, at_stretch(delta));
    if (f.broke != BondBreak::None) {
      EXPECT_EQ(f.broke, BondBreak::Tensile);
      EXPECT_GE(f.info.delta_n_m, dc * (1.0 - 1e-12));  // 1e-12: d0 + delta - d0 round-off
      EXPECT_LT(prev_delta, dc);
      EXPECT_EQ(h.state, softbond::kStateBrokenTensile);
      // Max force reached F_max to within one step of the elastic branch.
      EXPECT_NEAR(peak, f_max_N(c), c.kn_N_per_m * ddelta);
      return;
    }
    const double dn = at_stretch(delta).distance_m - kD0_m;  // stretch the law actually sees
    EXPECT_NEAR(f.normal_force_N, analytic_envelope_N(c, dn), kForceRelTol * f_max_N(c));
    EXPECT_EQ(h.softened != 0.0, dn > delta1_m(c));
    peak = std::max(peak, f.normal_force_N);
    prev_delta = dn;
  }
  FAIL() << "bond did not break";
}

TEST(BondLaw, WorkOfSeparationEqualsHalfFmaxTimesCriticalStretch) {
  const auto c = make_constants(kChi);
  BondHistory h = make_bond();
  const int n = 100000;
  const double dc = delta_c_m(c), ddelta = dc / n;
  double work = 0.0, f_prev = 0.0, d_prev = 0.0;
  BondForces f{};
  for (int i = 1; f.broke == BondBreak::None && i <= 2 * n; ++i) {
    const double d = at_stretch(i * ddelta).distance_m - kD0_m;
    f = step(c, h, at_stretch(i * ddelta));
    const double fi = f.broke == BondBreak::None ? f.normal_force_N : f.info.normal_force_N;
    work += 0.5 * (fi + f_prev) * (d - d_prev);
    f_prev = fi;
    d_prev = d;
  }
  ASSERT_EQ(f.broke, BondBreak::Tensile);
  const double wb = 0.5 * f_max_N(c) * dc;
  // Trapezoid error: only the cell containing the kink at delta1 errs, by ~h^2(kn+ku)/8, i.e.
  // ~3e-10 of W_b for n = 1e5; the stretch d0 + delta - d0 adds ~1e-13 per cell. 1e-6 is the
  // requirement and leaves a wide margin.
  EXPECT_NEAR(work, wb, 1e-6 * wb);
  // Bookkeeping of the law itself is exact: dissipated + released = W_b.
  EXPECT_NEAR(f.info.dissipated_J + f.info.released_J, wb, 1e-12 * wb);
}

void expect_unload_reload(Unloading rule) {
  const auto c = make_constants(kChi);
  BondHistory h = make_bond();
  const double d1 = delta1_m(c), dc = delta_c_m(c);
  const double dmax = d1 + 0.4 * (dc - d1);
  const double fmax_env = analytic_envelope_N(c, dmax);
  const double dp = rule == Unloading::Elastic ? dmax - fmax_env / c.kn_N_per_m : 0.0;
  const int n = 400;
  for (int i = 1; i <= n; ++i) step(c, h, at_stretch(dmax * i / n), rule);
  const double dissipated = h.dissipated_J;
  const double tol = kForceRelTol * f_max_N(c);
  auto expected_unload = [&](double d) {
    if (d < 0.0) return c.kn_N_per_m * d;
    if (rule == Unloading::Secant) return fmax_env * d / dmax;
    return std::max(0.0, c.kn_N_per_m * (d - dp));
  };
  // Unload into compression, then reload up to delta_max: one straight (or slack) path.
  for (int i = n; i >= -n / 4; --i) {
    const double d = at_stretch(dmax * i / n).distance_m - kD0_m;
    const BondForces f = step(c, h, at_stretch(dmax * i / n), rule);
    ASSERT_EQ(f.broke, BondBreak::None);
    EXPECT_NEAR(f.normal_force_N, expected_unload(d), tol) << "unloading at " << d;
  }
  EXPECT_EQ(h.dissipated_J, dissipated);  // no new dissipation off the envelope
  for (int i = -n / 4; i < n; ++i) {
    const double d = at_stretch(dmax * i / n).distance_m - kD0_m;
    const BondForces f = step(c, h, at_stretch(dmax * i / n), rule);
    EXPECT_NEAR(f.normal_force_N, expected_unload(d), tol) << "reloading at " << d;
  }
  // Past delta_max the envelope is rejoined; the bond then breaks in tension at delta_c.
  for (int i = n + 1;; ++i) {
    const double d = at_stretch(dmax * i / n).distance_m - kD0_m;
    const BondForces f = step(c, h, at_stretch(dmax * i / n), rule);
    if (f.broke != BondBreak::None) {
      EXPECT_EQ(f.broke, BondBreak::Tensile);
      EXPECT_GE(d, dc * (1.0 - 1e-12));  // 1e-12: round-off of d0 + delta - d0
      break;
    }
    EXPECT_NEAR(f.normal_force_N, analytic_envelope_N(c, d), tol);
  }
}

TEST(BondLaw, SecantUnloadReloadReturnsToOriginAndRejoinsEnvelopeAtDeltaMax) {
  expect_unload_reload(Unloading::Secant);
}

TEST(BondLaw, ElasticUnloadReloadKeepsPlasticOpeningAndRejoinsEnvelopeAtDeltaMax) {
  expect_unload_reload(Unloading::Elastic);
}

TEST(BondLaw, HugeCompressionNeverSoftensOrBreaks) {
  const auto c = make_constants(kChi, 0.5);
  BondHistory h = make_bond();
  const double delta = -1.0e3 * delta_c_m(c);  // far beyond any physical overlap
  const BondForces f =
      softbond::bond_step<true, true, true, true>(c, h, at_stretch(delta), Unloading::Secant);
  EXPECT_EQ(f.broke, BondBreak::None);
  EXPECT_EQ(h.softened, 0.0);
  EXPECT_EQ(h.dissipated_J, 0.0);
  const double dn = at_stretch(delta).distance_m - kD0_m;
  EXPECT_NEAR(f.normal_force_N, c.kn_N_per_m * dn, kForceRelTol * std::abs(c.kn_N_per_m * dn));
  EXPECT_NEAR(f.force_on_2_N[0], -c.kn_N_per_m * dn, kForceRelTol * std::abs(c.kn_N_per_m * dn));
}

// Shears particle 2 along +y in n_steps equal increments of size ds_m until the bond breaks.
BondForces shear_until_break(const softbond::BondConstants &c, BondHistory &h, double delta_m,
                             double ds_m, bool coulomb, int max_steps = 100000) {
  BondKinematics k = at_stretch(delta_m);
  k.dshear_m[1] = ds_m;
  for (int i = 0; i < max_steps; ++i) {
    const BondForces f =
        coulomb ? softbond::bond_step<true, true, true, true>(c, h, k, Unloading::Secant)
                : step(c, h, k);
    if (f.broke != BondBreak::None) return f;
  }
  return BondForces{};
}

// Shear displacement that raises |Fs|/A by stress_Pa.
double shear_disp_for_stress_m(const softbond::BondConstants &c, double stress_Pa) {
  return stress_Pa * c.area_m2 / c.ks_N_per_m;
}

TEST(BondLaw, ShearBreaksWhenShearStressReachesTauC) {
  const auto c = make_constants(kChi);
  BondHistory h = make_bond(kSigmaC_Pa, 0.5 * kSigmaC_Pa);
  const double ds = shear_disp_for_stress_m(c, 0.5 * kSigmaC_Pa) / 1000.0;
  const BondForces f = shear_until_break(c, h, 0.0, ds, false);
  ASSERT_EQ(f.broke, BondBreak::Shear);
  EXPECT_EQ(h.state, softbond::kStateBrokenShear);
  const double tau = f.info.shear_force_N / c.area_m2;
  EXPECT_GE(tau, 0.5 * kSigmaC_Pa);
  // Breaks within one increment of tau_c (one increment = tau_c / 1000, plus round-off).
  EXPECT_LT(tau - 0.5 * kSigmaC_Pa, 1.001e-3 * 0.5 * kSigmaC_Pa);
  EXPECT_EQ(h.shear_force_N[1], 0.0);
}

TEST(BondLaw, TwistAddsMtRbarOverJToShearStress) {
  const auto c = make_constants(kChi);
  const double tau_c = 0.5 * kSigmaC_Pa;
  BondHistory h = make_bond(kSigmaC_Pa, tau_c);
  // One twist step giving beta |Mt| Rbar / J = 0.4 tau_c: |Mt| = ksbar J theta_t.
  BondKinematics k = at_stretch(0.0);
  k.dtheta_rad[0] = 0.4 * tau_c * c.polar_m4 / (c.radius_m * c.twist_Nm_per_rad);
  ASSERT_EQ(step(c, h, k).broke, BondBreak::None);
  const double ds = shear_disp_for_stress_m(c, tau_c) / 1000.0;
  const BondForces f = shear_until_break(c, h, 0.0, ds, false);
  ASSERT_EQ(f.broke, BondBreak::Shear);
  EXPECT_NEAR(std::abs(f.info.twist_moment_Nm) * c.radius_m / c.polar_m4, 0.4 * tau_c,
              1e-12 * tau_c);  // one exact product chain, round-off only
  const double tau_s = f.info.shear_force_N / c.area_m2;
  EXPECT_GE(tau_s, 0.6 * tau_c * (1.0 - 1e-12));     // round-off of 0.4 + 0.6 split
  EXPECT_LT(tau_s - 0.6 * tau_c, 1.001e-3 * tau_c);  // within one increment (tau_c / 1000)
}

TEST(BondLaw, CoulombTermLowersShearStrengthInTensionAndRaisesItInCompression) {
  const double phi = std::atan(0.5);
  const auto c = make_constants(kChi, phi);
  const double tau_c = kSigmaC_Pa;
  for (double sign : {1.0, -1.0}) {
    BondHistory h = make_bond(kSigmaC_Pa, tau_c);
    const double delta = sign * 0.5 * delta1_m(c);  // sigma = +-0.5 sigma_c, elastic branch
    const double ds = shear_disp_for_stress_m(c, tau_c) / 2000.0;
    const BondForces f = shear_until_break(c, h, delta, ds, true);
    ASSERT_EQ(f.broke, BondBreak::Shear);
    const double sigma = f.info.normal_force_N / c.area_m2;
    EXPECT_NEAR(sigma, sign * 0.5 * kSigmaC_Pa, 1e-9 * kSigmaC_Pa);  // d0 + delta round-off
    const double strength = tau_c - sigma * 0.5;                     // tau_c - sigma tan(phi)
    const double tau = f.info.shear_force_N / c.area_m2;
    EXPECT_GE(tau, strength);
    EXPECT_LT(tau - strength, 1.001 * tau_c / 2000.0);  // within one increment
  }
}

TEST(BondLaw, BendingBreaksWhenEdgeStretchReachesCriticalStretch) {
  const auto c = make_constants(kChi);
  BondHistory h = make_bond(kSigmaC_Pa, 1.0e3 * kSigmaC_Pa);
  const double dc = delta_c_m(c);
  const double delta = 0.3 * delta1_m(c);
  BondKinematics k = at_stretch(delta);
  const double dn = k.distance_m - kD0_m;
  ASSERT_EQ(step(c, h, k).broke, BondBreak::None);
  const double theta_break = (dc - dn) / c.radius_m;  // Eq. 1 with beta = 1
  k.dtheta_rad[2] = theta_break / 1000.0;
  double prev_edge = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const BondForces f = step(c, h, k);
    if (f.broke != BondBreak::None) {
      EXPECT_EQ(f.broke, BondBreak::Tensile);
      EXPECT_GE(dn + c.radius_m * f.info.theta_rad, dc);
      EXPECT_LT(prev_edge, dc);
      // Breaks within one increment of the analytic angle (1e-3 of it, plus round-off).
      EXPECT_NEAR(f.info.theta_rad, theta_break, 1.001e-3 * theta_break);
      EXPECT_NEAR(f.info.normal_force_N, c.kn_N_per_m * dn, kForceRelTol * f_max_N(c));
      EXPECT_FALSE(f.info.softened);  // bending does not soften the normal spring
      return;
    }
    prev_edge = dn + c.radius_m * softbond::bend_angle_rad(h.bend_moment_Nm, c.bend_Nm_per_rad);
  }
  FAIL() << "bond did not break";
}

TEST(BondLaw, BendingLeavesSofteningOnsetUnchangedButBreaksEarlier) {
  const auto c = make_constants(kChi);
  const double d1 = delta1_m(c), dc = delta_c_m(c);
  const double theta0 = 0.5 * (dc - d1) / c.radius_m;  // edge stretch adds half the soft range
  BondHistory bent = make_bond(kSigmaC_Pa, 1.0e3 * kSigmaC_Pa);
  BondKinematics k0 = at_stretch(0.0);
  k0.dtheta_rad[1] = theta0;
  ASSERT_EQ(step(c, bent, k0).broke, BondBreak::None);
  const int n = 10000;
  const double ddelta = dc / n;
  for (int i = 1; i <= n; ++i) {
    const BondKinematics k = at_stretch(i * ddelta);
    const double dn = k.distance_m - kD0_m;
    const BondForces f = step(c, bent, k);
    if (f.broke != BondBreak::None) {
      EXPECT_EQ(f.broke, BondBreak::Tensile);
      const double dstar = dc - c.radius_m * theta0;  // delta_* of Ma & Huang Sec. 2
      EXPECT_GE(dn, dstar * (1.0 - 1e-12));           // round-off of the theta product
      EXPECT_LT(dn - ddelta, dstar);
      EXPECT_GT(f.info.normal_force_N, 0.0);  // residual force released at once
      EXPECT_NEAR(f.info.normal_force_N, analytic_envelope_N(c, dn), kForceRelTol * f_max_N(c));
      return;
    }
    EXPECT_NEAR(f.normal_force_N, analytic_envelope_N(c, dn), kForceRelTol * f_max_N(c));
    EXPECT_EQ(bent.softened != 0.0, dn > d1);  // onset set by delta_n alone
  }
  FAIL() << "bond did not break";
}

TEST(BondLaw, ChiZeroBreaksAtFmax) {
  const auto c = make_constants(0.0);
  BondHistory h = make_bond();
  const int n = 10000;
  const double ddelta = 1.5 * delta1_m(c) / n;
  double peak = 0.0;
  for (int i = 1; i <= n; ++i) {
    const BondForces f = step(c, h, at_stretch(i * ddelta));
    const double fi = f.broke == BondBreak::None ? f.normal_force_N : f.info.normal_force_N;
    ASSERT_TRUE(std::isfinite(fi));
    peak = std::max(peak, fi);
    if (f.broke != BondBreak::None) {
      EXPECT_EQ(f.broke, BondBreak::Tensile);
      EXPECT_LE(peak, f_max_N(c) * (1.0 + 1e-12));          // never above F_max (round-off)
      EXPECT_GT(peak, f_max_N(c) - c.kn_N_per_m * ddelta);  // within one step of it
      EXPECT_GE(f.info.delta_n_m, delta1_m(c) * (1.0 - 1e-12));
      return;
    }
  }
  FAIL() << "bond did not break";
}

TEST(BondLaw, SofteningDisabledIgnoresChiAndMatchesBrittleBond) {
  const auto soft = make_constants(100.0);
  const auto brittle = make_constants(0.0);
  BondHistory a = make_bond(), b = make_bond();
  const int n = 5000;
  const double ddelta = 2.0 * delta1_m(brittle) / n;
  for (int i = 1; i <= n; ++i) {
    const BondForces fa = softbond::bond_step<true, true, false, false>(
        soft, a, at_stretch(i * ddelta), Unloading::Secant);
    const BondForces fb = step(brittle, b, at_stretch(i * ddelta));
    ASSERT_EQ(fa.broke, fb.broke);
    EXPECT_EQ(fa.normal_force_N, fb.normal_force_N);  // identical arithmetic: bitwise equal
    if (fa.broke != BondBreak::None) {
      EXPECT_EQ(fa.broke, BondBreak::Tensile);
      EXPECT_EQ(fa.info.normal_force_N, fb.info.normal_force_N);
      return;
    }
  }
  FAIL() << "bond did not break";
}

TEST(BondLaw, LoadedPairRotatedRigidlyKeepsShearAndBendingMagnitudesInPlane) {
  const auto c = make_constants(kChi);
  BondHistory h = make_bond(kSigmaC_Pa, 1.0e3 * kSigmaC_Pa);
  BondKinematics k = at_stretch(0.5 * delta1_m(c));
  k.dshear_m[1] = shear_disp_for_stress_m(c, 0.3 * kSigmaC_Pa);
  k.dshear_m[2] = -0.5 * k.dshear_m[1];
  k.dtheta_rad[1] = 0.2 * delta1_m(c) / c.radius_m;
  k.dtheta_rad[2] = 0.1 * delta1_m(c) / c.radius_m;
  k.dtheta_rad[0] = 0.05 * delta1_m(c) / c.radius_m;
  const BondForces f0 = step(c, h, k);
  ASSERT_EQ(f0.broke, BondBreak::None);
  const double fs0 = softbond::norm3(h.shear_force_N), mb0 = softbond::norm3(h.bend_moment_Nm);
  const double mt0 = h.twist_moment_Nm;
  const double len = std::sqrt(14.0);
  const double axis[3] = {1.0 / len, 2.0 / len, 3.0 / len};
  const double n0[3] = {1.0, 0.0, 0.0};
  const int steps = 3600;
  const double dphi = 2.0 * softbond::kPi / steps;
  BondForces f{};
  for (int i = 1; i <= steps; ++i) {
    BondKinematics r{};
    softbond::copy3(n0, r.normal);
    softbond::rotate_about_axis(r.normal, axis, std::cos(i * dphi), std::sin(i * dphi));
    r.distance_m = k.distance_m;
    r.spin_rad = softbond::dot3(axis, r.normal) * dphi;  // w1 = w2 = w: spin (w . n) dt
    f = step(c, h, r);
    ASSERT_EQ(f.broke, BondBreak::None);
  }
  // Exact rotations plus projections: only accumulated round-off (~1e-14) changes the
  // magnitudes over 3600 steps; 1e-12 relative is the objectivity requirement.
  EXPECT_NEAR(softbond::norm3(h.shear_force_N), fs0, 1e-12 * fs0);
  EXPECT_NEAR(softbond::norm3(h.bend_moment_Nm), mb0, 1e-12 * mb0);
  EXPECT_NEAR(softbond::dot3(h.shear_force_N, h.normal_old), 0.0, 1e-12 * fs0);
  EXPECT_NEAR(softbond::dot3(h.bend_moment_Nm, h.normal_old), 0.0, 1e-12 * mb0);
  EXPECT_EQ(h.twist_moment_Nm, mt0);
  EXPECT_EQ(f.normal_force_N, f0.normal_force_N);
}

TEST(BondLaw, ForcesAndMomentsOnParticle2HaveDocumentedSigns) {
  const auto c = make_constants(kChi);
  BondHistory h = make_bond(kSigmaC_Pa, 1.0e3 * kSigmaC_Pa);
  BondKinematics k = at_stretch(0.5 * delta1_m(c));
  k.dshear_m[1] = 1.0e-9;
  k.dtheta_rad[0] = 1.0e-6;
  k.dtheta_rad[2] = 1.0e-6;
  const BondForces f = step(c, h, k);
  EXPECT_GT(f.normal_force_N, 0.0);   // tension positive
  EXPECT_LT(f.force_on_2_N[0], 0.0);  // tension pulls 2 back towards 1 (-n)
  EXPECT_LT(f.force_on_2_N[1], 0.0);  // shear resists the displacement of 2
  EXPECT_NEAR(f.force_on_2_N[1], -c.ks_N_per_m * 1.0e-9, 1e-15 * c.ks_N_per_m);
  EXPECT_LT(f.moment_Nm[0], 0.0);  // twist resists w2 - w1 along n
  EXPECT_LT(f.moment_Nm[2], 0.0);  // bending resists w2 - w1 in plane
  EXPECT_NEAR(f.moment_Nm[0], -c.twist_Nm_per_rad * 1.0e-6, 1e-15 * c.twist_Nm_per_rad);
  EXPECT_NEAR(f.moment_Nm[2], -c.bend_Nm_per_rad * 1.0e-6, 1e-15 * c.bend_Nm_per_rad);
}

TEST(BondLaw, WithoutMomentsTemplateCarriesNoMomentsAndNoBendingStretch) {
  const auto c = make_constants(kChi);
  BondHistory h = make_bond();
  BondKinematics k = at_stretch(0.5 * delta1_m(c));
  k.dtheta_rad[2] = 10.0 * delta_c_m(c) / c.radius_m;  // would break at once with moments
  const BondForces f = softbond::bond_step<false, true, true, false>(c, h, k, Unloading::Secant);
  EXPECT_EQ(f.broke, BondBreak::None);
  EXPECT_EQ(softbond::norm3(f.moment_Nm), 0.0);
}

TEST(BondLaw, UnbondedAndBrokenContactsReturnZeroForces) {
  const auto c = make_constants(kChi);
  BondHistory none{};
  const BondForces f0 = step(c, none, at_stretch(1.0e-6));
  EXPECT_EQ(f0.broke, BondBreak::None);
  EXPECT_EQ(f0.normal_force_N, 0.0);
  BondHistory h = make_bond();
  ASSERT_EQ(step(c, h, at_stretch(2.0 * delta_c_m(c))).broke, BondBreak::Tensile);
  const BondForces f1 = step(c, h, at_stretch(0.5 * delta1_m(c)));
  EXPECT_EQ(f1.broke, BondBreak::None);
  EXPECT_EQ(f1.normal_force_N, 0.0);
  EXPECT_EQ(softbond::norm3(f1.force_on_2_N), 0.0);
  EXPECT_EQ(h.state, softbond::kStateBrokenTensile);  // a broken bond never re-forms
}

TEST(BondLaw, SimultaneousTensileAndShearFailureIsRecordedTensileAndFlaggedAsTie) {
  const auto c = make_constants(kChi);
  BondHistory h = make_bond();
  BondKinematics k = at_stretch(2.0 * delta_c_m(c));
  k.dshear_m[1] = shear_disp_for_stress_m(c, 10.0 * kTauC_Pa);
  const BondForces f = step(c, h, k);
  EXPECT_EQ(f.broke, BondBreak::Tensile);
  EXPECT_TRUE(f.info.both_criteria);
}

TEST(BondLaw, PureTensileBreakIsNotFlaggedAsTie) {
  const auto c = make_constants(kChi);
  BondHistory h = make_bond();
  const BondForces f = step(c, h, at_stretch(2.0 * delta_c_m(c)));
  EXPECT_EQ(f.broke, BondBreak::Tensile);
  EXPECT_FALSE(f.info.both_criteria);
}

TEST(BondLaw, BreakReportsElasticEnergyOfAllFourSprings) {
  const auto c = make_constants(kChi);
  BondHistory h = make_bond(kSigmaC_Pa, 0.5 * kSigmaC_Pa);
  BondKinematics k = at_stretch(0.4 * delta1_m(c));
  k.dtheta_rad[0] = 1.0e-4;
  k.dtheta_rad[1] = 1.0e-4;
  ASSERT_EQ(step(c, h, k).broke, BondBreak::None);
  const double fn = c.kn_N_per_m * (k.distance_m - kD0_m);
  const double mt = c.twist_Nm_per_rad * 1.0e-4, mb = c.bend_Nm_per_rad * 1.0e-4;
  BondKinematics s = at_stretch(0.4 * delta1_m(c));
  s.dshear_m[2] = shear_disp_for_stress_m(c, 10.0 * kSigmaC_Pa);
  const BondForces f = step(c, h, s);
  ASSERT_EQ(f.broke, BondBreak::Shear);
  const double fs = c.ks_N_per_m * s.dshear_m[2];
  const double expected = 0.5 * fn * fn / c.kn_N_per_m + 0.5 * fs * fs / c.ks_N_per_m +
                          0.5 * mb * mb / c.bend_Nm_per_rad + 0.5 * mt * mt / c.twist_Nm_per_rad;
  EXPECT_NEAR(f.info.released_J, expected, 1e-12 * expected);  // sum of squares, round-off
  EXPECT_EQ(softbond::norm3(h.shear_force_N), 0.0);
  EXPECT_EQ(softbond::norm3(h.bend_moment_Nm), 0.0);
  EXPECT_EQ(h.twist_moment_Nm, 0.0);
}

TEST(BondLaw, ElasticEnergyUsesUnloadingLineOfEachRule) {
  const auto c = make_constants(kChi);
  for (Unloading rule : {Unloading::Secant, Unloading::Elastic}) {
    BondHistory h = make_bond();
    const double dmax = delta1_m(c) + 0.5 * (delta_c_m(c) - delta1_m(c));
    step(c, h, at_stretch(dmax), rule);
    const double dn = at_stretch(dmax).distance_m - kD0_m;
    const double f = analytic_envelope_N(c, dn);
    const double expected = rule == Unloading::Secant ? 0.5 * f * dn : 0.5 * f * f / c.kn_N_per_m;
    const double e = softbond::bond_elastic_energy_J(c, h, dn, f);
    EXPECT_NEAR(e, expected, 1e-12 * expected);  // round-off of delta_p = dmax - f/kn
  }
}

// Hard cases: chi in {0, 1e-3, 100, 1000}, tau_c/sigma_c in {0.01, 1000}, R1:R2 in {1, 10}.
struct HardCase {
  double chi;
  double strength_ratio;
  double radius_ratio;
};

class BondLawHardCases : public ::testing::TestWithParam<HardCase> {};

TEST_P(BondLawHardCases, ProportionalStretchShearAndBendingBreaksInExpectedModeWithoutNaN) {
  const HardCase p = GetParam();
  const double r2 = kRadius_m * p.radius_ratio;
  const auto c = make_constants(p.chi, 0.0, kRadius_m, r2);
  const double d0 = kRadius_m + r2;
  BondHistory h = make_bond(kSigmaC_Pa, p.strength_ratio * kSigmaC_Pa, d0);
  const double dc = (1.0 + p.chi) * kSigmaC_Pa * c.area_m2 / c.kn_N_per_m;
  // Shear displacement at which |Fs|/A reaches tau_c; tensile needs delta (1 + 0.1) >= dc.
  const double s_c = shear_disp_for_stress_m(c, p.strength_ratio * kSigmaC_Pa);
  const double inc = std::min(dc, s_c) / 2000.0;
  BondKinematics k = at_stretch(0.0, d0);
  k.dshear_m[1] = inc;
  k.dtheta_rad[2] = 0.1 * inc / c.radius_m;  // edge stretch adds 10 % of delta_n
  BondForces f{};
  for (int i = 1; f.broke == BondBreak::None && i <= 1000000; ++i) {
    k.distance_m = d0 + i * inc;
    f = softbond::bond_step<true, true, true, true>(c, h, k, Unloading::Secant);
    ASSERT_TRUE(std::isfinite(f.normal_force_N) && std::isfinite(softbond::norm3(f.moment_Nm)) &&
                std::isfinite(softbond::norm3(f.force_on_2_N)));
  }
  const BondBreak expected = p.strength_ratio < 1.0 ? BondBreak::Shear : BondBreak::Tensile;
  EXPECT_EQ(f.broke, expected);
  EXPECT_TRUE(std::isfinite(f.info.released_J) && std::isfinite(f.info.dissipated_J));
  EXPECT_GE(f.info.dissipated_J, 0.0);
}

std::vector<HardCase> hard_cases() {
  std::vector<HardCase> out;
  for (double chi : {0.0, 1e-3, 100.0, 1000.0})
    for (double ratio : {0.01, 1000.0})
      for (double radius : {1.0, 10.0}) out.push_back({chi, ratio, radius});
  return out;
}

INSTANTIATE_TEST_SUITE_P(ExtremeParameters, BondLawHardCases, ::testing::ValuesIn(hard_cases()));

}  // namespace

TEST(BondLaw, BrittleBreakBooksTheWholeWorkOfSeparation) {
  // chi = 0: the work 1/2 F_max delta_c is released at the break (booked as
  // dissipated + released, whichever side the breaking step lands on).
  const auto c = make_constants(0.0);
  BondHistory h = make_bond();
  BondForces f{};
  for (int n = 1; n <= 2000 && f.broke == BondBreak::None; ++n)
    f = step(c, h, at_stretch(n * 1e-3 * delta_c_m(c)));
  ASSERT_EQ(f.broke, BondBreak::Tensile);
  const double wb = 0.5 * c.kn_N_per_m * delta_c_m(c) * delta_c_m(c);  // 1/2 F_max delta_c
  // The last step overshoots delta_c by at most 1e-3 delta_c.
  EXPECT_NEAR(f.info.dissipated_J + f.info.released_J, wb, 2e-3 * wb);
}
