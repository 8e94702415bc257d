#include "fix_softbond_membrane.h"

#include <mpi.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <unordered_map>

#include "atom.h"
#include "error.h"
#include "fix_args.h"
#include "group.h"
#include "input.h"
#include "modify.h"
#include "update.h"
#include "variable.h"

namespace softbond {
namespace {

constexpr const char *kStyle = "fix softbond/membrane";
constexpr double kPi = 3.14159265358979323846;

struct DoubleInt {  // layout of MPI_DOUBLE_INT
  double value;
  int tag;
};

int parse_count(LAMMPS_NS::Error *error, const char *keyword, const char *text, int lo, int hi) {
  const double v = parse_number(error, kStyle, keyword, text);
  if (!(v >= lo && v <= hi) || v != std::floor(v)) {
    std::ostringstream s;
    s << kStyle << ": " << keyword << " = " << text << " is out of range; accepted range [" << lo
      << ", " << hi << "] (integer)";
    error->all(FLERR, s.str().c_str());
  }
  return static_cast<int>(v);
}

// Maximum with the atom tag of the maximum; ties keep the smaller tag (as
// MPI_MAXLOC does), so the result does not depend on the MPI layout.
inline void take(DoubleInt &cell, double value, int tag) {
  if (value > cell.value || (value == cell.value && tag < cell.tag)) {
    cell.value = value;
    cell.tag = tag;
  }
}

}  // namespace

FixSoftbondMembrane::FixSoftbondMembrane(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg) {
  vector_flag = 1;
  size_vector = 12;
  global_freq = 1;
  extvector = 0;
  parse(narg, arg);
}

void FixSoftbondMembrane::parse(int narg, char **arg) {
  auto bound = [&](const char *key, const char *text, Bound &b, bool allow_auto) {
    if (allow_auto && std::strcmp(text, "auto") == 0) {
      b.kind = Bound::Auto;
    } else if (std::strncmp(text, "v_", 2) == 0 && text[2] != '\0') {
      b.kind = Bound::Var;
      b.var = text + 2;
    } else {
      b.kind = Bound::Value;
      b.value = parse_number(error, kStyle, key, text);
    }
  };
  bool have_pressure = false;
  for (int a = 3; a < narg; a += 2) {
    const std::string key = arg[a];
    require_values(error, kStyle, a, 1, narg, arg);
    const char *val = arg[a + 1];
    if (key == "pressure") {
      bound("pressure", val, pressure_, false);
      if (pressure_.kind == Bound::Value && !(pressure_.value >= 0.0)) {
        std::ostringstream s;
        s << kStyle << ": pressure = " << val << " is out of range; accepted range >= 0 [Pa]";
        error->all(FLERR, s.str().c_str());
      }
      have_pressure = true;
    } else if (key == "axis") {
      if (std::strcmp(val, "x") == 0)
        axis_ = 0;
      else if (std::strcmp(val, "y") == 0)
        axis_ = 1;
      else if (std::strcmp(val, "z") == 0)
        axis_ = 2;
      else {
        std::ostringstream s;
        s << kStyle << ": axis = " << val << " is invalid; accepted values x y z";
        error->all(FLERR, s.str().c_str());
      }
      a1_ = (axis_ + 1) % 3;
      a2_ = (axis_ + 2) % 3;
    } else if (key == "center") {
      if (std::strcmp(val, "auto") == 0) {
        auto_center_ = true;
      } else {
        if (a + 2 >= narg)
          error->all(FLERR, "fix softbond/membrane: keyword 'center' needs two values or auto");
        auto_center_ = false;
        c1_ = parse_number(error, kStyle, "center", val);
        c2_ = parse_number(error, kStyle, "center", arg[a + 2]);
        a++;
      }
    } else if (key == "ntheta") {
      ntheta_ = parse_count(error, "ntheta", val, 8, 100000);
    } else if (key == "nz") {
      nz_ = parse_count(error, "nz", val, 1, 100000);
    } else if (key == "window") {
      window_ = parse_count(error, "window", val, 0, 1000);
    } else if (key == "every") {
      every_ = parse_count(error, "every", val, 1, 1000000);
    } else if (key == "ends") {
      if (std::strcmp(val, "yes") == 0)
        ends_ = true;
      else if (std::strcmp(val, "no") == 0)
        ends_ = false;
      else
        error->all(FLERR, "fix softbond/membrane: ends expects yes or no");
    } else if (key == "lo") {
      bound("lo", val, lo_, true);
    } else if (key == "hi") {
      bound("hi", val, hi_, true);
    } else if (key == "shell") {
      shell_ = parse_number(error, kStyle, "shell", val);
      if (!(shell_ > 0.0)) error->all(FLERR, "fix softbond/membrane: shell must be > 0 [m]");
    } else {
      std::ostringstream s;
      s << kStyle << ": unknown keyword '" << key
        << "'; accepted keywords: pressure axis center ntheta nz window every ends lo hi shell";
      error->all(FLERR, s.str().c_str());
    }
  }
  if (!have_pressure)
    error->all(FLERR, "fix softbond/membrane: keyword 'pressure' is required [Pa]");
  if (!atom->radius_flag)
    error->all(FLERR, "fix softbond/membrane requires atom_style granular (radius)");
}

int FixSoftbondMembrane::setmask() { return LAMMPS_NS::FixConst::POST_FORCE; }

void FixSoftbondMembrane::init() {
  for (Bound *b : {&pressure_, &lo_, &hi_}) {
    if (b->kind != Bound::Var) continue;
    b->ivar = input->variable->find(const_cast<char *>(b->var.c_str()));
    if (b->ivar < 0 || !input->variable->equalstyle(b->ivar)) {
      std::ostringstream s;
      s << kStyle << ": variable '" << b->var << "' does not exist or is not equal-style";
      error->all(FLERR, s.str().c_str());
    }
  }
  if (atom->map_style == 0)
    error->all(FLERR, "fix softbond/membrane requires atom_modify map array or hash");
  last_update_ = -1;
}

double FixSoftbondMembrane::evaluate(Bound &b) {
  if (b.kind == Bound::Var) return input->variable->compute_equal(b.ivar);
  return b.value;
}

void FixSoftbondMembrane::setup(int vflag) { post_force(vflag); }

void FixSoftbondMembrane::post_force(int) {
  const long step = static_cast<long>(update->ntimestep);
  if (last_update_ < 0 || step - last_update_ >= every_ || step < last_update_) {
    update_loads();
    last_update_ = step;
  }
  apply_loads();
}

void FixSoftbondMembrane::update_loads() {
  const double P = evaluate(pressure_);
  if (!(P >= 0.0)) {
    std::ostringstream s;
    s << kStyle << ": pressure evaluates to " << P << "; accepted range >= 0 [Pa]";
    error->all(FLERR, s.str().c_str());
  }
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const int *tag = atom->tag;
  double **x = atom->x;
  const double *radius = atom->radius;

  // Extent along the axis, centroid, largest radius.
  double lmin = DBL_MAX, lmax = -DBL_MAX, lrmax = 0.0, sums[3] = {0, 0, 0};
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    lmin = std::min(lmin, x[i][axis_] - radius[i]);
    lmax = std::max(lmax, x[i][axis_] + radius[i]);
    lrmax = std::max(lrmax, radius[i]);
    sums[0] += x[i][a1_];
    sums[1] += x[i][a2_];
    sums[2] += 1.0;
  }
  double gsum[3];
  MPI_Allreduce(sums, gsum, 3, MPI_DOUBLE, MPI_SUM, world);
  if (gsum[2] <= 0.0) error->all(FLERR, "fix softbond/membrane: the group is empty");
  double lv[3] = {-lmin, lmax, lrmax}, gv[3];
  MPI_Allreduce(lv, gv, 3, MPI_DOUBLE, MPI_MAX, world);
  const double amin = -gv[0], amax = gv[1], rmax = gv[2];
  if (auto_center_) {
    c1_ = gsum[0] / gsum[2];
    c2_ = gsum[1] / gsum[2];
  }
  const double lo = lo_.kind == Bound::Auto ? amin : evaluate(lo_);
  const double hi = hi_.kind == Bound::Auto ? amax : evaluate(hi_);
  const double H = hi - lo;
  if (!(H > 0.0)) {
    std::ostringstream s;
    s << kStyle << ": membrane height hi - lo = " << H << " m is not positive";
    error->all(FLERR, s.str().c_str());
  }

  // Outermost radial distance.
  double lrho = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double p1 = x[i][a1_] - c1_, p2 = x[i][a2_] - c2_;
    lrho = std::max(lrho, std::sqrt(p1 * p1 + p2 * p2) + radius[i]);
  }
  double rho_out;
  MPI_Allreduce(&lrho, &rho_out, 1, MPI_DOUBLE, MPI_MAX, world);
  const double shell = shell_ > 0.0 ? shell_ : 4.0 * rmax;

  // Lateral rays.
  const double dth = 2.0 * kPi / ntheta_, dz = H / nz_;
  const int ncell = ntheta_ * nz_;
  std::vector<DoubleInt> best(ncell, DoubleInt{-DBL_MAX, 0x7fffffff});
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double R = radius[i];
    const double p1 = x[i][a1_] - c1_, p2 = x[i][a2_] - c2_, za = x[i][axis_];
    const double rho = std::sqrt(p1 * p1 + p2 * p2);
    if (rho + R < rho_out - shell) continue;
    const int k0 = std::max(0, static_cast<int>(std::ceil((za - R - lo) / dz - 0.5)));
    const int k1 = std::min(nz_ - 1, static_cast<int>(std::floor((za + R - lo) / dz - 0.5)));
    if (k0 > k1) continue;
    int j0, nj;
    if (rho > R) {
      const double thc = std::atan2(p2, p1), w = std::asin(R / rho);
      j0 = static_cast<int>(std::floor((thc - w) / dth - 0.5));
      const int j1 = static_cast<int>(std::ceil((thc + w) / dth - 0.5));
      nj = std::min(ntheta_, j1 - j0 + 1);
    } else {
      j0 = 0;
      nj = ntheta_;
    }
    for (int jj = 0; jj < nj; jj++) {
      const int j = ((j0 + jj) % ntheta_ + ntheta_) % ntheta_;
      const double th = (j + 0.5) * dth, e1 = std::cos(th), e2 = std::sin(th);
      const double s = p1 * e1 + p2 * e2;
      if (s <= 0.0) continue;
      const double perp2 = std::max(0.0, rho * rho - s * s);
      for (int k = k0; k <= k1; k++) {
        const double h = za - (lo + (k + 0.5) * dz);
        const double d2 = perp2 + h * h;
        if (d2 >= R * R) continue;
        take(best[j * nz_ + k], s + std::sqrt(R * R - d2), tag[i]);
      }
    }
  }
  MPI_Allreduce(MPI_IN_PLACE, best.data(), ncell, MPI_DOUBLE_INT, MPI_MAXLOC, world);

  loads_.clear();
  std::unordered_map<int, size_t> index;
  auto add = [&](int t, double f1, double f2, double fa) {
    auto it = index.find(t);
    size_t n;
    if (it == index.end()) {
      n = loads_.size();
      index.emplace(t, n);
      loads_.push_back(Load{t, {0.0, 0.0, 0.0}});
    } else {
      n = it->second;
    }
    loads_[n].f[a1_] += f1;
    loads_[n].f[a2_] += f2;
    loads_[n].f[axis_] += fa;
  };
  // Local membrane envelope: the largest exit radius within +-window cells
  // (theta wraps, the axial index is clamped).
  std::vector<double> renv(ncell, 0.0);
  for (int j = 0; j < ntheta_; j++)
    for (int k = 0; k < nz_; k++) {
      double m = -DBL_MAX;
      for (int dj = -window_; dj <= window_; dj++)
        for (int dk = -window_; dk <= window_; dk++) {
          const int jj = ((j + dj) % ntheta_ + ntheta_) % ntheta_;
          const int kk = k + dk;
          if (kk < 0 || kk >= nz_) continue;
          m = std::max(m, best[jj * nz_ + kk].value);
        }
      renv[j * nz_ + k] = m;
    }
  double ftot = 0.0, rsum = 0.0, rhsum = 0.0;
  long nhit = 0;
  for (int j = 0; j < ntheta_; j++) {
    int ncol = 0;
    for (int k = 0; k < nz_; k++)
      if (best[j * nz_ + k].value > 0.0) ncol++;
    if (ncol == 0) continue;
    const double dzeff = H / ncol;
    const double th = (j + 0.5) * dth, e1 = std::cos(th), e2 = std::sin(th);
    for (int k = 0; k < nz_; k++) {
      const DoubleInt &c = best[j * nz_ + k];
      if (!(c.value > 0.0)) continue;
      const double r = renv[j * nz_ + k];
      const double F = P * r * dth * dzeff;  // [N]
      add(c.tag, -F * e1, -F * e2, 0.0);
      ftot += F;
      rsum += r;
      rhsum += c.value;
      nhit++;
    }
  }
  const double rmem = nhit > 0 ? rsum / nhit : 0.0;

  // End faces: rays along the axis on a square grid of spacing dz.
  double fend[2] = {0.0, 0.0};
  if (ends_) {
    const double hgrid = dz;
    const int ng = std::max(1, static_cast<int>(std::ceil(2.0 * rho_out / hgrid)));
    const double origin = -0.5 * ng * hgrid;  // grid centred on the axis
    std::vector<DoubleInt> top(ng * ng, DoubleInt{-DBL_MAX, 0x7fffffff});
    std::vector<DoubleInt> bot(ng * ng, DoubleInt{-DBL_MAX, 0x7fffffff});
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      const double R = radius[i];
      const double za = x[i][axis_];
      const bool near_top = za + R >= amax - shell, near_bot = za - R <= amin + shell;
      if (!near_top && !near_bot) continue;
      const double p1 = x[i][a1_] - c1_, p2 = x[i][a2_] - c2_;
      const int u0 = std::max(0, static_cast<int>(std::ceil((p1 - R - origin) / hgrid - 0.5)));
      const int u1 =
          std::min(ng - 1, static_cast<int>(std::floor((p1 + R - origin) / hgrid - 0.5)));
      const int v0 = std::max(0, static_cast<int>(std::ceil((p2 - R - origin) / hgrid - 0.5)));
      const int v1 =
          std::min(ng - 1, static_cast<int>(std::floor((p2 + R - origin) / hgrid - 0.5)));
      for (int u = u0; u <= u1; u++)
        for (int v = v0; v <= v1; v++) {
          const double d1 = origin + (u + 0.5) * hgrid - p1, d2 = origin + (v + 0.5) * hgrid - p2;
          const double q = R * R - d1 * d1 - d2 * d2;
          if (q <= 0.0) continue;
          const double sq = std::sqrt(q);
          // Offsets keep the compared values positive (a hit is value > 0).
          if (near_top) take(top[u * ng + v], za + sq - amin + R, tag[i]);
          if (near_bot) take(bot[u * ng + v], amax - (za - sq) + R, tag[i]);
        }
    }
    MPI_Allreduce(MPI_IN_PLACE, top.data(), ng * ng, MPI_DOUBLE_INT, MPI_MAXLOC, world);
    MPI_Allreduce(MPI_IN_PLACE, bot.data(), ng * ng, MPI_DOUBLE_INT, MPI_MAXLOC, world);
    const double F = P * hgrid * hgrid;
    for (int c = 0; c < ng * ng; c++) {
      if (top[c].value > 0.0) {
        add(top[c].tag, 0.0, 0.0, -F);
        fend[0] += F;
      }
      if (bot[c].value > 0.0) {
        add(bot[c].tag, 0.0, 0.0, F);
        fend[1] += F;
      }
    }
  }

  diag_[0] = P;
  diag_[1] = ftot;
  diag_[2] = rmem;
  diag_[3] = H;
  diag_[4] = rmem > 0.0 ? ftot / (2.0 * kPi * rmem * H) : 0.0;
  diag_[5] = static_cast<double>(nhit) / ncell;
  diag_[6] = static_cast<double>(loads_.size());
  diag_[7] = fend[0];
  diag_[8] = fend[1];
  diag_[9] = c1_;
  diag_[10] = c2_;
  diag_[11] = nhit > 0 ? rhsum / nhit : 0.0;
}

void FixSoftbondMembrane::apply_loads() {
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  double **f = atom->f;
  for (const Load &l : loads_) {
    const int i = atom->map(l.tag);
    if (i < 0 || i >= nlocal || !(mask[i] & groupbit)) continue;
    f[i][0] += l.f[0];
    f[i][1] += l.f[1];
    f[i][2] += l.f[2];
  }
}

double FixSoftbondMembrane::compute_vector(int n) {
  if (n < 0 || n >= size_vector) return 0.0;
  return diag_[n];
}

}  // namespace softbond
