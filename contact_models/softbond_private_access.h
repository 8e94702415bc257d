// Access to three private LIGGGHTS members that an extension outside the
// source tree needs (liggghts-extension-notes.md): Modify::fix_map (to
// register fix styles), Settings::settings (to name the style in the
// "unknown keyword" error), Thermo::lostflag (thermo_modify lost, for fix
// softbond/guard).  Uses the standard explicit-instantiation rule
// that lets a template argument name a private member.
#ifndef SOFTBOND_PRIVATE_ACCESS_H
#define SOFTBOND_PRIVATE_ACCESS_H

#include <map>
#include <string>

#include "modify.h"
#include "settings.h"
#include "thermo.h"

namespace softbond {
namespace access {

template <typename Tag, typename Tag::type Member>
struct Grant {
  friend typename Tag::type member_of(Tag) { return Member; }
};

using FixCreatorFn = LAMMPS_NS::Fix *(*)(LAMMPS_NS::LAMMPS *, int, char **);

struct ModifyFixMap {
  using type = std::map<std::string, FixCreatorFn> *LAMMPS_NS::Modify::*;
  friend type member_of(ModifyFixMap);
};

struct SettingsMap {
  using type = std::map<std::string, ::Setting *> Settings::*;
  friend type member_of(SettingsMap);
};

struct ThermoLostFlag {
  using type = int LAMMPS_NS::Thermo::*;
  friend type member_of(ThermoLostFlag);
};

// Defined in src/private_access.cpp, the one translation unit that
// instantiates the grants.
std::map<std::string, FixCreatorFn> &fix_map(LAMMPS_NS::Modify &modify);
std::map<std::string, ::Setting *> &settings_map(::Settings &settings);
// thermo_modify lost: 0 ignore, 1 warn, 2 error (LIGGGHTS thermo.cpp enum).
int thermo_lost_flag(LAMMPS_NS::Thermo &thermo);

}  // namespace access
}  // namespace softbond

#endif
