#include "cli/options.h"

#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/parse.h"
#include "integrate/request.h"
#include "model/fields.h"
#include "model/resolved.h"

namespace facet::cli {

void MaterialFlags::add_to(CLI::App& app) {
  app.add_option("--ndf", ndf_, fmt::format("Model: {} (default ggx)", fmt::join(ndf_names(), " | ")))
      ->group("Model");
  app.add_option("--masking", masking_,
                 fmt::format("Masking-shadowing: {} (default smith-correlated; none for {})",
                             fmt::join(masking_names(), " | "), ndf_names_where(true)))
      ->group("Model");
  app.add_option("--fresnel", fresnel_,
                 fmt::format("Fresnel: {} (default schlick)", fmt::join(fresnel_names(), " | ")))
      ->group("Model");
  o_alpha_ = app.add_option("--alpha", alpha_,
                            fmt::format("Lobe width α of {} (the Gaussian's m) in {} (default 0.25); the others "
                                        "derive their exponents from it. Widths below 1e-4 evaluate as 1e-4",
                                        ndf_names_with(FACET_PARAMS_WIDTH), range_text(limits::alpha)))
                 ->group("Parameters");
  o_alpha_y_ = app.add_option("--alpha-y", alpha_y_, "Width along the bitangent (default: --alpha)")->group("Parameters");
  o_roughness_ = app.add_option("--roughness", roughness_, fmt::format("Perceptual roughness r in {}, α = r² (instead of --alpha)",
                                                                    range_text(limits::roughness)))
                     ->group("Parameters");
  o_exponent_ = app.add_option("--exponent", exponent_,
                               fmt::format("Exponent e of {} in {} (default 100, or 2/α² − 2 from --alpha); nu = nv "
                                           "of {}",
                                           ndf_names_with(FACET_PARAMS_EXPONENT), range_text(limits::exponent),
                                           ndf_names_with(FACET_PARAMS_EXPONENTS)))
                    ->group("Parameters");
  o_nu_ = app.add_option("--nu", nu_, fmt::format("Exponent along the tangent of {}", ndf_names_with(FACET_PARAMS_EXPONENTS)))
              ->group("Parameters");
  o_nv_ = app.add_option("--nv", nv_, fmt::format("Exponent along the bitangent of {}", ndf_names_with(FACET_PARAMS_EXPONENTS)))
              ->group("Parameters");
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

Material MaterialFlags::build() const {
  MaterialFields f;
  auto text = [](const std::string& v) { return v.empty() ? std::nullopt : std::optional<std::string>(v); };
  auto number = [](const CLI::Option* o, double v) { return o->count() ? std::optional<double>(v) : std::nullopt; };
  auto colour = [](const std::string& v, const char* flag) {
    if (v.empty()) return std::optional<Rgb>();
    const auto t = parse_triple(v, flag, true);
    return std::optional<Rgb>(Rgb{t.x, t.y, t.z});
  };
  f.ndf = ndf_, f.masking = text(masking_), f.fresnel = text(fresnel_);
  f.alpha = number(o_alpha_, alpha_), f.alpha_y = number(o_alpha_y_, alpha_y_), f.roughness = number(o_roughness_, roughness_);
  f.exponent = number(o_exponent_, exponent_), f.nu = number(o_nu_, nu_), f.nv = number(o_nv_, nv_);
  f.ior = ior_;
  f.f0 = colour(f0_, "--f0"), f.eta = colour(eta_, "--eta"), f.k = colour(k_, "--k"), f.diffuse = colour(diffuse_, "--diffuse");
  return build_material(f);
}


}  // namespace facet::cli

namespace facet::cli {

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
    check_theta(v);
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
