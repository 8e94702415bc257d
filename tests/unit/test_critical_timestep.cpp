// PFC-style critical time-step estimates, doc/model.md §10.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/critical_timestep.h"

namespace {

TEST(CriticalTimestep, TranslationalIsSqrtMassOverStiffness) {
  // One sqrt of an exactly representable quotient: correctly rounded, so 1 ulp suffices.
  EXPECT_DOUBLE_EQ(softbond::critical_timestep_translational_s(4.0e-6, 1.0e6), 2.0e-6);
}

TEST(CriticalTimestep, RotationalIsSqrtInertiaOverRotationalStiffness) {
  EXPECT_DOUBLE_EQ(softbond::critical_timestep_rotational_s(9.0e-12, 1.0), 3.0e-6);
}

TEST(CriticalTimestep, UnattachedBodyHasInfiniteTimestep) {
  EXPECT_TRUE(std::isinf(softbond::critical_timestep_translational_s(1.0, 0.0)));
  EXPECT_TRUE(std::isinf(softbond::critical_timestep_rotational_s(1.0, -1.0)));
}

}  // namespace
