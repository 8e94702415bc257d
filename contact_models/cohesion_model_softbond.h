// Cohesion model "softbond": the displacement-softening parallel bond of
// Ma & Huang with brittle shear failure, bending and twisting moments.
// LIGGGHTS glue only: the law is contact_models/physics/bond_law.h, every bond is computed by
// the bond store fix (fixes/fix_softbond_bonds.h), and the point contact and friction of every
// pair, bonded or not, are the normal and tangential models' (doc/ARCHITECTURE.md).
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
      : CohesionModelBase(lmp, hsetup, cmb), glue_(lmp, cmb->is_wall()) {}

  void registerSettings(Settings &settings) { glue_.register_settings(settings); }
  void postSettings(IContactHistorySetup *, ContactModelBase *) {}
  void connectToProperties(PropertyRegistry &registry) { glue_.connect(registry); }

  void surfacesIntersect(SurfacesIntersectData &sidata, ForceData &, ForceData &) {
    glue_.touching(sidata);
  }
  void surfacesClose(SurfacesCloseData &, ForceData &, ForceData &) {}
  void endSurfacesIntersect(SurfacesIntersectData &, ForceData &, ForceData &) {}
  void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
  void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}

 private:
  softbond::glue::BondGlue glue_;
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif
#endif
