// The single translation unit that grants access to the private members
// named in contact_models/softbond_private_access.h.
#include "softbond_private_access.h"

namespace softbond {
namespace access {

template struct Grant<ModifyFixMap, &LAMMPS_NS::Modify::fix_map>;
template struct Grant<SettingsMap, &::Settings::settings>;
template struct Grant<ThermoLostFlag, &LAMMPS_NS::Thermo::lostflag>;
template struct Grant<OutputRestartFlag, &LAMMPS_NS::Output::restart_flag>;
template struct Grant<OutputNextRestart, &LAMMPS_NS::Output::next_restart>;

std::map<std::string, FixCreatorFn> &fix_map(LAMMPS_NS::Modify &modify) {
  return *(modify.*member_of(ModifyFixMap()));
}

std::map<std::string, ::Setting *> &settings_map(::Settings &settings) {
  return settings.*member_of(SettingsMap());
}

int thermo_lost_flag(LAMMPS_NS::Thermo &thermo) { return thermo.*member_of(ThermoLostFlag()); }

LAMMPS_NS::bigint next_periodic_restart(LAMMPS_NS::Output &output) {
  return output.*member_of(OutputRestartFlag()) ? output.*member_of(OutputNextRestart()) : -1;
}

}  // namespace access
}  // namespace softbond
