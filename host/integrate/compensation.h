#pragma once
// Kulla & Conty 2017 energy compensation from facet's own directional-albedo integrals.
#include "integrate/integrator.h"

namespace facet {

// Fills m's compensation fields: E(μ_k) of m's specular lobe with F = 1 (no diffuse) at the
// table's μ_k by quadrature, E_avg of the piecewise-linear table, and F_ms from the average
// Fresnel F_avg = 2 ∫ F(μ) μ dμ. Returns the device seconds it took.
double add_compensation(Material& m, Integrator& in, const IntegrateOptions& o = {});

}  // namespace facet
