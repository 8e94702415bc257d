#ifndef SOFTBOND_REGISTER_STYLES_H
#define SOFTBOND_REGISTER_STYLES_H

namespace LAMMPS_NS {
class LAMMPS;
}

namespace softbond {
// Registers the contact models, the granular pair/wall variants that use
// them, and the fix styles of this project with a freshly built LAMMPS.
void register_styles(LAMMPS_NS::LAMMPS *lmp);
}  // namespace softbond

#endif
