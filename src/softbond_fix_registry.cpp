#include "softbond_fix_registry.h"

#include "fix_softbond_install.h"
#include "lammps.h"
#include "modify.h"
#include "softbond_private_access.h"

namespace softbond {
namespace {

template <typename T>
LAMMPS_NS::Fix *create_fix(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg) {
  return new T(lmp, narg, arg);
}

}  // namespace

void register_fix_styles(LAMMPS_NS::LAMMPS *lmp) {
  auto &map = access::fix_map(*lmp->modify);
  map["softbond/install"] = &create_fix<FixSoftbondInstall>;
}

}  // namespace softbond
