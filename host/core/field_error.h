#pragma once
// An input the library rejects, named as the library knows it ("samples", "tolerance",
// "estimator", "channel override"), never as a front end spells it: what() is "FIELD DETAIL",
// e.g. "samples 2 is out of range: expected an integer in [4, 4294967295]". A front end that
// names the input otherwise (the CLI's --samples) puts its own name before detail.
#include <stdexcept>
#include <string>

namespace facet {

struct FieldError : std::invalid_argument {
  FieldError(std::string field_, std::string detail_)
      : std::invalid_argument(field_ + " " + detail_), field(std::move(field_)), detail(std::move(detail_)) {}
  std::string field, detail;
};

// Two fields that exclude each other, both given: what() is "alpha and roughness both given: use
// one (α = r²)"; a front end spells both fields its way.
struct FieldConflict : FieldError {
  FieldConflict(std::string a, std::string b, std::string hint_)
      : FieldError(a, "and " + b + " both given: " + hint_), other(std::move(b)), hint(std::move(hint_)) {}
  std::string other, hint;
};

}  // namespace facet
