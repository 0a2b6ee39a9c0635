/* The prefiltered environment of the split-sum estimator (host/environment/precompute.h), in map space
 * (before the rotation), one sample per work-item (a loop inside the work-item would keep PoCL's
 * work-item loop from vectorizing), `slices` samples per launch:
 * - a specular level: at each texel's direction r, with n = v = r (Karis 2013, "Real Shading in
 *   Unreal Engine 4", the split sum's first factor), the mean of L(l) n·l over l = reflect(v, m),
 *   m drawn by the NDF's own sampler (facet_sample_ndf: exact for GGX, Beckmann, Blinn-Phong;
 *   Beckmann's at their widths for the others) at the level's width α;
 * - the irradiance level (cosine = 1): the mean of L(l) over cosine-distributed l, that is
 *   E(n)/π, the radiance a white Lambert surface reflects.
 * Each sample reads the map's mip chain at the level whose texels match the sample's share of the
 * solid angle, 1/(N p(l)) (filtered importance sampling: Colbert & Křivánek 2007, GPU Gems 3
 * ch. 20, eq. 13, without its +1 bias: the coarse levels of a lat-long chain are poor filters), so
 * that few samples give a smooth result. acc: per slice, 4 planes (R, G, B, and the weight Σ n·l)
 * of `stride` >= w · h texels, summed and divided by the host at the end. */
#include "map.h"
#include "../sampling/hemisphere.h"
#include "../surface.h"

/* The mip chain's level m: w >> m by h >> m texels at texel offset off[m]. */
FACET_INLINE rgb mip_bilinear(__global const float* mips, __global const int* off, int w, int h, int m, real u, real v) {
  const facet_env e = {mips + (size_t)off[m] * 3u, 0, 0, 0, w >> m, h >> m, R(1.0), R(0.0)};
  return env_bilinear(e, u, v);
}

FACET_KERNEL void facet_prefilter_sample(__global const float* mips, __global const int* mip_off, int src_w, int src_h,
                                     int n_mips, int w, int h, int ndf_arg, real alpha, int cosine_arg, uint first,
                                     uint samples, uint stride, __global float* acc) {
#ifdef FACET_PF_NDF /* the NDF and the mode fixed at build time (the host always sets them) */
  const int ndf = FACET_PF_NDF, cosine = FACET_PF_COSINE;
#else
  const int ndf = ndf_arg, cosine = cosine_arg;
#endif
  /* Work-item g · stride + i takes sample first + g of texel i; those past the last texel (the
   * slices are whole work-groups) redo it into the padding of acc's planes: no branch. */
  const uint gid = get_global_id(0), g = udiv_small(gid, stride), i = gid - g * stride;
  const uint texel = min(i, (uint)(w * h) - 1u), sample = first + g;
  acc += (size_t)g * 4u * stride;
  const int y = (int)udiv_small(texel, (uint)w), x = (int)(texel - (uint)y * (uint)w);
  const v3 n = env_direction(((real)x + R(0.5)) / (real)w, R(1.0) - ((real)y + R(0.5)) / (real)h);
  v3 t, b;
  basis(n, &t, &b);
  /* Hammersley's points, turned in φ by a shift per texel (Cranley-Patterson): the same points for
   * every texel left a pattern of the points' own in the wide levels. */
  const uint shift = pcg_hash(texel ^ 0x5bd1e995u);
  const real u1 = ((real)sample + R(0.5)) / (real)samples, u2 = unit_from_bits(reverse_bits(sample) + shift);
  v3 l;
  real pdf, weight;
  if (cosine) {
    l = sample_cosine_hemisphere(u1, u2);
    pdf = l.z * FACET_INV_PI;
    weight = R(1.0);
  } else {
    const facet_lobe a = facet_lobe_from_width(ndf, alpha, alpha);
    const v3 m = facet_sample_ndf(ndf, a, u1, u2);
    /* l = reflect(v, m) with v = (0, 0, 1); dω_l = 4 (v·m) dω_m (Walter 2007, eq. 14) */
    l = v3_make(R(2.0) * m.z * m.x, R(2.0) * m.z * m.y, R(2.0) * m.z * m.z - R(1.0));
    pdf = facet_pdf_ndf(ndf, a, m) / fmax(R(4.0) * m.z, (real)FACET_TINY);
    weight = fmax(l.z, R(0.0));
  }
  const v3 d = v3_make(l.x * t.x + l.y * b.x + l.z * n.x, l.x * t.y + l.y * b.y + l.z * n.y,
                       l.x * t.z + l.y * b.z + l.z * n.z);
  real u, v, cos_lat;
  const facet_env e0 = {mips, 0, 0, 0, src_w, src_h, R(1.0), R(0.0)};
  env_uv(e0, d, &u, &v, &cos_lat);
  /* The sample's share 1/(N p) against a texel of level 0 at the equator, (2π/W)(π/H): rows are
   * π/H high at every latitude, and towards the poles, where a texel's solid angle shrinks by
   * cos(latitude), a level chosen by it would blur across the pole. One division: two were a pair
   * that PoCL's SLP pass packed. ½ log2 x = (½ / ln 2) ln x. */
  const real ratio = (real)src_w * (real)src_h / (R(19.739208802178716) * (real)samples * fmax(pdf, (real)FACET_TINY));
  const real lod = clamp(R(0.72134752044448170) * cf_log(ratio), R(0.0), (real)(n_mips - 1));
  /* One level, lod rounded up with probability frac(lod) by a dither of the sample's index (the
   * golden ratio's sequence, shifted per texel, independent of the points' own): the mean over the
   * samples is the trilinear lookup's, at half the reads. */
  const real dither = unit_from_bits(sample * 2654435769u + shift);
  const int m = min((int)(lod + dither), n_mips - 1);
  const rgb c = mip_bilinear(mips, mip_off, src_w, src_h, m, u, v);
  acc[i] += (float)(weight * c.r);
  acc[stride + i] += (float)(weight * c.g);
  acc[2u * stride + i] += (float)(weight * c.b);
  acc[3u * stride + i] += (float)weight;
}
