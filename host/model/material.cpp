#include "model/material.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>


namespace facet {

namespace {
#define FACET_NAME_(e, s) s,
const char* const kNdfNames[] = {FACET_NDF_LIST(FACET_NAME_)};
const char* const kMaskingNames[] = {FACET_MASKING_LIST(FACET_NAME_)};
const char* const kFresnelNames[] = {FACET_FRESNEL_LIST(FACET_NAME_)};
const char* const kDiffuseNames[] = {FACET_DIFFUSE_LIST(FACET_NAME_)};
#undef FACET_NAME_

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
    throw std::invalid_argument(fmt::format("masking '{}' does not apply to ndf '{}': that model has its own "
                                            "geometric factor; use masking 'none'",
                                            masking_name(m.masking), ndf_name(m.ndf)));
  check_range(m.alpha_x, limits::alpha, "alpha");
  check_range(m.alpha_y, limits::alpha, "alpha_y");
  const bool as = m.ndf == FACET_NDF_ASHIKHMIN_SHIRLEY;
  check_range(m.exponent_x, limits::exponent, as ? "nu" : "exponent");
  check_range(m.exponent_y, limits::exponent, as ? "nv" : "exponent");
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

std::string model_label(const Material& m) {
  std::string s = fmt::format("{}/{}/{}", ndf_name(m.ndf), masking_name(m.masking), fresnel_name(m.fresnel));
  if (m.diffuse != FACET_DIFFUSE_NONE) s += fmt::format("+{}", diffuse_name(m.diffuse));
  if (m.compensate) s += "+kulla-conty";
  return s;
}

}  // namespace facet
