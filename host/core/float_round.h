#pragma once
// x rounded to float and back, as a float kernel receives it. Through a volatile: GCC 12 at -O3
// folds double(float(x)) back to x in SLP-vectorized code (seen in the test grids; correct at -O0
// or with -fno-tree-vectorize).
namespace facet {
inline double round_to_float(double x) {
  volatile float f = static_cast<float>(x);
  return f;
}
}  // namespace facet
