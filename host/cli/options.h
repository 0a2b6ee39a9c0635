#pragma once
// Flags shared by the subcommands: the global options and the BRDF model flags.
#include <string>

#include <CLI/CLI.hpp>

#include "core/precision.h"
#include "model/material.h"

namespace facet::cli {

struct GlobalOptions {
  std::string device;  // --device
  bool verbose = false;
  int exit_status = 0;  // what main returns when no exception escapes: 3 = a tolerance not reached
};

// The model flags of `facet eval` (and every later command that takes a BRDF).
class MaterialFlags {
 public:
  void add_to(CLI::App& app);
  // The validated material (model/fields.h, build_material): its errors name fields, which
  // flag_message spells as the flags; a malformed colour names its flag.
  Material build() const;

 private:
  std::string ndf_ = "ggx", masking_, fresnel_, f0_, eta_, k_, diffuse_;
  double alpha_ = 0, alpha_y_ = 0, roughness_ = 0, exponent_ = 0, nu_ = 0, nv_ = 0, ior_ = 1.5;
  CLI::Option *o_alpha_ = nullptr, *o_alpha_y_ = nullptr, *o_roughness_ = nullptr,
              *o_exponent_ = nullptr, *o_nu_ = nullptr, *o_nv_ = nullptr;
};

}  // namespace facet::cli

namespace facet::cli {
// Prints an error to stderr as "facet: error: ..." (the CLI's one error format).
void print_error(const std::string& message);
}  // namespace facet::cli

namespace facet::cli {
// --theta: "30", "0,30,60" or "a:b:n" (n values from a to b); each in [0, 90).
std::vector<double> parse_theta_list(const std::string& s);

// Range checks on flag values; each throws std::invalid_argument naming the flag, the value and the range.
void check_integer_range(const std::string& flag, long long v, long long lo, long long hi);
void check_degrees(const std::string& flag, double v, double lo, double hi);
// An integer flag kept as text, so that -1 or 5e9 are reported rather than wrapped or cut:
// digits, or exponent notation with an integer value (1e6).
unsigned long long parse_integer(const std::string& flag, const std::string& s, unsigned long long lo,
                                 unsigned long long hi);
}  // namespace facet::cli
