#include "model/material.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "model/gaussian_c.h"

namespace facet {

namespace {
#define FACET_NAME_(e, s) s,
const char* const kNdfNames[] = {FACET_NDF_LIST(FACET_NAME_)};
const char* const kMaskingNames[] = {FACET_MASKING_LIST(FACET_NAME_)};
const char* const kFresnelNames[] = {FACET_FRESNEL_LIST(FACET_NAME_)};
const char* const kDiffuseNames[] = {FACET_DIFFUSE_LIST(FACET_NAME_)};
#undef FACET_NAME_

template <size_t N>
int parse_name(const char* const (&names)[N], const std::string& s, const char* what) {
  for (size_t i = 0; i < N; ++i)
    if (s == names[i]) return static_cast<int>(i);
  throw std::invalid_argument(
      fmt::format("{} '{}' is unknown; expected one of: {}", what, s, fmt::join(names, ", ")));
}
}  // namespace

const char* ndf_name(facet_ndf v) { return kNdfNames[v]; }
const char* masking_name(facet_masking v) { return kMaskingNames[v]; }
const char* fresnel_name(facet_fresnel v) { return kFresnelNames[v]; }
const char* diffuse_name(facet_diffuse v) { return kDiffuseNames[v]; }
facet_ndf parse_ndf(const std::string& s) { return facet_ndf(parse_name(kNdfNames, s, "--ndf")); }
facet_masking parse_masking(const std::string& s) {
  return facet_masking(parse_name(kMaskingNames, s, "--masking"));
}
facet_fresnel parse_fresnel(const std::string& s) {
  return facet_fresnel(parse_name(kFresnelNames, s, "--fresnel"));
}
facet_diffuse parse_diffuse(const std::string& s) {
  return facet_diffuse(parse_name(kDiffuseNames, s, "diffuse"));
}
std::vector<std::string> ndf_names() { return {std::begin(kNdfNames), std::end(kNdfNames)}; }
std::vector<std::string> masking_names() {
  return {std::begin(kMaskingNames), std::end(kMaskingNames)};
}
std::vector<std::string> fresnel_names() {
  return {std::begin(kFresnelNames), std::end(kFresnelNames)};
}

namespace {
void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}
void require_positive(double v, const char* flag) {
  require(std::isfinite(v) && v > 0, fmt::format("{} {} is invalid: expected a finite value > 0", flag, v));
}
void require_non_negative(double v, const char* flag) {
  require(std::isfinite(v) && v >= 0, fmt::format("{} {} is invalid: expected a finite value >= 0", flag, v));
}
}  // namespace

void validate(const Material& m) {
  const bool lobe = FACET_NDF_IS_LOBE(m.ndf);
  require(!lobe || m.masking == FACET_MASKING_NONE,
          fmt::format("--masking {} does not apply to --ndf {}: that model has its own geometric "
                      "factor; use --masking none",
                      masking_name(m.masking), ndf_name(m.ndf)));
  switch (m.ndf) {
  case FACET_NDF_BLINN_PHONG: require_non_negative(m.exponent_x, "--exponent"); break;
  case FACET_NDF_ASHIKHMIN_SHIRLEY:
    require_non_negative(m.exponent_x, "--nu");
    require_non_negative(m.exponent_y, "--nv");
    break;
  case FACET_NDF_GAUSSIAN: require_positive(m.alpha_x, "--alpha"); break;
  default:
    require_positive(m.alpha_x, "--alpha");
    require_positive(m.alpha_y, "--alpha-y");
  }
  if (m.fresnel == FACET_FRESNEL_SCHLICK)
    for (double v : m.f0)
      require(std::isfinite(v) && v >= 0 && v <= 1,
              fmt::format("--f0 component {} is invalid: expected a value in [0, 1]", v));
  if (m.fresnel == FACET_FRESNEL_DIELECTRIC) require_positive(m.ior, "--ior");
  if (m.fresnel == FACET_FRESNEL_CONDUCTOR) {
    for (double v : m.eta) require_positive(v, "--eta component");
    for (double v : m.k) require_non_negative(v, "--k component");
  }
  if (m.diffuse == FACET_DIFFUSE_LAMBERT)
    for (double v : m.diffuse_albedo) require_non_negative(v, "--diffuse component");
}

std::string model_label(const Material& m) {
  std::string s = fmt::format("{}/{}/{}", ndf_name(m.ndf), masking_name(m.masking), fresnel_name(m.fresnel));
  if (m.diffuse != FACET_DIFFUSE_NONE) s += fmt::format("+{}", diffuse_name(m.diffuse));
  if (m.compensate) s += "+kulla-conty";
  return s;
}

std::array<double, FACET_P_COUNT> pack_params(const Material& m) {
  std::array<double, FACET_P_COUNT> p{};
  p[FACET_P_ALPHA_X] = m.alpha_x;
  p[FACET_P_ALPHA_Y] = m.alpha_y;
  p[FACET_P_EXPONENT_X] = m.exponent_x;
  p[FACET_P_EXPONENT_Y] = m.exponent_y;
  p[FACET_P_GAUSS_C] =
      m.ndf == FACET_NDF_GAUSSIAN ? gaussian_normalization(std::max(m.alpha_x, double(FACET_ALPHA_MIN))) : 0.0;
  for (int c = 0; c < 3; ++c) {
    p[FACET_P_F0_R + c] = m.f0[c];
    p[FACET_P_ETA_R + c] = m.eta[c];
    p[FACET_P_K_R + c] = m.k[c];
    p[FACET_P_DIFFUSE_R + c] = m.diffuse_albedo[c];
  }
  p[FACET_P_IOR] = m.ior;
  p[FACET_P_COMPENSATE] = m.compensate ? 1 : 0;
  p[FACET_P_MS_EAVG] = m.ms_eavg;
  for (int c = 0; c < 3; ++c) p[FACET_P_MS_F_R + c] = m.ms_f[c];
  for (int k = 0; k < FACET_MS_TABLE_SIZE; ++k) p[FACET_P_MS_TABLE + k] = m.ms_table[k];
  return p;
}

}  // namespace facet
