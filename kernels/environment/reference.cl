/* Environment lighting of G-buffer pixels, the reference estimator: L = ∫ f(l, v) L_env(l) (n·l) dω
 * by randomized quasi-Monte Carlo with multiple importance sampling. Each pass (three launches of
 * facet_env_sample_indexed) adds one point of each of three strategies to every pixel: the specular lobe's sampler (GGX's
 * visible normals, the NDF sampler of the others), cosine-weighted (the broad lobes), and the
 * environment's texels (map.h), combined by the power heuristic. Points are the 2D Sobol sequence, Owen-scrambled per pixel, randomization and
 * strategy (a digital shift left the alias table's texel choice the same for all of a pixel's points
 * below their strata: the error stalled at 2%).
 * facet_env_fold closes a randomization: its mean joins the running mean and the spread of the
 * randomizations' means (Welford), from which the host takes each pixel's error estimate.
 * Pixel set-up, models and specialization as shade.cl (surface.h, specialize.h). */
#include "map.h"
#include "../sampling/hemisphere.h"
#include "../sampling/sequences.h"
#include "../launch.h"
#include "../surface.h"

#define FACET_ENV_ARGS                                                                              \
  FACET_SURFACE_ARGS, __global const float *env_rgb, __global const float *env_p,                    \
      __global const float *env_q, __global const uint *env_alias, int env_w, int env_h, real env_cr, \
      real env_sr, uint seed, uint sample, uint strategy, __global float *restrict acc
#define FACET_ENV_PASS(indexed) \
  FACET_SURFACE_PASS(indexed), env_rgb, env_p, env_q, env_alias, env_w, env_h, env_cr, env_sr, seed, sample, strategy, acc

/* The specular sampler's density per solid angle of l (0 where it draws none): m = (l + v)/|l + v|,
 * dω_l = 4 (v·m) dω_m (Walter 2007, eq. 14). */
FACET_INLINE real spec_pdf(int ndf, facet_lobe a, v3 l, v3 v) {
  const v3 hm = v3_make(l.x + v.x, l.y + v.y, l.z + v.z);
  const real len2 = v3_dot(hm, hm);
  const real inv = rsqrt(fmax(len2, (real)FACET_TINY));
  const v3 m = v3_make(hm.x * inv, hm.y * inv, hm.z * inv);
  const real vm = v3_dot(v, m);
  const real pm = ndf == FACET_NDF_GGX ? ggx_pdf_visible(v, m, a) : facet_pdf_ndf(ndf, a, m);
  return m.z > R(0.0) && vm > R(0.0) ? pm / (R(4.0) * vm) : R(0.0);
}

FACET_FN v3 to_world(facet_surface s, v3 l) {
  return v3_make(l.x * s.T.x + l.y * s.B.x + l.z * s.N.x, l.x * s.T.y + l.y * s.B.y + l.z * s.N.y,
                 l.x * s.T.z + l.y * s.B.z + l.z * s.N.z);
}

FACET_FN real cosine_pdf(v3 l) { return fmax(l.z, R(0.0)) * R(0.31830988618379067); }

/* One point of one strategy (`strategy`, the same for every work-item of a launch: 0 the lobe's
 * sampler, 1 cosine, 2 the map's texels; three launches make a pass): f L cos / p_own times the
 * power heuristic's weight p_own² / (p_spec² + p_cos² + p_env²) (Veach 1997, eq. 9.15), added to
 * the pixel's specular and broad sums. (The three strategies in one work-item were three alike
 * BRDF evaluations, which PoCL's SLP pass paired instead of vectorizing the loop.) */
FACET_INLINE void env_pass(size_t gid, FACET_ENV_ARGS) {
  size_t i;
  const facet_surface s = facet_surface_of(gid, &i, FACET_SURFACE_PASS(indexed));
  const facet_env e = {env_rgb, env_p, env_q, env_alias, env_w, env_h, env_cr, env_sr};
  const int ndf = s.mat.ndf; /* FACET_NDF in a specialized build (brdf.h) */
  const facet_lobe a = s.mat.lobe;
  const int lit = s.status == FACET_STATUS_OK;
  const uint h = pcg_hash((uint)i ^ pcg_hash(seed)), k = 2u * strategy + 1u;
  const uint b0 = owen_scramble(reverse_bits(sample), pcg_hash(h + k));
  const real u1 = unit_from_bits(b0), u2 = unit_from_bits(owen_scramble(sobol_dim1(sample), pcg_hash(h + k + 1u)));
  v3 l, lw;
  real pe = R(0.0);
  if (strategy == 0u) { /* m, then l = reflect(v, m) */
    const v3 m = ndf == FACET_NDF_GGX ? ggx_sample_visible(s.v, u1, u2, a.ax, a.ay) : facet_sample_ndf(ndf, a, u1, u2);
    const real vm = v3_dot(s.v, m);
    l = v3_make(R(2.0) * vm * m.x - s.v.x, R(2.0) * vm * m.y - s.v.y, R(2.0) * vm * m.z - s.v.z);
    lw = to_world(s, l);
  } else if (strategy == 1u) {
    l = sample_cosine_hemisphere(u1, u2);
    lw = to_world(s, l);
  } else {
    lw = env_sample(e, b0, u2, unit_from_bits(pcg_hash(sample ^ pcg_hash(h + 7u))), &pe);
    l = to_local(lw, s.T, s.B, s.N);
  }
  const real ps = spec_pdf(ndf, a, l, s.v), pc = cosine_pdf(l);
  pe = strategy == 2u ? pe : env_pdf(e, lw);
  const real p0 = strategy == 0u ? ps : strategy == 1u ? pc : pe;
  const facet_terms t = facet_brdf(s.mat, l, s.v);
  const rgb L = env_radiance(e, lw);
  const real d = ps * ps + pc * pc + pe * pe;
  const real w = lit && l.z > (real)FACET_COS_MIN && d > R(0.0) ? l.z * p0 / d : R(0.0);
  acc[i] += (float)(t.spec.r * L.r * w);
  acc[n + i] += (float)(t.spec.g * L.g * w);
  acc[2 * n + i] += (float)(t.spec.b * L.b * w);
  acc[3 * n + i] += (float)(t.broad.r * L.r * w);
  acc[4 * n + i] += (float)(t.broad.g * L.g * w);
  acc[5 * n + i] += (float)(t.broad.b * L.b * w);
}

/* Indexed and tail entry points (launch.h): a pass samples the pixels still above their
 * tolerance, at first the lit ones. */
#define FACET_ENV_PASS_AT(gid, indexed) env_pass(gid, FACET_ENV_PASS(indexed))
FACET_INDEXED_TAIL(facet_env_sample, FACET_ENV_ARGS, count, FACET_ENV_PASS_AT)

/* Ends randomization number reps[i] + 1 of `samples` passes: acc/samples (6 planes: specular RGB,
 * broad RGB) joins mean (6 planes), m2 gains the spread of the luminance of the total (Welford),
 * acc is cleared. */
FACET_KERNEL void facet_env_fold(uint n, __global const uint* index, uint count, int indexed, uint samples,
                             __global float* acc, __global float* mean, __global float* m2, __global float* reps) {
  const uint gid = get_global_id(0);
  if (gid >= count) return;
  const uint i = indexed ? index[gid] : gid;
  const float k = reps[i] + 1.0f, inv = 1.0f / (float)samples;
  float old_y = 0.0f, new_y = 0.0f, x_y = 0.0f;
#pragma unroll
  for (int c = 0; c < 6; ++c) {
    const float x = acc[c * n + i] * inv, m = mean[c * n + i];
    const float y = c % 3 == 0 ? FACET_LUMA_R : c % 3 == 1 ? FACET_LUMA_G : FACET_LUMA_B;
    const float nm = m + (x - m) / k;
    old_y += y * m, new_y += y * nm, x_y += y * x;
    mean[c * n + i] = nm;
    acc[c * n + i] = 0.0f;
  }
  m2[i] += (x_y - old_y) * (x_y - new_y);
  reps[i] = k;
}
