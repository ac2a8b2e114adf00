#include <gtest/gtest.h>
#include "expr/cuik_parser.h"
TEST(Smoke, Builds) { EXPECT_NO_THROW(cuik::ParseCuik("[SYSTEM VARS] x : [0,1]", "f", {})); }
