// Process-wide state shared by the softbond cohesion model and the fixes
// that steer it (bond installation, crack recording).  One LIGGGHTS
// instance per process, as in liggghts-softbond's main.
#ifndef SOFTBOND_RUNTIME_H
#define SOFTBOND_RUNTIME_H

#include <cstdint>
#include <vector>

#include "physics/bond_law.h"

namespace softbond {

// One broken bond, recorded once per pair (by the rank that owns the
// lower-ID atom's pair entry; see SoftbondRuntime::owns_pair).
struct BreakEvent {
  int64_t step;          // time step of the break [-]
  double time_s;         // simulation time [s]
  int id1;               // lower atom ID
  int id2;               // higher atom ID
  int mode;              // 1 tensile (Ma & Huang Eq. 1), 2 shear (Eq. 2)
  double position_m[3];  // contact point x_c [m]
  double normal[3];      // unit bond axis n from id1 to id2 [-]
  double radius_m;       // bond radius Rbar [m]
  double sigma_c_Pa;     // this bond's normal strength [Pa]
  double tau_c_Pa;       // this bond's shear strength [Pa]
  BondBreakInfo info;    // forces, moments, stretch, rotation, energies at failure
};

// One intact bond for the bond-network output.
struct BondSegment {
  int id1, id2;     // atom IDs, id1 < id2
  double x1_m[3];   // centre of particle id1 [m]
  double x2_m[3];   // centre of particle id2 [m]
  double softened;  // 1 once the softening branch was entered
  double damage;    // 1 - F_env(delta_max)/F_max, 0 while elastic [-]
};

struct BondInstallRequest {
  bool pending = false;      // install on the next force evaluation
  double gap_factor = 1e-6;  // bond if gap <= gap_factor (R1 + R2)/2 [-]
  uint64_t seed = 0;         // strength seed
  int groupbit = 1;          // both atoms must be in this group
  double min_gap_ratio = 0;  // smallest gap / ((R1 + R2)/2) of the group's pairs seen [-]
};

class SoftbondRuntime {
 public:
  static SoftbondRuntime &instance() {
    static SoftbondRuntime runtime;
    return runtime;
  }

  BondInstallRequest install;

  // Break events since the recorder last took them (only collected while
  // a recorder is attached, so scenes without one pay nothing).
  bool record_breaks = false;
  std::vector<BreakEvent> breaks;

  // Bond census of the last force evaluation (counted only on request).
  bool count_bonds = false;
  int64_t bonds_intact = 0;
  int64_t bonds_softening = 0;
  int64_t installed_last = 0;

  // Elastic energy of the last force evaluation (summed only on request).
  bool sum_energy = false;
  double bond_elastic_J = 0.0;   // normal, shear, bending and twist springs of intact bonds [J]
  double point_elastic_J = 0.0;  // normal springs of touching point contacts [J]

  // Intact bonds of one force evaluation (collected only on request).
  bool collect_bonds = false;
  std::vector<BondSegment> bonds;

  // Largest install gap used so far, relative to R1 + R2 [-]; enters the
  // contact distance factor.
  static constexpr double kMaxGapFactor = 0.02;

 private:
  SoftbondRuntime() = default;
};

}  // namespace softbond

#endif
