#include "cli/options.h"

#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/parse.h"
#include "model/gaussian_c.h"
#include "model/resolved.h"

namespace facet::cli {

void MaterialFlags::add_to(CLI::App& app) {
  app.add_option("--ndf", ndf_, fmt::format("Model: {} (default ggx)", fmt::join(ndf_names(), " | ")))
      ->group("Model");
  app.add_option("--masking", masking_,
                 fmt::format("Masking-shadowing: {} (default smith-correlated; none for ward, "
                             "ward-gmd, ashikhmin-shirley)",
                             fmt::join(masking_names(), " | ")))
      ->group("Model");
  app.add_option("--fresnel", fresnel_,
                 fmt::format("Fresnel: {} (default schlick)", fmt::join(fresnel_names(), " | ")))
      ->group("Model");
  o_alpha_ = app.add_option("--alpha", alpha_,
                            fmt::format("Lobe width α (Beckmann, GGX, Ward; the Gaussian's m) in {} (default "
                                        "0.25). Widths below 1e-4 evaluate as 1e-4",
                                        range_text(limits::alpha)))
                 ->group("Parameters");
  o_alpha_y_ = app.add_option("--alpha-y", alpha_y_, "Width along the bitangent (default: --alpha)")->group("Parameters");
  o_roughness_ = app.add_option("--roughness", roughness_, fmt::format("Perceptual roughness r in {}, α = r² (instead of --alpha)",
                                                                    range_text(limits::roughness)))
                     ->group("Parameters");
  o_exponent_ = app.add_option("--exponent", exponent_,
                               fmt::format("Blinn-Phong exponent e in {} (default 100, or 2/α² − 2 from --alpha); "
                                           "Ashikhmin-Shirley nu = nv",
                                           range_text(limits::exponent)))
                    ->group("Parameters");
  o_nu_ = app.add_option("--nu", nu_, "Ashikhmin-Shirley exponent along the tangent")->group("Parameters");
  o_nv_ = app.add_option("--nv", nv_, "Ashikhmin-Shirley exponent along the bitangent")->group("Parameters");
  app.add_option("--f0", f0_, fmt::format("Schlick reflectance at normal incidence in {}: r,g,b or one value (default 0.04)",
                                             range_text(limits::f0)))
      ->group("Parameters");
  app.add_option("--ior", ior_, fmt::format("Dielectric relative IOR η in {} (default 1.5)", range_text(limits::ior)))->group("Parameters");
  app.add_option("--eta", eta_, fmt::format("Conductor η in {} per channel r,g,b (default gold 0.2,0.92,1.1)",
                                               range_text(limits::eta)))->group("Parameters");
  app.add_option("--k", k_, fmt::format("Conductor k in {} per channel r,g,b (default gold 3.9,2.45,2.14)",
                                           range_text(limits::k)))->group("Parameters");
  app.add_option("--diffuse", diffuse_, fmt::format("Adds a Lambert base of albedo in {}: r,g,b (or one value)",
                                                       range_text(limits::albedo)))->group("Parameters");
}

namespace {
// Prefixes a name parser's message with the flag it came from: "--ndf 'ggxx' is unknown; ...".
template <typename F>
auto flagged(const char* flag, F parse) {
  try {
    return parse();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("{} {}", flag, e.what()));
  }
}
}  // namespace

Material MaterialFlags::build() const {
  Material m;
  m.ndf = flagged("--ndf", [&] { return parse_ndf(ndf_); });
  const bool lobe = FACET_NDF_IS_LOBE(m.ndf);
  m.masking = masking_.empty() ? (lobe ? FACET_MASKING_NONE : FACET_MASKING_SMITH_CORRELATED)
                               : flagged("--masking", [&] { return parse_masking(masking_); });
  if (!fresnel_.empty()) m.fresnel = flagged("--fresnel", [&] { return parse_fresnel(fresnel_); });

  if (o_alpha_->count() && o_roughness_->count())
    throw std::invalid_argument("--alpha and --roughness both given: use one (α = r²)");
  if (o_roughness_->count()) {
    check_range(roughness_, limits::roughness, "roughness");
    m.alpha_x = roughness_ * roughness_;
  } else if (o_alpha_->count()) {
    m.alpha_x = alpha_;
  }
  m.alpha_y = o_alpha_y_->count() ? alpha_y_ : m.alpha_x;

  if (m.ndf == FACET_NDF_BLINN_PHONG && !o_exponent_->count() && (o_alpha_->count() || o_roughness_->count())) {
    try {
      m.exponent_x = m.exponent_y = blinn_phong_exponent(m.alpha_x, "alpha");
    } catch (const ParameterError& e) {
      if (!o_roughness_->count()) throw;
      throw std::invalid_argument(fmt::format("--roughness {} gives the Blinn-Phong width α = r² = {}, outside {}",
                                              roughness_, m.alpha_x, range_text(e.range)));
    }
  } else if (o_exponent_->count()) {
    m.exponent_x = m.exponent_y = exponent_;
  }
  if (o_nu_->count()) m.exponent_x = nu_;
  if (o_nv_->count()) m.exponent_y = nv_;

  if (!f0_.empty()) {
    const auto v = parse_triple(f0_, "--f0", true);
    m.f0 = {v.x, v.y, v.z};
  }
  m.ior = ior_;
  if (!eta_.empty()) {
    const auto v = parse_triple(eta_, "--eta", true);
    m.eta = {v.x, v.y, v.z};
  }
  if (!k_.empty()) {
    const auto v = parse_triple(k_, "--k", true);
    m.k = {v.x, v.y, v.z};
  }
  if (!diffuse_.empty()) {
    const auto v = parse_triple(diffuse_, "--diffuse", true);
    m.diffuse = FACET_DIFFUSE_LAMBERT;
    m.diffuse_albedo = {v.x, v.y, v.z};
  }
  try {
    validate(m);
  } catch (const ParameterError& e) {
    // The exponents have three flags: name the one the user gave.
    const bool exponent_field = e.field == "exponent" || e.field == "nu" || e.field == "nv";
    const bool own_flag = (e.field == "nu" && o_nu_->count()) || (e.field == "nv" && o_nv_->count());
    if (!exponent_field || own_flag) throw;
    const char* given = o_exponent_->count() ? "exponent" : e.field == "exponent" && o_nv_->count() ? "nv" : e.field.c_str();
    throw ParameterError(given, e.component, e.value, e.range);
  }
  return m;
}

Precision parse_precision(const std::string& s) {
  if (s == "float") return Precision::Float;
  if (s == "double") return Precision::Double;
  throw std::invalid_argument(fmt::format("--precision '{}' is unknown; expected float or double", s));
}

}  // namespace facet::cli

namespace facet::cli {

nlohmann::json material_json(const Material& m) {
  nlohmann::json j{{"ndf", ndf_name(m.ndf)},
                   {"masking", masking_name(m.masking)},
                   {"fresnel", fresnel_name(m.fresnel)},
                   {"diffuse", diffuse_name(m.diffuse)}};
  switch (m.ndf) {
  case FACET_NDF_BLINN_PHONG: j["exponent"] = m.exponent_x; break;
  case FACET_NDF_ASHIKHMIN_SHIRLEY: j["nu"] = m.exponent_x; j["nv"] = m.exponent_y; break;
  case FACET_NDF_GAUSSIAN:
    j["alpha"] = m.alpha_x;
    j["gaussian_c"] = resolve(m).gaussian_c;
    break;
  default: j["alpha"] = m.alpha_x; j["alpha_y"] = m.alpha_y;
  }
  switch (m.fresnel) {
  case FACET_FRESNEL_SCHLICK: j["f0"] = m.f0; break;
  case FACET_FRESNEL_DIELECTRIC: j["ior"] = m.ior; break;
  case FACET_FRESNEL_CONDUCTOR: j["eta"] = m.eta; j["k"] = m.k; break;
  default: break;
  }
  if (m.diffuse == FACET_DIFFUSE_LAMBERT) j["diffuse_albedo"] = m.diffuse_albedo;
  if (m.compensate) j["kulla_conty"] = {{"E_avg", m.ms_eavg}, {"F_ms", m.ms_f}};
  return j;
}

std::string material_summary(const Material& m) {
  std::string s = model_label(m);
  switch (m.ndf) {
  case FACET_NDF_BLINN_PHONG: s += fmt::format("  exponent {}", m.exponent_x); break;
  case FACET_NDF_ASHIKHMIN_SHIRLEY: s += fmt::format("  nu {} nv {}", m.exponent_x, m.exponent_y); break;
  case FACET_NDF_GAUSSIAN: {
    double err = 0;
    const double c = gaussian_normalization(std::max(m.alpha_x, double(FACET_ALPHA_MIN)), &err);
    s += fmt::format("  m {}  c {:.10g} (so that ∫D(n·h)dω = 1; Gauss-Kronrod in double, integral error ≤ {:.1e})",
                     m.alpha_x, c, err);
    break;
  }
  default: s += fmt::format("  alpha {} x {}", m.alpha_x, m.alpha_y);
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

void print_error(const std::string& message) { fmt::print(stderr, "facet: error: {}\n", message); }

}  // namespace facet::cli

namespace facet::cli {

std::vector<double> parse_theta_list(const std::string& s) {
  auto number = [&](const std::string& t) {
    if (t.empty())
      throw std::invalid_argument(fmt::format("--theta '{}': an empty value; expected degrees in [0, 90)", s));
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (end != t.c_str() + t.size() || !std::isfinite(v))
      throw std::invalid_argument(
          fmt::format("--theta '{}': '{}' is not a number; expected degrees in [0, 90)", s, t));
    if (v < 0 || v >= 90)
      throw std::invalid_argument(fmt::format("--theta {} is invalid: expected degrees in [0, 90)", v));
    return v;
  };
  std::vector<double> out;
  if (s.find(':') != std::string::npos) {
    const auto a = s.find(':'), b = s.find(':', a + 1);
    if (b == std::string::npos)
      throw std::invalid_argument(fmt::format("--theta '{}': a range is a:b:n", s));
    const double lo = number(s.substr(0, a)), hi = number(s.substr(a + 1, b - a - 1));
    const std::string ns = s.substr(b + 1);
    char* end = nullptr;
    const long n = std::strtol(ns.c_str(), &end, 10);
    if (ns.empty() || *end || n < 1 || n > 100000)
      throw std::invalid_argument(fmt::format("--theta '{}': n '{}' must be a count from 1 to 100000", s, ns));
    for (long i = 0; i < n; ++i) out.push_back(n == 1 ? lo : lo + (hi - lo) * double(i) / double(n - 1));
    return out;
  }
  for (const auto& item : split(s, ',')) out.push_back(number(item));  // "30," has an empty item
  return out;
}

void check_integer_range(const std::string& flag, long long v, long long lo, long long hi) {
  if (v < lo || v > hi)
    throw std::invalid_argument(fmt::format("{} {} is out of range: expected an integer in [{}, {}]", flag, v, lo, hi));
}

void check_degrees(const std::string& flag, double v, double lo, double hi) {
  if (!(v >= lo && v <= hi))  // also catches NaN
    throw std::invalid_argument(fmt::format("{} {} is out of range: expected finite degrees in [{}, {}]", flag, v, lo, hi));
}

unsigned long long parse_integer(const std::string& flag, const std::string& s, unsigned long long lo,
                                 unsigned long long hi) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || std::isnan(v))
    throw std::invalid_argument(
        fmt::format("{} '{}' is not an integer: expected an integer in [{}, {}]", flag, s, lo, hi));
  // Exact: a double holds every integer below 2^53, and the ranges here stay below it.
  if (!(v >= double(lo) && v <= double(hi)) || v != std::floor(v))
    throw std::invalid_argument(fmt::format("{} {} is out of range: expected an integer in [{}, {}]", flag, s, lo, hi));
  return static_cast<unsigned long long>(v);
}

}  // namespace facet::cli
