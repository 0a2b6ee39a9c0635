#include "integrate/quantities.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "integrate/gauss_legendre.h"

namespace facet {

namespace {
#define FACET_NAME_(e, s) s,
const char* const kQuantityNames[] = {FACET_QUANTITY_LIST(FACET_NAME_)};
#undef FACET_NAME_
}  // namespace

const char* quantity_name(facet_quantity q) { return kQuantityNames[q]; }
std::vector<std::string> quantity_names() { return {std::begin(kQuantityNames), std::end(kQuantityNames)}; }
facet_quantity parse_quantity(const std::string& s) {
  for (int q = 0; q < FACET_QUANTITY_COUNT; ++q)
    if (s == kQuantityNames[q]) return facet_quantity(q);
  throw std::invalid_argument(fmt::format("'{}' is unknown; expected one of: {}", s, fmt::join(kQuantityNames, ", ")));
}

glm::dvec3 outgoing(double theta_deg) {
  const double t = theta_deg * M_PI / 180;
  return {std::sin(t), 0, std::cos(t)};
}

Estimate estimate(Integrator& in, const Integral& what, const Effort& effort) {
  return effort.tol > 0 ? in.run_to_tolerance(what, effort.tol, 2048, effort.options)
                        : in.run(what, effort.estimator, effort.samples, effort.options);
}

std::vector<Point> sweep(Integrator& in, facet_quantity q, const Material& m, const std::vector<double>& thetas,
                         const Effort& effort) {
  std::vector<Point> out;
  for (double t : thetas) {
    Point p;
    p.theta_deg = t;
    p.mu = std::cos(t * M_PI / 180);
    p.e = estimate(in, {q, m, outgoing(t)}, effort);
    out.push_back(p);
  }
  return out;
}

Estimate average_albedo(Integrator& in, const Material& m, const Effort& effort, int n_mu) {
  // E_avg = 2 ∫₀¹ E(μ) μ dμ = 4 ∫₀¹ E(t²) t³ dt (μ = t²), Gauss-Legendre in t. Small-α lobes
  // lose their energy in a band μ ≲ α near grazing, which the stretch t = √μ resolves; the
  // integrand stays smooth (s = μ², the other obvious choice, leaves a √s kink at 0).
  Estimate total;
  total.estimator = (effort.tol > 0 ? std::string("quadrature-adaptive") : effort.estimator.name()) +
                    " + gauss-legendre in √μ";
  double q[2][3] = {{0, 0, 0}, {0, 0, 0}}, err2[3] = {0, 0, 0};
  for (int pass = 0; pass < 2; ++pass) {
    const QuadratureRule r = gauss_legendre01(pass == 0 ? n_mu : n_mu / 2);
    for (size_t k = 0; k < r.nodes.size(); ++k) {
      const double t = r.nodes[k], mu = t * t, weight = 4 * r.weights[k] * t * t * t;
      // Node k enters E_avg with this weight: its E(μ_k) needs only tol / (n · weight) for the
      // sum to reach tol, which spares the costly grazing nodes.
      Effort node = effort;
      if (effort.tol > 0) node.tol = std::min(1e-2, effort.tol / (double(r.nodes.size()) * weight));
      const Estimate e = estimate(in, {FACET_QUANTITY_ALBEDO, m, {std::sqrt(1 - mu * mu), 0, mu}}, node);
      for (int c = 0; c < 3; ++c) {
        q[pass][c] += weight * e.value[c];
        if (pass == 0) err2[c] += std::pow(weight * e.error_estimate[c], 2);
      }
      total.samples += e.samples;
      total.seconds += e.seconds;
    }
  }
  for (int c = 0; c < 3; ++c) {
    total.value[c] = q[0][c];
    total.error_estimate[c] = std::abs(q[0][c] - q[1][c]) + std::sqrt(err2[c]);
  }
  return total;
}

const char* table_nodes_name(TableNodes t) { return t == TableNodes::EndPoints ? "end-points" : "centers"; }

TableNodes parse_table_nodes(const std::string& s) {
  for (TableNodes t : {TableNodes::Centers, TableNodes::EndPoints})
    if (s == table_nodes_name(t)) return t;
  throw std::invalid_argument(fmt::format("'{}' is unknown; expected centers or end-points", s));
}

std::string table_nodes_formula(TableNodes t) {
  return t == TableNodes::EndPoints
             ? "end points: mu_i = clamp(i/(n_mu - 1), 1e-4, 1), r_j = clamp(j/(n_alpha - 1), 1e-4, 1), alpha = r^2"
             : "cell centres: mu_i = (i + 0.5)/n_mu, r_j = (j + 0.5)/n_alpha, alpha = r^2";
}

double table_node(int i, int n, TableNodes t) {
  if (t == TableNodes::Centers) return (i + 0.5) / n;
  if (n < 2) throw std::invalid_argument(fmt::format("end-point nodes need at least 2 per axis, not {}", n));
  return std::clamp(double(i) / (n - 1), 1e-4, 1.0);
}

AlbedoTable albedo_table(Integrator& in, const Material& base, int n_mu, int n_alpha, const Effort& effort,
                         TableNodes nodes) {
  AlbedoTable t;
  t.n_mu = n_mu, t.n_alpha = n_alpha, t.nodes = nodes;
  for (int j = 0; j < n_alpha; ++j) {
    Material m = base;
    const double r = table_node(j, n_alpha, nodes);
    m.alpha_x = m.alpha_y = r * r;
    for (int i = 0; i < n_mu; ++i) {
      Point p;
      p.mu = table_node(i, n_mu, nodes);
      p.theta_deg = std::acos(p.mu) * 180 / M_PI;
      p.roughness = r, p.alpha = r * r;
      p.e = estimate(in, {FACET_QUANTITY_ALBEDO, m, {std::sqrt(1 - p.mu * p.mu), 0, p.mu}}, effort);
      t.seconds += p.e.seconds;
      t.cells.push_back(p);
    }
    Point avg;
    avg.roughness = r, avg.alpha = r * r;
    avg.e = average_albedo(in, m, effort);
    t.seconds += avg.e.seconds;
    t.averages.push_back(avg);
  }
  return t;
}

}  // namespace facet
