// Rusinkiewicz's half/difference angles: the slice's pairs have the stated θh, φh and θd.
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "eval/slice.h"

namespace facet::test {
namespace {

TEST(Slice, HalfAndDifferenceAngles) {
  for (double th : {0.0, 0.3, 1.2})
    for (double ph : {0.0, 0.8})
      for (double td : {0.0, 0.5, 1.4})
        for (double pd : {0.0, M_PI / 2, 2.0}) {
          glm::dvec3 l, v;
          half_diff_to_pair(th, ph, td, pd, l, v);
          EXPECT_NEAR(glm::length(l), 1.0, 1e-14);
          EXPECT_NEAR(glm::length(v), 1.0, 1e-14);
          const glm::dvec3 h = glm::normalize(l + v);
          EXPECT_NEAR(std::acos(std::min(1.0, h.z)), th, 1e-7);
          if (th > 0) EXPECT_NEAR(std::atan2(h.y, h.x), ph, 1e-12);
          EXPECT_NEAR(glm::dot(l, h), std::cos(td), 1e-12);
        }
}

TEST(Slice, GridCoversTheQuarter) {
  const Directions d = slice_directions(4, 3, M_PI / 2, 0);
  ASSERT_EQ(d.size(), 12u);
  const glm::dvec3 h0 = glm::normalize(d.l(0) + d.v(0));
  EXPECT_NEAR(std::acos(h0.z), 0.5 / 4 * M_PI / 2, 1e-9);  // first pixel center
}

}  // namespace
}  // namespace facet::test
