"""The linear point contact's normal stiffness (PFC deformability method, doc/model.md §2).

The stiffness rule is implemented for the simulation in C++, in
contact_models/physics/point_contact.h (point_stiffness_ball_ball, point_stiffness_ball_wall,
used by the pfc/linear normal model).  The toolkit needs the same numbers before a run (the
genesis time step, the contact stress of a packing), and takes them from this module only;
tests/post/test_point_contact.py compares these functions with the header's, computed by
tests/unit/point_contact_values.cpp.

  kn = A E_c / L,  A = pi r^2
  ball-ball: r = min(R1, R2), L = R1 + R2   ->  kn = pi min(R1, R2)^2 E_c / (R1 + R2)
  ball-wall: r = L = R                      ->  kn = pi R E_c
"""

import math


def kn_ball_ball(r1_m: float, r2_m: float, modulus_pa: float) -> float:
    """Normal stiffness [N/m] of two spheres of radii r1_m, r2_m in contact."""
    return math.pi * min(r1_m, r2_m) ** 2 * modulus_pa / (r1_m + r2_m)


def kn_ball_wall(r_m: float, modulus_pa: float) -> float:
    """Normal stiffness [N/m] of a sphere of radius r_m against a rigid wall."""
    return math.pi * r_m * modulus_pa
