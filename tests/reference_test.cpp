#include <gtest/gtest.h>

#include "reference/cook_torrance.h"

TEST(Placeholder, Builds) {
  using namespace pbrcheck::ref;
  BrdfModel m;
  EXPECT_GT(D_GGX(1.0, 0.5, m), 0.0);
}
