#include "integrate/gauss_legendre.h"

#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>

#include <fmt/format.h>

namespace facet {

QuadratureRule gauss_legendre01(int n) {
  if (n < 1) throw std::invalid_argument("gauss_legendre01: n must be >= 1");
  QuadratureRule r;
  r.nodes.resize(n);
  r.weights.resize(n);
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double x = std::cos(M_PI * (i + 0.75) / (n + 0.5)), dp = 0;
    for (int it = 0; it < 100; ++it) {  // Newton: P_n(x) = 0 via the three-term recurrence
      double p0 = 1, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1, p1 = p2;
      }
      if (n == 1) p1 = x, p0 = 1;
      dp = n * (x * p1 - p0) / (x * x - 1);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    const double w = 2 / ((1 - x * x) * dp * dp);
    // Map [−1, 1] to [0, 1]: node (1 ∓ x)/2, weight w/2.
    r.nodes[i] = 0.5 * (1 - x), r.nodes[n - 1 - i] = 0.5 * (1 + x);
    r.weights[i] = r.weights[n - 1 - i] = 0.5 * w;
  }
  return r;
}

const std::vector<double>& gauss_legendre01_packed(int n) {
  static std::mutex mutex;
  static std::map<int, std::vector<double>> rules;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = rules.find(n);
  if (it == rules.end()) {
    if (n < 2 || n % 2) throw std::invalid_argument(fmt::format("a two-panel rule needs an even n, not {}", n));
    const QuadratureRule r = gauss_legendre01(n / 2);
    std::vector<double> packed(2 * size_t(n));
    for (int panel = 0; panel < 2; ++panel)
      for (int i = 0; i < n / 2; ++i) {
        packed[size_t(panel * n / 2 + i)] = 0.5 * (panel + r.nodes[size_t(i)]);
        packed[size_t(n + panel * n / 2 + i)] = 0.5 * r.weights[size_t(i)];
      }
    it = rules.emplace(n, std::move(packed)).first;
  }
  return it->second;
}

}  // namespace facet
