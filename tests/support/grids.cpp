#include "support/grids.h"

#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <glm/geometric.hpp>

namespace facet::test {

namespace {
glm::dvec3 dir(double theta, double phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}
glm::dvec3 to_float(const glm::dvec3& d) { return {round_to_float(d.x), round_to_float(d.y), round_to_float(d.z)}; }
}  // namespace

Directions adversarial_pairs() {
  const double half_pi = M_PI / 2;
  const double thetas[] = {0, 1e-7, 1e-4, 0.01, 0.3, 0.8, 1.2, 1.5, half_pi - 1e-3, half_pi - 1e-6, half_pi - 1e-8};
  const double phis[] = {0, 0.7, 1.9, M_PI, 4.5};
  std::vector<glm::dvec3> dirs;
  for (double t : thetas)
    for (double p : phis) dirs.push_back(to_float(dir(t, p)));
  dirs.push_back(glm::dvec3(1, 0, 0));         // exactly on the horizon
  dirs.push_back(glm::dvec3(0.6, 0, -0.8));    // below it
  Directions d;
  for (const auto& l : dirs) {
    for (const auto& v : dirs) d.push(l, v);
    d.push(l, l);                                  // v = l
    d.push(l, to_float(glm::dvec3(-l.x, -l.y, l.z)));  // mirror direction: h = n
    d.push(l, -l);                                 // v = −l: no half vector
  }
  return d;
}

std::vector<std::pair<facet_masking, facet_fresnel>> combinations(facet_ndf ndf) {
  std::vector<std::pair<facet_masking, facet_fresnel>> out;
  for (int g = 0; g < FACET_MASKING_COUNT; ++g) {
    if (FACET_NDF_IS_LOBE(ndf) && g != FACET_MASKING_NONE) continue;
    for (int f = 0; f < FACET_FRESNEL_COUNT; ++f) out.emplace_back(facet_masking(g), facet_fresnel(f));
  }
  return out;
}

Material float_rounded(Material m) {
  auto r = [](double& v) { v = round_to_float(v); };
  for (double* v : {&m.alpha_x, &m.alpha_y, &m.exponent_x, &m.exponent_y, &m.ior}) r(*v);
  for (Rgb* c : {&m.f0, &m.eta, &m.k, &m.diffuse_albedo})
    for (double& v : *c) r(v);
  return m;
}

std::vector<Material> parameter_sets(facet_ndf ndf, facet_masking masking, facet_fresnel fresnel) {
  Material base;
  base.ndf = ndf;
  base.masking = masking;
  base.fresnel = fresnel;
  std::vector<Material> out;
  auto add = [&](auto setter) {
    Material m = base;
    setter(m);
    out.push_back(m);
  };
  // By the model's traits (shared/model.h): what sets its width, and whether it has one or two.
  switch (ndf_params(ndf)) {
  case FACET_PARAMS_EXPONENT:
    for (double e : {0.0, 1.0, 20.0, 1e3, 1e4}) add([&](Material& m) { m.exponent_x = e; });
    break;
  case FACET_PARAMS_EXPONENTS:
    for (const std::pair<double, double> e : {std::pair{0.0, 0.0}, {10.0, 10.0}, {100.0, 1000.0}, {1e4, 10.0}})
      add([&](Material& m) { m.exponent_x = e.first, m.exponent_y = e.second; });
    break;
  case FACET_PARAMS_WIDTH:
    if (FACET_NDF_IS_ISOTROPIC(ndf))
      for (double a : {1e-4, 1e-2, 0.3, 1.0, 3.0}) add([&](Material& m) { m.alpha_x = m.alpha_y = a; });
    else
      for (const std::pair<double, double> a : {std::pair{1e-4, 1e-4}, {1e-3, 1e-3}, {0.05, 0.05}, {0.3, 0.3}, {1.0, 1.0},
                                                {10.0, 10.0}, {0.05, 0.5}, {1e-3, 0.1}})
        add([&](Material& m) { m.alpha_x = a.first, m.alpha_y = a.second; });
  }
  // Vary the Fresnel inputs across the sets: colored F0 and both extremes, low/high IOR, metals.
  const Rgb f0s[] = {{0.04, 0.5, 1.0}, {0.0, 0.0, 0.0}, {0.9, 0.6, 0.2}};
  const double iors[] = {1.5, 1.0001, 0.6667, 3.0, 1.33};
  const Rgb etas[] = {{0.2, 0.92, 1.1}, {1.0, 1.5, 3.0}, {0.05, 0.5, 10.0}};
  const Rgb ks[] = {{3.9, 2.45, 2.14}, {0.0, 1.0, 10.0}, {5.0, 0.0, 0.1}};
  for (size_t i = 0; i < out.size(); ++i) {
    out[i].f0 = f0s[i % 3];
    out[i].ior = iors[i % 5];
    out[i].eta = etas[i % 3];
    out[i].k = ks[(i + 1) % 3];
    if (i % 4 == 1) out[i].diffuse = FACET_DIFFUSE_LAMBERT, out[i].diffuse_albedo = {0.5, 0.2, 0.8};
    out[i] = float_rounded(out[i]);
  }
  return out;
}

std::vector<Material> materials_for(facet_ndf ndf) {
  std::vector<Material> out;
  for (auto [g, f] : combinations(ndf))
    for (const auto& m : parameter_sets(ndf, g, f)) out.push_back(m);
  return out;
}

std::string describe(const Material& m) {
  return fmt::format("{} alpha {}x{} exp {}x{} f0 {} ior {} eta {} k {}", model_label(m), m.alpha_x, m.alpha_y,
                     m.exponent_x, m.exponent_y, fmt::join(m.f0, ","), m.ior, fmt::join(m.eta, ","),
                     fmt::join(m.k, ","));
}

}  // namespace facet::test
