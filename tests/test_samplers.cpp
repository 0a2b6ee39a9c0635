#include <gtest/gtest.h>
TEST(Samplers, Placeholder) { SUCCEED(); }
