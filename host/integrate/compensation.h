#pragma once
// Kulla & Conty 2017 energy compensation from facet's own directional-albedo integrals.
#include <map>
#include <string>

#include "integrate/integrator.h"

namespace facet {

// Fills m's compensation fields: E(μ_k) of m's specular lobe with F = 1 (no diffuse) at the
// table's μ_k by quadrature, E_avg of the piecewise-linear table, and F_ms from the average
// Fresnel F_avg = 2 ∫ F(μ) μ dμ. Returns the device seconds it took.
double add_compensation(Material& m, Integrator& in, const IntegrateOptions& o = {});

// Tables computed once per material (its model and parameters), for callers that see the same
// material again: the shader's frames, the Python package's calls.
class CompensationCache {
 public:
  // m with its table filled in (m as it is when it asks for none or already has one).
  Material with_table(const Material& m, Integrator& in);

 private:
  std::map<std::string, Material> done_;
};

}  // namespace facet
