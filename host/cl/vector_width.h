#pragma once
// The width PoCL's loop vectorizer gives the work-item loops, where facet sets it.
//
// PoCL vectorizes across a work-group's work-items at the width LLVM's cost model picks under the
// CPU's tuning, and the AVX-512 CPUs' tuning prefers 256-bit vectors: 8 floats, where AVX-512
// holds 16. PoCL accepts no build option that changes it (it passes only -cl-*, -D, -I, -w, -g
// and -Werror on), so facet sets LLVM's loop-vectorizer width in the LLVM library PoCL runs in
// this process (LLVMParseCommandLineOptions, -force-vector-width), once, before its first build;
// and every program then carries -DFACET_VECTOR_WIDTH=16, which keeps PoCL's disk cache of the
// 8-wide builds apart and marks the kernels min_vector_width(512) (kernels/real.h, FACET_KERNEL),
// without which LLVM splits each 16-wide operation into two 256-bit halves.
//
// FACET_POCL_VECTOR_WIDTH: 16 (the default on PoCL on an AVX-512 CPU), or 0 to leave PoCL its
// own choice (the default elsewhere); another value is an error naming the variable.
#include "cl/runtime.h"

namespace facet {

// The width set for this device (0: PoCL's own). Throws std::invalid_argument for a bad
// FACET_POCL_VECTOR_WIDTH.
unsigned pocl_vector_width(const DeviceInfo& d);

}  // namespace facet
