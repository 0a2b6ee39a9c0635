#include "integrate/request.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/field_error.h"

namespace facet {

std::vector<std::string> request_quantities() {
  std::vector<std::string> names = quantity_names();
  names.insert(names.end(), {kAverageAlbedo, kAlbedoTable});
  return names;
}

void check_request_quantity(const std::string& quantity) {
  const auto names = request_quantities();
  if (std::find(names.begin(), names.end(), quantity) == names.end())
    throw FieldError("quantity", fmt::format("'{}' is unknown; expected one of: {}", quantity, fmt::join(names, ", ")));
}

void check_theta(double degrees) {
  if (!(degrees >= 0 && degrees < 90))
    throw FieldError("theta", fmt::format("{} is invalid: expected degrees in [0, 90)", degrees));
}

IntegrateOutcome run_request(Integrator& in, const IntegrateRequest& r) {
  check_request_quantity(r.quantity);
  for (double t : r.thetas) check_theta(t);
  if (!(r.tol >= 0 && std::isfinite(r.tol)))
    throw FieldError("tolerance", fmt::format("{} is invalid: expected a finite value > 0 (0: none)", r.tol));
  IntegrateOutcome out;
  out.request = r;
  Effort& effort = out.request.effort;
  const Material& m = r.material;
  effort.tol = r.tol;
  if (r.quantity == kAverageAlbedo) {
    out.points.push_back(average_albedo(in, m, effort));
  } else if (r.quantity == kAlbedoTable) {
    out.table = albedo_table(in, m, r.mu_size, r.alpha_size, effort, r.table_nodes);
  } else {
    const facet_quantity q = parse_quantity(r.quantity);
    out.kernel_quantity = q;
    if (q == FACET_QUANTITY_NDF) {
      Point p;
      ToleranceHint hint;
      estimate(in, {q, m, {0, 0, 1}}, effort, hint, p);
      out.points.push_back(p);
    } else {
      out.points = sweep(in, q, m, r.thetas, effort);
    }
  }
  return out;
}

std::vector<const Point*> short_of_tolerance(const IntegrateOutcome& o) {
  std::vector<const Point*> out;
  const auto scan = [&](const std::vector<Point>& points) {
    for (const Point& p : points)
      if (p.tolerance && !p.tolerance->reached) out.push_back(&p);
  };
  scan(o.points);
  if (o.table) scan(o.table->cells), scan(o.table->averages);
  return out;
}

}  // namespace facet
