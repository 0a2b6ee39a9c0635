#include "integrate/quantities.h"

#include <cmath>

#include "integrate/gauss_legendre.h"

namespace facet {

glm::dvec3 outgoing(double theta_deg) {
  const double t = theta_deg * M_PI / 180;
  return {std::sin(t), 0, std::cos(t)};
}

std::vector<Point> sweep(Integrator& in, facet_quantity q, const Material& m, const std::vector<double>& thetas,
                         const Effort& effort) {
  std::vector<Point> out;
  for (double t : thetas) {
    Point p;
    p.theta_deg = t;
    p.mu = std::cos(t * M_PI / 180);
    p.e = in.run({q, m, outgoing(t)}, effort.estimator, effort.samples, effort.options);
    out.push_back(p);
  }
  return out;
}

Estimate average_albedo(Integrator& in, const Material& m, const Effort& effort, int n_mu) {
  Estimate total;
  total.estimator = effort.estimator.name() + " + gauss-legendre in μ";
  double q[2][3] = {{0, 0, 0}, {0, 0, 0}}, err2[3] = {0, 0, 0};
  for (int pass = 0; pass < 2; ++pass) {
    const QuadratureRule r = gauss_legendre01(pass == 0 ? n_mu : n_mu / 2);
    for (size_t k = 0; k < r.nodes.size(); ++k) {
      const double mu = r.nodes[k];
      const Estimate e = in.run({FACET_QUANTITY_ALBEDO, m, {std::sqrt(1 - mu * mu), 0, mu}}, effort.estimator,
                                effort.samples, effort.options);
      for (int c = 0; c < 3; ++c) {
        q[pass][c] += 2 * r.weights[k] * mu * e.value[c];
        if (pass == 0) err2[c] += std::pow(2 * r.weights[k] * mu * e.error_estimate[c], 2);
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

AlbedoTable albedo_table(Integrator& in, const Material& base, int n_mu, int n_alpha, const Effort& effort) {
  AlbedoTable t;
  t.n_mu = n_mu, t.n_alpha = n_alpha;
  for (int j = 0; j < n_alpha; ++j) {
    Material m = base;
    const double r = (j + 0.5) / n_alpha;
    m.alpha_x = m.alpha_y = r * r;
    for (int i = 0; i < n_mu; ++i) {
      Point p;
      p.mu = (i + 0.5) / n_mu;
      p.theta_deg = std::acos(p.mu) * 180 / M_PI;
      p.roughness = r, p.alpha = r * r;
      p.e = in.run({FACET_QUANTITY_ALBEDO, m, {std::sqrt(1 - p.mu * p.mu), 0, p.mu}}, effort.estimator,
                   effort.samples, effort.options);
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
