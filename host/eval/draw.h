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
// FieldError "sampler" naming them for another.
facet_sampler parse_draw_sampler(const std::string& name);
std::vector<std::string> draw_sampler_names();  // those it takes, in FACET_SAMPLER_LIST order

// Rows in, planes out, all used in place (CL_MEM_USE_HOST_PTR: the caller keeps them alive until
// the call returns): views o and directions l are n rows x y z, points u n rows u1 u2.
class Drawer {
 public:
  Drawer(Runtime& rt, ProgramCache& cache) : rt_(rt), cache_(cache) {}
  // Validates the material (std::invalid_argument), then draws l at each view o from u: out holds
  // 4 planes of n, l.x, l.y, l.z and the density. Returns the device seconds.
  double draw(const Material& m, facet_sampler s, size_t n, const float* o, const float* u, float* out);
  // The density per solid angle of each l at its view o (0 below either horizon): out holds n.
  double pdf(const Material& m, facet_sampler s, size_t n, const float* o, const float* l, float* out);

 private:
  double launch(const char* kernel, int planes, const Material& m, facet_sampler s, size_t n, const float* o,
                const float* in, int in_width, float* out);
  Runtime& rt_;
  ProgramCache& cache_;
};

}  // namespace facet
