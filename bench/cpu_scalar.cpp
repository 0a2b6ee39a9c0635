// Built with -O3 -fno-tree-vectorize: the plain scalar baseline.
#include "cpu_brdf.h"

namespace facet::bench {
void run_scalar(const GgxParams& p, const Soa& s) {
  // Local restrict pointers: the stores through out could otherwise alias s's members.
  const float *__restrict lx = s.lx, *__restrict ly = s.ly, *__restrict lz = s.lz;
  const float *__restrict vx = s.vx, *__restrict vy = s.vy, *__restrict vz = s.vz;
  float *__restrict r = s.out, *__restrict g = s.out + s.n, *__restrict b = s.out + 2 * s.n;
  for (size_t i = 0; i < s.n; ++i)
    ggx_corr_schlick(p, lx[i], ly[i], lz[i], vx[i], vy[i], vz[i], &r[i], &g[i], &b[i]);
}
}  // namespace facet::bench
