#include "environment/types.h"

#include <fmt/format.h>

#include "core/field_error.h"

namespace facet {

const char* env_method_name(EnvMethod m) { return m == EnvMethod::Prefiltered ? "prefiltered" : "reference"; }

EnvMethod parse_env_method(const std::string& name) {
  for (EnvMethod m : {EnvMethod::Reference, EnvMethod::Prefiltered})
    if (name == env_method_name(m)) return m;
  throw FieldError("env_method", fmt::format("'{}' is unknown; expected reference or prefiltered", name));
}

EnvironmentOptions environment_options(const std::string& method, long long spp, double tolerance, long long max_spp) {
  auto count = [](const char* field, long long v, long long hi) {
    if (v < 2 || v > hi)
      throw FieldError(field, fmt::format("{} is out of range: expected an integer in [2, {}]", v, hi));
    return int(v);
  };
  EnvironmentOptions o;
  o.method = parse_env_method(method);
  o.spp = count("spp", spp, 1 << 20);
  o.max_spp = count("max_spp", max_spp, 1 << 24);
  if (!(tolerance >= 0 && tolerance < 1))
    throw FieldError("tolerance",
                     fmt::format("{:g} is out of range: expected a relative error in [0, 1) (0: off)", tolerance));
  o.tol = tolerance;
  return o;
}

}  // namespace facet
