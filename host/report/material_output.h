#pragma once
// A material in reports: its model and the parameters that model reads (by the traits of
// shared/model.h), as JSON for --json and file metadata, and as one line of text.
#include <string>

#include <nlohmann/json.hpp>

#include "model/resolved.h"

namespace facet {

// ndf, masking, fresnel, diffuse, then alpha and alpha_y (the Gaussian: alpha and gaussian_c),
// exponent, or nu and nv; f0, ior, or eta and k; diffuse_albedo; kulla_conty {E_avg, F_ms}.
nlohmann::json material_json(const ResolvedMaterial& m);

// "ggx/smith-correlated/schlick  alpha 0.25 x 0.25  f0 0.04,0.04,0.04", the same fields.
std::string material_summary(const ResolvedMaterial& m);

}  // namespace facet
