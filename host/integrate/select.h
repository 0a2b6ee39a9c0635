#pragma once
// A tolerance: run every estimator at growing sample counts until its error estimate reaches the
// tolerance, and pick the one that got there in the least device time.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "integrate/integrator.h"

namespace facet {

struct Trial {
  std::string estimator;
  size_t samples = 0;
  double seconds = 0, error_estimate = 0;
  bool reached = false;
};

struct Selection {
  double tol = 0;
  std::vector<Trial> trials;  // the last run of each estimator
  struct {
    Estimator estimator;
    size_t samples = 0;
    double seconds = 0;
    bool reached = false;
  } chosen;
};

// Sample counts grow ×4 (MC, RQMC: as the error estimate predicts, at most ×64) up to 2^24.
Selection select_estimator(Integrator& in, const Integral& what, double tol, const IntegrateOptions& o);
nlohmann::json selection_json(const Selection& s);
std::string selection_text(const Selection& s);

}  // namespace facet
