// Specialised pair loop of 'pair_style gran model pfc/linear tangential
// history|history/objective|off cohesion softbond'. LIGGGHTS's generic PairStyles::Granular loop
// (pair_gran_base.h) fills a SurfacesCloseData and two ForceData for every neighbour pair and
// dispatches through every sub-model. This loop computes the bond of every bonded pair itself,
// touching or not, adding its forces straight to f and torque: intact unsoftened bonds 8 at a
// time in SIMD lanes (softbond_bond_batcher.h), every other bond, and every bond of a pass
// that collects bonds for output, with the scalar kernel inlined. For the
// pairs that do not touch, the rest is setting or clearing contact flags and zeroing the
// tangential history. Touching pairs then go through the contact models as in the generic loop,
// with the cohesion model's own bond step switched off for the pass. Whenever a pass
// needs a feature the fast loop does not handle (energy/virial tally, compute pair/gran/local,
// contact force storage, multicontact, predefined insertion, rigid bodies, bond installation, the
// critical-time-step estimate, fix softbond/energy, a computeflag or shearupdate pass off), the
// whole pass runs the generic loop.
#ifndef SOFTBOND_PAIR_STYLE_H
#define SOFTBOND_PAIR_STYLE_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>

#include "contact_models.h"
#include "fix_insert_stream.h"  // must precede pair_gran_base.h
#include "pair_gran_base.h"
#include "softbond_bond_batcher.h"
#include "softbond_private_access.h"

namespace softbond {
namespace access {

// Private members reached through the explicit-instantiation rule (softbond_private_access.h);
// the grants are instantiated in src/register_styles.cpp.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnon-template-friend"  // one friend per instance is the idea
template <typename Model>
struct GranularModelMember {
  using type = Model LIGGGHTS::PairStyles::Granular<Model>::*;
  friend type member_of(GranularModelMember);
};

template <typename Style>
struct CohesionMember {
  using type = LIGGGHTS::ContactModels::CohesionModel<Style::COHESION>
      LIGGGHTS::ContactModels::ContactModel<Style>::*;
  friend type member_of(CohesionMember);
};
#pragma GCC diagnostic pop

}  // namespace access

namespace glue {

template <typename Style>
class SoftbondGranular
    : public LIGGGHTS::PairStyles::Granular<LIGGGHTS::ContactModels::ContactModel<Style>> {
  using Model = LIGGGHTS::ContactModels::ContactModel<Style>;
  using Base = LIGGGHTS::PairStyles::Granular<Model>;
  // Both spring models keep 3 history slots that a non-touching pair zeroes.
  static constexpr bool kTangentialHistory =
      Style::TANGENTIAL == LIGGGHTS::ContactModels::TANGENTIAL_HISTORY ||
      Style::TANGENTIAL == LIGGGHTS::ContactModels::TANGENTIAL_HISTORY_OBJECTIVE;

 public:
  SoftbondGranular(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::PairGran *parent, int64_t hash)
      : Base(lmp, parent, hash), lmp_(lmp) {
    // The tangential history model registers its 3 slots right after the bond's 18
    // (ContactModel constructs surface, normal, cohesion, tangential, rolling in turn).
    tangential_offset_ = glue().history_offset() + 18;
    const int expected = kTangentialHistory ? tangential_offset_ + 3 : tangential_offset_;
    if (parent->dnum_pair() != expected)
      lmp->error->all(FLERR, "cohesion softbond: unexpected contact history layout");
  }

  void compute_force(LAMMPS_NS::PairGran *pg, int eflag, int vflag, int addflag) override {
    if (!fast_pass(pg, eflag, vflag, addflag)) {
      Base::compute_force(pg, eflag, vflag, addflag);
      return;
    }
    pg->evflag = pg->vflag_fdotr = 0;
    model().beginPass(sidata_, i_forces_, j_forces_);
    static constexpr std::array<Loop, kVariants> loops =
        loop_table(std::make_integer_sequence<int, kVariants>());
    glue().set_bonds_done_by_loop(true);
    (this->*loops[glue().variant()])(pg);
    glue().set_bonds_done_by_loop(false);
    model().endPass(sidata_, i_forces_, j_forces_);
  }

 private:
  Model &model() { return this->*member_of(access::GranularModelMember<Model>()); }
  BondGlue &glue() { return (model().*member_of(access::CohesionMember<Style>())).glue(); }

  bool fast_pass(LAMMPS_NS::PairGran *pg, int eflag, int vflag, int addflag) {
    LAMMPS_NS::LAMMPS *lmp = lmp_;
    return !eflag && !vflag && pg->computeflag() && pg->shearupdate() && !pg->storeSumDelta() &&
           !pg->storeContactForces() && !pg->storeContactForcesStress() &&
           !pg->store_sum_normal_force() && !pg->fr_pair() && !(pg->cpl() && addflag) &&
           !lmp->atom->shapetype_flag && lmp->atom->sphere_flag && lmp->atom->rmass &&
           pg->listgranhistory && lmp->modify->n_fixes_style("insert/stream/predefined") == 0 &&
           glue().loop_path_ready();
  }

  // The generic loop's treatment of a touching pair (pair_gran_base.h), with relax = 1; the
  // cohesion model does nothing here (set_bonds_done_by_loop), bond() came first.
  [[gnu::noinline]] void touching(LAMMPS_NS::PairGran *pg, int i, int j, double rsq,
                                  double *force_i, double *torque_i, double *force_j,
                                  double *torque_j) {
    LAMMPS_NS::Atom *atom = lmp_->atom;
    LIGGGHTS::ContactModels::SurfacesIntersectData &d = sidata_;
    i_forces_.reset();
    j_forces_.reset();
    const double r = std::sqrt(rsq), rinv = 1.0 / r;
    const double mi = atom->rmass[i], mj = atom->rmass[j];
    double meff = mi * mj / (mi + mj);
    const int freeze = pg->freeze_group_bit();
    if (atom->mask[i] & freeze) meff = mj;
    if (atom->mask[j] & freeze) meff = mi;
    d.r = r;
    d.rinv = rinv;
    d.meff = meff;
    d.mi = mi;
    d.mj = mj;
    for (int a = 0; a < 3; ++a) d.en[a] = d.delta[a] * rinv;
    d.omega_i = atom->omega[i];
    d.omega_j = atom->omega[j];
    model().surfacesIntersect(d, i_forces_, j_forces_);
    model().endSurfacesIntersect(d, 0, i_forces_, j_forces_);
    for (int a = 0; a < 3; ++a) {
      force_i[a] += i_forces_.delta_F[a];
      torque_i[a] += i_forces_.delta_torque[a];
      force_j[a] += j_forces_.delta_F[a];
      torque_j[a] += j_forces_.delta_torque[a];
    }
  }

  // The cohesion part of a pair within the contact distance, touching or not: the bond if
  // bonded; the flag of a broken bond (its record is kept).
  template <int Index>
  void bond(const LoopPass &pass, int i, int j, double ri, double rj, const double delta[3],
            double rsq, double *hist, int *flags, double *force_i, double *torque_i,
            double *force_j, double *torque_j) {
    double *bond = hist + glue().history_offset();
    const double state = bond[0];
    static_assert(offsetof(BondHistory, softened) == sizeof(double), "softened is slot 1");
    if (state == kStateBonded && !pass.collect_bonds && bond[1] == 0.0)
      batcher_.template add<Index>(glue(), pass, i, j, ri, rj, delta, rsq, bond, flags, force_i,
                                   torque_i, force_j, torque_j);
    else if (state == kStateBonded)
      glue().template loop_bonded<Index>(pass, i, j, ri, rj, delta, rsq, hist, flags, force_i,
                                         torque_i, force_j, torque_j);
    else if (state != kStateNone)
      *flags |= LIGGGHTS::ContactModels::CONTACT_COHESION_MODEL;
  }

  // A pair within the contact distance that does not touch, after bond(): the tangential
  // history model's surfacesClose.
  void untouched(double *hist, int *flags) const {
    if (!kTangentialHistory) return;
    *flags &= ~LIGGGHTS::ContactModels::CONTACT_TANGENTIAL_MODEL;
    double *shear = hist + tangential_offset_;
    shear[0] = shear[1] = shear[2] = 0.0;
  }

  // The pass for kernel variant Index, the bond step inlined.
  using Loop = void (SoftbondGranular::*)(LAMMPS_NS::PairGran *);
  template <int... I>
  static constexpr std::array<Loop, kVariants> loop_table(std::integer_sequence<int, I...>) {
    return {&SoftbondGranular::loop<I>...};
  }

  template <int Index>
  [[gnu::flatten]] void loop(LAMMPS_NS::PairGran *pg) {
    LAMMPS_NS::Atom *atom = lmp_->atom;
    double **x = atom->x, **f = atom->f, **torque = atom->torque, **v = atom->v;
    const double *radius = atom->radius;
    const int *type = atom->type;
    const int nlocal = atom->nlocal, dnum = pg->dnum();
    LAMMPS_NS::NeighList *list = pg->list;
    int **first_flags = pg->listgranhistory->firstneigh;
    double **first_hist = pg->listgranhistory->firstdouble;
    const double cdf = lmp_->neighbor->contactDistanceFactor;
    const double close_factor = cdf * cdf;  // as the generic loop rounds it
    LIGGGHTS::ContactModels::SurfacesIntersectData &d = sidata_;
    d.is_wall = false;
    d.area_ratio = 1.0;
    d.computeflag = 1;
    d.shearupdate = 1;
    double ghost_force[3] = {0.0, 0.0, 0.0};  // newton off: forces on ghosts are not kept
    double ghost_torque[3] = {0.0, 0.0, 0.0};
    const LoopPass pass = glue().loop_pass();
    for (int ii = 0; ii < list->inum; ++ii) {
      const int i = list->ilist[ii];
      const double *xi = x[i];
      int *flags = first_flags[i];
      double *hist = first_hist[i];
      const int *jlist = list->firstneigh[i];
      const double ri = radius[i];
      d.i = i;
      d.radi = ri;
      d.v_i = v[i];
      d.itype = type[i];
      const int jnum = list->numneigh[i];
      for (int jj = 0; jj < jnum; ++jj) {
        const int j = jlist[jj] & NEIGHMASK;
        const double delta[3] = {xi[0] - x[j][0], xi[1] - x[j][1], xi[2] - x[j][2]};
        const double rsq = delta[0] * delta[0] + delta[1] * delta[1] + delta[2] * delta[2];
        const double rj = radius[j], radsum = ri + rj;
        if (!(rsq < close_factor * radsum * radsum)) continue;
        double *fj = j < nlocal ? f[j] : ghost_force;
        double *tj = j < nlocal ? torque[j] : ghost_torque;
        double *pair_hist = &hist[dnum * jj];
        bond<Index>(pass, i, j, ri, rj, delta, rsq, pair_hist, &flags[jj], f[i], torque[i], fj, tj);
        const bool touches = rsq < radsum * radsum;
        if (touches) std::copy(delta, delta + 3, d.delta);  // the contact models read d.delta
        if (touches && model().checkSurfaceIntersect(d)) {
          d.j = j;
          d.radj = rj;
          d.rsq = rsq;
          d.radsum = radsum;
          d.contact_flags = &flags[jj];
          d.contact_history = pair_hist;
          d.v_j = v[j];
          d.jtype = type[j];
          touching(pg, i, j, rsq, f[i], torque[i], fj, tj);
        } else {
          untouched(pair_hist, &flags[jj]);
        }
      }
    }
    batcher_.template flush<Index>(glue(), pass);  // before ghost_force goes out of scope
  }

  LAMMPS_NS::LAMMPS *lmp_;
  int tangential_offset_ = 0;
  LIGGGHTS::ContactModels::SurfacesIntersectData sidata_{};
  LIGGGHTS::ContactModels::ForceData i_forces_, j_forces_;
  BondBatcher batcher_;
};

}  // namespace glue
}  // namespace softbond

#endif
