// Prints the point-contact normal stiffnesses of physics/point_contact.h for the radii and
// moduli given on the command line, so that the toolkit's Python statement of the same rule
// (post/softbond/point_contact.py) can be compared with it (tests/post/test_point_contact.py).
//
//   point_contact_values R1_m R2_m Ec_Pa [R1_m R2_m Ec_Pa ...]
//
// One line per triple: kn ball-ball (R1, R2) and kn ball-wall (R1), in N/m, 17 digits.
#include <cstdio>
#include <cstdlib>

#include "physics/point_contact.h"

int main(int argc, char **argv) {
  if (argc < 4 || (argc - 1) % 3 != 0) {
    std::fprintf(stderr, "usage: point_contact_values R1_m R2_m Ec_Pa [R1_m R2_m Ec_Pa ...]\n");
    return 2;
  }
  for (int i = 1; i + 2 < argc; i += 3) {
    const double r1_m = std::strtod(argv[i], nullptr);
    const double r2_m = std::strtod(argv[i + 1], nullptr);
    const double modulus_Pa = std::strtod(argv[i + 2], nullptr);
    const double kappa = 1.0;  // kn does not depend on kn/ks
    const auto ball = softbond::point_stiffness_ball_ball(r1_m, r2_m, modulus_Pa, kappa);
    const auto wall = softbond::point_stiffness_ball_wall(r1_m, modulus_Pa, kappa);
    std::printf("%.17g %.17g\n", ball.kn_N_per_m, wall.kn_N_per_m);
  }
  return 0;
}
