#pragma once
// A BRDF as the user describes it: model IDs (from the shared header) and explicit parameters.
#include <array>
#include <string>
#include <vector>

extern "C" {
#include "shared/model.h"
}

namespace facet {

using Rgb = std::array<double, 3>;

struct Material {
  facet_ndf ndf = FACET_NDF_GGX;
  facet_masking masking = FACET_MASKING_SMITH_CORRELATED;
  facet_fresnel fresnel = FACET_FRESNEL_SCHLICK;
  facet_diffuse diffuse = FACET_DIFFUSE_NONE;
  double alpha_x = 0.25, alpha_y = 0.25;  // Beckmann/GGX/Ward widths; Gaussian m = alpha_x
  double exponent_x = 100, exponent_y = 100;  // Blinn-Phong e = exponent_x; Ashikhmin-Shirley nu, nv
  Rgb f0{0.04, 0.04, 0.04};
  double ior = 1.5;
  Rgb eta{0.2, 0.92, 1.1}, k{3.9, 2.45, 2.14};  // gold at ~650/550/450 nm (pbrt's Au)
  Rgb diffuse_albedo{0.5, 0.5, 0.5};
  // Kulla-Conty energy compensation (host/integrate/compensation.h builds it from facet's own
  // directional-albedo table): E(μ) at μ_k = (k/(K − 1))², E_avg and the Fresnel tint F_ms.
  bool compensate = false;
  std::array<double, FACET_MS_TABLE_SIZE> ms_table{};
  double ms_eavg = 0;
  Rgb ms_f{1, 1, 1};
};

// Names, as the CLI and the docs spell them (from the X-lists of shared/model.h).
const char* ndf_name(facet_ndf v);
const char* masking_name(facet_masking v);
const char* fresnel_name(facet_fresnel v);
const char* diffuse_name(facet_diffuse v);
// Parse a name; throws std::invalid_argument listing the allowed names.
facet_ndf parse_ndf(const std::string& s);
facet_masking parse_masking(const std::string& s);
facet_fresnel parse_fresnel(const std::string& s);
facet_diffuse parse_diffuse(const std::string& s);
std::vector<std::string> ndf_names();
std::vector<std::string> masking_names();
std::vector<std::string> fresnel_names();

// Throws std::invalid_argument naming the parameter (as its CLI flag), its value and the
// allowed range: α <= 0, negative exponents, η <= 0, k < 0, non-finite values, or a masking
// term on a model that has its own (Ward, Ward-GMD, Ashikhmin-Shirley).
void validate(const Material& m);

// "ggx/smith-correlated/schlick" (+ "+lambert").
std::string model_label(const Material& m);

// The parameter array the kernels read (layout FACET_P_* of shared/model.h), in double;
// derived values (the Gaussian's c) are computed here.
std::array<double, FACET_P_COUNT> pack_params(const Material& m);

}  // namespace facet
