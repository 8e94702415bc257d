#ifndef SOFTBOND_FIX_REGISTRY_H
#define SOFTBOND_FIX_REGISTRY_H

namespace LAMMPS_NS {
class LAMMPS;
}

namespace softbond {
// Inserts this project's fix styles into the LAMMPS instance's fix map.
void register_fix_styles(LAMMPS_NS::LAMMPS *lmp);
}  // namespace softbond

#endif
