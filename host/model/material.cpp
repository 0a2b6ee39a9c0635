#include "model/material.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/field_error.h"


namespace facet {

namespace {
#define FACET_NAME_(e, s) s,
#define FACET_NDF_NAME_(e, s, kind, params, shape) s,
const char* const kNdfNames[] = {FACET_NDF_LIST(FACET_NDF_NAME_)};
const char* const kMaskingNames[] = {FACET_MASKING_LIST(FACET_NAME_)};
const char* const kFresnelNames[] = {FACET_FRESNEL_LIST(FACET_NAME_)};
const char* const kDiffuseNames[] = {FACET_DIFFUSE_LIST(FACET_NAME_)};
#undef FACET_NAME_
#undef FACET_NDF_NAME_

template <size_t N>
int parse_name(const char* const (&names)[N], const std::string& s) {
  for (size_t i = 0; i < N; ++i)
    if (s == names[i]) return static_cast<int>(i);
  throw std::invalid_argument(fmt::format("'{}' is unknown; expected one of: {}", s, fmt::join(names, ", ")));
}
}  // namespace

const char* ndf_name(facet_ndf v) { return kNdfNames[v]; }
const char* masking_name(facet_masking v) { return kMaskingNames[v]; }
const char* fresnel_name(facet_fresnel v) { return kFresnelNames[v]; }
const char* diffuse_name(facet_diffuse v) { return kDiffuseNames[v]; }
facet_ndf parse_ndf(const std::string& s) { return facet_ndf(parse_name(kNdfNames, s)); }
facet_masking parse_masking(const std::string& s) {
  return facet_masking(parse_name(kMaskingNames, s));
}
facet_fresnel parse_fresnel(const std::string& s) {
  return facet_fresnel(parse_name(kFresnelNames, s));
}
facet_diffuse parse_diffuse(const std::string& s) {
  return facet_diffuse(parse_name(kDiffuseNames, s));
}
std::vector<std::string> ndf_names() { return {std::begin(kNdfNames), std::end(kNdfNames)}; }

facet_ndf_params ndf_params(facet_ndf v) {
#define FACET_NDF_PARAMS_(e, s, kind, params, shape) FACET_PARAMS_##params,
  static const facet_ndf_params table[] = {FACET_NDF_LIST(FACET_NDF_PARAMS_)};
#undef FACET_NDF_PARAMS_
  return table[v];
}

std::string ndf_names_with(facet_ndf_params params) {
  std::vector<std::string> names;
  for (int n = 0; n < FACET_NDF_COUNT; ++n)
    if (ndf_params(facet_ndf(n)) == params) names.push_back(kNdfNames[n]);
  return fmt::format("{}", fmt::join(names, ", "));
}

std::string ndf_names_where(bool lobe) {
  std::vector<std::string> names;
  for (int n = 0; n < FACET_NDF_COUNT; ++n)
    if (bool(FACET_NDF_IS_LOBE(n)) == lobe) names.push_back(kNdfNames[n]);
  return fmt::format("{}", fmt::join(names, ", "));
}
std::vector<std::string> masking_names() {
  return {std::begin(kMaskingNames), std::end(kMaskingNames)};
}
std::vector<std::string> fresnel_names() {
  return {std::begin(kFresnelNames), std::end(kFresnelNames)};
}

ParameterError::ParameterError(std::string f, int c, double v, Range r)
    : std::invalid_argument(""), field(std::move(f)), component(c), value(v), range(r) {
  message_ = fmt::format("{} {}", component >= 0 ? fmt::format("{}[{}]", field, component) : field, problem());
}
const char* ParameterError::what() const noexcept { return message_.c_str(); }

std::string ParameterError::problem(const std::string& after_value) const {
  return fmt::format("{}{} is out of range: expected a value in {}", value, after_value, range_text(range));
}

std::string range_text(Range r) { return fmt::format("[{:g}, {:g}]", r.lo, r.hi); }

void check_range(double v, Range r, const std::string& field, int component) {
  if (!r.contains(v)) throw ParameterError(field, component, v, r);
}

void validate(const Material& m) {
  if (FACET_NDF_IS_LOBE(m.ndf) && m.masking != FACET_MASKING_NONE)
    throw FieldError("masking", fmt::format("'{}' does not apply to ndf '{}': that model has its own geometric factor; "
                                            "use masking 'none'",
                                            masking_name(m.masking), ndf_name(m.ndf)));
  check_range(m.alpha_x, limits::alpha, "alpha");
  check_range(m.alpha_y, limits::alpha, "alpha_y");
  const bool nu_nv = ndf_params(m.ndf) == FACET_PARAMS_EXPONENTS;
  check_range(m.exponent_x, limits::exponent, nu_nv ? "nu" : "exponent");
  check_range(m.exponent_y, limits::exponent, nu_nv ? "nv" : "exponent");
  check_range(m.ior, limits::ior, "ior");
  for (int c = 0; c < 3; ++c) {
    check_range(m.f0[c], limits::f0, "f0", c);
    check_range(m.eta[c], limits::eta, "eta", c);
    check_range(m.k[c], limits::k, "k", c);
    check_range(m.diffuse_albedo[c], limits::albedo, "diffuse", c);
  }
}

double blinn_phong_exponent(double alpha, const std::string& field) {
  check_range(alpha, limits::blinn_phong_alpha, field);
  return std::max(0.0, 2 / (alpha * alpha) - 2);
}

Material at_width(const Material& m, double alpha) {
  Material r = m;
  r.alpha_x = r.alpha_y = alpha;
  const double w = std::max(alpha, double(FACET_EXPONENT_ALPHA_MIN));
  r.exponent_x = r.exponent_y = std::max(0.0, 2 / (w * w) - 2);
  return r;
}

std::string material_key(const Material& m) {
  std::string k = model_label(m) + ":";
  for (double v : {m.alpha_x, m.alpha_y, m.exponent_x, m.exponent_y, m.ior, m.ms_eavg}) k += fmt::format("{:a},", v);
  for (const Rgb* c : {&m.f0, &m.eta, &m.k, &m.diffuse_albedo, &m.ms_f})
    for (double v : *c) k += fmt::format("{:a},", v);
  for (double v : m.ms_table) k += fmt::format("{:a},", v);
  return k;
}

std::string model_label(const Material& m) {
  std::string s = fmt::format("{}/{}/{}", ndf_name(m.ndf), masking_name(m.masking), fresnel_name(m.fresnel));
  if (m.diffuse != FACET_DIFFUSE_NONE) s += fmt::format("+{}", diffuse_name(m.diffuse));
  if (m.compensate) s += "+kulla-conty";
  return s;
}

}  // namespace facet
