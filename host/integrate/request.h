#pragma once
// What `facet integrate` computes: a kernel quantity (ndf, furnace, albedo) at each θo, or one
// built on the albedo: avg-albedo (E_avg) or table (E(μ, α)).
#include <optional>
#include <string>
#include <vector>

#include "integrate/quantities.h"
#include "integrate/select.h"

namespace facet {

// The two quantities built on the albedo, by name.
constexpr const char* kAverageAlbedo = "avg-albedo";
constexpr const char* kAlbedoTable = "table";

struct IntegrateRequest {
  std::string quantity;            // quantity_names(), kAverageAlbedo or kAlbedoTable
  Material material;
  std::vector<double> thetas{0};   // θo in degrees: furnace and albedo
  Effort effort;
  // > 0: every value (each θo, each table cell and E_avg) to this tolerance (select.h).
  double tol = 0;
  int mu_size = 32, alpha_size = 32;  // table
  TableNodes table_nodes = TableNodes::Centers;
};

// The quantities a request takes; check_request_quantity throws FieldError "quantity" for another.
std::vector<std::string> request_quantities();
void check_request_quantity(const std::string& quantity);
// θo in degrees, in [0, 90): FieldError "theta" otherwise (at 90° the view is on the horizon).
void check_theta(double degrees);

struct IntegrateOutcome {
  IntegrateRequest request;            // as run
  std::vector<Point> points;           // ndf, avg-albedo: one; furnace, albedo: one per θo
  std::optional<AlbedoTable> table;    // table
  std::optional<facet_quantity> kernel_quantity;  // ndf, furnace, albedo
  // Per channel: everything built on the albedo (ndf and furnace have one value).
  bool rgb() const { return !kernel_quantity || *kernel_quantity == FACET_QUANTITY_ALBEDO; }
};

IntegrateOutcome run_request(Integrator& in, const IntegrateRequest& r);

// The values of a run to a tolerance that did not reach it (points, table cells, averages).
std::vector<const Point*> short_of_tolerance(const IntegrateOutcome& o);

}  // namespace facet
