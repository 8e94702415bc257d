// Inline definitions of softbond_bond_glue.h.
#ifndef SOFTBOND_BOND_GLUE_IMPL_H
#define SOFTBOND_BOND_GLUE_IMPL_H

#include <cstddef>
#include <type_traits>

#include "domain.h"

namespace softbond {
namespace glue {

using LIGGGHTS::ContactModels::CONTACT_COHESION_MODEL;
using LIGGGHTS::ContactModels::ForceData;
using LIGGGHTS::ContactModels::SurfacesCloseData;

// History slot names, in BondHistory order.  Every slot is stored in the
// canonical (lower atom ID first) frame, so no slot flips sign for the
// partner: newton flag "0" throughout.
inline const char *const kHistoryNames[18] = {
    "softbond_state",         "softbond_softened",      "softbond_ref_distance",
    "softbond_delta_max",     "softbond_plastic",       "softbond_shear_force_x",
    "softbond_shear_force_y", "softbond_shear_force_z", "softbond_bend_moment_x",
    "softbond_bend_moment_y", "softbond_bend_moment_z", "softbond_twist_moment",
    "softbond_normal_old_x",  "softbond_normal_old_y",  "softbond_normal_old_z",
    "softbond_sigma_c",       "softbond_tau_c",         "softbond_dissipated"};

inline BondGlue::BondGlue(LAMMPS_NS::LAMMPS *lmp, LIGGGHTS::IContactHistorySetup *hsetup,
                          bool is_wall)
    : lmp_(lmp), is_wall_(is_wall) {
  history_offset_ = hsetup->add_history_value(kHistoryNames[0], "0");
  for (int s = 1; s < 18; ++s) hsetup->add_history_value(kHistoryNames[s], "0");
}

// newton pair and the atom style, checked at pair_style once the box
// exists (the atom style is then fixed; newton pair could change only
// through the two-argument 'newton off on', which this check rejects too
// early) and again at init.  The pair_style check is the one that names
// this style: at init, pair gran's own checks of both run before the
// models connect.
inline void check_newton_and_atom_style(LAMMPS_NS::LAMMPS *lmp) {
  if (lmp->force->newton_pair)
    lmp->error->all(FLERR,
                    "cohesion softbond: newton pair = on is not supported; accepted: off "
                    "(use 'newton off'; granular pair styles with contact history need it)");
  LAMMPS_NS::Atom *atom = lmp->atom;
  if (atom->radius_flag && atom->omega_flag && atom->rmass_flag) return;
  std::ostringstream s;
  s << "cohesion softbond: atom_style " << atom->atom_style << " lacks per-atom";
  if (!atom->radius_flag) s << " radius";
  if (!atom->rmass_flag) s << " rmass";
  if (!atom->omega_flag) s << " omega";
  s << "; accepted: an atom style with radius, rmass and omega (atom_style granular or sphere)";
  lmp->error->all(FLERR, s.str().c_str());
}

// dtSafetyAction error|warn, one setting object per Settings.
inline void register_dt_safety_action(::Settings &settings, bool &target) {
  auto &map = access::settings_map(settings);
  ::Setting *&slot = map[DtSafetyActionSetting::kName];
  if (!slot) slot = new DtSafetyActionSetting();
  static_cast<DtSafetyActionSetting *>(slot)->registerTarget(target);
}

// Radius, mass and position of every atom: positive and finite, so that a
// malformed data file (e.g. a diameter that read_data parsed as 0) stops
// here, naming the atom, not later in an unrelated style.
inline void check_atom_values(LAMMPS_NS::LAMMPS *lmp) {
  LAMMPS_NS::Atom *atom = lmp->atom;
  double bad[2] = {HUGE_VAL, 0.0}, first[2];  // lowest bad atom ID, its slot
  for (int i = 0; i < atom->nlocal; ++i) {
    const double r = atom->radius[i], m = atom->rmass[i], *x = atom->x[i];
    const bool ok = std::isfinite(r) && r > 0.0 && std::isfinite(m) && m > 0.0 &&
                    std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]);
    if (!ok && atom->tag[i] < bad[0]) bad[0] = atom->tag[i];
  }
  MPI_Allreduce(bad, first, 1, MPI_DOUBLE, MPI_MIN, lmp->world);
  if (!std::isfinite(first[0])) return;
  std::ostringstream s;
  s << "cohesion softbond: atom " << first[0] << " has a radius, mass or position that is "
    << "zero, negative or not finite";
  const int i = atom->map_style ? atom->map(static_cast<int>(first[0])) : -1;
  if (i >= 0 && i < atom->nlocal)
    s << " (radius " << atom->radius[i] << " m, mass " << atom->rmass[i] << " kg, x "
      << atom->x[i][0] << " " << atom->x[i][1] << " " << atom->x[i][2] << " m)";
  s << "; accepted: radius > 0 m, mass > 0 kg, finite x (a truncated or malformed data file?)";
  lmp->error->all(FLERR, s.str().c_str());
}

inline void BondGlue::register_settings(::Settings &settings) {
  if (!is_wall_ && lmp_->domain->box_exist) check_newton_and_atom_style(lmp_);
  settings.registerOnOff("moments", moments_, true);
  settings.registerOnOff("shearFailure", shear_failure_, true);
  settings.registerOnOff("softening", softening_, true);
  settings.registerOnOff("elasticUnloading", elastic_unloading_, false);
  settings.registerDoubleSetting("dtSafety", dt_safety_, 0.8);
  register_dt_safety_action(settings, dt_stop_);
  register_choice(settings, kCohesionStyle, "rotation", {"exact", "project"}, rotation_, 0);
  if (!is_wall_) register_unknown_keyword_guard(settings, kCohesionStyle);
}

// Optional per type pair property: connected if defined, else a constant.
class OptionalPairProperty {
 public:
  double **get(PropertyRegistry &registry, const char *name, double fallback, int ntypes);

 private:
  std::vector<double> storage_;
  std::vector<double *> rows_;
};

template <const char *Name>
double **optional_pair_property(PropertyRegistry &registry, double fallback, const char *unit,
                                const Range &range) {
  static OptionalPairProperty holder;
  LAMMPS_NS::LAMMPS *lmp = registry.getLAMMPS();
  const int n = lmp->atom->ntypes;
  if (!lmp->modify->find_fix_property(Name, "property/global", "peratomtypepair", n, n,
                                      kCohesionStyle, false)) {
    return holder.get(registry, Name, fallback, n);
  }
  double **target = nullptr;
  connect_pair_property<Name>(registry, target, kCohesionStyle, unit, range);
  return target;
}

inline double **OptionalPairProperty::get(PropertyRegistry &, const char *, double fallback,
                                          int ntypes) {
  const int n = ntypes + 1;
  storage_.assign(n * n, fallback);
  rows_.resize(n);
  for (int a = 0; a < n; ++a) rows_[a] = &storage_[a * n];
  return rows_.data();
}

inline void BondGlue::connect_properties(PropertyRegistry &r) {
  const char *s = kCohesionStyle;
  connect_pair_property<kBondModulus>(r, p_.modulus_Pa, s, "Pa", positive());
  connect_pair_property<kBondStiffnessRatio>(r, p_.stiffness_ratio, s, "-", positive());
  connect_pair_property<kBondTensileStrength>(r, p_.sigma_mean_Pa, s, "Pa", positive());
  connect_pair_property<kBondTensileStrengthSD>(r, p_.sigma_sd_Pa, s, "Pa", non_negative());
  connect_pair_property<kBondShearStrength>(r, p_.tau_mean_Pa, s, "Pa", positive());
  connect_pair_property<kBondShearStrengthSD>(r, p_.tau_sd_Pa, s, "Pa", non_negative());
  connect_pair_property<kBondSoftening>(r, p_.chi, s, "-", non_negative());
  p_.radius_multiplier = optional_pair_property<kBondRadiusMultiplier>(r, 1.0, "-", positive());
  p_.beta = optional_pair_property<kBondMomentFactor>(r, 1.0, "-", closed(0.0, 1.0));
  p_.friction_angle_deg =
      optional_pair_property<kBondFrictionAngle>(r, 0.0, "deg", {0.0, true, 89.0, "[0, 89]"});
}

inline void BondGlue::connect(PropertyRegistry &registry) {
  if (is_wall_) return;
  check_newton_and_atom_style(lmp_);
  check_atom_values(lmp_);
  if (!(dt_safety_ > 0.0 && dt_safety_ <= 2.0)) {
    std::ostringstream s;
    s << "cohesion softbond: dtSafety = " << dt_safety_
      << " is out of range; accepted range (0, 2]";
    lmp_->error->all(FLERR, s.str().c_str());
  }
  connect_properties(registry);
  choose_kernel();
  register_contact_distance();
  dt_estimator_.arm(dt_safety_, dt_stop_);
  ensure_guard_fix(lmp_);
}

inline void BondGlue::choose_kernel() {
  const int n = lmp_->atom->ntypes;
  bool any_chi = false, any_phi = false;
  for (int a = 1; a <= n; ++a)
    for (int b = 1; b <= n; ++b) {
      any_chi = any_chi || p_.chi[a][b] > 0.0;
      any_phi = any_phi || p_.friction_angle_deg[a][b] > 0.0;
    }
  ntypes1_ = n + 1;
  pair_params_.assign(ntypes1_ * ntypes1_, PairParams{});
  for (int a = 1; a <= n; ++a)
    for (int b = 1; b <= n; ++b)
      pair_params_[a * ntypes1_ + b] = {p_.modulus_Pa[a][b],
                                        1.0 / p_.stiffness_ratio[a][b],
                                        p_.radius_multiplier[a][b],
                                        p_.beta[a][b],
                                        p_.chi[a][b],
                                        std::tan(p_.friction_angle_deg[a][b] * kDegToRad)};
  const int variant = variant_index(moments_, shear_failure_, softening_ && any_chi,
                                    shear_failure_ && any_phi, rotation_ == 1);
  kernel_ = select_kernel(variant);
  variant_ = variant;
  rule_ = elastic_unloading_ ? Unloading::Elastic : Unloading::Secant;
}

// Largest stretch an intact bond reaches is delta_c = sigma_c (1+chi)(R1+R2)/Ebar
// (Eq. 3), with sigma_c at most mean + kMaxStrengthSigmas sd; the pair must
// stay inside the neighbour range until then (model-spec.md §6.3).
inline void BondGlue::register_contact_distance() {
  const int n = lmp_->atom->ntypes;
  double stretch = 0.0;
  for (int a = 1; a <= n; ++a)
    for (int b = 1; b <= n; ++b) {
      const double sigma = p_.sigma_mean_Pa[a][b] + kMaxStrengthSigmas * p_.sigma_sd_Pa[a][b];
      const double chi = softening_ ? p_.chi[a][b] : 0.0;
      stretch = std::max(stretch, sigma * (1.0 + chi) / p_.modulus_Pa[a][b]);
    }
  const double margin = 0.01;  // round-off and one step of overshoot [-]
  lmp_->neighbor->register_contact_dist_factor(1.0 + SoftbondRuntime::kMaxGapFactor + stretch +
                                               margin);
}

inline void BondGlue::begin_pass() {
  if (is_wall_) return;
  SoftbondRuntime &rt = SoftbondRuntime::instance();
  if (rt.count_bonds) rt.bonds_intact = rt.bonds_softening = 0;
  if (rt.install.pending) rt.installed_last = 0;
  if (rt.sum_energy) rt.bond_elastic_J = rt.point_elastic_J = 0.0;
  dt_estimator_.begin_if_armed(lmp_->atom->nmax);
}

inline void BondGlue::end_pass() {
  if (is_wall_) return;
  SoftbondRuntime &rt = SoftbondRuntime::instance();
  if (rt.install.pending) {
    rt.install.pending = false;
    int64_t local = rt.installed_last, total = 0;
    MPI_Allreduce(&local, &total, 1, MPI_LONG_LONG, MPI_SUM, lmp_->world);
    rt.installed_last = total;
    if (lmp_->comm->me == 0) {
      std::ostringstream s;
      s << "fix softbond/install: installed " << total << " bonds (gap factor "
        << rt.install.gap_factor << ", seed " << rt.install.seed << ")\n";
      if (lmp_->screen) fputs(s.str().c_str(), lmp_->screen);
      if (lmp_->logfile) fputs(s.str().c_str(), lmp_->logfile);
    }
  }
}

inline bool BondGlue::owns_pair(int i, int j) const {
  // newton off: a pair straddling two ranks is computed on both; count it
  // on one (liggghts-extension-notes.md, "MPI").
  return j < lmp_->atom->nlocal || lmp_->atom->tag[i] < lmp_->atom->tag[j];
}

inline bool BondGlue::owns_pair(const SurfacesCloseData &d) const { return owns_pair(d.i, d.j); }

inline bool BondGlue::owns_pair(const PairFrame &f) const {
  return f.i_is_1 ? owns_pair(f.p1, f.p2) : owns_pair(f.p2, f.p1);
}

inline PairFrame BondGlue::pair_frame(const SurfacesCloseData &d, bool update) const {
  return pair_frame(d.i, d.j, d.delta, d.rsq, update);
}

// delta = x_i - x_j, rsq = |delta|^2 as the pair loop computed them.
inline PairFrame BondGlue::pair_frame(int i, int j, const double delta[3], double rsq,
                                      bool update) const {
  LAMMPS_NS::Atom *atom = lmp_->atom;
  PairFrame f = ordered_frame(atom->tag, i, j, atom->radius[i], atom->radius[j], delta, rsq);
  if (!update) {
    zero3(f.k.dshear_m);
    zero3(f.k.dtheta_rad);
    f.k.spin_rad = 0.0;
    return f;
  }
  frame_motion(f, atom->v[f.p1], atom->v[f.p2], atom->omega[f.p1], atom->omega[f.p2],
               lmp_->update->dt);
  return f;
}

// pair_frame() with what the pass fetched once and the radii the pair loop read.
inline PairFrame BondGlue::loop_frame(const LoopPass &pass, int i, int j, double ri, double rj,
                                      const double delta[3], double rsq) {
  PairFrame f = ordered_frame(pass.tag, i, j, ri, rj, delta, rsq);
  frame_motion(f, pass.v[f.p1], pass.v[f.p2], pass.omega[f.p1], pass.omega[f.p2], pass.dt_s);
  return f;
}

// Canonical order (particle 1 = lower atom ID) and geometry of the pair i, j of radii ri, rj.
inline PairFrame BondGlue::ordered_frame(const int *tag, int i, int j, double ri, double rj,
                                         const double delta[3], double rsq) {
  PairFrame f;
  f.i_is_1 = tag[i] < tag[j];
  f.p1 = f.i_is_1 ? i : j;
  f.p2 = f.i_is_1 ? j : i;
  f.r1_m = f.i_is_1 ? ri : rj;
  f.r2_m = f.i_is_1 ? rj : ri;
  frame_geometry(f, delta, rsq);
  return f;
}

// Distance, unit normal n = (x2 - x1)/|x2 - x1| and lever arms, with f.i_is_1, r1 and r2 set.
inline void BondGlue::frame_geometry(PairFrame &f, const double delta[3], double rsq) {
  const double sign = f.i_is_1 ? -1.0 : 1.0;  // delta = x_i - x_j; x2 - x1 = sign*delta
  const double dist = std::sqrt(rsq);
  const double scale = sign / dist;
  BondKinematics &k = f.k;
  k.distance_m = dist;
  for (int a = 0; a < 3; ++a) k.normal[a] = scale * delta[a];
  const double half_gap = 0.5 * (dist - f.r1_m - f.r2_m);
  f.arm1_m = f.r1_m + half_gap;
  f.arm2_m = f.r2_m + half_gap;
}

// Increments of one step from the velocities and spins of particles 1 and 2.
inline void BondGlue::frame_motion(PairFrame &f, const double *v1, const double *v2,
                                   const double *w1, const double *w2, double dt) {
  BondKinematics &k = f.k;
  // v_c = (v2 + w2 x (x_c - x2)) - (v1 + w1 x (x_c - x1)), x_c - x1 = arm1 n, x_c - x2 = -arm2 n
  double w1n[3], w2n[3], dv[3];
  cross3(w1, k.normal, w1n);
  cross3(w2, k.normal, w2n);
  for (int a = 0; a < 3; ++a) dv[a] = (v2[a] - f.arm2_m * w2n[a]) - (v1[a] + f.arm1_m * w1n[a]);
  const double dvn = dot3(dv, k.normal);
  for (int a = 0; a < 3; ++a) {
    k.dshear_m[a] = (dv[a] - dvn * k.normal[a]) * dt;
    k.dtheta_rad[a] = (w2[a] - w1[a]) * dt;
  }
  double wsum[3] = {w1[0] + w2[0], w1[1] + w2[1], w1[2] + w2[2]};
  k.spin_rad = 0.5 * dot3(wsum, k.normal) * dt;
}

inline BondConstants BondGlue::constants(const PairFrame &f) const {
  return constants(f, lmp_->atom->type);
}

inline BondConstants BondGlue::constants(const PairFrame &f, const int *type) const {
  const PairParams &q = pair_params_[type[f.p1] * ntypes1_ + type[f.p2]];
  return bond_constants_prepared(q.radius_multiplier * std::min(f.r1_m, f.r2_m), f.r1_m + f.r2_m,
                                 q.modulus_Pa, q.inv_stiffness_ratio, q.beta, q.chi, q.tan_phi);
}

inline bool BondGlue::try_install(BondHistory &h, const PairFrame &f) {
  BondInstallRequest &req = SoftbondRuntime::instance().install;
  LAMMPS_NS::Atom *atom = lmp_->atom;
  if (!(atom->mask[f.p1] & req.groupbit) || !(atom->mask[f.p2] & req.groupbit)) return false;
  const double gap = f.k.distance_m - f.r1_m - f.r2_m;
  req.min_gap_ratio = std::min(req.min_gap_ratio, gap / (0.5 * (f.r1_m + f.r2_m)));  // for errors
  if (gap > req.gap_factor * 0.5 * (f.r1_m + f.r2_m)) return false;  // spec §7.2 step 5
  const int t1 = atom->type[f.p1], t2 = atom->type[f.p2];
  const int id1 = atom->tag[f.p1], id2 = atom->tag[f.p2];
  const double sigma =
      bond_gaussian_draw(req.seed, id1, id2, 0, p_.sigma_mean_Pa[t1][t2], p_.sigma_sd_Pa[t1][t2]);
  const double tau =
      bond_gaussian_draw(req.seed, id1, id2, 1, p_.tau_mean_Pa[t1][t2], p_.tau_sd_Pa[t1][t2]);
  bond_install(h, f.k.distance_m, f.k.normal, sigma, tau);
  return true;
}

// F2 on particle 2, F1 = -F2; T2 = (x_c - x2) x F2 + M, T1 = (x_c - x1) x F1 - M.
// Added to the force and torque of the pair loop's i and j.
inline void BondGlue::apply(const PairFrame &f, const BondForces &b, double *force_i,
                            double *torque_i, double *force_j, double *torque_j) {
  const double *n = f.k.normal;
  double nxf[3];
  cross3(n, b.force_on_2_N, nxf);
  double *f1 = f.i_is_1 ? force_i : force_j, *t1 = f.i_is_1 ? torque_i : torque_j;
  double *f2 = f.i_is_1 ? force_j : force_i, *t2 = f.i_is_1 ? torque_j : torque_i;
  for (int a = 0; a < 3; ++a) {
    f2[a] += b.force_on_2_N[a];
    f1[a] -= b.force_on_2_N[a];
    t2[a] += -f.arm2_m * nxf[a] + b.moment_Nm[a];
    t1[a] += -f.arm1_m * nxf[a] - b.moment_Nm[a];
  }
}

inline void BondGlue::record_break(const PairFrame &f, const BondForces &b,
                                   const BondHistory &h) const {
  LAMMPS_NS::Atom *atom = lmp_->atom;
  BreakEvent e;
  e.step = lmp_->update->ntimestep;
  e.time_s =
      lmp_->update->atime + (lmp_->update->ntimestep - lmp_->update->atimestep) * lmp_->update->dt;
  e.id1 = atom->tag[f.p1];
  e.id2 = atom->tag[f.p2];
  e.mode = b.broke == BondBreak::Tensile ? 1 : 2;
  for (int a = 0; a < 3; ++a) {
    e.normal[a] = f.k.normal[a];
    e.position_m[a] = atom->x[f.p1][a] + f.arm1_m * f.k.normal[a];
  }
  const int t1 = atom->type[f.p1], t2 = atom->type[f.p2];
  e.radius_m = p_.radius_multiplier[t1][t2] * std::min(f.r1_m, f.r2_m);
  e.sigma_c_Pa = h.sigma_c_Pa;
  e.tau_c_Pa = h.tau_c_Pa;
  e.info = b.info;
  SoftbondRuntime::instance().breaks.push_back(e);
}

inline void BondGlue::add_timestep_stiffness(const PairFrame &f, bool bonded, double kn_point,
                                             double ks_point) {
  double kt = kn_point, kr1 = ks_point * f.r1_m * f.r1_m, kr2 = ks_point * f.r2_m * f.r2_m;
  if (bonded) {
    const BondConstants c = constants(f);
    kt += c.kn_N_per_m;
    const double kr = std::max(c.bend_Nm_per_rad, c.twist_Nm_per_rad);
    kr1 += kr + c.ks_N_per_m * f.r1_m * f.r1_m;
    kr2 += kr + c.ks_N_per_m * f.r2_m * f.r2_m;
  }
  const int nlocal = lmp_->atom->nlocal;
  if (f.p1 < nlocal) dt_estimator_.add(f.p1, kt, kr1);
  if (f.p2 < nlocal) dt_estimator_.add(f.p2, kt, kr2);
}

// A touching wall contact of local atom i: kn = pi R E_c, rotational ks R^2.
inline void BondGlue::add_wall_timestep_stiffness(const SurfacesCloseData &d, double kn_point,
                                                  double ks_point) {
  if (!dt_estimator_.active() || !(kn_point > 0.0) || d.i >= lmp_->atom->nlocal) return;
  const double r = lmp_->atom->radius[d.i];
  dt_estimator_.add(d.i, kn_point, ks_point * r * r);
}

inline void BondGlue::contact(SurfacesCloseData &d, double kn_point, double ks_point,
                              ForceData &i_forces, ForceData &j_forces) {
  if (is_wall_) return add_wall_timestep_stiffness(d, kn_point, ks_point);
  if (!d.contact_history) return;
  double *slot = &d.contact_history[history_offset_];
  SoftbondRuntime &rt = *rt_;
  if (rt.sum_energy && kn_point > 0.0 && owns_pair(d)) add_point_energy(d, kn_point);
  static_assert(offsetof(BondHistory, state) == 0, "state is the first history slot");
  const double state = slot[0];
  const bool install = state == kStateNone && rt.install.pending;
  if (state != kStateBonded && !install) {
    // Never bonded, or broken: a broken bond keeps its record (and so never
    // re-forms) while the pair stays in range.
    if (state != kStateNone && d.contact_flags) *d.contact_flags |= CONTACT_COHESION_MODEL;
    if (dt_estimator_.active() && kn_point > 0.0)
      add_timestep_stiffness(pair_frame(d, false), false, kn_point, ks_point);
    return;
  }
  const bool update = d.computeflag && d.shearupdate;
  const PairFrame f = pair_frame(d, update);
  BondHistory h;
  if (install) {
    if (!try_install(h, f)) return;
    if (owns_pair(d)) ++rt.installed_last;
  } else {
    std::memcpy(&h, slot, sizeof(BondHistory));
  }
  if (d.contact_flags) *d.contact_flags |= CONTACT_COHESION_MODEL;
  if (dt_estimator_.active()) add_timestep_stiffness(f, true, kn_point, ks_point);
  const BondConstants c = constants(f);
  const BondForces b = kernel_(c, h, f.k, rule_);
  std::memcpy(slot, &h, sizeof(BondHistory));
  if (rt.sum_energy && b.broke == BondBreak::None && owns_pair(d))
    rt.bond_elastic_J +=
        bond_elastic_energy_J(c, h, f.k.distance_m - h.ref_distance_m, b.normal_force_N);
  apply(f, b, i_forces.delta_F, i_forces.delta_torque, j_forces.delta_F, j_forces.delta_torque);
  d.has_force_update = true;
  after_step(f, b, h);
}

// Break records and bond census of one bonded pair evaluation.
inline void BondGlue::after_step(const PairFrame &f, const BondForces &b, const BondHistory &h) {
  const SoftbondRuntime &rt = *rt_;
  if (b.broke == BondBreak::None && !rt.count_bonds && !rt.collect_bonds) return;
  if (owns_pair(f)) book_owned_step(f, b, h);
}

// after_step() of the specialised pair loop, with the runtime flags of the pass.
inline void BondGlue::after_loop_step(const LoopPass &pass, const PairFrame &f, const BondForces &b,
                                      const BondHistory &h) {
  if (b.broke == BondBreak::None && !pass.census) return;
  // owns_pair(i, j) for the loop's local i: j local, or i the lower ID (i is 1).
  if (f.i_is_1 || f.p1 < pass.nlocal) book_owned_step(f, b, h);
}

inline void BondGlue::book_owned_step(const PairFrame &f, const BondForces &b,
                                      const BondHistory &h) {
  SoftbondRuntime &rt = *rt_;
  if (b.broke != BondBreak::None) {
    if (rt.record_breaks) record_break(f, b, h);
    return;
  }
  if (rt.count_bonds) {
    ++rt.bonds_intact;
    if (h.softened != 0.0) ++rt.bonds_softening;
  }
  if (rt.collect_bonds) collect_bond(f, h);
}

inline bool BondGlue::loop_path_ready() const {
  const SoftbondRuntime &rt = *rt_;
  return !is_wall_ && kernel_ && !dt_estimator_.busy() && !rt.install.pending && !rt.sum_energy;
}

inline LoopPass BondGlue::loop_pass() const {
  const LAMMPS_NS::Atom *atom = lmp_->atom;
  const SoftbondRuntime &rt = *rt_;
  return {atom->x,         atom->radius,     atom->tag,
          atom->type,      atom->v,          atom->omega,
          atom->nlocal,    lmp_->update->dt, rt.count_bonds || rt.collect_bonds,
          rt.collect_bonds};
}

// contact() for a bonded pair (kinematics updated; the point-contact stiffnesses enter only the
// energy sum and the time-step estimate, both off while loop_path_ready()), called by the
// specialised pair loop (softbond_pair_style.h) with the forces and torques of i and j to add to.
template <int Index>
inline void BondGlue::loop_bonded(const LoopPass &pass, int i, int j, double ri, double rj,
                                  const double delta[3], double rsq, double *contact_history,
                                  int *contact_flags, double *force_i, double *torque_i,
                                  double *force_j, double *torque_j) {
  // The 18 history doubles updated in place, no copy: BondHistory is 18 doubles without
  // padding (static_assert in bond_history.h), and every access to it is a double access.
  static_assert(std::is_standard_layout<BondHistory>::value, "BondHistory: plain doubles");
  BondHistory &h = *reinterpret_cast<BondHistory *>(contact_history + history_offset_);
  const PairFrame f = loop_frame(pass, i, j, ri, rj, delta, rsq);
  *contact_flags |= CONTACT_COHESION_MODEL;
  const BondConstants c = constants(f, pass.type);
  const BondForces b = kernel_instance<Index>(c, h, f.k, rule_);
  apply(f, b, force_i, torque_i, force_j, torque_j);
  after_loop_step(pass, f, b, h);
}

// Normal spring of a touching point contact: kn overlap^2 / 2 [J].
inline void BondGlue::add_point_energy(const SurfacesCloseData &d, double kn_point) const {
  const double overlap = d.radsum - std::sqrt(d.rsq);
  if (overlap > 0.0)
    SoftbondRuntime::instance().point_elastic_J += 0.5 * kn_point * overlap * overlap;
}

inline void BondGlue::collect_bond(const PairFrame &f, const BondHistory &h) const {
  LAMMPS_NS::Atom *atom = lmp_->atom;
  BondSegment s;
  s.id1 = atom->tag[f.p1];
  s.id2 = atom->tag[f.p2];
  for (int a = 0; a < 3; ++a) {
    s.x1_m[a] = atom->x[f.p1][a];
    s.x2_m[a] = atom->x[f.p2][a];
  }
  s.softened = h.softened;
  const BondConstants c = constants(f);
  const double f_max = h.sigma_c_Pa * c.area_m2;
  const double chi = softening_ ? c.chi : 0.0;
  s.damage = h.softened != 0.0
                 ? 1.0 - normal_envelope_N(h.delta_max_m, f_max, c.kn_N_per_m, chi) / f_max
                 : 0.0;
  SoftbondRuntime::instance().bonds.push_back(s);
}

}  // namespace glue
}  // namespace softbond

#endif
