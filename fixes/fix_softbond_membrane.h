// fix ID group softbond/membrane pressure P [axis x|y|z] [center c1 c2|auto]
//                                [ntheta N] [nz N] [ends yes|no] [every N]
//                                [lo Z|v_name|auto] [hi Z|v_name|auto] [shell dr]
//
// A flexible confining membrane around a cylindrical specimen (doc/model.md §11,
// a deformable membrane): a uniform pressure P acting
// on the lateral surface of the group (and, with ends yes, on its two end
// faces), transmitted to the outermost particles by ray casting.  Every
// `every` steps:
//   * the lateral surface is discretised into ntheta x nz cells of the
//     current cylinder (axial range lo..hi, default the extent of the group
//     along the axis, min(z - R) .. max(z + R)); the centre of cell (j, k)
//     casts a ray from the axis radially outward at angle theta_j and
//     height z_k;
//   * the particle whose sphere surface the ray leaves last (largest exit
//     radius r_hit) is the one the membrane touches there;
//   * that particle is loaded with P * r_hit * dtheta * dz_k along -e_r(theta_j)
//     (horizontal, through its centre: no torque), where dz_k = H / n_hit(j)
//     spreads the column height H over the n_hit(j) cells of column j whose
//     ray hits something, i.e. a membrane bridges the few rays that miss
//     (only possible at the rough ends) instead of losing their area;
//   * ends yes: a square grid (spacing = the lateral cell height) on each
//     end face casts rays along -axis / +axis; the first particle hit gets
//     P * spacing^2 (the total end force is P * (hit cells) * spacing^2).
// Between updates the same forces (vectors, by atom ID) are re-applied.
// Approximations: the membrane has no stiffness or tension of its own, it
// loads the particles it touches first along the ray direction (not along
// the local surface normal), and it is re-fitted to the deformed specimen
// each update (so it follows bulging and shear bands exactly).
//   pressure P   [Pa]   required; a number or v_name (equal-style variable,
//                       re-evaluated at every update); >= 0 (compressive)
//   axis         default z
//   center c1 c2 [m]    axis position in the two other coordinates; default
//                       auto = the group's centroid, re-computed each update
//   ntheta N     default 48;   nz N  default 32   (cells; aim for cell size
//                       about one mean particle radius)
//   every N      default 1
//   lo, hi       [m]    axial range of the membrane; default auto
//   shell dr     [m]    only particles whose outer radial distance exceeds
//                       (max over the group) - dr are ray-cast; default
//                       4 x the largest radius of the group
// The fix must be defined before fix damping/local (it adds forces in
// post_force).  Global vector (f_ID[k]):
//   1 P, the pressure applied [Pa]
//   2 total lateral force sum |F| [N]
//   3 membrane radius: mean r_hit over the lateral rays that hit [m]
//   4 membrane height H = hi - lo [m]
//   5 lateral stress applied = [2] / (2 pi [3] [4]) [Pa]
//   6 fraction of lateral rays that hit a particle [-]
//   7 number of particles loaded (lateral + ends) [-]
//   8 total end force on the hi face (along -axis) [N]
//   9 total end force on the lo face (along +axis) [N]
//  10 axis centre coordinate c1 [m];  11  c2 [m]
#ifndef SOFTBOND_FIX_SOFTBOND_MEMBRANE_H
#define SOFTBOND_FIX_SOFTBOND_MEMBRANE_H

#include <string>
#include <vector>

#include "fix.h"

namespace softbond {

class FixSoftbondMembrane : public LAMMPS_NS::Fix {
 public:
  FixSoftbondMembrane(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);
  int setmask() override;
  void init() override;
  void setup(int vflag) override;
  void post_force(int vflag) override;
  double compute_vector(int n) override;

 private:
  struct Load {
    int tag;
    double f[3];  // [N]
  };
  struct Bound {  // a number, a variable, or automatic
    enum Kind { Auto, Value, Var } kind = Auto;
    double value = 0.0;
    std::string var;
    int ivar = -1;
  };

  void parse(int narg, char **arg);
  double evaluate(Bound &b);
  void update_loads();
  void apply_loads();

  Bound pressure_, lo_, hi_;
  int axis_ = 2;  // index of the axis; a1_, a2_ the other two (right-handed)
  int a1_ = 0, a2_ = 1;
  bool auto_center_ = true;
  double c1_ = 0.0, c2_ = 0.0;
  int ntheta_ = 48, nz_ = 32, every_ = 1, window_ = 1;
  bool ends_ = false;
  double shell_ = -1.0;  // [m], < 0: 4 x max radius
  std::vector<Load> loads_;
  double diag_[12] = {0};
  long last_update_ = -1;
};

}  // namespace softbond

#endif
