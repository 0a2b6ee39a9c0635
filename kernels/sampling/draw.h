/* The integrators' samplers (FACET_SAMPLER_LIST of shared/model.h) as one function of a point
 * (u1, u2), and the density of a direction under each: integrate.cl draws with them, sample.cl
 * gives both to the Python package (facet.sample, facet.pdf). */
#ifndef FACET_SAMPLING_DRAW_H
#define FACET_SAMPLING_DRAW_H
#include "../brdf.h"
#include "hemisphere.h"
#include "slope.h"

/* A direction in the integration domain (m for NDF and FURNACE, l for ALBEDO) from the point
 * (u1, u2), and 1 / its density per solid angle in *inv_pdf (0 where it has none). */
FACET_FN v3 draw(int sampler, int ndf, facet_lobe a, int quantity, real u1, real u2, v3 o, real* inv_pdf,
                 v3* m_out) {
  *m_out = v3_make(R(0.0), R(0.0), R(0.0)); /* set when the sampler draws m */
  if ((sampler == FACET_SAMPLER_UNIFORM) | (sampler == FACET_SAMPLER_COSINE)) {
    const int cosine = sampler == FACET_SAMPLER_COSINE;
    const v3 d = cosine ? sample_cosine_hemisphere(u1, u2) : sample_uniform_hemisphere(u1, u2);
    *inv_pdf = cosine ? (d.z > R(0.0) ? FACET_PI / d.z : R(0.0)) : R(2.0) * FACET_PI;
    return d;
  }
  v3 m;
  real jac;
  if (sampler == FACET_SAMPLER_SLOPE) {
    const int clip = quantity == FACET_QUANTITY_ALBEDO    ? SLOPE_CLIP_REFLECT
                     : quantity == FACET_QUANTITY_FURNACE ? SLOPE_CLIP_FACING
                                                          : SLOPE_CLIP_NONE;
    m = slope_map(u1, u2, a.ax, a.ay, o, clip, &jac);
  } else {
    const int ndf_sampler = sampler == FACET_SAMPLER_NDF;
    m = ndf_sampler ? facet_sample_ndf(ndf, a, u1, u2) : ggx_sample_visible(o, u1, u2, a.ax, a.ay);
    const real pdf = ndf_sampler ? facet_pdf_ndf(ndf, a, m) : ggx_pdf_visible(o, m, a);
    jac = pdf > R(0.0) ? R(1.0) / pdf : R(0.0);
  }
  if (quantity != FACET_QUANTITY_ALBEDO) {
    *inv_pdf = jac;
    return m;
  }
  /* l = reflect(o, m), dω_l = 4 |o·m| dω_m (Walter 2007, eq. 14) */
  const real om = v3_dot(o, m);
  *m_out = m;
  *inv_pdf = om > R(0.0) ? jac * R(4.0) * om : R(0.0);
  return v3_make(R(2.0) * om * m.x - o.x, R(2.0) * om * m.y - o.y, R(2.0) * om * m.z - o.z);
}

/* The albedo's Smith factor of f cos θl / pdf for l = reflect(o, m), m drawn by ggx_sample_visible,
 * where the model is GGX with a Smith masking of GGX's own Λ: D, the cosines and 4 (o·m) cancel,
 * and f cos θl / pdf = F(o·m) G2(o, l) / G1(o) (Heitz 2018, "Sampling the GGX Distribution of
 * Visible Normals", JCGT 7(4)). This returns G2 / G1(o): G1(l) for the separable G2, and
 * (1 + Λo) / (1 + Λo + Λl) for the height-correlated one, one quotient with Λl = ql / dl
 * (ggx_lambda). Cosines clamped as facet_brdf_half clamps them. */
FACET_FN real ggx_vndf_masking_weight(int masking, facet_lobe a, v3 l, v3 o) {
  const v3 lc = v3_make(l.x, l.y, fmax(l.z, (real)FACET_COS_MIN));
  if (masking == FACET_MASKING_SMITH) return ggx_G1(lc, a.ax, a.ay);
  const real lo = R(1.0) + ggx_lambda(v3_make(o.x, o.y, fmax(o.z, (real)FACET_COS_MIN)), a.ax, a.ay);
  const real qx = a.ax * lc.x, qy = a.ay * lc.y;
  const real ql = fma(qx, qx, qy * qy);
  const real dl = R(2.0) * lc.z * (sqrt(lc.z * lc.z + ql) + lc.z);
  return lo * dl / fma(lo, dl, ql);
}

/* Whether the albedo under the VNDF sampler takes ggx_vndf_masking_weight instead of f cos / pdf. */
#define FACET_VNDF_WEIGHT_APPLIES(sampler, ndf, masking, quantity)                                      \
  ((sampler) == FACET_SAMPLER_VNDF && (ndf) == FACET_NDF_GGX && (quantity) == FACET_QUANTITY_ALBEDO &&   \
   FACET_USES_MASKING(masking) && ((masking) == FACET_MASKING_SMITH || (masking) == FACET_MASKING_SMITH_CORRELATED))

/* The density per solid angle of l (unit, local frame) under draw's sampler for the albedo,
 * o the view: uniform 1/2π, cosine l.z/π, and for the samplers of m its density over the half
 * vector m = (l + o)/|l + o| divided by 4 (o·m) (Walter 2007, eq. 14). 0 below the horizon, and
 * for the slope sampler, whose density is only known along its own map. */
FACET_FN real draw_pdf(int sampler, int ndf, facet_lobe a, v3 l, v3 o) {
  const v3 h = v3_make(l.x + o.x, l.y + o.y, l.z + o.z);
  const real hl2 = v3_dot(h, h);
  const real inv_h = hl2 > (real)FACET_TINY ? rsqrt(hl2) : R(0.0);
  const v3 m = v3_make(h.x * inv_h, h.y * inv_h, h.z * inv_h);
  const real om = v3_dot(o, m);
  const real pm = sampler == FACET_SAMPLER_NDF ? facet_pdf_ndf(ndf, a, m) : ggx_pdf_visible(o, m, a);
  const real p = sampler == FACET_SAMPLER_UNIFORM  ? R(0.15915494309189535)
                 : sampler == FACET_SAMPLER_COSINE ? l.z * R(0.31830988618379067)
                 : sampler == FACET_SAMPLER_SLOPE  ? R(0.0)
                 : om > R(0.0) && m.z > R(0.0)     ? pm / (R(4.0) * om)
                                                   : R(0.0);
  return l.z > R(0.0) && o.z > R(0.0) ? p : R(0.0);
}

#endif
