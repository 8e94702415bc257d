// The bond store (physics/bond_store.h), the pair frame and loads (physics/pair_kinematics.h)
// and the read-only normal force of the law (bond_normal_force_now_N).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "bond_test_helpers.h"
#include "physics/bond_batch.h"
#include "physics/bond_store.h"
#include "physics/pair_kinematics.h"

namespace {

using softbond::BondHistory;
using softbond::BondStore;
namespace field = softbond::field;

// A history whose every double differs from every other one's.
BondHistory distinct_history(double base) {
  BondHistory h;
  double *row = reinterpret_cast<double *>(&h);
  for (int k = 0; k < softbond::kBondHistoryDoubles; ++k) row[k] = base + k;
  return h;
}

void expect_same_history(const BondHistory &a, const BondHistory &b) {
  const double *ra = reinterpret_cast<const double *>(&a);
  const double *rb = reinterpret_cast<const double *>(&b);
  for (int k = 0; k < softbond::kBondHistoryDoubles; ++k) EXPECT_EQ(ra[k], rb[k]) << "field " << k;
}

TEST(BondStore, ColumnsHoldEachHistoryFieldAtTheBondsIndex) {
  BondStore s;
  s.append(3, 7, distinct_history(100.0));
  s.append(4, 9, distinct_history(200.0));
  EXPECT_EQ(s.size(), 2);
  EXPECT_EQ(s.tag1(1), 4);
  EXPECT_EQ(s.tag2(1), 9);
  EXPECT_EQ(s.column(field::kShearForce + 2)[1], 200.0 + field::kShearForce + 2);
  EXPECT_EQ(s.value(field::kTauC, 0), 100.0 + field::kTauC);
  expect_same_history(s.history(1), distinct_history(200.0));
}

TEST(BondStore, PackedBondUnpacksToTheSameIdsAndHistory) {
  BondStore from, to;
  from.append(11, 42, distinct_history(5.0));
  std::vector<double> buf(BondStore::kPackedDoubles);
  from.pack(0, buf.data());
  EXPECT_EQ(to.unpack(buf.data()), 0);
  EXPECT_EQ(to.tag1(0), 11);
  EXPECT_EQ(to.tag2(0), 42);
  expect_same_history(to.history(0), from.history(0));
}

TEST(BondStore, SelectKeepsTheChosenBondsInTheGivenOrder) {
  BondStore s;
  for (int b = 0; b < 5; ++b) s.append(b + 1, b + 10, distinct_history(100.0 * b));
  s.select({3, 0, 4});
  ASSERT_EQ(s.size(), 3);
  EXPECT_EQ(s.tag1(0), 4);
  EXPECT_EQ(s.tag1(1), 1);
  EXPECT_EQ(s.tag1(2), 5);
  expect_same_history(s.history(0), distinct_history(300.0));
  expect_same_history(s.history(2), distinct_history(400.0));
}

// A batch may read kBatchLanes bonds from any bond index: past the last bond the columns hold
// a bond at rest that the batch leaves to the caller (not bonded) and computes finitely.
TEST(BondStore, ColumnsArePaddedWithBondsAtRestThatTheBatchFlagsAndKeepsFinite) {
  BondStore s;
  BondHistory h{};
  const double ex[3] = {1.0, 0.0, 0.0};
  softbond::bond_install(h, 2e-3, ex, 1e7, 2e7);
  for (int b = 0; b < 3; ++b) s.append(1, 2 + b, h);
  for (int b = 3; b < softbond::kBatchLanes; ++b) {
    EXPECT_EQ(s.value(field::kState, b), softbond::kStateNone);
    EXPECT_EQ(s.value(field::kRefDistance, b), 1.0);
  }
  softbond::BondLanes lanes{};
  for (int l = 0; l < softbond::kBatchLanes; ++l) lanes.set_rest(l);
  softbond::bond_batch_elastic_step<true, true, true, false>(lanes, softbond::bond_columns(s, 0),
                                                               1e-7);
  for (int l = 3; l < softbond::kBatchLanes; ++l) {
    EXPECT_EQ(lanes.elastic[l], 0) << "lane " << l;
    for (int a = 0; a < 3; ++a) EXPECT_TRUE(std::isfinite(lanes.force_on_2_N[a][l]));
  }
}

// A lane whose bond is broken or softened is left to the scalar step, history untouched.
TEST(BondBatchLanes, BrokenAndSoftenedBondsAreFlaggedAndKeepTheirHistory) {
  BondStore s;
  BondHistory h{};
  const double ex[3] = {1.0, 0.0, 0.0};
  softbond::bond_install(h, 2e-3, ex, 1e7, 2e7);
  h.shear_force_N[1] = 0.5;
  BondHistory broken = h, softened = h;
  broken.state = softbond::kStateBrokenTensile;
  softened.softened = 1.0;
  s.append(1, 2, broken);
  s.append(1, 3, softened);
  s.append(1, 4, h);
  softbond::BondLanes lanes{};
  for (int l = 0; l < softbond::kBatchLanes; ++l) {
    lanes.set_rest(l);
    lanes.d_m[0][l] = 2e-3;
    lanes.rsq_m2[l] = 4e-6;
    lanes.r1_m[l] = lanes.r2_m[l] = 1e-3;
    lanes.modulus_Pa[l] = 1e10;
    lanes.v2[1][l] = 1e-2;  // a shear increment
  }
  softbond::bond_batch_elastic_step<true, true, true, false>(lanes, softbond::bond_columns(s, 0),
                                                               1e-7);
  EXPECT_EQ(lanes.elastic[0], 0);
  EXPECT_EQ(lanes.elastic[1], 0);
  EXPECT_EQ(lanes.elastic[2], 1);
  EXPECT_EQ(s.value(field::kShearForce + 1, 0), 0.5);
  EXPECT_EQ(s.value(field::kShearForce + 1, 1), 0.5);
  EXPECT_NE(s.value(field::kShearForce + 1, 2), 0.5);
}

// pair_motion from its definition: x_c halfway across the gap, rigid-body velocity of each
// particle there, tangential part; dt = 0 gives no increments.
TEST(PairKinematics, MotionIsTheRelativeContactPointVelocityInThePlaneTimesDt) {
  const softbond::Vec3 d = {3e-3, 0.0, 0.0};  // gap 1e-3 between radii 1e-3
  const softbond::Vec3 v1 = {0.0, 0.1, 0.0}, v2 = {0.0, 0.0, 0.0};
  const softbond::Vec3 w1 = {0.0, 0.0, 10.0}, w2 = {0.0, 0.0, -10.0};
  const softbond::PairMotion m = softbond::pair_motion(d, 9e-6, 1e-3, 1e-3, v1, v2, w1, w2, 1e-6);
  EXPECT_DOUBLE_EQ(m.distance_m, 3e-3);
  EXPECT_DOUBLE_EQ(m.arm1_m, 1.5e-3);
  EXPECT_DOUBLE_EQ(m.arm2_m, 1.5e-3);
  // v_c1 = v1 + w1 x (1.5e-3 x) = (0, 0.1 + 0.015, 0); v_c2 = w2 x (-1.5e-3 x) = (0, 0.015, 0)
  // 1e-20 m: a few ulps of the 1e-7 m increment (products and a difference of O(0.1) m/s).
  EXPECT_NEAR(m.dshear_m.y, (0.015 - 0.115) * 1e-6, 1e-20);
  EXPECT_DOUBLE_EQ(m.dtheta_rad.z, -20.0 * 1e-6);
  EXPECT_DOUBLE_EQ(m.spin_rad, 0.0);
  const softbond::PairMotion rest = softbond::pair_motion(d, 9e-6, 1e-3, 1e-3, v1, v2, w1, w2, 0);
  EXPECT_EQ(rest.dshear_m.y, 0.0);
  EXPECT_EQ(rest.dtheta_rad.z, 0.0);
}

// The loads balance: F1 = -F2 and the torques about the origin sum to zero net moment of the
// pair when the bond moment is zero (both act at x_c).
TEST(PairKinematics, LoadsOfABondForceAtTheContactPointBalanceAboutAnyPoint) {
  const softbond::Vec3 x1 = {0.0, 0.0, 0.0}, d = {1e-3, 2e-3, -1e-3};
  const double rsq = softbond::dot(d, d);
  const softbond::Vec3 zero = {0.0, 0.0, 0.0};
  const softbond::PairMotion m =
      softbond::pair_motion(d, rsq, 1.1e-3, 1.2e-3, zero, zero, zero, zero, 1e-7);
  const softbond::Vec3 f2 = {3.0, -1.0, 2.0};
  const softbond::PairLoads l = softbond::pair_loads(m, f2, zero);
  const softbond::Vec3 x2 = softbond::plus(x1, d);
  const softbond::Vec3 net = softbond::plus(
      softbond::plus(l.torque_1_Nm, softbond::cross(x1, softbond::scale(-1.0, f2))),
      softbond::plus(l.torque_2_Nm, softbond::cross(x2, f2)));
  // 1e-15 N m: the torques are of order 1e-2 N m, so a sum of them cancels to ~1e-17; a lever
  // arm off by a fraction of a percent would leave 1e-5 N m.
  EXPECT_NEAR(net.x, 0.0, 1e-15);
  EXPECT_NEAR(net.y, 0.0, 1e-15);
  EXPECT_NEAR(net.z, 0.0, 1e-15);
}

// The force a step computed is what bond_normal_force_now_N gives for its history afterwards,
// on the elastic branch, the softening envelope and the unloading line.
TEST(BondLaw, NormalForceNowEqualsTheForceTheStepComputed) {
  const softbond::BondConstants c = softbond_test::make_constants(6.67);
  const double delta1 = softbond_test::kSigmaC_Pa * c.area_m2 / c.kn_N_per_m;
  for (const auto rule : {softbond::Unloading::Secant, softbond::Unloading::Elastic}) {
    BondHistory h = softbond_test::make_bond();
    for (const double delta : {0.5 * delta1, 2.0 * delta1, 3.0 * delta1, 1.5 * delta1, -delta1}) {
      const softbond::BondKinematics k = softbond_test::at_stretch(delta);
      const softbond::BondForces f = softbond::bond_step<true, true, true, false>(c, h, k, rule);
      ASSERT_EQ(f.broke, softbond::BondBreak::None);
      const double delta_n = k.distance_m - h.ref_distance_m;  // as the step computes it
      EXPECT_EQ(softbond::bond_normal_force_now_N(c, h, delta_n, rule), f.normal_force_N)
          << "stretch " << delta / delta1 << " delta1";
    }
  }
}

}  // namespace
