#include <gtest/gtest.h>
#include "neurocore/neurocore.hpp"
using namespace neurocore;
TEST(Smoke, Builds) {
  TwoLinkArm arm;
  EXPECT_GT(arm.mass_matrix(Vector2::Zero()).determinant(), 0);
}
