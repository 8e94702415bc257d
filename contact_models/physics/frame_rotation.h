// Objective rotation of stored contact-plane vectors (shear force, bending moment) when the
// contact normal turns, doc/model.md §6: tilt n_old -> n_new (Rodrigues), spin about n_new,
// re-project onto the new plane.
#pragma once

#include <cmath>

#include "math_util.h"

namespace softbond {

// Rodrigues rotation of v about the unit axis k by the angle whose cosine / sine are c / s.
inline void rotate_about_axis(double v[3], const double k[3], double c, double s) {
  double kxv[3];
  cross3(k, v, kxv);
  const double kv = dot3(k, v);
  for (int i = 0; i < 3; ++i) v[i] = v[i] * c + kxv[i] * s + k[i] * kv * (1.0 - c);
}

// Minimal rotation taking unit a to unit b applied to v, with axis a x b (|a x b| = sin):
// v' = c v + (a x b) x v + (a x b)((a x b).v)/(1 + c). Dividing by 1 + c instead of sin^2
// keeps it exact as a -> b; for antiparallel normals (c -> -1) the tilt is skipped.
inline void tilt(double v[3], const double a[3], const double b[3]) {
  const double c = dot3(a, b);
  if (c <= -1.0 + 1e-12) return;
  double axb[3], axbxv[3];
  cross3(a, b, axb);
  cross3(axb, v, axbxv);
  const double w = dot3(axb, v) / (1.0 + c);
  for (int i = 0; i < 3; ++i) v[i] = c * v[i] + axbxv[i] + w * axb[i];
}

// Normalises a copy of n into out; returns false for a zero vector.
inline bool unit_copy(const double n[3], double out[3]) {
  const double len = norm3(n);
  if (!(len > 0.0)) return false;
  for (int i = 0; i < 3; ++i) out[i] = n[i] / len;
  return true;
}

// cos and sin of a small spin angle: Taylor series below 1e-3 rad (the next terms are
// below 1e-21, under double rounding), libm above.
inline void small_angle_cos_sin(double phi, double &c, double &s) {
  if (std::fabs(phi) < 1e-3) {
    const double p2 = phi * phi;
    constexpr double k24 = 1.0 / 24.0, k6 = 1.0 / 6.0, k120 = 1.0 / 120.0;
    c = 1.0 - 0.5 * p2 + p2 * p2 * k24;
    s = phi * (1.0 - p2 * k6 + p2 * p2 * k120);
    return;
  }
  c = std::cos(phi);
  s = std::sin(phi);
}

// The rotation of one step, built once and applied to every stored vector of a contact:
// tilt from unit n_old to unit n_new, then spin about n_new, as one quaternion
// q = q_spin q_tilt; then re-projection onto the new plane (doc/model.md §6).
// q_tilt = (1 + c, n_old x n_new) is the minimal rotation, left unnormalised (|q_tilt|^2 =
// 2 (1 + c)) so that no square root is needed: the rotation divides by |q|^2 instead. It is
// skipped (q_tilt = 1) for antiparallel normals. q_spin = (cos(phi/2), sin(phi/2) n_new).
struct PlaneRotation {
  double n[3];   // n_new [-]
  double w;      // scalar part of q [-]
  double u[3];   // vector part of q [-]
  double scale;  // 2 / |q|^2 [-]
};

inline PlaneRotation make_plane_rotation(const double n_old[3], const double n_new[3],
                                         double spin_rad) {
  PlaneRotation r;
  copy3(n_new, r.n);
  const double c = dot3(n_old, n_new);
  double tw = 1.0, tu[3] = {0.0, 0.0, 0.0};  // q_tilt
  r.scale = 2.0;
  if (c > -1.0 + 1e-12) {
    cross3(n_old, n_new, tu);
    tw = 1.0 + c;
    r.scale = 1.0 / tw;  // 2 / (2 (1 + c))
  }
  double ch, sh;  // cos, sin of phi/2
  small_angle_cos_sin(0.5 * spin_rad, ch, sh);
  const double su[3] = {sh * n_new[0], sh * n_new[1], sh * n_new[2]};
  double sxt[3];
  cross3(su, tu, sxt);
  r.w = ch * tw - dot3(su, tu);  // (ch, su) (tw, tu)
  for (int i = 0; i < 3; ++i) r.u[i] = ch * tu[i] + tw * su[i] + sxt[i];
  return r;
}

// v' = v + (2/|q|^2) (w (u x v) + u x (u x v)), then v' - (v'.n) n. Works on local copies so
// that the compiler need not assume v aliases r.
inline void apply_plane_rotation(const PlaneRotation &r, double v[3]) {
  const double x = v[0], y = v[1], z = v[2];
  const double u0 = r.u[0], u1 = r.u[1], u2 = r.u[2], k = r.scale;
  const double t0 = u1 * z - u2 * y;  // t = u x v
  const double t1 = u2 * x - u0 * z;
  const double t2 = u0 * y - u1 * x;
  const double rx = x + k * (r.w * t0 + (u1 * t2 - u2 * t1));
  const double ry = y + k * (r.w * t1 + (u2 * t0 - u0 * t2));
  const double rz = z + k * (r.w * t2 + (u0 * t1 - u1 * t0));
  const double vn = r.n[0] * rx + r.n[1] * ry + r.n[2] * rz;  // re-projection
  v[0] = rx - vn * r.n[0];
  v[1] = ry - vn * r.n[1];
  v[2] = rz - vn * r.n[2];
}

// Spec section 4.4. spin_rad = ((w1 + w2)/2 . n) dt [rad]. The normals need not be exactly
// unit (they are normalised here); a zero n_old skips the tilt, a zero n_new leaves v unchanged.
inline void rotate_into_plane(double v[3], const double n_old[3], const double n_new[3],
                              double spin_rad) {
  double a[3], b[3];
  if (!unit_copy(n_new, b)) return;
  if (!unit_copy(n_old, a)) copy3(b, a);
  apply_plane_rotation(make_plane_rotation(a, b, spin_rad), v);
}

}  // namespace softbond
