#pragma once
// The floating-point type a kernel computes in.
#include <string>

namespace facet {

enum class Precision { Float, Double };
inline const char* precision_name(Precision p) { return p == Precision::Double ? "double" : "float"; }
// "float" or "double"; FieldError "precision" otherwise (core/field_error.h).
Precision parse_precision(const std::string& s);

}  // namespace facet
