#include "integrate/request.h"

#include <algorithm>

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

IntegrateOutcome run_request(Integrator& in, const IntegrateRequest& r) {
  check_request_quantity(r.quantity);
  IntegrateOutcome out;
  out.request = r;
  Effort& effort = out.request.effort;
  const Material& m = r.material;
  if (r.quantity == kAverageAlbedo || r.quantity == kAlbedoTable) effort.tol = r.tol;
  if (r.quantity == kAverageAlbedo) {
    Point p;
    p.e = average_albedo(in, m, effort);
    out.points.push_back(p);
  } else if (r.quantity == kAlbedoTable) {
    out.table = albedo_table(in, m, r.mu_size, r.alpha_size, effort, r.table_nodes);
  } else {
    const facet_quantity q = parse_quantity(r.quantity);
    out.kernel_quantity = q;
    if (r.tol > 0) {
      out.selection = select_estimator(in, {q, m, outgoing(r.thetas.back())}, r.tol, effort.options);
      effort.estimator = out.selection->chosen.estimator;
      effort.samples = out.selection->chosen.samples;
    }
    if (q == FACET_QUANTITY_NDF) {
      Point p;
      p.e = in.run({q, m, {0, 0, 1}}, effort.estimator, effort.samples, effort.options);
      out.points.push_back(p);
    } else {
      out.points = sweep(in, q, m, r.thetas, effort);
    }
  }
  return out;
}

}  // namespace facet
