// Built with -O3 -ffast-math -march=native: what the compiler's auto-vectorizer reaches on all
// cores, to show the distance to the CPU's limit.
#include <thread>
#include <vector>

#include "cpu_brdf.h"

namespace facet::bench {
namespace {
void run_range(const GgxParams& p, const Soa& s, size_t begin, size_t end) {
  // Local restrict pointers: the stores through out could otherwise alias s's members.
  const float *__restrict lx = s.lx, *__restrict ly = s.ly, *__restrict lz = s.lz;
  const float *__restrict vx = s.vx, *__restrict vy = s.vy, *__restrict vz = s.vz;
  float *__restrict r = s.out, *__restrict g = s.out + s.n, *__restrict b = s.out + 2 * s.n;
  // The nine planes never overlap; GCC gives up on proving it (18 alias checks).
#pragma GCC ivdep
  for (size_t i = begin; i < end; ++i)
    ggx_corr_schlick(p, lx[i], ly[i], lz[i], vx[i], vy[i], vz[i], &r[i], &g[i], &b[i]);
}
}  // namespace

void run_fast_math(const GgxParams& p, const Soa& s, unsigned threads) {
  std::vector<std::thread> pool;
  const size_t chunk = (s.n + threads - 1) / threads;
  for (unsigned t = 0; t < threads; ++t) {
    const size_t b = t * chunk, e = std::min(s.n, b + chunk);
    if (b < e) pool.emplace_back(run_range, std::cref(p), std::cref(s), b, e);
  }
  for (auto& th : pool) th.join();
}
}  // namespace facet::bench
