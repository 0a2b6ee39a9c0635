/* Shading G-buffer pixels: L = Σ_lights f(l, v) E (n·l), with f the material's BRDF (specular
 * lobe times a per-pixel specular tint, plus Lambert with a per-pixel diffuse color).
 * Inputs are planes of n pixels (structure of arrays). materials holds FACET_P_COUNT reals per
 * material id (index 0: background, never shaded); material_models 4 ints per id (ndf, masking,
 * fresnel, diffuse). lights: 7 reals each: type (0 directional, 1 point), direction towards the
 * light or position, then RGB irradiance (directional) or intensity (point, 1/d² falloff).
 * A specialized build (specialize.h) fixes the model of every material through FACET_NDF etc.
 * and the light count through FACET_LIGHT_COUNT. */
#include "brdf.h"
#include "specialize.h"

#ifdef FACET_LIGHT_COUNT
#define FACET_LIGHTS_N FACET_LIGHT_COUNT
#else
#define FACET_LIGHTS_N n_lights
#endif

/* Channels present and light types, fixed when specialized (FACET_CHANNELS is a bit set in the
 * order of the has_* arguments; FACET_LIGHT_TYPES: 1 all directional, 2 all point, 3 mixed). */
#ifdef FACET_CHANNELS
#define HAS(bit, arg) ((FACET_CHANNELS >> (bit)) & 1)
#else
#define HAS(bit, arg) (arg)
#endif

/* An orthonormal basis around a unit n (Duff et al. 2017, "Building an Orthonormal Basis,
 * Revisited", listing 3): continuous except at n = −z, where it still returns a valid frame. */
FACET_FN void basis(v3 n, v3* t, v3* b) {
  const real sign = n.z >= R(0.0) ? R(1.0) : R(-1.0);
  const real a = R(-1.0) / (sign + n.z);
  const real c = n.x * n.y * a;
  *t = v3_make(R(1.0) + sign * n.x * n.x * a, sign * c, -sign * n.x);
  *b = v3_make(c, sign + n.y * n.y * a, -n.y);
}

FACET_FN v3 to_local(v3 w, v3 t, v3 b, v3 n) { return v3_make(v3_dot(w, t), v3_dot(w, b), v3_dot(w, n)); }

/* A colour from a G-buffer: non-negative and finite (false for NaN). */
FACET_FN int rgb_ok(float r, float g, float b) { return r >= 0.0f && g >= 0.0f && b >= 0.0f && isfinite(r + g + b); }

/* out: 4 planes (R, G, B, A); aov (if aov_planes > 0): diffuse RGB, specular RGB, D, G, F (mean). */
__kernel void facet_shade(__global const float* nx, __global const float* ny, __global const float* nz,
                          __global const float* px, __global const float* py, __global const float* pz,
                          __global const float* mat, __global const float* rough,
                          __global const float* dr, __global const float* dg, __global const float* db,
                          __global const float* sr, __global const float* sg, __global const float* sb,
                          __global const float* br, __global const float* bg, __global const float* bb,
                          __global const float* metal, __global const float* aniso,
                          __global const float* tx, __global const float* ty, __global const float* tz,
                          int has_rough, int has_diffuse, int has_spec, int has_metallic, int has_aniso,
                          int has_tangent,
                          __constant real* materials, __constant int* material_models, int n_materials,
                          __constant real* lights, int n_lights, real cx, real cy, real cz,
                          uint n, __global float* out, int aov_planes, __global float* aov) {
  const uint i = get_global_id(0);
  if (i >= n) return;
  has_rough = HAS(0, has_rough);
  has_diffuse = HAS(1, has_diffuse);
  has_spec = HAS(2, has_spec);
  has_metallic = HAS(3, has_metallic);
  has_aniso = HAS(4, has_aniso);
  has_tangent = HAS(5, has_tangent);
  const int id = (int)mat[i];
  const real nlen2 = (real)nx[i] * nx[i] + (real)ny[i] * ny[i] + (real)nz[i] * nz[i];
  /* Background (id 0), unknown ids and unusable normals stay transparent black. */
  /* material_models[4·id] < 0 marks an id the scene does not define. */
  const int known = id > 0 && id < n_materials && material_models[4 * (id > 0 && id < n_materials ? id : 0)] >= 0;
  /* Bad material values leave the pixel transparent (the host counts them, shader.cpp): a roughness
   * outside [0, FACET_ROUGHNESS_MAX], a negative or non-finite colour, a non-finite metallic or
   * anisotropy. Comparisons are false for NaN, so each test is written to fail on it. */
  const real r_in = has_rough ? (real)rough[i] : R(0.0);
  const int rough_ok = r_in >= R(0.0) && r_in <= (real)FACET_ROUGHNESS_MAX;
  /* An absent channel is a one-element buffer: read element 0 of it. */
  const int iD = has_diffuse ? i : 0, iS = has_spec ? i : 0, iB = has_metallic ? i : 0, iA = has_aniso ? i : 0;
  const int colours_ok = (!has_diffuse | rgb_ok(dr[iD], dg[iD], db[iD])) & (!has_spec | rgb_ok(sr[iS], sg[iS], sb[iS])) &
                         (!has_metallic | (rgb_ok(br[iB], bg[iB], bb[iB]) & isfinite(metal[iB]))) &
                         (!has_aniso | isfinite(aniso[iA]));
  const int lit = known && nlen2 > R(1e-12) && isfinite(nlen2) && rough_ok && colours_ok;
  const int mid = lit ? id : 0;
  const real inv_n = rsqrt(lit ? nlen2 : R(1.0));
  const v3 N = v3_make(nx[i] * inv_n, ny[i] * inv_n, nz[i] * inv_n);
  v3 T, B;
  basis(N, &T, &B);
  if (has_tangent) {  /* the tangent channel, made orthogonal to N (Gram-Schmidt) */
    const v3 t0 = v3_make(tx[i], ty[i], tz[i]);
    const real tn = v3_dot(t0, N);
    const v3 t1 = v3_make(t0.x - tn * N.x, t0.y - tn * N.y, t0.z - tn * N.z);
    const real tl2 = v3_dot(t1, t1);
    if (tl2 > R(1e-12)) {
      const real inv_t = rsqrt(tl2);
      T = v3_make(t1.x * inv_t, t1.y * inv_t, t1.z * inv_t);
      B = v3_make(N.y * T.z - N.z * T.y, N.z * T.x - N.x * T.z, N.x * T.y - N.y * T.x);
    }
  }
  const v3 P = v3_make(px[i], py[i], pz[i]);
  const v3 vw = v3_make(cx - P.x, cy - P.y, cz - P.z);
  const real inv_v = rsqrt(fmax(v3_dot(vw, vw), (real)FACET_TINY));
  const v3 v = to_local(v3_make(vw.x * inv_v, vw.y * inv_v, vw.z * inv_v), T, B, N);

  __constant real* p = materials + mid * FACET_P_COUNT;
#ifdef FACET_NDF
  const int ndf = FACET_NDF, masking = FACET_MASKING, fresnel = FACET_FRESNEL;
#else
  const int ndf = material_models[4 * mid], masking = material_models[4 * mid + 1];
  const int fresnel = material_models[4 * mid + 2];
#endif
  const int diffuse = material_models[4 * mid + 3];
  /* Roughness channel: α = r² (Blender, Filament, glTF), else the material's widths. */
  const real r = lit ? r_in : R(0.0);
  real ax = has_rough ? fmax(r * r, (real)FACET_ALPHA_MIN) : facet_alpha_x(ndf, p);
  real ay = has_rough ? fmax(r * r, (real)FACET_ALPHA_MIN) : facet_alpha_y(ndf, p);
  if (has_aniso) {  /* Kulla & Conty 2017: αt = α(1 + a), αb = α(1 − a), a in [−1, 1] */
    const real an = clamp((real)aniso[iA], R(-1.0), R(1.0));
    const real a0 = sqrt(ax * ay);
    ax = fmax(a0 * (R(1.0) + an), (real)FACET_ALPHA_MIN);
    ay = fmax(a0 * (R(1.0) - an), (real)FACET_ALPHA_MIN);
  }
  rgb tint = has_spec ? rgb_make(sr[iS], sg[iS], sb[iS]) : rgb_splat(R(1.0));
  rgb kd = has_diffuse ? rgb_make(dr[iD], dg[iD], db[iD])
                       : rgb_make(p[FACET_P_DIFFUSE_R], p[FACET_P_DIFFUSE_G], p[FACET_P_DIFFUSE_B]);
  int use_diffuse = has_diffuse || diffuse == FACET_DIFFUSE_LAMBERT;
  /* Metallic workflow (glTF 2.0, Filament): diffuse = base (1 − m), F0 = 0.04 (1 − m) + base m,
   * Schlick's Fresnel with that F0 in place of the material's. */
  const real mt = has_metallic ? clamp((real)metal[iB], R(0.0), R(1.0)) : R(0.0);
  const rgb base = has_metallic ? rgb_make(br[iB], bg[iB], bb[iB]) : rgb_splat(R(0.0));
  const rgb f0 = rgb_make(R(0.04) * (R(1.0) - mt) + base.r * mt, R(0.04) * (R(1.0) - mt) + base.g * mt,
                          R(0.04) * (R(1.0) - mt) + base.b * mt);
  if (has_metallic) {
    kd = rgb_scale(base, R(1.0) - mt);
    use_diffuse = 1;
  }
  const int fresnel_used = has_metallic ? FACET_FRESNEL_NONE : fresnel;

  rgb Ld = rgb_splat(R(0.0)), Ls = rgb_splat(R(0.0));
  real sumD = R(0.0), sumG = R(0.0), sumF = R(0.0);
  for (int k = 0; k < FACET_LIGHTS_N; ++k) {
    __constant real* L = lights + 7 * k;
#if defined(FACET_LIGHT_TYPES) && FACET_LIGHT_TYPES == 1
    const int point = 0;
#elif defined(FACET_LIGHT_TYPES) && FACET_LIGHT_TYPES == 2
    const int point = 1;
#else
    const int point = L[0] != R(0.0);
#endif
    v3 lw = v3_make(L[1], L[2], L[3]);
    real falloff = R(1.0);
    if (point) {
      lw = v3_make(L[1] - P.x, L[2] - P.y, L[3] - P.z);
      const real d2 = fmax(v3_dot(lw, lw), (real)FACET_TINY);
      falloff = R(1.0) / d2;
    }
    const real inv_l = rsqrt(fmax(v3_dot(lw, lw), (real)FACET_TINY));
    const v3 l = to_local(v3_make(lw.x * inv_l, lw.y * inv_l, lw.z * inv_l), T, B, N);
    const real nl = l.z > (real)FACET_COS_MIN && v.z > (real)FACET_COS_MIN ? l.z : R(0.0);
    const rgb E = rgb_make(L[4] * falloff * nl, L[5] * falloff * nl, L[6] * falloff * nl);
    const real hl = fmax(l.z, (real)FACET_COS_MIN) + fmax(v.z, (real)FACET_COS_MIN);
    const v3 hs = v3_make(l.x + v.x, l.y + v.y, hl);
    const real len2 = v3_dot(hs, hs), inv_len = rsqrt(len2);
    const v3 h = v3_make(hs.x * inv_len, hs.y * inv_len, hs.z * inv_len);
    const real vh = clamp(R(0.5) * len2 * inv_len, (real)FACET_COS_MIN, R(1.0));
    facet_terms t = facet_brdf_half(ndf, masking, fresnel_used, FACET_DIFFUSE_NONE, 0, p, l, v, h, vh, len2, ax, ay);
    if (has_metallic) {
      t.F = rgb_make(fresnel_schlick(vh, f0.r), fresnel_schlick(vh, f0.g), fresnel_schlick(vh, f0.b));
      t.f = rgb_make(t.f.r * t.F.r, t.f.g * t.F.g, t.f.b * t.F.b);
    }
    Ls = rgb_add(Ls, rgb_make(t.f.r * tint.r * E.r, t.f.g * tint.g * E.g, t.f.b * tint.b * E.b));
    if (use_diffuse) Ld = rgb_add(Ld, rgb_make(kd.r * FACET_INV_PI * E.r, kd.g * FACET_INV_PI * E.g, kd.b * FACET_INV_PI * E.b));
    sumD += t.D, sumG += t.G, sumF += (t.F.r + t.F.g + t.F.b) * R(0.333333333333333333);
  }
  const real a = lit ? R(1.0) : R(0.0);
  /* Selected, not multiplied: a rejected pixel's NaN colour must not reach the output as 0 · NaN. */
  out[i] = lit ? (float)(Ld.r + Ls.r) : 0.0f;
  out[n + i] = lit ? (float)(Ld.g + Ls.g) : 0.0f;
  out[2 * n + i] = lit ? (float)(Ld.b + Ls.b) : 0.0f;
  out[3 * n + i] = (float)a;
  if (aov_planes > 0) {
    const float vals[9] = {(float)Ld.r, (float)Ld.g, (float)Ld.b, (float)Ls.r, (float)Ls.g, (float)Ls.b,
                           (float)sumD, (float)sumG, (float)sumF};
    for (int k = 0; k < 9; ++k) aov[k * n + i] = lit ? vals[k] : 0.0f;
  }
}
