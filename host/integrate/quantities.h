#pragma once
// The quantities of `facet integrate`, built on Integrator: single values, sweeps over θo,
// E_avg, and the E(μ, α) table that Kulla-Conty compensation needs.
#include <cmath>
#include <string>
#include <vector>

#include <optional>

#include "integrate/integrator.h"
#include "integrate/select.h"

namespace facet {

struct Point {          // one estimate with its coordinates (NaN where they do not apply)
  Estimate e;
  double theta_deg = NAN, mu = NAN, roughness = NAN, alpha = NAN;
  std::optional<ToleranceOutcome> tolerance;  // run to a tolerance
};

// Effort: the estimator and its samples per integral.
struct Effort {
  Estimator estimator;
  size_t samples = 65536;
  IntegrateOptions options;
  double tol = 0;  // > 0: to this tolerance (select.h) instead of a fixed effort
};

// One integral at the effort: to effort.tol when > 0 (hint carries what the previous integral of
// a sweep learnt), else a fixed run. Fills p.e and p.tolerance.
void estimate(Integrator& in, const Integral& what, const Effort& effort, ToleranceHint& hint, Point& p);
// The same for a batch, each integral to its own tolerance tols[k] (when effort.tol > 0), into
// points[k] (as many as what has directions).
void estimate(Integrator& in, const Integrals& what, const Effort& effort, const std::vector<double>& tols,
              ToleranceHint& hint, std::vector<Point>& points);

// The kernel quantities by name, from FACET_QUANTITY_LIST of shared/model.h: "ndf", "furnace",
// "albedo". parse_quantity throws std::invalid_argument "'x' is unknown; expected one of: ...".
const char* quantity_name(facet_quantity q);
facet_quantity parse_quantity(const std::string& s);
std::vector<std::string> quantity_names();

glm::dvec3 outgoing(double theta_deg);  // (sin θ, 0, cos θ)

std::vector<Point> sweep(Integrator& in, facet_quantity q, const Material& m, const std::vector<double>& thetas,
                         const Effort& effort);

// E_avg = 2 ∫ E(μ) μ dμ by Gauss-Legendre in √μ (n nodes, and n/2 for the error estimate, plus
// the propagated errors of the E(μ) estimates). With effort.tol, n doubles from n_mu (up to 256)
// until that error reaches tol, each node's E(μ) to its share of it; p.tolerance says whether
// every part got there.
Point average_albedo(Integrator& in, const Material& m, const Effort& effort, int n_mu = 16);

// Where a table's nodes sit on [0, 1], for μ and for the roughness r (α = r²): at the cell centres,
// x_i = (i + ½)/n; or at the end points, x_i = i/(n − 1) clamped to [1e-4, 1], the layout of Cycles'
// precomputed tables (table_ggx_E), so that a table can be compared with theirs node by node.
enum class TableNodes { Centers, EndPoints };
const char* table_nodes_name(TableNodes t);              // "centers", "end-points"
TableNodes parse_table_nodes(const std::string& s);      // throws std::invalid_argument
std::string table_nodes_formula(TableNodes t);           // for the CSV and EXR metadata
double table_node(int i, int n, TableNodes t);           // end points need n >= 2

struct AlbedoTable {
  int n_mu = 32, n_alpha = 32;   // μ_i = table_node(i, n_mu), r_j = table_node(j, n_alpha), α = r²
  TableNodes nodes = TableNodes::Centers;
  std::vector<Point> cells;      // row-major: j (roughness) major, i (μ) minor
  std::vector<Point> averages;   // E_avg per roughness
  double seconds = 0;            // device time of everything run (to a tolerance: trials and checks too)
};
// with_averages: also E_avg per roughness (16 more integrals a row).
AlbedoTable albedo_table(Integrator& in, const Material& m, int n_mu, int n_alpha, const Effort& effort,
                         TableNodes nodes = TableNodes::Centers, bool with_averages = true);

}  // namespace facet
