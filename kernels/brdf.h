/* The full BRDF  f(l, v) = diffuse + D G F / (4 n·l n·v)  (Cook & Torrance 1982; Walter 2007,
 * eq. 20), and the complete lobes of Ward, Ward-GMD and Ashikhmin-Shirley times F.
 * Returns f, not f·cosθ. Conventions and policies: shared/model.h.
 *
 * Model IDs arrive as ints. A specialized program passes compile-time constants (FACET_NDF, ...),
 * so that after inlining the compiler folds every switch and drops the unused models; the
 * generic program passes the run-time kernel arguments. Both run this same code. */
#ifndef FACET_BRDF_H
#define FACET_BRDF_H
#include "common/real.h"
#include "shared/model.h"
#include "ndf/beckmann.h"
#include "ndf/ggx.h"
#include "ndf/blinn_phong.h"
#include "ndf/gaussian.h"
#include "lobes/ward.h"
#include "lobes/ashikhmin_shirley.h"
#include "masking/masking.h"
#include "fresnel/fresnel.h"
#include "specialize.h"

typedef struct {
  real D;        /* D(h); for Ward, Ward-GMD and Ashikhmin-Shirley, their whole lobe without F */
  real g1v, g1l; /* single-direction masking terms (1 where the masking has none) */
  real G;        /* G(l, v) */
  rgb F;         /* F(v·h) */
  rgb f;         /* the BRDF */
} facet_terms;

/* Lobe widths after the α → 0 policy; for Blinn-Phong the equivalent Beckmann width. */
FACET_FN real facet_alpha_x(int ndf, __constant const real* p) {
  return ndf == FACET_NDF_BLINN_PHONG ? blinn_phong_alpha(p[FACET_P_EXPONENT_X])
                                      : fmax(p[FACET_P_ALPHA_X], (real)FACET_ALPHA_MIN);
}
FACET_FN real facet_alpha_y(int ndf, __constant const real* p) {
  return ndf == FACET_NDF_BLINN_PHONG ? blinn_phong_alpha(p[FACET_P_EXPONENT_X])
         : ndf == FACET_NDF_GAUSSIAN  ? fmax(p[FACET_P_ALPHA_X], (real)FACET_ALPHA_MIN)
                                      : fmax(p[FACET_P_ALPHA_Y], (real)FACET_ALPHA_MIN);
}

/* 2^64 D (real.h: FACET_SCALE), so that f = F D V keeps full precision where D alone is subnormal. */
FACET_FN real facet_ndf_D_scaled(int ndf, v3 h, real ax, real ay, __constant const real* p) {
  /* FACET_USES_NDF (specialize.h) drops the models a program does not use. */
  if (ndf == FACET_NDF_GAUSSIAN && FACET_USES_NDF(FACET_NDF_GAUSSIAN)) return gaussian_D_scaled(h, ax, p[FACET_P_GAUSS_C]);
  if (ndf == FACET_NDF_BECKMANN && FACET_USES_NDF(FACET_NDF_BECKMANN)) return beckmann_D_scaled(h, ax, ay);
  if (ndf == FACET_NDF_GGX && FACET_USES_NDF(FACET_NDF_GGX)) return ggx_D(h, ax, ay) * FACET_SCALE;
  if (ndf == FACET_NDF_BLINN_PHONG && FACET_USES_NDF(FACET_NDF_BLINN_PHONG))
    return blinn_phong_D_scaled(h, p[FACET_P_EXPONENT_X]);
  return R(0.0);
}

FACET_FN real facet_ndf_D(int ndf, v3 h, real ax, real ay, __constant const real* p) {
  return facet_ndf_D_scaled(ndf, h, ax, ay, p) * FACET_INV_SCALE;
}

/* The whole lobe of the non-microfacet models; len2 = |l + v|². */
FACET_FN real facet_lobe(int ndf, v3 h, real len2, real nl, real nv, real vh, real ax, real ay,
                         __constant const real* p) {
  if (ndf == FACET_NDF_WARD && FACET_USES_NDF(FACET_NDF_WARD)) return ward_lobe(h, nl, nv, ax, ay);
  if (ndf == FACET_NDF_WARD_GMD && FACET_USES_NDF(FACET_NDF_WARD_GMD)) return ward_gmd_lobe(h, len2, ax, ay);
  if (ndf == FACET_NDF_ASHIKHMIN_SHIRLEY && FACET_USES_NDF(FACET_NDF_ASHIKHMIN_SHIRLEY))
    return ashikhmin_shirley_lobe(h, vh, nl, nv, p[FACET_P_EXPONENT_X], p[FACET_P_EXPONENT_Y]);
  return R(0.0);
}

FACET_FN rgb facet_fresnel(int fresnel, real c, __constant const real* p) {
  switch (FACET_USES_FRESNEL(fresnel) ? fresnel : FACET_FRESNEL_NONE) {
  case FACET_FRESNEL_SCHLICK:
    return rgb_make(fresnel_schlick(c, p[FACET_P_F0_R]), fresnel_schlick(c, p[FACET_P_F0_G]),
                    fresnel_schlick(c, p[FACET_P_F0_B]));
  case FACET_FRESNEL_DIELECTRIC: return rgb_splat(fresnel_dielectric(c, p[FACET_P_IOR]));
  case FACET_FRESNEL_CONDUCTOR:
    return rgb_make(fresnel_conductor(c, p[FACET_P_ETA_R], p[FACET_P_K_R]),
                    fresnel_conductor(c, p[FACET_P_ETA_G], p[FACET_P_K_G]),
                    fresnel_conductor(c, p[FACET_P_ETA_B], p[FACET_P_K_B]));
  default: return rgb_splat(R(1.0));
  }
}

/* E(μ) from the compensation table: linear in sqrt(μ) between the nodes μ_k = (k/(K − 1))². */
FACET_FN real facet_ms_E(__constant const real* p, real mu) {
  const real x = sqrt(clamp(mu, R(0.0), R(1.0))) * (real)(FACET_MS_TABLE_SIZE - 1);
  const int i = min((int)x, FACET_MS_TABLE_SIZE - 2);
  const real t = x - (real)i;
  return p[FACET_P_MS_TABLE + i] * (R(1.0) - t) + p[FACET_P_MS_TABLE + i + 1] * t;
}

/* The broad lobes: Lambert ρd/π, and Kulla & Conty 2017's multiple-scattering lobe
 *   f_ms = F_ms (1 − E(μo))(1 − E(μi)) / (π (1 − E_avg)),
 * which makes the albedo of the F = 1 BRDF exactly 1 (slides "Revisiting Physically Based
 * Shading at Imageworks", eq. for f_ms; F_ms = F_avg² E_avg / (1 − F_avg (1 − E_avg))). */
FACET_FN rgb facet_broad(int diffuse, int compensate, __constant const real* p, real nl, real nv) {
  rgb f = rgb_splat(R(0.0));
  if (diffuse == FACET_DIFFUSE_LAMBERT)
    f = rgb_make(p[FACET_P_DIFFUSE_R] * FACET_INV_PI, p[FACET_P_DIFFUSE_G] * FACET_INV_PI,
                 p[FACET_P_DIFFUSE_B] * FACET_INV_PI);
  if (compensate) {
    const real ms = (R(1.0) - facet_ms_E(p, nl)) * (R(1.0) - facet_ms_E(p, nv)) * FACET_INV_PI /
                    fmax(R(1.0) - p[FACET_P_MS_EAVG], R(1e-6));
    f = rgb_add(f, rgb_make(p[FACET_P_MS_F_R] * ms, p[FACET_P_MS_F_G] * ms, p[FACET_P_MS_F_B] * ms));
  }
  return f;
}

/* The BRDF given its half vector: h = normalize(l + v), vh = v·h, len2 = |l + v|². Integrators
 * that draw h call this directly: recomputing h from l + v in float tilts it by ~ε/|l + v|, which
 * at grazing angles and α ~ 1e-4 is a visible fraction of the lobe width. */
/* ax, ay: the lobe widths (facet_alpha_x/y of the parameters, or a per-pixel override). */
FACET_FN facet_terms facet_brdf_half(int ndf, int masking, int fresnel, int diffuse, int compensate,
                                     __constant const real* p, v3 l, v3 v, v3 h, real vh, real len2,
                                     real ax, real ay) {
  facet_terms t;
  const int valid = l.z > (real)FACET_COS_MIN && v.z > (real)FACET_COS_MIN;
  /* Clamped cosines keep every lane finite; invalid lanes are zeroed at the end. */
  const real nl = fmax(l.z, (real)FACET_COS_MIN);
  const real nv = fmax(v.z, (real)FACET_COS_MIN);
  const real nh = h.z;

  t.F = facet_fresnel(fresnel, vh, p);
  rgb spec;
  if (FACET_NDF_IS_LOBE(ndf)) {
    t.D = facet_lobe(ndf, h, len2, nl, nv, vh, ax, ay, p);
    t.g1v = t.g1l = t.G = R(1.0);
    spec = rgb_scale(t.F, t.D);
  } else {
    const real d_scaled = facet_ndf_D_scaled(ndf, h, ax, ay, p);
    t.D = d_scaled * FACET_INV_SCALE;
    /* The clamped cosines keep Λ finite for lanes below the horizon (zeroed below). */
    const facet_masking_terms m = facet_masking(masking, ndf, v3_make(l.x, l.y, nl), v3_make(v.x, v.y, nv),
                                                nh, nl, nv, vh, len2, ax, ay);
    t.g1v = m.g1v;
    t.g1l = m.g1l;
    t.G = m.g;
    /* Visibility V = G / (4 n·l n·v) first: D·G alone underflows to subnormals at grazing,
     * where G ~ n·l n·v. 2^-64 V <= 2^-6 (V <= 2.5e17) and stays normal unless G = 0 (Smith's V
     * falls to ~1/α² at grazing), 2^64 D <= 2^89 (α >= FACET_ALPHA_MIN): the product is finite,
     * never subnormal on the way, and equals D V. */
    spec = rgb_scale(t.F, d_scaled * (t.G / (R(4.0) * nl * nv) * FACET_INV_SCALE));
  }
  const rgb f = rgb_add(spec, facet_broad(diffuse, compensate, p, nl, nv));
  t.f = rgb_make(valid ? f.r : R(0.0), valid ? f.g : R(0.0), valid ? f.b : R(0.0));
  return t;
}

FACET_FN facet_terms facet_brdf(int ndf, int masking, int fresnel, int diffuse, int compensate,
                                __constant const real* p, v3 l, v3 v) {
  const real nl = fmax(l.z, (real)FACET_COS_MIN);
  const real nv = fmax(v.z, (real)FACET_COS_MIN);
  /* l + v, with its z from the clamped cosines so that |l + v| > 0 even for v = −l. */
  const v3 hs = v3_make(l.x + v.x, l.y + v.y, nl + nv);
  const real len2 = v3_dot(hs, hs);
  const real inv_len = rsqrt(len2);
  const v3 h = v3_make(hs.x * inv_len, hs.y * inv_len, hs.z * inv_len);
  /* v·h = l·h = |l + v|/2 for unit vectors. This form is symmetric in l and v (reciprocity holds
   * to the last bit) and well conditioned for inputs that are unit only to float precision: the
   * dot product v·h errs by 2(|v| − 1)/(1 + l·v) relative, which grows without bound as v → −l.
   * Clamped to 1: above it (v = l, rounding) Schlick's (1 − v·h)⁵ would turn negative. */
  const real vh = clamp(R(0.5) * len2 * inv_len, (real)FACET_COS_MIN, R(1.0));
  return facet_brdf_half(ndf, masking, fresnel, diffuse, compensate, p, l, v, h, vh, len2,
                         facet_alpha_x(ndf, p), facet_alpha_y(ndf, p));
}

#endif
