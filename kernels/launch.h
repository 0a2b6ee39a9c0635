/* Entry points from one body (host/cl/launch.h, launch_bulk_and_tail, launches them). Over n
 * work-items, the host runs
 *  - NAME over the whole work-groups that fit in n, with no bounds test: a test makes every load
 *    conditional, and PoCL's vectorizer then reads each parameter with a masked gather on every
 *    work-item (the loads cannot be hoisted from under it) instead of once (docs/pocl.md);
 *  - NAME_indexed likewise, where work-item gid shades element index[gid] (a launch per model of a
 *    scene that mixes models): gathers and scatters, where NAME reads and writes by vector loads
 *    and stores (one kernel doing both was 1.3x slower on the prefiltered estimator);
 *  - NAME_tail over the last partial work-group, with the test: work-item i is element
 *    facet_first + i, the bulk's size passed as an argument, not as the launch's global offset
 *    (PoCL compiles a kernel once per offset kind, zero or not: an offset tail was a second
 *    compile of every tail kernel, a third of the programs PoCL built in a test run).
 * CALL(gid, indexed) is the body: a macro that takes the work-item's index and whether it goes
 * through an index (a constant in NAME and NAME_indexed, the kernel argument `indexed` in
 * NAME_tail); ARGS the kernel's parameter list; BOUND the parameter that counts the work-items. */
#ifndef FACET_LAUNCH_H
#define FACET_LAUNCH_H
#include "real.h"

/* Each generator spells its kernels out: ARGS expands to a list with commas, which a nested
 * macro call would split into arguments. */

/* NAME and NAME_tail: work-items that read and write element gid. */
#define FACET_BULK_TAIL(NAME, ARGS, BOUND, CALL)          \
  FACET_KERNEL void NAME(ARGS) { CALL(get_global_id(0), 0); } \
  FACET_KERNEL void NAME##_tail(ARGS, uint facet_first) {    \
    const size_t gid_ = facet_first + get_global_id(0);   \
    if (gid_ < BOUND) CALL(gid_, 0);                      \
  }

/* NAME, NAME_indexed and NAME_tail (ARGS has `int indexed`). */
#define FACET_BULK_INDEXED_TAIL(NAME, ARGS, BOUND, CALL)            \
  FACET_KERNEL void NAME(ARGS) { CALL(get_global_id(0), 0); }           \
  FACET_KERNEL void NAME##_indexed(ARGS) { CALL(get_global_id(0), 1); } \
  FACET_KERNEL void NAME##_tail(ARGS, uint facet_first) {              \
    const size_t gid_ = facet_first + get_global_id(0);             \
    if (gid_ < BOUND) CALL(gid_, indexed);                          \
  }

/* NAME_indexed and NAME_tail only: for passes over a shrinking set of elements. */
#define FACET_INDEXED_TAIL(NAME, ARGS, BOUND, CALL)                 \
  FACET_KERNEL void NAME##_indexed(ARGS) { CALL(get_global_id(0), 1); } \
  FACET_KERNEL void NAME##_tail(ARGS, uint facet_first) {              \
    const size_t gid_ = facet_first + get_global_id(0);             \
    if (gid_ < BOUND) CALL(gid_, indexed);                          \
  }

#endif
