// Per-bond history (doc/model.md, "Bond state"): the state a bond carries from step to step.
// The bond store (bond_store.h) keeps each field as a column of its own; BondHistory is one
// bond's row, the form the scalar law (bond_law.h) works on.
#pragma once

#include <cstddef>
#include <cstring>

#include "math_util.h"

namespace softbond {

// PFC pb_state codes (doc/model.md §4).
constexpr double kStateNone = 0.0;           // never bonded
constexpr double kStateBonded = 3.0;         // bonded
constexpr double kStateBrokenTensile = 1.0;  // broken by Ma & Huang Eq. 1
constexpr double kStateBrokenShear = 2.0;    // broken by Ma & Huang Eq. 2

struct BondHistory {
  double state;              // 0 never bonded, 3 bonded, 1 broken tensile, 2 broken shear
  double softened;           // 0/1: delta_max has passed delta1
  double ref_distance_m;     // d0: centre distance when the bond was installed [m]
  double delta_max_m;        // largest neutral-plane stretch reached [m]
  double plastic_m;          // plastic opening delta_p (Elastic unloading rule only) [m]
  double shear_force_N[3];   // bond shear force on particle 2, global frame, in plane [N]
  double bend_moment_Nm[3];  // bond bending moment on particle 2, in plane [N m]
  double twist_moment_Nm;    // bond twisting moment on particle 2 about n [N m]
  double normal_old[3];      // unit normal n at the previous step [-]
  double sigma_c_Pa;         // this bond's normal (tensile) strength [Pa]
  double tau_c_Pa;           // this bond's shear strength (cohesion) [Pa]
  double dissipated_J;       // softening work dissipated so far [J]
};

// Doubles of one bond's history; field k of BondHistory is double k of the row.
constexpr int kBondHistoryDoubles = sizeof(BondHistory) / sizeof(double);
static_assert(sizeof(BondHistory) == kBondHistoryDoubles * sizeof(double),
              "BondHistory must be plain doubles without padding");

// Column index of the BondHistory member at offset_bytes (bond_store.h).
constexpr int history_field(std::size_t offset_bytes) {
  return static_cast<int>(offset_bytes / sizeof(double));
}

// Column indices of the members; a 3-vector takes three consecutive columns (x, y, z).
namespace field {
constexpr int kState = history_field(offsetof(BondHistory, state));
constexpr int kSoftened = history_field(offsetof(BondHistory, softened));
constexpr int kRefDistance = history_field(offsetof(BondHistory, ref_distance_m));
constexpr int kDeltaMax = history_field(offsetof(BondHistory, delta_max_m));
constexpr int kPlastic = history_field(offsetof(BondHistory, plastic_m));
constexpr int kShearForce = history_field(offsetof(BondHistory, shear_force_N));
constexpr int kBendMoment = history_field(offsetof(BondHistory, bend_moment_Nm));
constexpr int kTwistMoment = history_field(offsetof(BondHistory, twist_moment_Nm));
constexpr int kNormalOld = history_field(offsetof(BondHistory, normal_old));
constexpr int kSigmaC = history_field(offsetof(BondHistory, sigma_c_Pa));
constexpr int kTauC = history_field(offsetof(BondHistory, tau_c_Pa));
constexpr int kDissipated = history_field(offsetof(BondHistory, dissipated_J));
}  // namespace field

// Installs a bond at the current distance: forces and moments start at zero (doc/model.md §3).
inline void bond_install(BondHistory &h, double distance_m, const double normal[3],
                         double sigma_c_Pa, double tau_c_Pa) {
  std::memset(&h, 0, sizeof(BondHistory));
  h.state = kStateBonded;
  h.ref_distance_m = distance_m;
  copy3(normal, h.normal_old);
  h.sigma_c_Pa = sigma_c_Pa;
  h.tau_c_Pa = tau_c_Pa;
}

inline bool bond_is_active(const BondHistory &h) { return h.state == kStateBonded; }

}  // namespace softbond
