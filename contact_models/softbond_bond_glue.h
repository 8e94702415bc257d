// LIGGGHTS glue of the softbond cohesion model: history slots, settings,
// properties, pair ordering, kinematics, force application, installation,
// break events and the critical-time-step report.  All bond physics is in
// physics/bond_law.h.
#ifndef SOFTBOND_BOND_GLUE_H
#define SOFTBOND_BOND_GLUE_H

#include <mpi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <sstream>
#include <utility>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "contact_interface.h"
#include "contact_model_constants.h"
#include "error.h"
#include "force.h"
#include "neighbor.h"
#include "physics/bond_law.h"
#include "physics/bond_strength_rng.h"
#include "physics/critical_timestep.h"
#include "property_registry.h"
#include "settings.h"
#include "softbond_properties.h"
#include "softbond_runtime.h"
#include "softbond_timestep_guard.h"
#include "update.h"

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

// Per type pair constants of the bond law, prepared once per run.
struct PairParams {
  double modulus_Pa;           // Ebar_c [Pa]
  double inv_stiffness_ratio;  // 1/kappabar [-]
  double radius_multiplier;    // lambdabar [-]
  double beta;                 // moment contribution factor [-]
  double chi;                  // softening coefficient [-]
  double tan_phi;              // tan of the bond friction angle [-]
};

// Kinematics of a pair in the canonical frame (particle 1 = lower atom ID).
struct PairFrame {
  int p1, p2;   // local/ghost indices of particles 1 and 2
  bool i_is_1;  // the framework's i is particle 1
  double r1_m, r2_m;
  double arm1_m;  // |x_c - x1| = R1 + g/2 [m]
  double arm2_m;  // |x_c - x2| = R2 + g/2 [m]
  BondKinematics k;
};

// What the specialised pair loop's bonded pairs read, fetched once per pass instead of once
// per pair (loop_pass()).
struct LoopPass {
  double **x;
  const double *radius;
  const int *tag;
  const int *type;
  double **v;
  double **omega;
  int nlocal;
  double dt_s;
  bool census;         // count or collect intact bonds (SoftbondRuntime)
  bool collect_bonds;  // collect intact bonds (SoftbondRuntime)
};

using BondKernel = BondForces (*)(const BondConstants &, BondHistory &, const BondKinematics &,
                                  Unloading);

// Kernel variants: effects that are off are compiled out of the per-bond step. Bit 4 of the
// index: moments, 3: shearFailure, 2: softening, 1: Coulomb strength, 0: rotation project.
constexpr bool variant_bit(int index, int bit) { return (index >> bit) & 1; }
template <int Index>
constexpr FrameUpdate variant_update() {
  return variant_bit(Index, 0) ? FrameUpdate::Project : FrameUpdate::Exact;
}
inline int variant_index(bool moments, bool shear, bool soften, bool coulomb, bool project) {
  return (moments << 4) | (shear << 3) | (soften << 2) | (coulomb << 1) | int(project);
}
constexpr int kVariants = 32;

template <int Index>
BondForces kernel_instance(const BondConstants &c, BondHistory &h, const BondKinematics &k,
                           Unloading rule) {
  return bond_step<variant_bit(Index, 4), variant_bit(Index, 3), variant_bit(Index, 2),
                   variant_bit(Index, 1), variant_update<Index>()>(c, h, k, rule);
}

template <int... I>
constexpr std::array<BondKernel, kVariants> kernel_table(std::integer_sequence<int, I...>) {
  return {kernel_instance<I>...};
}

// Selects the specialised kernel once at setup.
inline BondKernel select_kernel(int variant) {
  static constexpr std::array<BondKernel, kVariants> table =
      kernel_table(std::make_integer_sequence<int, kVariants>());
  return table[variant];
}

class BondGlue {
 public:
  BondGlue(LAMMPS_NS::LAMMPS *lmp, LIGGGHTS::IContactHistorySetup *hsetup, bool is_wall);

  void register_settings(::Settings &settings);
  void connect(PropertyRegistry &registry);
  void begin_pass();
  void end_pass();

  // One pair evaluation; kn/ks are the point-contact stiffnesses when touching.
  void contact(LIGGGHTS::ContactModels::SurfacesCloseData &d, double kn_point, double ks_point,
               LIGGGHTS::ContactModels::ForceData &i_forces,
               LIGGGHTS::ContactModels::ForceData &j_forces);

  // Fast path of the specialised pair loop (softbond_pair_style.h).
  bool loop_path_ready() const;
  int history_offset() const { return history_offset_; }
  const PairParams &pair_params(int type1, int type2) const {
    return pair_params_[type1 * ntypes1_ + type2];
  }
  int variant() const { return variant_; }
  LoopPass loop_pass() const;
  // While set, the cohesion model skips contact() for touching pairs: the specialised pair loop
  // has done the bond part of each pair itself (loop_bonded) before the contact models run.
  void set_bonds_done_by_loop(bool done) { bonds_done_by_loop_ = done; }
  bool bonds_done_by_loop() const { return bonds_done_by_loop_; }
  // contact() for a bonded pair, touching or not, kernel variant Index (see variant_index);
  // ri, rj are the radii of i and j.
  template <int Index>
  void loop_bonded(const LoopPass &pass, int i, int j, double ri, double rj, const double delta[3],
                   double rsq, double *contact_history, int *contact_flags, double *force_i,
                   double *torque_i, double *force_j, double *torque_j);

 private:
  void connect_properties(PropertyRegistry &registry);
  void choose_kernel();
  void register_contact_distance();
  PairFrame pair_frame(const LIGGGHTS::ContactModels::SurfacesCloseData &d, bool update) const;
  BondConstants constants(const PairFrame &f) const;
  bool try_install(BondHistory &h, const PairFrame &f);
  PairFrame pair_frame(int i, int j, const double delta[3], double rsq, bool update) const;
  static PairFrame loop_frame(const LoopPass &pass, int i, int j, double ri, double rj,
                              const double delta[3], double rsq);
  static PairFrame ordered_frame(const int *tag, int i, int j, double ri, double rj,
                                 const double delta[3], double rsq);
  static void frame_geometry(PairFrame &f, const double delta[3], double rsq);
  static void frame_motion(PairFrame &f, const double *v1, const double *v2, const double *w1,
                           const double *w2, double dt_s);
  BondConstants constants(const PairFrame &f, const int *type) const;
  static void apply(const PairFrame &f, const BondForces &b, double *force_i, double *torque_i,
                    double *force_j, double *torque_j);
  void after_step(const PairFrame &f, const BondForces &b, const BondHistory &h);
  void after_loop_step(const LoopPass &pass, const PairFrame &f, const BondForces &b,
                       const BondHistory &h);
  void book_owned_step(const PairFrame &f, const BondForces &b, const BondHistory &h);
  [[gnu::noinline]] void record_break(const PairFrame &f, const BondForces &b,
                                      const BondHistory &h) const;
  [[gnu::noinline]] void collect_bond(const PairFrame &f, const BondHistory &h) const;

  void add_point_energy(const LIGGGHTS::ContactModels::SurfacesCloseData &d, double kn_point) const;
  bool owns_pair(int i, int j) const;
  bool owns_pair(const LIGGGHTS::ContactModels::SurfacesCloseData &d) const;
  bool owns_pair(const PairFrame &f) const;
  void add_timestep_stiffness(const PairFrame &f, bool bonded, double kn_point, double ks_point);
  void add_wall_timestep_stiffness(const LIGGGHTS::ContactModels::SurfacesCloseData &d,
                                   double kn_point, double ks_point);

  LAMMPS_NS::LAMMPS *lmp_;
  bool is_wall_;
  bool bonds_done_by_loop_ = false;
  int history_offset_ = -1;
  bool moments_ = true, shear_failure_ = true, softening_ = true, elastic_unloading_ = false;
  double dt_safety_ = 0.8;
  bool dt_stop_ = true;  // dtSafetyAction error (true) or warn
  int rotation_ = 0;     // 'rotation': 0 exact (quaternion), 1 project
  BondProperties p_;
  BondKernel kernel_ = nullptr;
  int variant_ = 0;
  std::vector<PairParams> pair_params_;  // (ntypes+1)^2, row-major by type
  int ntypes1_ = 0;                      // ntypes + 1
  SoftbondRuntime *rt_ = &SoftbondRuntime::instance();
  Unloading rule_ = Unloading::Secant;
  TimestepEstimator &dt_estimator_ = TimestepEstimator::shared();
};

}  // namespace glue
}  // namespace softbond

#include "softbond_bond_glue_impl.h"

#endif
