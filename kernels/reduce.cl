/* The second stage of integrate.cl's reduction, a program of its own: it depends on the
 * precision alone, so one build serves every specialized integration program. */
#include "real.h"

/* Sums the group partials (`planes` values each, at most 6) of one segment per work-group:
 * segment s covers groups [s·per_segment, (s + 1)·per_segment). out receives `planes` values per
 * segment. */
FACET_KERNEL void facet_reduce(__global const real* partials, uint per_segment, uint planes, __local real* scratch,
                           __global real* out) {
  const uint lid = get_local_id(0), n = get_local_size(0), seg = get_group_id(0);
  real acc[6] = {R(0.0), R(0.0), R(0.0), R(0.0), R(0.0), R(0.0)};
  for (uint g = lid; g < per_segment; g += n)
    for (uint k = 0; k < planes; ++k) acc[k] += partials[(seg * per_segment + g) * planes + k];
  for (uint k = 0; k < planes; ++k) scratch[k * n + lid] = acc[k];
  barrier(CLK_LOCAL_MEM_FENCE);
  for (uint stride = n / 2; stride > 0; stride /= 2) {
    if (lid < stride)
      for (uint k = 0; k < planes; ++k) scratch[k * n + lid] += scratch[k * n + lid + stride];
    barrier(CLK_LOCAL_MEM_FENCE);
  }
  if (lid < planes) out[seg * planes + lid] = scratch[lid * n];
}

