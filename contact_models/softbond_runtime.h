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
  BondBreakInfo info;    // forces, moments, stretch, rotation, energies at failure
};

struct BondInstallRequest {
  bool pending = false;      // install on the next force evaluation
  double gap_factor = 1e-6;  // bond if gap <= gap_factor (R1 + R2)/2 [-]
  uint64_t seed = 0;         // strength seed
  int groupbit = 1;          // both atoms must be in this group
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

  // Largest install gap used so far, relative to R1 + R2 [-]; enters the
  // contact distance factor.
  static constexpr double kMaxGapFactor = 0.02;

 private:
  SoftbondRuntime() = default;
};

}  // namespace softbond

#endif
