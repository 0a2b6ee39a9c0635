#pragma once
// The floating-point type a kernel computes in.
namespace facet {

enum class Precision { Float, Double };
inline const char* precision_name(Precision p) { return p == Precision::Double ? "double" : "float"; }

}  // namespace facet
