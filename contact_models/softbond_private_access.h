// Access to three private LIGGGHTS members that an extension outside the
// source tree needs (liggghts-extension-notes.md): Modify::fix_map (to
// register fix styles), Settings::settings (to name the style in the
// "unknown keyword" error).  Uses the standard explicit-instantiation rule
// that lets a template argument name a private member.
#ifndef SOFTBOND_PRIVATE_ACCESS_H
#define SOFTBOND_PRIVATE_ACCESS_H

#include <map>
#include <string>

#include "modify.h"
#include "settings.h"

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

// Defined in src/private_access.cpp, the one translation unit that
// instantiates the grants.
std::map<std::string, FixCreatorFn> &fix_map(LAMMPS_NS::Modify &modify);
std::map<std::string, ::Setting *> &settings_map(::Settings &settings);

}  // namespace access
}  // namespace softbond

#endif
