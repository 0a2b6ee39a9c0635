/* A G-buffer pixel as the shading kernel sees it: its status, its shading frame, the direction
 * to the camera and its material, with the pixel's channels applied to the scene's material.
 * Roles and planes: FACET_ROLE_LIST and FACET_PLANE of shared/model.h. */
#ifndef FACET_SURFACE_H
#define FACET_SURFACE_H
#include "brdf.h"
#include "codegen.h"
#include "specialize.h"

/* The roles present: fixed by FACET_CHANNELS in a specialized build, else the run-time bits. */
#ifdef FACET_CHANNELS
#define FACET_HAS_ROLE(r, bits) ((FACET_CHANNELS >> FACET_ROLE_##r) & 1)
#else
#define FACET_HAS_ROLE(r, bits) (((bits) >> FACET_ROLE_##r) & 1)
#endif

typedef struct {
  int status;  /* FACET_STATUS_*: only OK pixels are shaded */
  int id;      /* the material id (0 unless OK) */
  v3 P;        /* position (world) */
  v3 T, B, N;  /* the shading frame (world) */
  v3 v;        /* towards the camera, in the frame */
  facet_material mat;
} facet_surface;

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

/* 1, or 2^-64 (exact) where |w|² is beyond 2^100: |w|² overflows float from |w| ≈ 1.8e19 (a far
 * pixel or light), and scaled it stays finite for every |w| up to float's largest. A select on
 * the dot product, not the largest |component|: that max-reduction is what PoCL's SLP pass pairs. */
FACET_FN real far_scale(v3 w) { return v3_dot(w, w) > (real)0x1p100 ? (real)0x1p-64 : R(1.0); }

FACET_FN v3 v3_scale(v3 w, real s) { return v3_make(w.x * s, w.y * s, w.z * s); }

FACET_FN v3 normalized(v3 w) {
  const v3 u = v3_scale(w, far_scale(w));
  return v3_scale(u, rsqrt(fmax(v3_dot(u, u), (real)FACET_TINY)));
}

/* A colour from a G-buffer: non-negative and finite (false for NaN). */
FACET_FN int rgb_ok(float r, float g, float b) { return r >= 0.0f && g >= 0.0f && b >= 0.0f && isfinite(r + g + b); }

/* Where pixel i of n reads its channels: plane_at[FACET_PLANE(role, c)] is the position of that
 * plane in `planes`; an absent plane points at a present one, so that every read is in bounds (its
 * value is not used). */
typedef struct {
  __global const float* planes;
  __constant const int* plane_at;
  uint n;
  size_t i; /* not uint: get_global_id's size_t kept whole is what PoCL's vectorizer sees as
             * consecutive, and loads as a vector; a uint's wrap-around made every read a gather */
  int channels; /* the roles present (generic build) */
} facet_pixel;
#define AT(role, c) px.planes[(size_t)px.plane_at[FACET_PLANE(FACET_ROLE_##role, c)] * px.n + px.i]
#define HAS(role) FACET_HAS_ROLE(role, px.channels)

/* Bad values: a roughness outside [0, FACET_ROUGHNESS_MAX], a negative or non-finite colour, a
 * non-finite metallic or anisotropy. Comparisons are false for NaN, so each test fails on it. */
FACET_INLINE int pixel_values_ok(facet_pixel px) {
  const real r = HAS(ROUGHNESS) ? (real)AT(ROUGHNESS, 0) : R(0.0);
  return (r >= R(0.0)) & (r <= (real)FACET_ROUGHNESS_MAX) &
         (!HAS(DIFFUSE) | rgb_ok(AT(DIFFUSE, 0), AT(DIFFUSE, 1), AT(DIFFUSE, 2))) &
         (!HAS(SPECULAR) | rgb_ok(AT(SPECULAR, 0), AT(SPECULAR, 1), AT(SPECULAR, 2))) &
         (!HAS(METALLIC) | (rgb_ok(AT(BASE, 0), AT(BASE, 1), AT(BASE, 2)) & isfinite(AT(METALLIC, 0)))) &
         (!HAS(ANISOTROPY) | isfinite(AT(ANISOTROPY, 0)));
}

/* The frame from the normal (|n|² = nlen2 > 0), and the tangent channel made orthogonal to it
 * (Gram-Schmidt) where there is one. Returns 1/|n| (finite). */
FACET_INLINE real pixel_frame(facet_pixel px, real nlen2, facet_surface* s) {
  /* sqrt(1/x), not rsqrt: the normal's rsqrt beside the view's (normalized) was a pair that
   * PoCL's SLP pass packs (docs/pocl.md). */
  const real inv_n = sqrt(R(1.0) / nlen2);
  s->N = v3_make(AT(NORMAL, 0) * inv_n, AT(NORMAL, 1) * inv_n, AT(NORMAL, 2) * inv_n);
  basis(s->N, &s->T, &s->B);
  if (HAS(TANGENT)) {
    const v3 t0 = v3_make(AT(TANGENT, 0), AT(TANGENT, 1), AT(TANGENT, 2)), N = s->N;
    const real tn = v3_dot(t0, N);
    const v3 t1 = v3_make(t0.x - tn * N.x, t0.y - tn * N.y, t0.z - tn * N.z);
    if (v3_dot(t1, t1) > R(1e-12)) {
      const v3 T = normalized(t1);
      s->T = T;
      s->B = v3_make(N.y * T.z - N.z * T.y, N.z * T.x - N.x * T.z, N.x * T.y - N.y * T.x);
    }
  }
  return inv_n;
}

/* The scene's material of id mid with the pixel's channels in place of its values. Every pixel
 * gets a Lambert term, zero where neither the material nor a channel gives one. */
FACET_INLINE facet_material pixel_material(facet_pixel px, int mid, int lit, __constant const real* materials,
                                           __constant const int* models) {
  __constant const int* model = models + mid * FACET_MODEL_FIELD_COUNT;
#ifdef FACET_NDF
  const int ndf = FACET_NDF, masking = FACET_MASKING, fresnel = FACET_FRESNEL;
#else
  const int ndf = model[FACET_MODEL_NDF], masking = model[FACET_MODEL_MASKING], fresnel = model[FACET_MODEL_FRESNEL];
#endif
  __constant const real* p = materials + mid * FACET_P_COUNT;
  /* Kulla-Conty's lobe (brdf.h, facet_broad) where a material has it: read only in programs for
   * scenes that use it (FACET_SHADE_COMPENSATE), so that the others keep no branch for it. */
#ifdef FACET_SHADE_COMPENSATE
  const int compensate = p[FACET_P_COMPENSATE] != R(0.0);
#else
  const int compensate = 0;
#endif
  facet_material m = facet_material_make(ndf, masking, fresnel, FACET_DIFFUSE_LAMBERT, compensate, p);
  m.own_kd = model[FACET_MODEL_DIFFUSE] != FACET_DIFFUSE_LAMBERT; /* then kd = 0 */
  const int anisotropic = HAS(ANISOTROPY) & !FACET_NDF_IS_ISOTROPIC(ndf);
  if (HAS(ROUGHNESS) | anisotropic) {
    /* Roughness: α = r² (Blender, Filament, glTF). Anisotropy a in [−1, 1]: αt = α(1 + a),
     * αb = α(1 − a) (Kulla & Conty 2017). The model derives everything else from the widths. */
    const real r_px = HAS(ROUGHNESS) ? (real)AT(ROUGHNESS, 0) : R(0.0); /* read unconditionally, as above */
    const real r = lit ? r_px : R(0.0);
    real ax = HAS(ROUGHNESS) ? r * r : m.lobe.ax, ay = HAS(ROUGHNESS) ? r * r : m.lobe.ay;
    if (anisotropic) {
      const real an = clamp((real)AT(ANISOTROPY, 0), R(-1.0), R(1.0)), a0 = sqrt(ax * ay);
      ax = a0 * (R(1.0) + an);
      ay = a0 * (R(1.0) - an);
    }
    m.lobe = facet_lobe_from_width(ndf, ax, ay);
  }
  if (HAS(SPECULAR)) m.tint = rgb_make(AT(SPECULAR, 0), AT(SPECULAR, 1), AT(SPECULAR, 2));
  if (HAS(DIFFUSE)) {
    m.own_kd = 1;
    m.kd = rgb_make(AT(DIFFUSE, 0), AT(DIFFUSE, 1), AT(DIFFUSE, 2));
  }
  if (HAS(METALLIC)) {
    /* Metallic workflow (glTF 2.0, Filament): diffuse = base (1 − m), Schlick's Fresnel with
     * F0 = 0.04 (1 − m) + base m in place of the material's. */
    const real mt = clamp((real)AT(METALLIC, 0), R(0.0), R(1.0));
    const rgb base = rgb_make(AT(BASE, 0), AT(BASE, 1), AT(BASE, 2));
    m.fresnel = FACET_FRESNEL_SCHLICK;
    m.own_f0 = m.own_kd = 1;
    m.f0 = rgb_make(R(0.04) * (R(1.0) - mt) + base.r * mt, R(0.04) * (R(1.0) - mt) + base.g * mt,
                    R(0.04) * (R(1.0) - mt) + base.b * mt);
    m.kd = rgb_scale(base, R(1.0) - mt);
  }
  return m;
}

/* Pixel px: models holds FACET_MODEL_FIELD_COUNT ints per material id, materials FACET_P_COUNT reals
 * (id 0, the background, is never shaded). Rejected pixels get material 0 and a unit normal, so that
 * their BRDF stays finite (a non-finite position only makes their view NaN, which the selects in
 * shade.cl keep out of the output); their status says why. */
FACET_INLINE facet_surface facet_surface_at(facet_pixel px, __constant const real* materials,
                                            __constant const int* models, int n_materials, v3 camera) {
  facet_surface s;
  /* An id that is not a whole number (1.5, 0.99999, NaN) is no material's: unknown, never
   * truncated to a neighbour's or to the background. */
  const real id_value = AT(MATERIAL, 0);
  const int id = id_value >= R(0.0) && id_value < (real)n_materials ? (int)id_value : -1;
  const int whole = (real)id == id_value;
  const int in_table = whole && id > 0;
  const int known = in_table && models[(in_table ? id : 0) * FACET_MODEL_FIELD_COUNT + FACET_MODEL_NDF] >= 0;
  const real nx = AT(NORMAL, 0), ny = AT(NORMAL, 1), nz = AT(NORMAL, 2);
  const real nlen2 = nx * nx + ny * ny + nz * nz;
  const int normal_ok = nlen2 > R(1e-12) && isfinite(nlen2);
  /* The position (or the depth or view direction it was made from, host/shade/inputs.cpp). */
  const real px_ = AT(POSITION, 0), py_ = AT(POSITION, 1), pz_ = AT(POSITION, 2);
  const int position_ok = !any_nonfinite3(pz_, py_, px_);
  /* Read before the choice, not in it: a read in one arm of ?: is conditional, and PoCL gathers a
   * conditional read of a plane where it loads an unconditional one as a vector. */
  const int values_ok = pixel_values_ok(px);
  s.status = whole && id == 0 ? FACET_STATUS_BACKGROUND
             : !known            ? FACET_STATUS_UNKNOWN_MATERIAL
             : !normal_ok        ? FACET_STATUS_BAD_NORMAL
             : !position_ok      ? FACET_STATUS_BAD_POSITION
             : !values_ok        ? FACET_STATUS_BAD_VALUE
                                 : FACET_STATUS_OK;
  const int lit = s.status == FACET_STATUS_OK;
  const real inv_n = pixel_frame(px, lit ? nlen2 : R(1.0), &s);
  s.P = v3_make(px_, py_, pz_); /* a rejected lane's NaN never reaches the output (shade.cl selects) */
  /* The view tied to the frame (inv_n is finite): the normal's sqrt and the view's rsqrt. */
  const v3 to_camera = v3_make(tie_to(camera.x - s.P.x, inv_n), camera.y - s.P.y, camera.z - s.P.z);
  s.v = to_local(normalized(to_camera), s.T, s.B, s.N);
  s.id = lit ? id : 0;
  s.mat = pixel_material(px, s.id, lit, materials, models);
  return s;
}
#undef AT
#undef HAS

/* What every surface kernel (shade.cl, the environment's) takes first: the G-buffer's planes and
 * where each role's plane is in them, the roles present, the material records (FACET_P_COUNT reals
 * and FACET_MODEL_FIELD_COUNT ints per id, n_materials ids), the camera, the pixel count n, and
 * the pixels of this launch: index[0 .. count) when indexed, else 0 .. count (launch.h). */
#define FACET_SURFACE_ARGS                                                                          \
  __global const float *planes, __constant int *plane_at, int channels, __constant real *materials,  \
      __constant int *models, int n_materials, real cx, real cy, real cz, uint n,                      \
      __global const uint *index, uint count, int indexed
/* The same, with `indexed` given (a constant in the bulk kernels). */
#define FACET_SURFACE_PASS(indexed_) \
  planes, plane_at, channels, materials, models, n_materials, cx, cy, cz, n, index, count, indexed_

/* Work-item gid's pixel: *pixel, its index in the planes, and the surface it shows. */
FACET_INLINE facet_surface facet_surface_of(size_t gid, size_t* pixel, FACET_SURFACE_ARGS) {
  const size_t i = indexed ? (size_t)index[gid] : gid;
  *pixel = i;
  const facet_pixel px = {planes, plane_at, n, i, channels};
  return facet_surface_at(px, materials, models, n_materials, v3_make(cx, cy, cz));
}

#endif
