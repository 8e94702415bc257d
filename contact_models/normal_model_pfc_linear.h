// Normal model "pfc/linear": the linear, no-tension point contact of PFC's
// parallel-bond model with the deformability stiffness (doc/model.md §2).
//
//   pair_style gran model pfc/linear tangential history [cohesion softbond ...]
//
// Properties (fix property/global, peratomtypepair):
//   pfcContactModulus   E_c [Pa]  > 0   kn = pi min(R1,R2)^2 E_c / (R1+R2); wall kn = pi R E_c
//   pfcStiffnessRatio   kappa [-] > 0   ks = kn / kappa
// Friction (mu) comes from the packaged tangential history model (coefficientFriction).
//
// sidata contract: reads deltan, radi, radj, is_wall, itype, jtype;
// writes Fn = kn*deltan [N] (compression positive), kn, kt [N/m], gamman = gammat = 0.
#ifdef NORMAL_MODEL
// clang-format off
NORMAL_MODEL(NORMAL_PFC_LINEAR,pfc/linear,40)
// clang-format on
#else
#ifndef SOFTBOND_NORMAL_MODEL_PFC_LINEAR_H
#define SOFTBOND_NORMAL_MODEL_PFC_LINEAR_H

#include "contact_models.h"
#include "normal_model_base.h"
#include "physics/point_contact.h"
#include "softbond_properties.h"

namespace softbond {
namespace glue {
inline constexpr char kModulusName[] = "pfcContactModulus";
inline constexpr char kRatioName[] = "pfcStiffnessRatio";
}  // namespace glue
}  // namespace softbond

namespace LIGGGHTS {
namespace ContactModels {

template <>
class NormalModel<NORMAL_PFC_LINEAR> : public NormalModelBase {
 public:
  NormalModel(LAMMPS *lmp, IContactHistorySetup *hsetup, class ContactModelBase *cmb)
      : NormalModelBase(lmp, hsetup, cmb), is_wall_(cmb->is_wall()) {}

  void registerSettings(Settings &settings) {
    if (!is_wall_) softbond::glue::register_unknown_keyword_guard(settings, kStyle);
  }
  void postSettings(IContactHistorySetup *, ContactModelBase *) {}

  void connectToProperties(PropertyRegistry &registry) {
    using softbond::glue::connect_pair_property;
    using softbond::glue::positive;
    connect_pair_property<softbond::glue::kModulusName>(registry, modulus_Pa_, kStyle, "Pa",
                                                        positive());
    connect_pair_property<softbond::glue::kRatioName>(registry, stiffness_ratio_, kStyle, "-",
                                                      positive());
  }

  double stressStrainExponent() { return 1.0; }

  void surfacesIntersect(SurfacesIntersectData &sidata, ForceData &i_forces, ForceData &j_forces) {
    if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_NORMAL_MODEL;
    const double Ec = modulus_Pa_[sidata.itype][sidata.jtype];
    const double kappa = stiffness_ratio_[sidata.itype][sidata.jtype];
    const softbond::PointStiffness k =
        sidata.is_wall ? softbond::point_stiffness_ball_wall(sidata.radi, Ec, kappa)
                       : softbond::point_stiffness_ball_ball(sidata.radi, sidata.radj, Ec, kappa);
    sidata.Fn = softbond::point_normal_force_N(k.kn_N_per_m, sidata.deltan);
    sidata.kn = k.kn_N_per_m;
    sidata.kt = k.ks_N_per_m;
    sidata.gamman = 0.0;  // no contact dashpot (PFC dp_nratio = 0)
    sidata.gammat = 0.0;
    // Repulsion on i along en = (x_i - x_j)/r, reaction on j (walls: area-weighted).
    const double scale = sidata.is_wall ? sidata.area_ratio : 1.0;
    for (int d = 0; d < 3; ++d) {
      const double f = scale * sidata.Fn * sidata.en[d];
      i_forces.delta_F[d] += f;
      if (!sidata.is_wall) j_forces.delta_F[d] -= f;
    }
  }

  void surfacesClose(SurfacesCloseData &, ForceData &, ForceData &) {}
  void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
  void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}

 private:
  static constexpr const char *kStyle = "model pfc/linear";

  bool is_wall_;
  double **modulus_Pa_ = nullptr;
  double **stiffness_ratio_ = nullptr;
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif
#endif
