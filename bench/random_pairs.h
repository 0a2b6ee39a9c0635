#pragma once
// Direction pairs for the benches: l and v uniform on the upper hemisphere, a fixed seed.
#include <algorithm>
#include <cmath>
#include <random>

#include "eval/directions.h"

namespace facet::bench {

inline Directions random_pairs(size_t n) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0, 1);
  auto dir = [&] {
    const double z = u(rng), phi = 2 * M_PI * u(rng), r = std::sqrt(std::max(0.0, 1 - z * z));
    return glm::dvec3(r * std::cos(phi), r * std::sin(phi), z);
  };
  Directions d;
  for (size_t i = 0; i < n; ++i) d.push(dir(), dir());
  return d;
}

}  // namespace facet::bench
