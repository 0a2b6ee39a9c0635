/* The specular models (lobes/: one file each) behind one set of functions that switch on the
 * model ID. A specialized program passes a compile-time ID and the compiler folds the switch;
 * FACET_USES_NDF (specialize.h) drops the models a model-set program does not use. */
#ifndef FACET_LOBE_H
#define FACET_LOBE_H
#include "lobes/ashikhmin_shirley.h"
#include "lobes/beckmann.h"
#include "lobes/blinn_phong.h"
#include "lobes/gaussian.h"
#include "lobes/ggx.h"
#include "lobes/ward.h"
#include "lobes/ward_duer.h"
#include "lobes/ward_gmd.h"
#include "specialize.h"

#define FACET_IS_(ndf, ID) ((ndf) == FACET_NDF_##ID && FACET_USES_NDF(FACET_NDF_##ID))

/* A material's lobe as the host resolved it (host/model/resolved.cpp). */
FACET_FN facet_lobe facet_lobe_from_params(__constant const real* p) {
  return lobe_make_inv(p[FACET_P_ALPHA_X], p[FACET_P_ALPHA_Y], p[FACET_P_INV_ALPHA2_X], p[FACET_P_INV_ALPHA2_Y],
                       p[FACET_P_EXPONENT_X], p[FACET_P_EXPONENT_Y], p[FACET_P_GAUSS_C]);
}

/* The lobe of a width (αx, αy), e.g. from a roughness channel: each model derives all of its
 * width-dependent constants from it (the isotropic ones from αx). */
FACET_FN facet_lobe facet_lobe_from_width(int ndf, real ax, real ay) {
  if (FACET_IS_(ndf, GAUSSIAN)) return gaussian_from_width(ax);
  if (FACET_IS_(ndf, BLINN_PHONG)) return blinn_phong_from_width(ax);
  if (FACET_IS_(ndf, ASHIKHMIN_SHIRLEY)) return ashikhmin_shirley_from_width(ax, ay);
  if (FACET_IS_(ndf, WARD) || FACET_IS_(ndf, WARD_GMD) || FACET_IS_(ndf, WARD_DUER)) return ward_from_width(ax, ay);
  if (FACET_IS_(ndf, BECKMANN)) return beckmann_from_width(ax, ay);
  return ggx_from_width(ax, ay);
}

/* 2^64 D (real.h: FACET_SCALE), so that f = F D V keeps full precision where D alone is subnormal. */
FACET_FN real facet_D_scaled(int ndf, facet_lobe a, v3 h) {
  if (FACET_IS_(ndf, GAUSSIAN)) return gaussian_D_scaled(h, a.ax, a.c);
  if (FACET_IS_(ndf, BECKMANN)) return beckmann_D_scaled(h, a);
  if (FACET_IS_(ndf, GGX)) return ggx_D(h, a) * FACET_SCALE;
  if (FACET_IS_(ndf, BLINN_PHONG)) return blinn_phong_D_scaled(h, a.ex);
  return R(0.0);
}

FACET_FN real facet_D(int ndf, facet_lobe a, v3 h) { return facet_D_scaled(ndf, a, h) * FACET_INV_SCALE; }

/* The whole lobe of the models that are not microfacet NDFs (FACET_NDF_IS_LOBE), without F;
 * len2 = |l + v|², the cosines clamped to >= FACET_COS_MIN. */
FACET_FN real facet_complete_lobe(int ndf, facet_lobe a, v3 h, real len2, real nl, real nv, real vh) {
  if (FACET_IS_(ndf, WARD)) return ward_lobe(h, nl, nv, a);
  if (FACET_IS_(ndf, WARD_GMD)) return ward_gmd_lobe(h, len2, a);
  if (FACET_IS_(ndf, WARD_DUER)) return ward_duer_lobe(h, nl, nv, a);
  if (FACET_IS_(ndf, ASHIKHMIN_SHIRLEY)) return ashikhmin_shirley_lobe(h, vh, nl, nv, a.ex, a.ey);
  return R(0.0);
}

/* Smith Λ and G1 = 1/(1 + Λ) from the NDF's own distribution: GGX's closed form for GGX,
 * Beckmann's exact erfc form for Beckmann and the Beckmann-like Blinn-Phong and Gaussian. */
FACET_INLINE real facet_smith_lambda(int ndf, facet_lobe a, v3 w) {
  return ndf == FACET_NDF_GGX ? ggx_lambda(w, a.ax, a.ay) : beckmann_lambda(w, a.ax, a.ay);
}
FACET_INLINE real facet_smith_G1(int ndf, facet_lobe a, v3 w) {
  return ndf == FACET_NDF_GGX ? ggx_G1(w, a.ax, a.ay) : beckmann_G1(w, a.ax, a.ay);
}

/* NDF importance sampling of m with density D·cos: exact for GGX, Beckmann and Blinn-Phong; the
 * other models draw from Beckmann at their widths, with Beckmann's density (still unbiased). */
FACET_FN v3 facet_sample_ndf(int ndf, facet_lobe a, real u1, real u2) {
  if (ndf == FACET_NDF_GGX) return ggx_sample(u1, u2, a.ax, a.ay);
  if (ndf == FACET_NDF_BLINN_PHONG) return blinn_phong_sample(u1, u2, a.ex);
  return beckmann_sample(u1, u2, a.ax, a.ay);
}
FACET_FN real facet_pdf_ndf(int ndf, facet_lobe a, v3 m) {
  if (ndf == FACET_NDF_GGX) return ggx_pdf(m, a);
  if (ndf == FACET_NDF_BLINN_PHONG) return blinn_phong_pdf(m, a.ex);
  return beckmann_pdf(m, a);
}

#endif
