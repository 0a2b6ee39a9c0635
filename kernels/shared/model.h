/* The model description shared by the OpenCL kernels and the C++ host: model IDs, their
 * command-line names, the parameter layout and the numerical policy constants.
 * This file must stay valid C, C++ and OpenCL C 1.2: only macros and enums.
 *
 * Conventions (all of facet):
 *  - Local shading frame: normal n = +z, tangent = +x, bitangent = +y.
 *  - wi = l points towards the light, wo = v towards the viewer; both point away from the surface.
 *  - eval returns the BRDF f(l, v) itself, NOT f·cosθ.
 *  - The surface is one-sided: f = 0 unless n·l > FACET_COS_MIN and n·v > FACET_COS_MIN.
 *  - α is the lobe width of Beckmann/GGX (Beckmann's m); perceptual roughness r maps to α = r². */
#ifndef FACET_SHARED_MODEL_H
#define FACET_SHARED_MODEL_H

/* X(ENUM_SUFFIX, "cli-name") lists; the enum value is the position in the list. */
#define FACET_NDF_LIST(X)                                                                       \
  X(GAUSSIAN, "gaussian")                                                                       \
  X(BECKMANN, "beckmann")                                                                       \
  X(GGX, "ggx")                                                                                 \
  X(BLINN_PHONG, "blinn-phong")                                                                 \
  X(WARD, "ward")                                                                               \
  X(WARD_GMD, "ward-gmd")                                                                       \
  X(ASHIKHMIN_SHIRLEY, "ashikhmin-shirley")

#define FACET_MASKING_LIST(X)                                                                   \
  X(NONE, "none")                                                                               \
  X(COOK_TORRANCE, "cook-torrance")                                                             \
  X(COOK_TORRANCE_PRODUCT, "cook-torrance-product")                                             \
  X(SMITH, "smith")                                                                             \
  X(SMITH_WALTER, "smith-walter")                                                               \
  X(SMITH_CORRELATED, "smith-correlated")                                                       \
  X(SCHLICK_SMITH, "schlick-smith")                                                             \
  X(KELEMEN, "kelemen")

#define FACET_FRESNEL_LIST(X)                                                                   \
  X(NONE, "none")                                                                               \
  X(SCHLICK, "schlick")                                                                         \
  X(DIELECTRIC, "dielectric")                                                                   \
  X(CONDUCTOR, "conductor")

#define FACET_DIFFUSE_LIST(X)                                                                   \
  X(NONE, "none")                                                                               \
  X(LAMBERT, "lambert")

#define FACET_ENUM_NDF_(e, s) FACET_NDF_##e,
#define FACET_ENUM_MASKING_(e, s) FACET_MASKING_##e,
#define FACET_ENUM_FRESNEL_(e, s) FACET_FRESNEL_##e,
#define FACET_ENUM_DIFFUSE_(e, s) FACET_DIFFUSE_##e,
enum facet_ndf { FACET_NDF_LIST(FACET_ENUM_NDF_) FACET_NDF_COUNT };
enum facet_masking { FACET_MASKING_LIST(FACET_ENUM_MASKING_) FACET_MASKING_COUNT };
enum facet_fresnel { FACET_FRESNEL_LIST(FACET_ENUM_FRESNEL_) FACET_FRESNEL_COUNT };
enum facet_diffuse { FACET_DIFFUSE_LIST(FACET_ENUM_DIFFUSE_) FACET_DIFFUSE_COUNT };

/* Ward, Ward-GMD and Ashikhmin-Shirley are complete specular lobes with their own geometric
 * factor: they take no masking term (masking must be NONE). The others are microfacet NDFs. */
#define FACET_NDF_IS_LOBE(ndf)                                                                  \
  ((ndf) == FACET_NDF_WARD || (ndf) == FACET_NDF_WARD_GMD || (ndf) == FACET_NDF_ASHIKHMIN_SHIRLEY)

/* Hemisphere integration (kernels/integrate.cl).
 * Quantities:  NDF      ∫ D(m) (n·m) dω_m                                   (over m)
 *              FURNACE  (1/n·o) ∫ G1(o, m) max(0, o·m) D(m) dω_m            (over m)
 *              ALBEDO   ∫ f(l, o) (n·l) dω_l, o the outgoing direction      (over l)
 * Points:      GAUSS_LEGENDRE product rule, RANDOM (hash-based MC), SOBOL (digitally shifted).
 * Samplers map a point of [0,1)² to a direction with its pdf:
 *              SLOPE    m from slope radius ρ = u/(1 − u) in units of α, φ = 2πu (quadrature)
 *              UNIFORM, COSINE  in the integration domain
 *              NDF      m from the model's NDF (D·cos); l = reflect(o, m) for ALBEDO
 *              VNDF     m from GGX's visible normals (Heitz 2018) at the model's width */
#define FACET_QUANTITY_LIST(X) X(NDF, "ndf") X(FURNACE, "furnace") X(ALBEDO, "albedo")
#define FACET_POINTS_LIST(X) X(GAUSS_LEGENDRE, "quadrature") X(RANDOM, "mc") X(SOBOL, "rqmc")
#define FACET_SAMPLER_LIST(X) X(SLOPE, "slope") X(UNIFORM, "uniform") X(COSINE, "cosine") X(NDF, "ndf") X(VNDF, "vndf")
#define FACET_ENUM_QUANTITY_(e, s) FACET_QUANTITY_##e,
#define FACET_ENUM_POINTS_(e, s) FACET_POINTS_##e,
#define FACET_ENUM_SAMPLER_(e, s) FACET_SAMPLER_##e,
enum facet_quantity { FACET_QUANTITY_LIST(FACET_ENUM_QUANTITY_) FACET_QUANTITY_COUNT };
enum facet_points { FACET_POINTS_LIST(FACET_ENUM_POINTS_) FACET_POINTS_COUNT };
enum facet_sampler { FACET_SAMPLER_LIST(FACET_ENUM_SAMPLER_) FACET_SAMPLER_COUNT };

/* Kulla-Conty energy compensation table: E(μ) at μ_k = (k/(K − 1))², K = FACET_MS_TABLE_SIZE:
 * both ends included, denser near grazing where E changes fastest. */
#define FACET_MS_TABLE_SIZE 64

/* Parameter layout: the kernels read params[FACET_P_...] from one array of reals.
 *  ALPHA_X/Y   lobe widths (Beckmann, GGX, Ward; Gaussian m is ALPHA_X)
 *  EXPONENT_X/Y  Blinn-Phong exponent (X), Ashikhmin-Shirley nu (X) and nv (Y)
 *  GAUSS_C     the Gaussian NDF's normalization constant c, computed on the host
 *  F0_*        Schlick reflectance at normal incidence, per channel
 *  IOR         dielectric relative index of refraction η (inside / outside)
 *  ETA_*, K_*  conductor complex IOR η + ik, per channel
 *  DIFFUSE_*   Lambert albedo ρd, per channel
 *  COMPENSATE  1 to add the Kulla-Conty multiple-scattering lobe, 0 not to
 *  MS_EAVG, MS_F_*, MS_TABLE  its E_avg, Fresnel tint F_ms per channel, and E(μ) table */
#define FACET_PARAM_LIST(X)                                                                     \
  X(ALPHA_X) X(ALPHA_Y) X(EXPONENT_X) X(EXPONENT_Y) X(GAUSS_C)                                  \
  X(F0_R) X(F0_G) X(F0_B) X(IOR)                                                                \
  X(ETA_R) X(ETA_G) X(ETA_B) X(K_R) X(K_G) X(K_B)                                               \
  X(DIFFUSE_R) X(DIFFUSE_G) X(DIFFUSE_B)                                                       \
  X(COMPENSATE) X(MS_EAVG) X(MS_F_R) X(MS_F_G) X(MS_F_B) X(MS_TABLE)
#define FACET_ENUM_PARAM_(e) FACET_P_##e,
/* MS_TABLE is the first of FACET_MS_TABLE_SIZE entries: the table is the end of the array. */
enum facet_param { FACET_PARAM_LIST(FACET_ENUM_PARAM_) FACET_P_COUNT = FACET_P_MS_TABLE + FACET_MS_TABLE_SIZE };

/* Numerical policy, shared so that the kernels and the double reference agree on it.
 *
 * α → 0 (a delta lobe): lobe widths below FACET_ALPHA_MIN are evaluated at FACET_ALPHA_MIN,
 * as Mitsuba 3 does. At α = 1e-4, D at the normal is already 3.2e7 and the lobe is 1e-4 rad
 * wide, below what the half vector of two float directions resolves away from the peak.
 *
 * Horizon: a direction with n·ω <= FACET_COS_MIN (within 1e-9 rad of the horizon) counts as
 * below it and gives f = 0. This bounds 1/(4 n·l n·v) by 2.5e17, so no model overflows float.
 *
 * FACET_TINY guards denominators that only underflow where their numerator is already 0. */
#define FACET_ALPHA_MIN 1e-4f
/* The largest roughness accepted (α = r² = 9.99), in flags, scene files and per G-buffer pixel. */
#define FACET_ROUGHNESS_MAX 3.16f
#define FACET_COS_MIN 1e-9f
#define FACET_TINY 1e-30f

/* The terms facet_eval_terms writes, in plane order (kernels/eval.cl): X(ENUM_SUFFIX, "report name"). */
#define FACET_TERM_LIST(X)                                                                      \
  X(D, "D") X(G1V, "G1(wo)") X(G1L, "G1(wi)") X(G, "G")                                         \
  X(F_R, "F.r") X(F_G, "F.g") X(F_B, "F.b") X(BRDF_R, "f.r") X(BRDF_G, "f.g") X(BRDF_B, "f.b")
#define FACET_ENUM_TERM_(e, s) FACET_TERM_##e,
enum facet_term { FACET_TERM_LIST(FACET_ENUM_TERM_) FACET_TERM_COUNT };

#endif
