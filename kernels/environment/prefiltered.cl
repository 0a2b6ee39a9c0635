/* Environment lighting of G-buffer pixels, the prefiltered estimator (split sum: Karis 2013,
 * "Real Shading in Unreal Engine 4"): the specular part of L = ∫ f L_env (n·l) dω as
 *   E_spec(μ, α) · L_α(r),
 * L_α the environment prefiltered with the lobe at width α (prefilter.cl: levels at
 * roughness r_k = k/(K − 1), α = r², level 0 the map itself) read in the direction r, and E_spec
 * the lobe's directional albedo from facet's E(μ, α) tables (host/environment/precompute.h); the broad
 * part as the Lambert albedo (and Kulla-Conty's, where the material has it) times the
 * cosine-convolved map E(n)/π. Both are exact for a constant
 * environment (the white furnace). For the albedo, Schlick's F splits into a scale and a bias,
 *   E = F0 (E₁ − E₀) + E₀,
 * E₁ the albedo with F = 1 and E₀ with F = (1 − v·h)⁵ (F0 = 0); a dielectric or conductor reads its
 * own RGB table. A width is the mean √(αx αy) of an anisotropic lobe; roughness above 1 reads
 * the last level and the last table row.
 * Pixel set-up, models and specialization as shade.cl (surface.h, specialize.h). */
#include "map.h"
#include "../launch.h"
#include "../surface.h"

#define FACET_PF_ARGS                                                                            \
  FACET_SURFACE_ARGS, __global const float *levels, __global const int *level_off,                \
      __global const int *level_w, __global const float *irr, int irr_w, real env_cr, real env_sr, \
      __global const int *mat_set, __global const float *tables, __global float *restrict out
#define FACET_PF_PASS(indexed) \
  FACET_SURFACE_PASS(indexed), levels, level_off, level_w, irr, irr_w, env_cr, env_sr, mat_set, tables, out

/* Table t (FACET_PF_TABLE_LIST) of a material at node coordinates (x, y) = (μ, r)·(N − 1) in
 * [0, N − 1], bilinear between the nodes i/(N − 1). */
FACET_INLINE real table_at(__global const float* tab, int t, real x, real y) {
  const int tn = FACET_PF_TABLE_SIZE;
  const int i0 = min((int)x, tn - 2), j0 = min((int)y, tn - 2);
  const real fx = x - (real)i0, fy = y - (real)j0;
  __global const float* p = tab + ((size_t)t * (size_t)tn + (size_t)j0) * (size_t)tn + (size_t)i0;
  return (R(1.0) - fy) * ((R(1.0) - fx) * p[0] + fx * p[1]) + fy * ((R(1.0) - fx) * p[tn] + fx * p[tn + 1]);
}

FACET_INLINE void pf_pixel(size_t gid, FACET_PF_ARGS) {
  size_t i;
  const facet_surface s = facet_surface_of(gid, &i, FACET_SURFACE_PASS(indexed));
  const int lit = s.status == FACET_STATUS_OK;
  const int id = s.id;
  const facet_material m = s.mat;
  const real alpha = sqrt(m.lobe.ax * m.lobe.ay);
  const real mu = clamp(s.v.z, R(0.0), R(1.0));
  /* The specular dominant direction: the mirror direction bent towards n as the lobe widens
   * (Lagarde & de Rousiers 2014, "Moving Frostbite to Physically Based Rendering 3.0"). */
  const real bend = (R(1.0) - alpha) * (sqrt(fmax(R(1.0) - alpha, R(0.0))) + alpha);
  const real k = fmax(bend, R(0.0));
  const v3 dl = v3_make(-s.v.x * k, -s.v.y * k, s.v.z * k + (R(1.0) - k));
  const v3 dw = normalized(v3_make(dl.x * s.T.x + dl.y * s.B.x + dl.z * s.N.x, dl.x * s.T.y + dl.y * s.B.y + dl.z * s.N.y,
                                   dl.x * s.T.z + dl.y * s.B.z + dl.z * s.N.z));
  /* r = √min(α, 1), tied to dw (finite): its sqrt and normalized's were a pair. The table
   * coordinates are written unalike for the same reason (codegen.h). */
  const real r = sqrt(tie_to(fmin(alpha, R(1.0)), dw.x));
  const real tx = mu * (real)(FACET_PF_TABLE_SIZE - 1), ty = mul_unpaired(r, (real)(FACET_PF_TABLE_SIZE - 1));
  /* The level pair around r, read at dw's (u, v). */
  const facet_env e0 = {levels, 0, 0, 0, level_w[0], level_w[0] / 2, env_cr, env_sr};
  real u, v, cl;
  env_uv(e0, dw, &u, &v, &cl);
  const real lr = r * (real)(FACET_PF_LEVELS - 1);
  const int k0 = min((int)lr, FACET_PF_LEVELS - 2);
  const real fk = lr - (real)k0;
  const int set = mat_set[id] * FACET_PF_LEVELS;
  const int w0 = level_w[k0], w1 = level_w[k0 + 1];
  const facet_env a = {levels + (size_t)level_off[set + k0] * 3u, 0, 0, 0, w0, w0 / 2, env_cr, env_sr};
  const facet_env b = {levels + (size_t)level_off[set + k0 + 1] * 3u, 0, 0, 0, w1, w1 / 2, env_cr, env_sr};
  const rgb la = env_bilinear(a, u, v), lb = env_bilinear(b, u, v);
  /* The albedo of the specular lobe. */
  __global const float* tab = tables + (size_t)id * FACET_PF_TABLE_COUNT * (size_t)(FACET_PF_TABLE_SIZE * FACET_PF_TABLE_SIZE);
  const real e1 = table_at(tab, FACET_PF_TABLE_E1, tx, ty), e0v = table_at(tab, FACET_PF_TABLE_E0, tx, ty);
  const int schlick = m.fresnel == FACET_FRESNEL_SCHLICK, own = (m.fresnel == FACET_FRESNEL_DIELECTRIC) | (m.fresnel == FACET_FRESNEL_CONDUCTOR);
  const rgb f0 = facet_f0(m);
  rgb E = schlick ? rgb_make(fma(f0.r, e1 - e0v, e0v), fma(f0.g, e1 - e0v, e0v), fma(f0.b, e1 - e0v, e0v)) : rgb_splat(e1);
  if (own)
    E = rgb_make(table_at(tab, FACET_PF_TABLE_OWN_R, tx, ty), table_at(tab, FACET_PF_TABLE_OWN_G, tx, ty),
                 table_at(tab, FACET_PF_TABLE_OWN_B, tx, ty));
  /* The broad lobe: the Lambert albedo times E(n)/π, at n's (u, v). */
  const facet_env ie = {irr, 0, 0, 0, irr_w, irr_w / 2, env_cr, env_sr};
  real un, vn, cln;
  env_uv(ie, s.N, &un, &vn, &cln);
  const rgb li = env_bilinear(ie, un, vn);
  rgb kd = facet_kd(m);
  if (m.compensate) { /* Kulla-Conty's lobe: ∫ f_ms cos dω = F_ms (1 − E(μo)), times E(n)/π */
    const real ms = R(1.0) - facet_ms_E(m.p, mu);
    kd = rgb_make(fma(m.p[FACET_P_MS_F_R], ms, kd.r), fma(m.p[FACET_P_MS_F_G], ms, kd.g), fma(m.p[FACET_P_MS_F_B], ms, kd.b));
  }
  /* Selects, not a product with 0: a rejected pixel's view may be NaN (surface.h). */
  const int ok = lit & (s.v.z > (real)FACET_COS_MIN);
  const rgb sp = rgb_make(E.r * m.tint.r * ((R(1.0) - fk) * la.r + fk * lb.r), E.g * m.tint.g * ((R(1.0) - fk) * la.g + fk * lb.g),
                          E.b * m.tint.b * ((R(1.0) - fk) * la.b + fk * lb.b));
  out[i] = ok ? (float)sp.r : 0.0f;
  out[n + i] = ok ? (float)sp.g : 0.0f;
  out[2 * n + i] = ok ? (float)sp.b : 0.0f;
  out[3 * n + i] = ok ? (float)(kd.r * li.r) : 0.0f;
  out[4 * n + i] = ok ? (float)(kd.g * li.g) : 0.0f;
  out[5 * n + i] = ok ? (float)(kd.b * li.b) : 0.0f;
}

/* Bulk, indexed and tail entry points (launch.h). */
#define FACET_PF_AT(gid, indexed) pf_pixel(gid, FACET_PF_PASS(indexed))
FACET_BULK_INDEXED_TAIL(facet_env_prefiltered, FACET_PF_ARGS, count, FACET_PF_AT)
