// LIGGGHTS glue of 'tangential history/objective': the point-contact friction of
// physics/tangential_spring.h (an objective tangential spring with a Coulomb limit). Same
// history slots (shearx, sheary, shearz [m]), property (coeffFrict) and force/torque
// convention as the packaged 'tangential history'; the stored spring also turns with the
// pair's spin about the contact normal. Walls do not spin: for a wall contact only the
// projection onto the contact plane (length kept) is applied.
#ifdef TANGENTIAL_MODEL
TANGENTIAL_MODEL(TANGENTIAL_HISTORY_OBJECTIVE, history / objective, 40)
#else
#ifndef SOFTBOND_TANGENTIAL_MODEL_HISTORY_OBJECTIVE_H
#define SOFTBOND_TANGENTIAL_MODEL_HISTORY_OBJECTIVE_H

#include "contact_models.h"
#include "physics/tangential_spring.h"
#include "tangential_model_base.h"
#include "update.h"

namespace LIGGGHTS {
namespace ContactModels {

template <>
class TangentialModel<TANGENTIAL_HISTORY_OBJECTIVE> : public TangentialModelBase {
 public:
  TangentialModel(LAMMPS *lmp, IContactHistorySetup *hsetup, class ContactModelBase *c)
      : TangentialModelBase(lmp, hsetup, c) {
    history_offset_ = hsetup->add_history_value("shearx", "1");
    hsetup->add_history_value("sheary", "1");
    hsetup->add_history_value("shearz", "1");
  }

  void registerSettings(Settings &) {}
  void postSettings(IContactHistorySetup *, ContactModelBase *) {}

  void connectToProperties(PropertyRegistry &registry) {
    registry.registerProperty("coeffFrict", &MODEL_PARAMS::createCoeffFrict);
    registry.connect("coeffFrict", coeff_frict_, "tangential_model history/objective");
  }

  void surfacesIntersect(const SurfacesIntersectData &d, ForceData &i_forces, ForceData &j_forces) {
    if (d.contact_flags) *d.contact_flags |= CONTACT_TANGENTIAL_MODEL;
    double *stored = &d.contact_history[history_offset_];  // shear displacement [m]
    const bool update_history = d.computeflag && d.shearupdate;
    double scratch[3] = {stored[0], stored[1], stored[2]};
    double *u = update_history ? stored : scratch;  // a pass without update keeps the history
    const double vt[3] = {d.vtr1, d.vtr2, d.vtr3};
    if (update_history) softbond::advance_tangential_spring(u, d.en, spin_rad(d), vt, update->dt);
    const double mu = coeff_frict_[d.itype][d.jtype];
    const softbond::TangentialForce t =
        softbond::coulomb_tangential_force(u, vt, d.kt, d.gammat, mu * std::fabs(d.Fn));
    add(d, t.force_N, i_forces, j_forces);
  }

  void surfacesClose(SurfacesCloseData &d, ForceData &, ForceData &) {
    if (d.contact_flags) *d.contact_flags &= ~CONTACT_TANGENTIAL_MODEL;
    if (!d.contact_history) return;
    double *u = &d.contact_history[history_offset_];
    u[0] = u[1] = u[2] = 0.0;
  }

  void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
  void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}

 private:
  // phi = ((w_i + w_j)/2 . n) dt [rad]; 0 for a wall.
  double spin_rad(const SurfacesIntersectData &d) const {
    if (d.is_wall || !d.omega_i || !d.omega_j) return 0.0;
    double s = 0.0;
    for (int a = 0; a < 3; ++a) s += 0.5 * (d.omega_i[a] + d.omega_j[a]) * d.en[a];
    return s * update->dt;
  }

  // Force F on i, -F on j; torque -c_i (n x F) on i and -c_j (n x F) on j (the packaged
  // convention: c = the distance of the contact point from the centre).
  static void add(const SurfacesIntersectData &d, const double F[3], ForceData &i_forces,
                  ForceData &j_forces) {
    const double *n = d.en;
    const double nxF[3] = {n[1] * F[2] - n[2] * F[1], n[2] * F[0] - n[0] * F[2],
                           n[0] * F[1] - n[1] * F[0]};
    const double w = d.is_wall ? d.area_ratio : 1.0;
    for (int a = 0; a < 3; ++a) {
      i_forces.delta_F[a] += w * F[a];
      i_forces.delta_torque[a] += -w * d.cri * nxF[a];
    }
    if (d.is_wall) return;
    for (int a = 0; a < 3; ++a) {
      j_forces.delta_F[a] -= F[a];
      j_forces.delta_torque[a] += -d.crj * nxF[a];
    }
  }

  double **coeff_frict_ = nullptr;
  int history_offset_ = 0;
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif
#endif
