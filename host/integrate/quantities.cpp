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

void estimate(Integrator& in, const Integral& what, const Effort& effort, ToleranceHint& hint, Point& p) {
  std::vector<Point> points{p};
  estimate(in, Integrals{what.quantity, what.material, {what.o}}, effort, {effort.tol}, hint, points);
  p = std::move(points[0]);
}

void estimate(Integrator& in, const Integrals& what, const Effort& effort, const std::vector<double>& tols,
              ToleranceHint& hint, std::vector<Point>& points) {
  if (effort.tol > 0) {
    std::vector<ToleranceEstimate> t = integrate_to_tolerance(in, what, tols, effort.options, hint);
    for (size_t k = 0; k < what.size(); ++k) {
      points[k].e = t[k].estimate;
      points[k].tolerance = std::move(t[k].outcome);
    }
  } else {
    std::vector<Estimate> e = in.run(what, effort.estimator, effort.samples, effort.options);
    for (size_t k = 0; k < what.size(); ++k) points[k].e = std::move(e[k]);
  }
}

std::vector<Point> sweep(Integrator& in, facet_quantity q, const Material& m, const std::vector<double>& thetas,
                         const Effort& effort) {
  std::vector<Point> out(thetas.size());
  Integrals what{q, m, {}};
  for (size_t k = 0; k < thetas.size(); ++k) {
    out[k].theta_deg = thetas[k];
    out[k].mu = std::cos(thetas[k] * M_PI / 180);
    what.o.push_back(outgoing(thetas[k]));
  }
  ToleranceHint hint;
  estimate(in, what, effort, std::vector<double>(thetas.size(), effort.tol), hint, out);
  return out;
}

namespace {
// One pass of E_avg's outer rule with n nodes: the sum, and the square of the propagated error.
struct OuterPass {
  double sum[3] = {0, 0, 0}, err2[3] = {0, 0, 0};
  bool reached = true;
  double seconds_all = 0;  // device time with every trial and check
};
OuterPass outer_pass(Integrator& in, const Material& m, const Effort& effort, int n, ToleranceHint& hint,
                     Estimate& total) {
  // E_avg = 2 ∫₀¹ E(μ) μ dμ = 4 ∫₀¹ E(t²) t³ dt (μ = t²), Gauss-Legendre in t. Small-α lobes
  // lose their energy in a band μ ≲ α near grazing, which the stretch t = √μ resolves; the
  // integrand stays smooth (s = μ², the other obvious choice, leaves a √s kink at 0).
  OuterPass pass;
  const QuadratureRule r = gauss_legendre01(n);
  Integrals nodes{FACET_QUANTITY_ALBEDO, m, {}};
  std::vector<double> weights, tols;
  for (size_t k = 0; k < r.nodes.size(); ++k) {
    const double t = r.nodes[k], mu = t * t, weight = 4 * r.weights[k] * t * t * t;
    nodes.o.push_back({std::sqrt(1 - mu * mu), 0, mu});
    weights.push_back(weight);
    // Node k enters E_avg with this weight: its E(μ_k) needs only tol / (2 √n · weight) for the
    // propagated error to stay within tol / 2, which spares the costly grazing nodes.
    tols.push_back(effort.tol > 0 ? std::min(1e-2, effort.tol / (2 * std::sqrt(double(n)) * weight)) : 0.0);
  }
  std::vector<Point> points(nodes.size());
  estimate(in, nodes, effort, tols, hint, points);
  for (size_t k = 0; k < points.size(); ++k) {
    const Point& p = points[k];
    const double weight = weights[k];
    if (p.tolerance) pass.reached = pass.reached && p.tolerance->reached;
    pass.seconds_all += p.tolerance ? p.tolerance->seconds : p.e.seconds;
    for (int c = 0; c < 3; ++c) {
      pass.sum[c] += weight * p.e.value[c];
      pass.err2[c] += std::pow(weight * p.e.error_estimate[c], 2);
    }
    total.samples += p.e.samples;
    total.seconds += p.e.seconds;
  }
  return pass;
}
}  // namespace

Point average_albedo(Integrator& in, const Material& m, const Effort& effort, int n_mu) {
  Point out;
  Estimate& total = out.e;
  total.estimator = (effort.tol > 0 ? std::string("to tolerance") : effort.estimator.name()) + " + gauss-legendre in √μ";
  ToleranceHint hint;
  OuterPass coarse = outer_pass(in, m, effort, n_mu / 2, hint, total);
  double seconds_all = coarse.seconds_all;
  for (int n = n_mu;; n *= 2) {
    const OuterPass fine = outer_pass(in, m, effort, n, hint, total);
    seconds_all += fine.seconds_all;
    double worst = 0;
    for (int c = 0; c < 3; ++c) {
      total.value[c] = fine.sum[c];
      total.error_estimate[c] = std::abs(fine.sum[c] - coarse.sum[c]) + std::sqrt(fine.err2[c]);
      worst = std::max(worst, total.error_estimate[c]);
    }
    const bool reached = fine.reached && worst <= effort.tol;
    if (effort.tol <= 0 || reached || n >= 256) {
      if (effort.tol > 0) {
        ToleranceOutcome t;
        t.tol = effort.tol, t.reached = reached, t.error_reached = worst, t.seconds = seconds_all;
        t.check = "each node's own";
        t.trials.push_back({"gauss-legendre in √μ", fmt::format("{} nodes against {}", n, n / 2)});
        out.tolerance = t;
      }
      return out;
    }
    coarse = fine;
  }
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
                         TableNodes nodes, bool with_averages) {
  AlbedoTable t;
  t.n_mu = n_mu, t.n_alpha = n_alpha, t.nodes = nodes;
  ToleranceHint hint;
  for (int j = 0; j < n_alpha; ++j) {
    const double r = table_node(j, n_alpha, nodes);
    const Material m = at_width(base, r * r);
    std::vector<Point> row(n_mu);  // one batch
    Integrals what{FACET_QUANTITY_ALBEDO, m, {}};
    for (int i = 0; i < n_mu; ++i) {
      Point& p = row[i];
      p.mu = table_node(i, n_mu, nodes);
      p.theta_deg = std::acos(p.mu) * 180 / M_PI;
      p.roughness = r, p.alpha = r * r;
      what.o.push_back({std::sqrt(1 - p.mu * p.mu), 0, p.mu});
    }
    estimate(in, what, effort, std::vector<double>(n_mu, effort.tol), hint, row);
    for (Point& p : row) {
      t.seconds += p.tolerance ? p.tolerance->seconds : p.e.seconds;
      t.cells.push_back(std::move(p));
    }
    if (!with_averages) continue;
    Point avg = average_albedo(in, m, effort);
    avg.roughness = r, avg.alpha = r * r;
    t.seconds += avg.tolerance ? avg.tolerance->seconds : avg.e.seconds;
    t.averages.push_back(avg);
  }
  return t;
}

}  // namespace facet
