#include "report/material_output.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace facet {

nlohmann::json material_json(const ResolvedMaterial& rm) {
  const Material& m = rm.material;
  nlohmann::json j{{"ndf", ndf_name(m.ndf)},
                   {"masking", masking_name(m.masking)},
                   {"fresnel", fresnel_name(m.fresnel)},
                   {"diffuse", diffuse_name(m.diffuse)}};
  switch (ndf_params(m.ndf)) {
  case FACET_PARAMS_EXPONENT: j["exponent"] = m.exponent_x; break;
  case FACET_PARAMS_EXPONENTS: j["nu"] = m.exponent_x, j["nv"] = m.exponent_y; break;
  case FACET_PARAMS_WIDTH:
    j["alpha"] = m.alpha_x;
    if (!FACET_NDF_IS_ISOTROPIC(m.ndf)) j["alpha_y"] = m.alpha_y;
    break;
  }
  if (m.ndf == FACET_NDF_GAUSSIAN) j["gaussian_c"] = rm.gaussian_c;
  switch (m.fresnel) {
  case FACET_FRESNEL_SCHLICK: j["f0"] = m.f0; break;
  case FACET_FRESNEL_DIELECTRIC: j["ior"] = m.ior; break;
  case FACET_FRESNEL_CONDUCTOR: j["eta"] = m.eta, j["k"] = m.k; break;
  default: break;
  }
  if (m.diffuse == FACET_DIFFUSE_LAMBERT) j["diffuse_albedo"] = m.diffuse_albedo;
  if (m.compensate) j["kulla_conty"] = {{"E_avg", m.ms_eavg}, {"F_ms", m.ms_f}};
  return j;
}

std::string material_summary(const ResolvedMaterial& rm) {
  const Material& m = rm.material;
  std::string s = model_label(m);
  switch (ndf_params(m.ndf)) {
  case FACET_PARAMS_EXPONENT: s += fmt::format("  exponent {}", m.exponent_x); break;
  case FACET_PARAMS_EXPONENTS: s += fmt::format("  nu {} nv {}", m.exponent_x, m.exponent_y); break;
  case FACET_PARAMS_WIDTH:
    if (m.ndf == FACET_NDF_GAUSSIAN)
      s += fmt::format("  m {}  c {:.10g} (so that ∫D(n·h)dω = 1; Gauss-Kronrod in double, integral error ≤ {:.1e})",
                       m.alpha_x, rm.gaussian_c, rm.gaussian_c_error);
    else if (FACET_NDF_IS_ISOTROPIC(m.ndf))
      s += fmt::format("  alpha {}", m.alpha_x);
    else
      s += fmt::format("  alpha {} x {}", m.alpha_x, m.alpha_y);
    break;
  }
  switch (m.fresnel) {
  case FACET_FRESNEL_SCHLICK: s += fmt::format("  f0 {}", fmt::join(m.f0, ",")); break;
  case FACET_FRESNEL_DIELECTRIC: s += fmt::format("  ior {}", m.ior); break;
  case FACET_FRESNEL_CONDUCTOR: s += fmt::format("  eta {}  k {}", fmt::join(m.eta, ","), fmt::join(m.k, ",")); break;
  default: break;
  }
  if (m.diffuse == FACET_DIFFUSE_LAMBERT) s += fmt::format("  diffuse {}", fmt::join(m.diffuse_albedo, ","));
  return s;
}

}  // namespace facet
