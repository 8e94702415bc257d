// LIGGGHTS glue of the softbond cohesion model: its pair_style keywords, its fix
// property/global values, the checks of the scene, and the constants it hands to the bond
// store fix (fixes/fix_softbond_bonds.h), which computes every bond. In the pair loop the
// model itself only adds what a touching point contact contributes to the time-step estimate
// and to the energy sum (doc/ARCHITECTURE.md).
#ifndef SOFTBOND_BOND_GLUE_H
#define SOFTBOND_BOND_GLUE_H

#include <mpi.h>

#include <cmath>
#include <sstream>
#include <vector>

#include "atom.h"
#include "contact_interface.h"
#include "domain.h"
#include "error.h"
#include "fix_softbond_bonds.h"
#include "force.h"
#include "modify.h"
#include "neighbor.h"
#include "property_registry.h"
#include "settings.h"
#include "softbond_bond_config.h"
#include "softbond_properties.h"
#include "softbond_timestep_guard.h"

namespace softbond {
namespace glue {

inline constexpr char kBondModulus[] = "bondModulus";
inline constexpr char kBondStiffnessRatio[] = "bondStiffnessRatio";
inline constexpr char kBondTensileStrength[] = "bondTensileStrength";
inline constexpr char kBondTensileStrengthSD[] = "bondTensileStrengthSD";
inline constexpr char kBondShearStrength[] = "bondShearStrength";
inline constexpr char kBondShearStrengthSD[] = "bondShearStrengthSD";
inline constexpr char kBondSoftening[] = "bondSofteningCoefficient";
inline constexpr char kBondRadiusMultiplier[] = "bondRadiusMultiplier";
inline constexpr char kBondMomentFactor[] = "bondMomentFactor";
inline constexpr char kBondFrictionAngle[] = "bondFrictionAngle";

constexpr const char *kCohesionStyle = "cohesion softbond";
// A friction spring restarts from zero when its contact opens, as a bonded pair's does when the
// bond breaks and the particles part. LIGGGHTS's tangential models zero their history in
// surfacesClose, which the pair loop calls only for pairs within contactDistanceFactor x
// (R1 + R2). A band of 0.1 % is more than any pair opens in one step (that would take
// 0.001 (R1 + R2)/dt of relative speed, 20 m/s for 2 mm spheres at dt = 1e-7 s, far above the
// speeds of a laboratory test), so every opening contact passes through it [-]. A wider band
// would only call LIGGGHTS's surfacesClose for more pairs.
constexpr double kFrictionResetBand = 1.001;
constexpr double kDegToRad = kPi / 180.0;  // [rad/deg]

// Per type pair bond parameters, connected from fix property/global.
struct BondProperties {
  double **modulus_Pa = nullptr;
  double **stiffness_ratio = nullptr;
  double **sigma_mean_Pa = nullptr;
  double **sigma_sd_Pa = nullptr;
  double **tau_mean_Pa = nullptr;
  double **tau_sd_Pa = nullptr;
  double **chi = nullptr;
  double **radius_multiplier = nullptr;
  double **beta = nullptr;
  double **friction_angle_deg = nullptr;
};

// newton pair and the atom style, checked at pair_style once the box exists (the atom style
// is then fixed; newton pair could change only through the two-argument 'newton off on', which
// this check rejects too early) and again at init. The pair_style check is the one that names
// this style: at init, pair gran's own checks of both run before the models connect.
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

// Radius, mass and position of every atom: positive and finite, so that a malformed data file
// (e.g. a diameter that read_data parsed as 0) stops here, naming the atom, not later in an
// unrelated style.
inline void check_atom_values(LAMMPS_NS::LAMMPS *lmp) {
  LAMMPS_NS::Atom *atom = lmp->atom;
  double bad = HUGE_VAL, first = HUGE_VAL;  // lowest bad atom ID
  for (int i = 0; i < atom->nlocal; ++i) {
    const double r = atom->radius[i], m = atom->rmass[i], *x = atom->x[i];
    const bool ok = std::isfinite(r) && r > 0.0 && std::isfinite(m) && m > 0.0 &&
                    std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]);
    if (!ok && atom->tag[i] < bad) bad = atom->tag[i];
  }
  MPI_Allreduce(&bad, &first, 1, MPI_DOUBLE, MPI_MIN, lmp->world);
  if (!std::isfinite(first)) return;
  std::ostringstream s;
  s << "cohesion softbond: atom " << first << " has a radius, mass or position that is "
    << "zero, negative or not finite";
  const int i = atom->map_style ? atom->map(static_cast<int>(first)) : -1;
  if (i >= 0 && i < atom->nlocal)
    s << " (radius " << atom->radius[i] << " m, mass " << atom->rmass[i] << " kg, x "
      << atom->x[i][0] << " " << atom->x[i][1] << " " << atom->x[i][2] << " m)";
  s << "; accepted: radius > 0 m, mass > 0 kg, finite x (a truncated or malformed data file?)";
  lmp->error->all(FLERR, s.str().c_str());
}

// Optional per type pair property: connected if defined, else a constant.
class OptionalPairProperty {
 public:
  double **get(double fallback, int ntypes) {
    const int n = ntypes + 1;
    storage_.assign(n * n, fallback);
    rows_.resize(n);
    for (int a = 0; a < n; ++a) rows_[a] = &storage_[a * n];
    return rows_.data();
  }

 private:
  std::vector<double> storage_;
  std::vector<double *> rows_;
};

template <const char *Name>
double **optional_pair_property(PropertyRegistry &registry, OptionalPairProperty &holder,
                                double fallback, const char *unit, const Range &range) {
  LAMMPS_NS::LAMMPS *lmp = registry.getLAMMPS();
  const int n = lmp->atom->ntypes;
  if (!lmp->modify->find_fix_property(Name, "property/global", "peratomtypepair", n, n,
                                      kCohesionStyle, false))
    return holder.get(fallback, n);
  double **target = nullptr;
  connect_pair_property<Name>(registry, target, kCohesionStyle, unit, range);
  return target;
}

class BondGlue {
 public:
  BondGlue(LAMMPS_NS::LAMMPS *lmp, bool is_wall) : lmp_(lmp), is_wall_(is_wall) {}

  void register_settings(::Settings &settings) {
    if (!is_wall_ && lmp_->domain->box_exist) {
      check_newton_and_atom_style(lmp_);
      FixSoftbondBonds::ensure(lmp_);  // takes its bonds from a restart file right away
    }
    settings.registerOnOff("moments", moments_, true);
    settings.registerOnOff("shearFailure", shear_failure_, true);
    settings.registerOnOff("softening", softening_, true);
    settings.registerOnOff("elasticUnloading", elastic_unloading_, false);
    settings.registerDoubleSetting("dtSafety", dt_safety_, 0.8);
    register_dt_safety_action(settings, dt_stop_);
    register_choice(settings, kCohesionStyle, "rotation", {"exact", "project"}, rotation_, 0);
    if (!is_wall_) register_unknown_keyword_guard(settings, kCohesionStyle);
  }

  // At every run's init: checks, properties, the store's constants, the time-step check.
  void connect(PropertyRegistry &registry) {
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
    lmp_->neighbor->register_contact_dist_factor(kFrictionResetBand);
    store_ = FixSoftbondBonds::ensure(lmp_);
    store_->configure(model_config());
    store_->timestep_estimator().arm(dt_safety_, dt_stop_);
    ensure_guard_fix(lmp_);
  }

  // A touching contact of i and j (kn, ks its point-contact stiffnesses): its share of the
  // time-step estimate and of the point-contact energy, when either is being summed.
  void touching(const LIGGGHTS::ContactModels::SurfacesIntersectData &d) {
    FixSoftbondBonds *store = store_ ? store_ : (store_ = FixSoftbondBonds::find(lmp_));
    if (!store) return;
    if (store->timestep_estimator().active() && d.kn > 0.0) add_timestep_stiffness(*store, d);
    if (!is_wall_ && store->sum_energy() && owns_pair(d.i, d.j)) {
      const double overlap = d.radsum - std::sqrt(d.rsq);
      if (overlap > 0.0) store->add_point_energy(0.5 * d.kn * overlap * overlap);
    }
  }

 private:
  // newton off: a pair straddling two ranks is computed on both; it is counted on the rank of
  // its local i when j is local too, or when i has the lower atom ID.
  bool owns_pair(int i, int j) const {
    return j < lmp_->atom->nlocal || lmp_->atom->tag[i] < lmp_->atom->tag[j];
  }

  void connect_properties(PropertyRegistry &r) {
    const char *s = kCohesionStyle;
    connect_pair_property<kBondModulus>(r, p_.modulus_Pa, s, "Pa", positive());
    connect_pair_property<kBondStiffnessRatio>(r, p_.stiffness_ratio, s, "-", positive());
    connect_pair_property<kBondTensileStrength>(r, p_.sigma_mean_Pa, s, "Pa", positive());
    connect_pair_property<kBondTensileStrengthSD>(r, p_.sigma_sd_Pa, s, "Pa", non_negative());
    connect_pair_property<kBondShearStrength>(r, p_.tau_mean_Pa, s, "Pa", positive());
    connect_pair_property<kBondShearStrengthSD>(r, p_.tau_sd_Pa, s, "Pa", non_negative());
    connect_pair_property<kBondSoftening>(r, p_.chi, s, "-", non_negative());
    p_.radius_multiplier =
        optional_pair_property<kBondRadiusMultiplier>(r, lambda_, 1.0, "-", positive());
    p_.beta = optional_pair_property<kBondMomentFactor>(r, beta_, 1.0, "-", closed(0.0, 1.0));
    p_.friction_angle_deg = optional_pair_property<kBondFrictionAngle>(
        r, phi_, 0.0, "deg", {0.0, true, 89.0, "[0, 89]"});
  }

  BondModelConfig model_config() const {
    BondModelConfig c;
    const int n = lmp_->atom->ntypes;
    c.ntypes = n;
    c.pairs.assign((n + 1) * (n + 1), BondPairParams{});
    bool any_chi = false, any_phi = false;
    for (int a = 1; a <= n; ++a)
      for (int b = 1; b <= n; ++b) {
        any_chi = any_chi || p_.chi[a][b] > 0.0;
        any_phi = any_phi || p_.friction_angle_deg[a][b] > 0.0;
        c.pairs[a * (n + 1) + b] = {p_.modulus_Pa[a][b],
                                    1.0 / p_.stiffness_ratio[a][b],
                                    p_.radius_multiplier[a][b],
                                    p_.beta[a][b],
                                    p_.chi[a][b],
                                    std::tan(p_.friction_angle_deg[a][b] * kDegToRad),
                                    p_.sigma_mean_Pa[a][b],
                                    p_.sigma_sd_Pa[a][b],
                                    p_.tau_mean_Pa[a][b],
                                    p_.tau_sd_Pa[a][b]};
      }
    c.variant = variant_index(moments_, shear_failure_, softening_ && any_chi,
                              shear_failure_ && any_phi, rotation_ == 1);
    c.rule = elastic_unloading_ ? Unloading::Elastic : Unloading::Secant;
    c.softening = softening_;
    c.dt_safety = dt_safety_;
    c.dt_stop = dt_stop_;
    return c;
  }

  // Point-contact stiffness on the local atoms of a touching contact: kn translational,
  // ks R^2 rotational (a wall contact: atom i only).
  void add_timestep_stiffness(FixSoftbondBonds &store,
                              const LIGGGHTS::ContactModels::SurfacesIntersectData &d) const {
    TimestepEstimator &e = store.timestep_estimator();
    const int nlocal = lmp_->atom->nlocal;
    const double *radius = lmp_->atom->radius;
    if (d.i < nlocal) e.add(d.i, d.kn, d.kt * radius[d.i] * radius[d.i]);
    if (!d.is_wall && d.j < nlocal) e.add(d.j, d.kn, d.kt * radius[d.j] * radius[d.j]);
  }

  LAMMPS_NS::LAMMPS *lmp_;
  bool is_wall_;
  FixSoftbondBonds *store_ = nullptr;
  bool moments_ = true, shear_failure_ = true, softening_ = true, elastic_unloading_ = false;
  double dt_safety_ = 0.8;
  bool dt_stop_ = true;  // dtSafetyAction error (true) or warn
  int rotation_ = 0;     // 'rotation': 0 exact (quaternion), 1 project
  BondProperties p_;
  OptionalPairProperty lambda_, beta_, phi_;
};

}  // namespace glue
}  // namespace softbond

#endif
