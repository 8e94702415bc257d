// Constants and small 3-vector helpers shared by the softbond physics headers (no physics).
#pragma once

#include <cmath>

namespace softbond {

constexpr double kPi = 3.14159265358979323846;  // pi [-]

inline double dot3(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

inline double norm3(const double a[3]) { return std::sqrt(dot3(a, a)); }

inline void cross3(const double a[3], const double b[3], double out[3]) {
  const double x = a[1] * b[2] - a[2] * b[1];
  const double y = a[2] * b[0] - a[0] * b[2];
  const double z = a[0] * b[1] - a[1] * b[0];
  out[0] = x;
  out[1] = y;
  out[2] = z;
}

inline void copy3(const double a[3], double out[3]) {
  out[0] = a[0];
  out[1] = a[1];
  out[2] = a[2];
}

inline void zero3(double out[3]) {
  out[0] = 0.0;
  out[1] = 0.0;
  out[2] = 0.0;
}

// out += s * a
inline void axpy3(double s, const double a[3], double out[3]) {
  out[0] += s * a[0];
  out[1] += s * a[1];
  out[2] += s * a[2];
}

// Removes the component of v along the unit vector n: v <- v - (v.n) n.
inline void project_out3(const double n[3], double v[3]) { axpy3(-dot3(v, n), n, v); }

// An in-plane spring's update: v <- v - k (d - (d.n) n), the increment d projected onto the
// plane of unit normal n first, so v stays in the plane.
inline void add_in_plane_spring_increment(double v[3], double stiffness, const double d[3],
                                          const double n[3]) {
  double d_in_plane[3];
  copy3(d, d_in_plane);
  project_out3(n, d_in_plane);
  axpy3(-stiffness, d_in_plane, v);
}

}  // namespace softbond
