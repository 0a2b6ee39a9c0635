#include "model/fields.h"

#include <fmt/format.h>

#include "core/field_error.h"

namespace facet {

namespace {

// A name parser's std::invalid_argument as a FieldError on `field`.
template <typename Parse>
auto parse_field(const std::string& field, const std::string& name, Parse parse) {
  try {
    return parse(name);
  } catch (const std::invalid_argument& e) {
    throw FieldError(field, e.what());
  }
}

}  // namespace

Material build_material(const MaterialFields& f) {
  Material m;
  if (f.ndf) m.ndf = parse_field("ndf", *f.ndf, parse_ndf);
  m.masking = FACET_NDF_IS_LOBE(m.ndf) ? FACET_MASKING_NONE : FACET_MASKING_SMITH_CORRELATED;
  if (f.masking) m.masking = parse_field("masking", *f.masking, parse_masking);
  if (f.fresnel) m.fresnel = parse_field("fresnel", *f.fresnel, parse_fresnel);

  if (f.alpha && f.roughness) throw FieldConflict("alpha", "roughness", "use one (α = r²)");
  if (f.roughness) {
    check_range(*f.roughness, limits::roughness, "roughness");
    m.alpha_x = *f.roughness * *f.roughness;
  } else if (f.alpha) {
    m.alpha_x = *f.alpha;
  }
  m.alpha_y = f.alpha_y ? *f.alpha_y : m.alpha_x;
  if (ndf_params(m.ndf) == FACET_PARAMS_EXPONENT && (f.alpha || f.roughness) && !f.exponent) {
    if (f.roughness && !limits::blinn_phong_alpha.contains(m.alpha_x))
      throw FieldError("roughness", fmt::format("{} gives the {} width α = r² = {}, outside {}", *f.roughness,
                                                ndf_name(m.ndf), m.alpha_x, range_text(limits::blinn_phong_alpha)));
    m.exponent_x = m.exponent_y = blinn_phong_exponent(m.alpha_x, "alpha");
  }
  if (f.exponent) m.exponent_x = m.exponent_y = *f.exponent;
  if (f.nu) m.exponent_x = *f.nu;
  if (f.nv) m.exponent_y = *f.nv;

  if (f.f0) m.f0 = *f.f0;
  if (f.ior) m.ior = *f.ior;
  if (f.eta) m.eta = *f.eta;
  if (f.k) m.k = *f.k;
  if (f.diffuse) m.diffuse = FACET_DIFFUSE_LAMBERT, m.diffuse_albedo = *f.diffuse;
  if (f.compensate) m.compensate = *f.compensate;
  try {
    validate(m);
  } catch (const ParameterError& e) {
    // The exponents have three fields (exponent sets both): name the one the user gave.
    const bool exponent_field = e.field == "exponent" || e.field == "nu" || e.field == "nv";
    const bool own_field = (e.field == "nu" && f.nu) || (e.field == "nv" && f.nv) || (e.field == "exponent" && f.exponent);
    if (!exponent_field || own_field) throw;
    const char* given = f.exponent ? "exponent" : e.field == "exponent" && f.nv ? "nv" : e.field.c_str();
    throw ParameterError(given, e.component, e.value, e.range);
  }
  return m;
}

}  // namespace facet
