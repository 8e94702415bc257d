// The batched elastic step (physics/bond_batch.h) against the scalar bond_step() of
// bond_law.h, lane by lane, on random loaded bonds. The pair frame is built here from its
// definition (contact point halfway across the gap, rigid-body velocity of each particle at
// that point), independently of the glue's frame code.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "physics/bond_batch.h"
#include "physics/bond_law.h"

namespace {

using softbond::kBatchLanes;
namespace field = softbond::field;

// One random bond: two spheres near contact, moving and spinning, with a loaded history.
struct Pair {
  double x1[3], x2[3], r1, r2, v1[3], v2[3], w1[3], w2[3];
  double modulus, inv_kappa, lambda, beta, chi, tan_phi;
  softbond::BondHistory h;
};

constexpr double kDt_s = 1.0e-7;  // time step [s]

double norm(const double a[3]) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

// A bond installed at a random orientation, then turned by a small random angle and loaded:
// stretch up to 80 % of delta1 (or compression), shear force, moments well below failure.
Pair random_pair(std::mt19937_64 &g, bool coulomb) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
  Pair p{};
  p.r1 = 0.8e-3 + 0.5e-3 * pos(g);
  p.r2 = 0.8e-3 + 0.5e-3 * pos(g);
  p.modulus = 14e9 * (0.5 + pos(g));
  p.inv_kappa = 1.0 / (1.0 + 2.0 * pos(g));
  p.lambda = 0.5 + 0.5 * pos(g);
  p.beta = pos(g);
  p.chi = 10.0 * pos(g);
  p.tan_phi = coulomb ? 0.5 * pos(g) : 0.0;
  double n0[3] = {u(g), u(g), u(g)};
  const double l0 = norm(n0);
  for (double &c : n0) c /= l0;
  const double d0 = (p.r1 + p.r2) * (1.0 + 0.005 * pos(g));
  const softbond::BondConstants c =
      softbond::bond_constants_prepared(p.lambda * std::min(p.r1, p.r2), p.r1 + p.r2, p.modulus,
                                        p.inv_kappa, p.beta, p.chi, p.tan_phi);
  const double sigma_c = 20e6 * (0.5 + pos(g)), tau_c = 40e6 * (0.5 + pos(g));
  softbond::bond_install(p.h, d0, n0, sigma_c, tau_c);
  const double delta1 = sigma_c * c.area_m2 / c.kn_N_per_m;
  const double delta = delta1 * (0.8 * pos(g) - 0.4);
  double n[3] = {n0[0] + 1e-4 * u(g), n0[1] + 1e-4 * u(g), n0[2] + 1e-4 * u(g)};
  const double ln = norm(n);
  for (int a = 0; a < 3; ++a) {
    n[a] /= ln;
    p.x1[a] = 1e-2 * u(g);
    p.x2[a] = p.x1[a] + (d0 + delta) * n[a];
  }
  // History in the old plane: shear force and bending moment at up to 20 % of their strengths.
  double s[3] = {u(g), u(g), u(g)}, m[3] = {u(g), u(g), u(g)};
  softbond::project_out3(n0, s);
  softbond::project_out3(n0, m);
  const double f_shear = 0.2 * pos(g) * tau_c * c.area_m2 / std::max(norm(s), 1e-300);
  const double m_bend =
      0.05 * pos(g) * delta1 * c.bend_Nm_per_rad / (c.radius_m * std::max(norm(m), 1e-300));
  for (int a = 0; a < 3; ++a) {
    p.h.shear_force_N[a] = f_shear * s[a];
    p.h.bend_moment_Nm[a] = m_bend * m[a];
  }
  p.h.twist_moment_Nm = 0.1 * u(g) * tau_c * c.polar_m4 / c.radius_m;
  p.h.delta_max_m = std::max(0.0, delta1 * 0.5 * pos(g));
  for (int a = 0; a < 3; ++a) {
    p.v1[a] = 0.05 * u(g);
    p.v2[a] = 0.05 * u(g);
    p.w1[a] = 50.0 * u(g);
    p.w2[a] = 50.0 * u(g);
  }
  return p;
}

// Kinematics of the step from the definitions (bond_law.h, BondKinematics).
softbond::BondKinematics kinematics(const Pair &p) {
  softbond::BondKinematics k{};
  double d[3];
  for (int a = 0; a < 3; ++a) d[a] = p.x2[a] - p.x1[a];
  k.distance_m = norm(d);
  for (int a = 0; a < 3; ++a) k.normal[a] = d[a] / k.distance_m;
  const double gap = k.distance_m - p.r1 - p.r2;
  double c1[3], c2[3];  // x_c - x1, x_c - x2
  for (int a = 0; a < 3; ++a) {
    c1[a] = (p.r1 + 0.5 * gap) * k.normal[a];
    c2[a] = -(p.r2 + 0.5 * gap) * k.normal[a];
  }
  double w1c[3], w2c[3], dv[3];
  softbond::cross3(p.w1, c1, w1c);
  softbond::cross3(p.w2, c2, w2c);
  for (int a = 0; a < 3; ++a) dv[a] = (p.v2[a] + w2c[a]) - (p.v1[a] + w1c[a]);
  const double dvn = softbond::dot3(dv, k.normal);
  double wsum = 0.0;
  for (int a = 0; a < 3; ++a) {
    k.dshear_m[a] = (dv[a] - dvn * k.normal[a]) * kDt_s;
    k.dtheta_rad[a] = (p.w2[a] - p.w1[a]) * kDt_s;
    wsum += 0.5 * (p.w1[a] + p.w2[a]) * k.normal[a];
  }
  k.spin_rad = wsum * kDt_s;
  return k;
}

// One batch: the lanes a store fix gathers and the store's history columns of 8 bonds.
struct Batch {
  softbond::BondLanes lanes{};
  softbond::BondStore store;
  double hist(int k, int l) const { return store.value(k, l); }
};

// Lane l of b (lanes are filled in order 0, 1, ...): kinematics and constants into the lanes,
// the history as bond l of the store.
void fill_lane(Batch &b, int l, const Pair &p) {
  softbond::BondLanes &lanes = b.lanes;
  double rsq = 0.0;
  for (int a = 0; a < 3; ++a) {
    lanes.d_m[a][l] = p.x2[a] - p.x1[a];
    rsq += lanes.d_m[a][l] * lanes.d_m[a][l];
    lanes.v1[a][l] = p.v1[a];
    lanes.v2[a][l] = p.v2[a];
    lanes.w1[a][l] = p.w1[a];
    lanes.w2[a][l] = p.w2[a];
  }
  lanes.rsq_m2[l] = rsq;
  lanes.r1_m[l] = p.r1;
  lanes.r2_m[l] = p.r2;
  lanes.modulus_Pa[l] = p.modulus;
  lanes.inv_kappa[l] = p.inv_kappa;
  lanes.lambda[l] = p.lambda;
  lanes.beta[l] = p.beta;
  lanes.chi[l] = p.chi;
  lanes.tan_phi[l] = p.tan_phi;
  ASSERT_EQ(b.store.append(1 + 2 * l, 2 + 2 * l, p.h), l);
}

template <bool Moments, bool Shear, bool Soft, bool Coulomb,
          softbond::FrameUpdate Update = softbond::FrameUpdate::Exact>
void run_batch(Batch &b) {
  softbond::bond_batch_elastic_step<Moments, Shear, Soft, Coulomb, Update>(
      b.lanes, softbond::bond_columns(b.store, 0), kDt_s);
}

// Largest |a - b| over a 3-vector, relative to |b| (or to scale_floor when |b| is smaller).
double rel_diff3(const double a[3], const double b[3], double scale_floor) {
  double d = 0.0;
  for (int i = 0; i < 3; ++i) d = std::max(d, std::fabs(a[i] - b[i]));
  return d / std::max(norm(b), scale_floor);
}

double lane3(const softbond::BondLanes::Lanes<double> (&v)[3], int l, int a) { return v[a][l]; }

// Round-off bound. The two evaluations differ where the compiler fuses a multiply and an add,
// and the test's kinematics take the distance from positions, the batch from |x2 - x1|^2; both
// reach the forces through delta_n = d - d0, where one ulp of d (4e-19 m at d = 2 mm) is
// 2e-12 of a stretch of 2e-7 m. Measured: the largest difference lies between 3e-12 and 1e-11.
constexpr double kRoundOff = 1e-11;

template <bool Moments, bool Shear, bool Soft, bool Coulomb,
          softbond::FrameUpdate Update = softbond::FrameUpdate::Exact>
void expect_lanes_match_scalar(unsigned seed) {
  std::mt19937_64 g(seed);
  int elastic_lanes = 0;
  for (int trial = 0; trial < 50; ++trial) {
    Pair pairs[kBatchLanes];
    Batch b;
    for (int l = 0; l < kBatchLanes; ++l) {
      pairs[l] = random_pair(g, Coulomb);
      fill_lane(b, l, pairs[l]);
    }
    run_batch<Moments, Shear, Soft, Coulomb, Update>(b);
    for (int l = 0; l < kBatchLanes; ++l) {
      const Pair &p = pairs[l];
      softbond::BondHistory h = p.h;
      const softbond::BondConstants c =
          softbond::bond_constants_prepared(p.lambda * std::min(p.r1, p.r2), p.r1 + p.r2, p.modulus,
                                            p.inv_kappa, p.beta, p.chi, p.tan_phi);
      const softbond::BondForces f = softbond::bond_step<Moments, Shear, Soft, Coulomb, Update>(
          c, h, kinematics(p), softbond::Unloading::Secant);
      ASSERT_EQ(f.broke, softbond::BondBreak::None) << "the generator makes elastic bonds";
      ASSERT_EQ(b.lanes.elastic[l], 1) << "trial " << trial << " lane " << l;
      ++elastic_lanes;
      const double f2[3] = {lane3(b.lanes.force_on_2_N, l, 0), lane3(b.lanes.force_on_2_N, l, 1),
                            lane3(b.lanes.force_on_2_N, l, 2)};
      EXPECT_LT(rel_diff3(f2, f.force_on_2_N, 1e-300), kRoundOff);
      const double fs[3] = {b.hist(field::kShearForce + 0, l), b.hist(field::kShearForce + 1, l),
                            b.hist(field::kShearForce + 2, l)};
      EXPECT_LT(rel_diff3(fs, h.shear_force_N, 1e-9), kRoundOff);
      const double mb[3] = {b.hist(field::kBendMoment + 0, l), b.hist(field::kBendMoment + 1, l),
                            b.hist(field::kBendMoment + 2, l)};
      EXPECT_LT(rel_diff3(mb, h.bend_moment_Nm, 1e-12), kRoundOff);
      const double no[3] = {b.hist(field::kNormalOld + 0, l), b.hist(field::kNormalOld + 1, l),
                            b.hist(field::kNormalOld + 2, l)};
      EXPECT_LT(rel_diff3(no, h.normal_old, 1.0), kRoundOff);
      EXPECT_NEAR(b.hist(field::kTwistMoment, l), h.twist_moment_Nm,
                  kRoundOff * (1e-12 + std::fabs(h.twist_moment_Nm)));
      EXPECT_NEAR(b.hist(field::kDeltaMax, l), h.delta_max_m, kRoundOff * (1e-12 + h.delta_max_m));
      // Torques: T2 = (x_c - x2) x F2 + M, T1 = (x_c - x1) x (-F2) - M, from the scalar forces.
      const double dist = std::sqrt(b.lanes.rsq_m2[l]);
      const double gap = dist - p.r1 - p.r2;
      double n[3], c1[3], c2[3], t1[3], t2[3], f1[3];
      for (int a = 0; a < 3; ++a) {
        n[a] = b.lanes.d_m[a][l] / dist;
        c1[a] = (p.r1 + 0.5 * gap) * n[a];
        c2[a] = -(p.r2 + 0.5 * gap) * n[a];
        f1[a] = -f.force_on_2_N[a];
      }
      softbond::cross3(c2, f.force_on_2_N, t2);
      softbond::cross3(c1, f1, t1);
      for (int a = 0; a < 3; ++a) {
        t2[a] += f.moment_Nm[a];
        t1[a] -= f.moment_Nm[a];
      }
      const double bt1[3] = {lane3(b.lanes.torque_1_Nm, l, 0), lane3(b.lanes.torque_1_Nm, l, 1),
                             lane3(b.lanes.torque_1_Nm, l, 2)};
      const double bt2[3] = {lane3(b.lanes.torque_2_Nm, l, 0), lane3(b.lanes.torque_2_Nm, l, 1),
                             lane3(b.lanes.torque_2_Nm, l, 2)};
      EXPECT_LT(rel_diff3(bt1, t1, 1e-12), kRoundOff);
      EXPECT_LT(rel_diff3(bt2, t2, 1e-12), kRoundOff);
    }
  }
  EXPECT_EQ(elastic_lanes, 50 * kBatchLanes);
}

TEST(BondBatch, ElasticLanesAgreeWithTheScalarBondStepInEveryVariant) {
  expect_lanes_match_scalar<true, true, true, false>(1);
  expect_lanes_match_scalar<true, true, true, true>(2);
  expect_lanes_match_scalar<false, true, true, false>(3);
  expect_lanes_match_scalar<false, false, false, false>(4);
  expect_lanes_match_scalar<true, true, false, true>(5);
  expect_lanes_match_scalar<true, true, true, false, softbond::FrameUpdate::Project>(6);
  expect_lanes_match_scalar<false, false, false, false, softbond::FrameUpdate::Project>(7);
}

// Lane by lane: softening onset, Eq. 1 with bending, Eq. 2, a spin past the series' range and
// an antiparallel normal are left to the scalar step, with the history as it was; the other
// lanes of the same batch are still updated.
TEST(BondBatch, LanesLeavingTheElasticCaseAreFlaggedAndKeepTheirHistory) {
  std::mt19937_64 g(7);
  Pair pairs[kBatchLanes];
  Batch b;
  for (int l = 0; l < kBatchLanes; ++l) pairs[l] = random_pair(g, false);
  auto stretch_to = [](Pair &p, double delta) {
    const double d = p.h.ref_distance_m + delta;
    double n[3];
    for (int a = 0; a < 3; ++a) n[a] = p.x2[a] - p.x1[a];
    const double ln = norm(n);
    for (int a = 0; a < 3; ++a) p.x2[a] = p.x1[a] + d * n[a] / ln;
  };
  auto constants = [](const Pair &p) {
    return softbond::bond_constants_prepared(p.lambda * std::min(p.r1, p.r2), p.r1 + p.r2,
                                             p.modulus, p.inv_kappa, p.beta, p.chi, p.tan_phi);
  };
  auto delta1 = [&](const Pair &p) {
    const softbond::BondConstants c = constants(p);
    return p.h.sigma_c_Pa * c.area_m2 / c.kn_N_per_m;
  };
  stretch_to(pairs[0], 1.01 * delta1(pairs[0]));  // softening onset
  {  // Eq. 1 through the bending term: beta Rbar |theta| = 2 delta_c
    Pair &p = pairs[1];
    p.beta = 1.0;
    const softbond::BondConstants c = constants(p);
    const double theta = 2.0 * (1.0 + p.chi) * delta1(p) / c.radius_m;
    const double scale = theta * c.bend_Nm_per_rad / norm(p.h.bend_moment_Nm);
    for (double &m : p.h.bend_moment_Nm) m *= scale;
  }
  {  // Eq. 2: |Fs| / A = 2 tau_c
    Pair &p = pairs[2];
    const double scale = 2.0 * p.h.tau_c_Pa * constants(p).area_m2 / norm(p.h.shear_force_N);
    for (double &s : p.h.shear_force_N) s *= scale;
  }
  for (double &w : pairs[3].w1) w = 0.0;
  {
    double n[3];
    for (int a = 0; a < 3; ++a) n[a] = pairs[3].x2[a] - pairs[3].x1[a];
    const double ln = norm(n), spin = 2.5e-3 / kDt_s;  // phi = spin dt / 2 = 1.25e-3 rad
    for (int a = 0; a < 3; ++a) pairs[3].w2[a] = 2.0 * spin * n[a] / ln;
  }
  {  // n_old exactly antiparallel to the current normal
    Pair &p = pairs[4];
    double n[3];
    for (int a = 0; a < 3; ++a) n[a] = p.x2[a] - p.x1[a];
    const double ln = norm(n);
    for (int a = 0; a < 3; ++a) p.h.normal_old[a] = -n[a] / ln;
  }
  for (int l = 0; l < kBatchLanes; ++l) fill_lane(b, l, pairs[l]);
  const Batch before = b;
  run_batch<true, true, true, false>(b);
  for (int l = 0; l < 5; ++l) {
    EXPECT_EQ(b.lanes.elastic[l], 0) << "lane " << l;
    EXPECT_EQ(b.hist(field::kDeltaMax, l), before.hist(field::kDeltaMax, l));
    EXPECT_EQ(b.hist(field::kTwistMoment, l), before.hist(field::kTwistMoment, l));
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(b.hist(field::kShearForce + a, l), before.hist(field::kShearForce + a, l));
      EXPECT_EQ(b.hist(field::kBendMoment + a, l), before.hist(field::kBendMoment + a, l));
      EXPECT_EQ(b.hist(field::kNormalOld + a, l), before.hist(field::kNormalOld + a, l));
    }
  }
  // The scalar law confirms each flagged lane leaves the elastic case: softens or breaks.
  for (int l = 0; l < 3; ++l) {
    softbond::BondHistory h = pairs[l].h;
    const softbond::BondForces f = softbond::bond_step<true, true, true, false>(
        constants(pairs[l]), h, kinematics(pairs[l]), softbond::Unloading::Secant);
    EXPECT_TRUE(f.broke != softbond::BondBreak::None || h.softened != 0.0) << "lane " << l;
  }
  for (int l = 5; l < kBatchLanes; ++l) EXPECT_EQ(b.lanes.elastic[l], 1) << "lane " << l;
  EXPECT_NE(b.hist(field::kShearForce + 0, 5), before.hist(field::kShearForce + 0, 5));
}

// The limits of the other variants: a brittle bond (softening off) past delta1 = delta_c, the
// Coulomb strength tau_c - sigma tan(phi) reached in tension below tau_c, and with the
// projected rotation a shear break. Each flagged lane keeps its history, and the scalar law
// confirms the break.
TEST(BondBatch, BrittleCoulombAndProjectedLanesPastTheirLimitsAreFlagged) {
  std::mt19937_64 g(11);
  Pair pairs[kBatchLanes];
  for (int l = 0; l < kBatchLanes; ++l) pairs[l] = random_pair(g, true);
  auto constants = [](const Pair &p) {
    return softbond::bond_constants_prepared(p.lambda * std::min(p.r1, p.r2), p.r1 + p.r2,
                                             p.modulus, p.inv_kappa, p.beta, p.chi, p.tan_phi);
  };
  auto stretch_to = [&](Pair &p, double fraction_of_delta1) {
    const softbond::BondConstants c = constants(p);
    const double d =
        p.h.ref_distance_m + fraction_of_delta1 * p.h.sigma_c_Pa * c.area_m2 / c.kn_N_per_m;
    double n[3];
    for (int a = 0; a < 3; ++a) n[a] = p.x2[a] - p.x1[a];
    const double ln = norm(n);
    for (int a = 0; a < 3; ++a) p.x2[a] = p.x1[a] + d * n[a] / ln;
  };
  auto set_shear_stress = [&](Pair &p, double tau_Pa) {  // |Fs| / A = tau, no twist
    const double scale = tau_Pa * constants(p).area_m2 / norm(p.h.shear_force_N);
    for (double &s : p.h.shear_force_N) s *= scale;
    p.h.twist_moment_Nm = 0.0;
  };
  stretch_to(pairs[0], 1.01);  // lane 0: brittle, past F_max
  stretch_to(pairs[1], 0.9);   // lane 1: sigma = 0.9 sigma_c lowers the strength
  pairs[1].tan_phi = 0.5;
  set_shear_stress(pairs[1], pairs[1].h.tau_c_Pa - 0.2 * pairs[1].h.sigma_c_Pa);
  // lane 1 alone is above its Coulomb strength tau_c - 0.45 sigma_c, below tau_c
  Batch b;
  for (int l = 0; l < kBatchLanes; ++l) fill_lane(b, l, pairs[l]);
  const Batch before = b;
  run_batch<true, true, false, true>(b);
  for (int l = 0; l < 2; ++l) {
    EXPECT_EQ(b.lanes.elastic[l], 0) << "lane " << l;
    for (int a = 0; a < 3; ++a) EXPECT_EQ(b.hist(field::kShearForce + a, l), before.hist(field::kShearForce + a, l));
    softbond::BondHistory h = pairs[l].h;
    const softbond::BondForces f = softbond::bond_step<true, true, false, true>(
        constants(pairs[l]), h, kinematics(pairs[l]), softbond::Unloading::Secant);
    EXPECT_EQ(f.broke, l == 0 ? softbond::BondBreak::Tensile : softbond::BondBreak::Shear);
  }
  for (int l = 2; l < kBatchLanes; ++l) EXPECT_EQ(b.lanes.elastic[l], 1) << "lane " << l;

  // Projected rotation: a shear break at |Fs| / A = 1.5 tau_c.
  Pair p = random_pair(g, false);
  set_shear_stress(p, 1.5 * p.h.tau_c_Pa);
  Batch bp;
  for (int l = 0; l < kBatchLanes; ++l) fill_lane(bp, l, l == 0 ? p : pairs[l]);
  run_batch<true, true, true, false, softbond::FrameUpdate::Project>(bp);
  EXPECT_EQ(bp.lanes.elastic[0], 0);
  softbond::BondHistory h = p.h;
  EXPECT_EQ((softbond::bond_step<true, true, true, false, softbond::FrameUpdate::Project>(
                 constants(p), h, kinematics(p), softbond::Unloading::Secant)
                 .broke),
            softbond::BondBreak::Shear);
}

}  // namespace
