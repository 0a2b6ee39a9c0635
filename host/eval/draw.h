#pragma once
// The integrators' samplers over arrays of views (kernels/sample.cl): directions drawn from given
// points, and the density of given directions. For the Python package's facet.sample and
// facet.pdf; float precision, programs specialized to the model and the sampler.
#include <string>
#include <vector>

#include "cl/program_cache.h"
#include "model/material.h"

namespace facet {

// "uniform", "cosine", "ndf", "vndf" (the samplers with a density for any direction); throws
// std::invalid_argument naming the others.
facet_sampler parse_draw_sampler(const std::string& name);
std::vector<std::string> draw_sampler_names();  // those it takes, in FACET_SAMPLER_LIST order

// Structure of arrays, n values each.
struct DrawResult {
  size_t n = 0;
  std::vector<float> planes;  // draw: l.x, l.y, l.z, density; pdf: density
  double seconds = 0;         // device time
};

class Drawer {
 public:
  Drawer(Runtime& rt, ProgramCache& cache) : rt_(rt), cache_(cache) {}
  // Validates the material (std::invalid_argument), then draws l at each view o from (u1, u2).
  DrawResult draw(const Material& m, facet_sampler s, size_t n, const float* const o[3], const float* u1,
                  const float* u2);
  // The density per solid angle of each l at its view o (0 below either horizon).
  DrawResult pdf(const Material& m, facet_sampler s, size_t n, const float* const o[3], const float* const l[3]);

 private:
  DrawResult launch(const char* kernel, int planes, const Material& m, facet_sampler s, size_t n,
                    const float* const o[3], const float* const a[3]);
  Runtime& rt_;
  ProgramCache& cache_;
};

}  // namespace facet
