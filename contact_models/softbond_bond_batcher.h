// Bonded pairs of the specialised pair loop (softbond_pair_style.h), computed kBatchLanes at a
// time by the SIMD elastic step of physics/bond_batch.h. add() orders the pair by atom ID and
// copies its kinematics, constants and history into a lane; flush() runs the batch, writes the
// history of the lanes that stayed elastic back and adds their forces, and hands every other
// lane (softening, a break, a large turn) to the scalar BondGlue::loop_bonded, whose history
// the batch left untouched. The bond count of the pass (fix softbond/cracks asks for it every
// step) includes the elastic lanes; a pass that collects bonds for output does not batch. Forces
// reach the atoms when the batch is flushed, so the pair loop flushes before it returns.
#ifndef SOFTBOND_BOND_BATCHER_H
#define SOFTBOND_BOND_BATCHER_H

#include "physics/bond_batch.h"
#include "softbond_bond_glue.h"

namespace softbond {
namespace glue {

class BondBatcher {
 public:
  BondBatcher() {
    // Lanes past the last bond of a pass hold finite values (a unit-length bond at rest).
    for (int l = 0; l < kBatchLanes; ++l) {
      b_.rsq_m2[l] = b_.modulus_Pa[l] = b_.lambda[l] = b_.sigma_c_Pa[l] = 1.0;
      b_.r1_m[l] = b_.r2_m[l] = 0.25;
      b_.normal_old[0][l] = 1.0;
    }
  }

  // A bonded, unsoftened pair i, j (delta = x_i - x_j, rsq = |delta|^2) whose bond history
  // starts at bond (BondHistory layout) and whose forces go to fi, ti, fj, tj.
  template <int Index>
  void add(BondGlue &g, const LoopPass &pass, int i, int j, double ri, double rj,
           const double delta[3], double rsq, double *bond, int *flags, double *fi, double *ti,
           double *fj, double *tj) {
    constexpr bool moments = variant_bit(Index, 4), softening = variant_bit(Index, 2);
    constexpr bool coulomb = variant_bit(Index, 1);
    const int l = n_;
    const bool i_is_1 = pass.tag[i] < pass.tag[j];
    const int p1 = i_is_1 ? i : j, p2 = i_is_1 ? j : i;
    lanes_[l] = {
        i, j, bond, flags, i_is_1 ? fi : fj, i_is_1 ? ti : tj, i_is_1 ? fj : fi, i_is_1 ? tj : ti};
    const double sign = i_is_1 ? -1.0 : 1.0;  // x2 - x1 = sign delta
    const double *v1 = pass.v[p1], *v2 = pass.v[p2], *w1 = pass.omega[p1], *w2 = pass.omega[p2];
    const BondHistory &h = *reinterpret_cast<const BondHistory *>(bond);
    for (int a = 0; a < 3; ++a) {
      b_.d_m[a][l] = sign * delta[a];
      b_.v1[a][l] = v1[a];
      b_.v2[a][l] = v2[a];
      b_.w1[a][l] = w1[a];
      b_.w2[a][l] = w2[a];
      b_.shear_force_N[a][l] = h.shear_force_N[a];
      if (moments) b_.bend_moment_Nm[a][l] = h.bend_moment_Nm[a];
      b_.normal_old[a][l] = h.normal_old[a];
    }
    b_.rsq_m2[l] = rsq;
    b_.r1_m[l] = i_is_1 ? ri : rj;
    b_.r2_m[l] = i_is_1 ? rj : ri;
    const PairParams &q = g.pair_params(pass.type[p1], pass.type[p2]);
    b_.modulus_Pa[l] = q.modulus_Pa;
    b_.inv_kappa[l] = q.inv_stiffness_ratio;
    b_.lambda[l] = q.radius_multiplier;
    if (moments) b_.beta[l] = q.beta;
    if (softening) b_.chi[l] = q.chi;
    if (coulomb) b_.tan_phi[l] = q.tan_phi;
    b_.ref_distance_m[l] = h.ref_distance_m;
    b_.delta_max_m[l] = h.delta_max_m;
    if (moments) b_.twist_moment_Nm[l] = h.twist_moment_Nm;
    b_.sigma_c_Pa[l] = h.sigma_c_Pa;
    b_.tau_c_Pa[l] = h.tau_c_Pa;
    *flags |= LIGGGHTS::ContactModels::CONTACT_COHESION_MODEL;
    if (++n_ == kBatchLanes) flush<Index>(g, pass);
  }

  template <int Index>
  void flush(BondGlue &g, const LoopPass &pass) {
    if (n_ == 0) return;
    bond_batch_elastic_step<variant_bit(Index, 4), variant_bit(Index, 3), variant_bit(Index, 2),
                            variant_bit(Index, 1), variant_update<Index>()>(b_, pass.dt_s);
    for (int l = 0; l < n_; ++l) {
      if (b_.elastic[l])
        store_lane<variant_bit(Index, 4)>(l, lanes_[l]);
      else
        scalar_step<Index>(g, pass, lanes_[l]);
    }
    if (pass.census) count_elastic(pass);
    n_ = 0;
  }

 private:
  struct Lane {
    int i, j;
    double *bond;
    int *flags;
    double *f1, *t1, *f2, *t2;  // forces and torques of particles 1 and 2
  };

  // The elastic lanes in the bond count (none of them softening), on the rank that books
  // them (BondGlue::after_loop_step): j local, or i the lower ID.
  void count_elastic(const LoopPass &pass) const {
    int64_t counted = 0;
    for (int l = 0; l < n_; ++l) {
      const Lane &s = lanes_[l];
      counted += b_.elastic[l] && (s.j < pass.nlocal || pass.tag[s.i] < pass.tag[s.j]);
    }
    SoftbondRuntime::instance().bonds_intact += counted;
  }

  // The updated history of lane l and its forces and torques on particles 1 and 2.
  template <bool Moments>
  void store_lane(int l, const Lane &s) {
    BondHistory &h = *reinterpret_cast<BondHistory *>(s.bond);
    h.delta_max_m = b_.delta_max_m[l];
    h.twist_moment_Nm = Moments ? b_.twist_moment_Nm[l] : 0.0;
    for (int a = 0; a < 3; ++a) {
      h.shear_force_N[a] = b_.shear_force_N[a][l];
      h.bend_moment_Nm[a] = Moments ? b_.bend_moment_Nm[a][l] : 0.0;
      h.normal_old[a] = b_.normal_old[a][l];
      s.f2[a] += b_.force_on_2_N[a][l];
      s.f1[a] -= b_.force_on_2_N[a][l];
      s.t2[a] += b_.torque_2_Nm[a][l];
      s.t1[a] += b_.torque_1_Nm[a][l];
    }
  }

  // BondGlue::loop_bonded on a lane, with delta and rsq recomputed as the pair loop does.
  template <int Index>
  void scalar_step(BondGlue &g, const LoopPass &pass, const Lane &s) {
    const double *xi = pass.x[s.i], *xj = pass.x[s.j];
    const double delta[3] = {xi[0] - xj[0], xi[1] - xj[1], xi[2] - xj[2]};
    const double rsq = delta[0] * delta[0] + delta[1] * delta[1] + delta[2] * delta[2];
    const bool i_is_1 = pass.tag[s.i] < pass.tag[s.j];
    g.loop_bonded<Index>(pass, s.i, s.j, pass.radius[s.i], pass.radius[s.j], delta, rsq,
                         s.bond - g.history_offset(), s.flags, i_is_1 ? s.f1 : s.f2,
                         i_is_1 ? s.t1 : s.t2, i_is_1 ? s.f2 : s.f1, i_is_1 ? s.t2 : s.t1);
  }

  BondBatch b_{};
  Lane lanes_[kBatchLanes];
  int n_ = 0;
};

}  // namespace glue
}  // namespace softbond

#endif
