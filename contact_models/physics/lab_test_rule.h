// The rules of a self-stopping lab test (fix softbond/labtest): the running peak of the
// checked stress, the post-peak stop without a stress floor, the hard stops, the share of
// bonds lost before loading, the time to the hard stop and the progress line.  Stresses in
// Pa (loading direction positive), strains and shares dimensionless, times in s.  No
// LIGGGHTS here; doc/fix_softbond_labtest.md states the rules.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace softbond {

enum class LabStop { kNone, kPostPeak, kMaxStrain, kStepBudget, kLostAtoms };

inline const char *lab_stop_name(LabStop r) {
  switch (r) {
    case LabStop::kPostPeak:
      return "post_peak";
    case LabStop::kMaxStrain:
      return "max_strain";
    case LabStop::kStepBudget:
      return "step_budget";
    case LabStop::kLostAtoms:
      return "lost_atoms";
    default:
      return "none";
  }
}

// The post-peak rule: the stress fell below stopfrac x peak after the peak, where the peak
// counts only if it is positive, at least `rise` x peak above the stress at the start of
// loading, reached at or after check `minchecks`, the strain has passed the peak strain by
// `margin` x (peak strain - start strain), at least `mincracks` bonds broke in loading and
// at least `zonecracks` of them in the zone (a notched specimen: ahead of the notch tip).
// A peak at or below zero (confined extension past the corner of the envelope, where sigma3
// is compressive at failure: the stress -sigma3 rises from -sigma1 to a negative peak) counts
// once it has risen by `rise` x |start stress| from a negative start, and the stress must then
// fall below stopfrac of that rise: start + stopfrac (peak - start).
struct LabStopRule {
  double stopfrac = 0.8;   // [-], 0 < stopfrac < 1
  double rise = 0.2;       // [-], 0 <= rise < 1
  double margin = 0.005;   // [-], >= 0
  long minchecks = 3;      // [checks], >= 1
  long mincracks = 0;      // [-], >= 0
  long zonecracks = 0;     // [-], >= 0: bonds broken in loading inside the zone
  double maxstrain = 0.0;  // hard stop on the strain [-], > 0
  long maxsteps = 0;       // loading steps before step_budget (0: none)
  long minatoms = 0;       // fewer atoms in the box: lost_atoms
};

// One check of the stress and strain (every N steps of loading).
struct LabCheck {
  long step = 0;         // time step
  double stress = 0.0;   // [Pa]
  double strain = 0.0;   // [-]
  long cracks = 0;       // bonds broken since the start of loading
  long zone_cracks = 0;  // of these, the ones inside the zone
  long atoms = 0;        // atoms in the box
};

// The loop state: the start of loading and the running peak (the maximum of the checked
// stress, its first occurrence).
struct LabState {
  long start_step = 0;
  double start_stress = 0.0, start_strain = 0.0;
  long checks = 0;  // checks done
  double peak = -std::numeric_limits<double>::infinity();
  double peak_strain = 0.0;
  long peak_step = -1, peak_check = 0;
};

// Counts the check and updates the running peak; true if the check set a new maximum.
inline bool lab_update_peak(LabState &s, const LabCheck &c) {
  ++s.checks;
  if (!(c.stress > s.peak)) return false;
  s.peak = c.stress;
  s.peak_strain = c.strain;
  s.peak_step = c.step;
  s.peak_check = s.checks;
  return true;
}

inline bool lab_peak_counts(const LabStopRule &r, const LabState &s) {
  const double risen = s.peak - s.start_stress;
  const bool rose = s.peak > 0.0 ? risen >= r.rise * s.peak
                                 : s.start_stress < 0.0 && risen >= -r.rise * s.start_stress;
  return rose && s.peak_check >= r.minchecks;
}

// The stress below which a check is past the peak [Pa] (the rule above).
inline double lab_stop_level(const LabStopRule &r, const LabState &s) {
  return s.peak > 0.0 ? r.stopfrac * s.peak
                      : s.start_stress + r.stopfrac * (s.peak - s.start_stress);
}

inline bool lab_past_peak(const LabStopRule &r, const LabState &s, const LabCheck &c) {
  return lab_peak_counts(r, s) && c.stress < lab_stop_level(r, s) &&
         c.strain - s.peak_strain >= r.margin * (s.peak_strain - s.start_strain) &&
         c.cracks >= r.mincracks && c.zone_cracks >= r.zonecracks;
}

// The stop decision of a check, after lab_update_peak, in the order lost atoms, post-peak,
// strain, step budget.
inline LabStop lab_decide(const LabStopRule &r, const LabState &s, const LabCheck &c) {
  if (c.atoms < r.minatoms) return LabStop::kLostAtoms;
  if (lab_past_peak(r, s, c)) return LabStop::kPostPeak;
  if (c.strain - s.start_strain >= r.maxstrain) return LabStop::kMaxStrain;
  if (r.maxsteps > 0 && c.step - s.start_step >= r.maxsteps) return LabStop::kStepBudget;
  return LabStop::kNone;
}

// The hard stop on the loading strain: failmult x the larger of the strain at which a bond
// fails completely in tension, sigma (1 + chi)/Eb (Eq. 1 with softening), and in shear,
// tau/G with G = Eb/kappab (Eq. 2), but at least `base`.  `source` names the governing term.
struct LabHardStop {
  double strain;
  const char *source;  // "base", "tension" or "shear"
};

inline LabHardStop lab_hard_stop(double base, double failmult, double sigma_pa, double chi,
                                 double tau_pa, double eb_pa, double kappab) {
  const double tension = failmult * sigma_pa * (1.0 + chi) / eb_pa;
  const double shear = failmult * tau_pa * kappab / eb_pa;
  if (base >= tension && base >= shear) return {base, "base"};
  return tension >= shear ? LabHardStop{tension, "tension"} : LabHardStop{shear, "shear"};
}

// Share of the installed bonds that broke before loading [-].
inline double lab_loss_share(long installed, long intact) {
  return installed > 0 ? double(installed - intact) / double(installed) : 0.0;
}

// Upper bound of the wall time to the hard stop [s]: the strain left over the strain
// rate per step times the steps per second (infinite if the strain does not grow).
inline double lab_eta_s(double strain_left, double strain_per_step, double steps_per_s) {
  const double rate = strain_per_step * steps_per_s;
  return rate > 0.0 ? std::max(0.0, strain_left) / rate : std::numeric_limits<double>::infinity();
}

// The progress line (stderr), with the stop strain, stresses in MPa and the ETA.
inline std::string lab_progress_line(const char *test, long step, double strain, double stop,
                                     double stress_pa, double peak_pa, double stopfrac,
                                     long tensile, long shear, double steps_per_s, double elapsed_s,
                                     double eta_s) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "in.%s: step %ld  strain %.4g / stop %.4g  stress %.4g MPa  peak %.4g MPa (stops "
                "below %.0f %% of it)  cracks t %ld s %ld  %.0f steps/s  elapsed %.0f s  ETA <= "
                "%.0f s\n",
                test, step, strain, stop, stress_pa / 1e6, peak_pa / 1e6, stopfrac * 100, tensile,
                shear, steps_per_s, elapsed_s, std::min(eta_s, 1e18));
  return buf;
}

}  // namespace softbond
