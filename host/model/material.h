#pragma once
// A BRDF as the user describes it: model IDs (from the shared header) and explicit parameters.
#include <array>
#include <stdexcept>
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
// Parse a name; throws std::invalid_argument "'x' is unknown; expected one of: ..." (callers name the
// flag or field).
facet_ndf parse_ndf(const std::string& s);
facet_masking parse_masking(const std::string& s);
facet_fresnel parse_fresnel(const std::string& s);
facet_diffuse parse_diffuse(const std::string& s);
std::vector<std::string> ndf_names();
// The traits of shared/model.h's FACET_NDF_LIST: what sets a model's width, and the names of the
// models of one kind ("ward, ward-gmd, ashikhmin-shirley, ward-duer" for the lobes).
facet_ndf_params ndf_params(facet_ndf v);
std::string ndf_names_where(bool lobe);
std::string ndf_names_with(facet_ndf_params params);  // "blinn-phong" for EXPONENT
std::vector<std::string> masking_names();
std::vector<std::string> fresnel_names();

// The values facet accepts for each parameter, closed intervals. `facet check` sweeps them to
// their ends, so every value inside evaluates without NaN, Inf or a negative result. Widths
// below FACET_ALPHA_MIN evaluate as FACET_ALPHA_MIN (so α = 0 is a mirror at that width).
struct Range {
  double lo, hi;
  bool contains(double v) const { return v >= lo && v <= hi; }  // false for NaN
};
namespace limits {
constexpr Range alpha{0, 10};
constexpr Range roughness{0, FACET_ROUGHNESS_MAX};  // α = r² = 9.99 at most
// Blinn-Phong e, Ashikhmin-Shirley nu, nv. At e = 2e8 (the width FACET_ALPHA_MIN) the double
// kernel's D misses facet check's bound (2e3 ulp at D = 6e-35: the rounding of y = e/2 ln(1 − s²)
// times |y| exceeds the 2|ln D| stated for the exponential), so the range stops at 1e6.
constexpr Range exponent{0, 1e6};
constexpr Range blinn_phong_alpha{0.0015, 10};  // a Blinn-Phong width: e = 2/α² − 2 <= 888887
constexpr Range f0{0, 1};
constexpr Range ior{0.1, 10};   // relative: below 1 seen from inside the denser medium
constexpr Range eta{0.01, 100};  // conductor (silver's η is ~0.05 in the visible)
constexpr Range k{0, 100};
constexpr Range albedo{0, 1};  // the Lambert base
}  // namespace limits

// A parameter outside its range. field: the scene file's spelling ("alpha", "f0"); component:
// 0..2 for colours, -1 otherwise. what(): "f0[1] 1.5 is out of range: expected a value in [0, 1]".
struct ParameterError : std::invalid_argument {
  ParameterError(std::string field, int component, double value, Range range);
  std::string field;
  int component;
  double value;
  Range range;
  // "1.5 is out of range: expected a value in [0, 1]", after_value put after the value.
  std::string problem(const std::string& after_value = "") const;
  const char* what() const noexcept override;

 private:
  std::string message_;
};
std::string range_text(Range r);  // "[0, 10]"
// Throws ParameterError unless r contains v.
void check_range(double v, Range r, const std::string& field, int component = -1);

// Checks every parameter against its range (also those the chosen model does not read) and
// throws ParameterError; throws FieldError "masking" for a masking term on a model that has its
// own (FACET_NDF_IS_LOBE: Ward and its variants, Ashikhmin-Shirley).
void validate(const Material& m);

// Blinn-Phong's exponent for a Beckmann-equivalent width, e = 2/α² − 2 (Walter 2007, sec. 5.2);
// throws ParameterError on field when e would leave limits::exponent.
double blinn_phong_exponent(double alpha, const std::string& field);

// m at the isotropic width α, as a roughness channel sets it (kernels/lobe.h,
// facet_lobe_from_width): αx = αy = α, and for the exponent lobes (Blinn-Phong,
// Ashikhmin-Shirley) e = 2/α² − 2 with α at least FACET_EXPONENT_ALPHA_MIN.
Material at_width(const Material& m, double alpha);

// "ggx/smith-correlated/schlick" (+ "+lambert").
std::string model_label(const Material& m);

// What identifies a material for caches of what is computed from it (its Kulla-Conty table, its
// prefiltered albedo tables): the model label and every parameter, to the bit.
std::string material_key(const Material& m);

}  // namespace facet
