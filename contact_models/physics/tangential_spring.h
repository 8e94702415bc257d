// Objective tangential spring of the point contact ('tangential history/objective'): the
// linear frictional contact of Ma & Huang §2 (Fs <= mu Fn), with the stored shear displacement
// carried along with the pair. Per step, for the stored shear displacement u [m]:
//   1. turn u with the pair (frame_projection.h with n_old = n_new = n): about the contact
//      normal n by the pair's mean spin phi = ((w_i + w_j)/2 . n) dt [rad], then onto the
//      current contact plane, keeping |u| (the packaged 'tangential history' only removes the
//      normal part: it follows a tilt of the pair but not a spin about n);
//   2. add the increment: u += v_t dt, v_t the tangential relative velocity at the contact;
//   3. Coulomb limit: F = -kt u - gt v_t while kt |u| <= mu Fn; otherwise F = -mu Fn u/|u|
//      (no damping while sliding) and u is cut back to |F| / kt.
#pragma once

#include <cmath>

#include "frame_projection.h"

namespace softbond {

// Steps 1-2: u [m] in place; n [-] unit normal; spin_rad [rad]; vt [m/s]; dt [s].
inline void advance_tangential_spring(double u_m[3], const double n[3], double spin_rad,
                                      const double vt_m_per_s[3], double dt_s) {
  project_into_plane(u_m, n, n, spin_rad);
  for (int a = 0; a < 3; ++a) u_m[a] += vt_m_per_s[a] * dt_s;  // u += v_t dt
}

struct TangentialForce {
  double force_N[3];  // on particle i [N]
  bool sliding;       // the Coulomb limit was reached
};

// Step 3: kt [N/m], gt [N s/m], mu_Fn = mu |Fn| [N]. Cuts u back to the limit when sliding.
inline TangentialForce coulomb_tangential_force(double u_m[3], const double vt_m_per_s[3],
                                                double kt_N_per_m, double gt_N_s_per_m,
                                                double mu_Fn_N) {
  TangentialForce out{};
  const double u_len = std::sqrt(u_m[0] * u_m[0] + u_m[1] * u_m[1] + u_m[2] * u_m[2]);
  const double elastic_N = kt_N_per_m * u_len;  // |kt u|
  out.sliding = elastic_N > mu_Fn_N;
  if (!out.sliding) {
    for (int a = 0; a < 3; ++a)
      out.force_N[a] = -kt_N_per_m * u_m[a] - gt_N_s_per_m * vt_m_per_s[a];  // F = -kt u - gt vt
    return out;
  }
  const double scale = u_len > 0.0 ? mu_Fn_N / elastic_N : 0.0;  // |F| = mu Fn
  for (int a = 0; a < 3; ++a) {
    out.force_N[a] = -kt_N_per_m * u_m[a] * scale;
    u_m[a] *= scale;  // u = -F / kt
  }
  return out;
}

}  // namespace softbond
