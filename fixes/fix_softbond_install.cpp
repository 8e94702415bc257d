#include "fix_softbond_install.h"

#include <mpi.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>

#include "error.h"
#include "group.h"
#include "fix_args.h"
#include "softbond_runtime.h"

namespace softbond {
namespace {

constexpr const char *kStyle = "fix softbond/install";

}  // namespace

FixSoftbondInstall::FixSoftbondInstall(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg) {
  scalar_flag = 1;
  global_freq = 1;
  extscalar = 0;
  for (int a = 3; a < narg; a += 2) {
    const std::string key = arg[a];
    require_values(error, kStyle, a, 1, narg, arg);
    if (key == "allowNone") {
      const std::string v = arg[a + 1];
      if (v != "yes" && v != "no") {
        std::ostringstream s;
        s << kStyle << ": allowNone = '" << v << "' is not accepted; accepted values: yes no";
        error->all(FLERR, s.str().c_str());
      }
      allow_none_ = v == "yes";
      continue;
    }
    const double v = parse_number(error, kStyle, arg[a], arg[a + 1]);
    if (key == "gap") {
      if (!(v >= 0.0 && v <= 2.0 * SoftbondRuntime::kMaxGapFactor))
        out_of_range(error, kStyle, "gap", v, "[0, 0.04] (gap / mean radius)");
      gap_factor_ = v;
    } else if (key == "seed") {
      if (!(v >= 0.0) || v != static_cast<long long>(v))
        out_of_range(error, kStyle, "seed", v, ">= 0, integer");
      seed_ = static_cast<long long>(v);
    } else {
      std::ostringstream s;
      s << kStyle << ": unknown keyword '" << key << "'; accepted keywords: gap seed allowNone";
      error->all(FLERR, s.str().c_str());
    }
  }
}

int FixSoftbondInstall::setmask() { return LAMMPS_NS::FixConst::PRE_FORCE; }

void FixSoftbondInstall::setup_pre_force(int) {
  if (done_) return;
  BondInstallRequest &req = SoftbondRuntime::instance().install;
  req.pending = true;
  req.gap_factor = gap_factor_;
  req.seed = static_cast<uint64_t>(seed_);
  req.groupbit = groupbit;
  req.min_gap_ratio = HUGE_VAL;
  done_ = true;
}

// After the setup force evaluation the softbond model has taken the request;
// if it is still pending, no cohesion softbond pair style exists.
void FixSoftbondInstall::setup(int) {
  if (SoftbondRuntime::instance().install.pending)
    error->all(FLERR,
               "fix softbond/install: no pair style with 'cohesion softbond' evaluated "
               "any pair; define 'pair_style gran model pfc/linear ... cohesion softbond' "
               "before the run that installs bonds");
  if (!installed_checked_) check_installed_any();
}

// Zero bonds is almost always a mistake (the contacts opened before the
// install, a wrong group, a too small gap): stop unless allowNone yes.
void FixSoftbondInstall::check_installed_any() {
  installed_checked_ = true;
  SoftbondRuntime &rt = SoftbondRuntime::instance();
  if (rt.installed_last > 0 || allow_none_) return;
  double gap = rt.install.min_gap_ratio;
  MPI_Allreduce(MPI_IN_PLACE, &gap, 1, MPI_DOUBLE, MPI_MIN, world);
  std::ostringstream s;
  s << kStyle << ": installed 0 bonds: no pair of atoms in group '" << group->names[igroup]
    << "' has a surface gap <= gap (R1 + R2)/2 with gap = " << gap_factor_ << "; ";
  if (std::isfinite(gap))
    s << "the smallest surface gap found is " << gap << " (R1 + R2)/2";
  else
    s << "no pair of the group is within the neighbour cutoff";
  s << ". Install before the contacts open, raise 'gap' (accepted range [0, 0.04]), or add "
       "'allowNone yes' to accept zero bonds";
  error->all(FLERR, s.str().c_str());
}

double FixSoftbondInstall::compute_scalar() {
  return static_cast<double>(SoftbondRuntime::instance().installed_last);
}

}  // namespace softbond
