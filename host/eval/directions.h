#pragma once
// Arrays of direction pairs (l = wi, v = wo) in the local frame, as structure of arrays.
#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

namespace facet {

struct Directions {
  std::vector<double> lx, ly, lz, vx, vy, vz;
  size_t size() const { return lx.size(); }
  void push(const glm::dvec3& l, const glm::dvec3& v) {
    lx.push_back(l.x); ly.push_back(l.y); lz.push_back(l.z);
    vx.push_back(v.x); vy.push_back(v.y); vz.push_back(v.z);
  }
  glm::dvec3 l(size_t i) const { return {lx[i], ly[i], lz[i]}; }
  glm::dvec3 v(size_t i) const { return {vx[i], vy[i], vz[i]}; }
};

}  // namespace facet
