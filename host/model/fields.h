#pragma once
// A material as the user gives it, field by field: what the model flags of the CLI, a scene
// file's "materials" entry and facet.Material(...) fill in, each field optional. build_material
// is the one place of facet's material rules: the defaults; alpha or roughness (α = r²), not
// both; a width gives an exponent model (PARAMS EXPONENT, shared/model.h) its exponent
// e = 2/α² − 2; exponent, then nu and nv; masking none by default for the lobe models; diffuse
// adds a Lambert base; every range (limits:: of model/material.h).
#include <optional>
#include <string>

#include "model/material.h"

namespace facet {

struct MaterialFields {
  std::optional<std::string> ndf, masking, fresnel;
  std::optional<double> alpha, roughness, alpha_y, exponent, nu, nv, ior;
  std::optional<Rgb> f0, eta, k, diffuse;
  std::optional<bool> compensate;
};

// The validated material. Errors name the field as a scene file spells it: FieldError (an
// unknown name, a width an exponent model cannot take, a masking a lobe model does not take),
// FieldConflict (alpha and roughness), ParameterError (a value outside its range, on the field
// the user gave: an exponent model's range error names exponent, nu or nv as given). The front
// ends spell the fields their way (cli/flag_errors.cpp: --alpha-y; a scene file: materials.3.alpha_y).
Material build_material(const MaterialFields& f);

}  // namespace facet
