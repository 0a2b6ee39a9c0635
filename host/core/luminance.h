#pragma once
// Luminance of linear Rec. 709 RGB, with shared/model.h's weights (the kernels use them too), in
// the precision of its arguments.
extern "C" {
#include "shared/model.h"
}

namespace facet {
template <typename T>
T luminance(T r, T g, T b) {
  return T(FACET_LUMA_R) * r + T(FACET_LUMA_G) * g + T(FACET_LUMA_B) * b;
}
}  // namespace facet
