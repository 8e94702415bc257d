// Cohesion model "softbond": the displacement-softening parallel bond of
// Ma & Huang with brittle shear failure, bending and twisting moments.
// LIGGGHTS glue only: the law is contact_models/physics/bond_law.h.
//
//   pair_style gran model pfc/linear tangential history cohesion softbond
//       [moments on|off] [shearFailure on|off] [softening on|off]
//       [elasticUnloading on|off] [dtSafety f] [rotation exact|project]
//
// Documentation: doc/cohesion_softbond.md (properties, history, outputs).
#ifdef COHESION_MODEL
// clang-format off
COHESION_MODEL(COHESION_SOFTBOND,softbond,40)
// clang-format on
#else
#ifndef SOFTBOND_COHESION_MODEL_SOFTBOND_H
#define SOFTBOND_COHESION_MODEL_SOFTBOND_H

#include "cohesion_model_base.h"
#include "contact_models.h"
#include "softbond_bond_glue.h"

namespace LIGGGHTS {
namespace ContactModels {

template <>
class CohesionModel<COHESION_SOFTBOND> : public CohesionModelBase {
 public:
  CohesionModel(LAMMPS *lmp, IContactHistorySetup *hsetup, class ContactModelBase *cmb)
      : CohesionModelBase(lmp, hsetup, cmb), glue_(lmp, hsetup, cmb->is_wall()) {}

  void registerSettings(Settings &settings) { glue_.register_settings(settings); }
  void postSettings(IContactHistorySetup *, ContactModelBase *) {}
  void connectToProperties(PropertyRegistry &registry) { glue_.connect(registry); }

  void surfacesIntersect(SurfacesIntersectData &sidata, ForceData &i_forces, ForceData &j_forces) {
    if (glue_.bonds_done_by_loop()) return;  // the specialised pair loop did the bond
    glue_.contact(sidata, sidata.kn, sidata.kt, i_forces, j_forces);
  }
  void surfacesClose(SurfacesCloseData &scdata, ForceData &i_forces, ForceData &j_forces) {
    glue_.contact(scdata, 0.0, 0.0, i_forces, j_forces);
  }
  void endSurfacesIntersect(SurfacesIntersectData &, ForceData &, ForceData &) {}
  void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) { glue_.begin_pass(); }
  void endPass(SurfacesIntersectData &, ForceData &, ForceData &) { glue_.end_pass(); }

  softbond::glue::BondGlue &glue() { return glue_; }

 private:
  softbond::glue::BondGlue glue_;
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif
#endif
