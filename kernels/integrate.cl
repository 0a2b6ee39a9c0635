/* Hemisphere integration: one point per work-item, a contribution c = w · integrand / pdf, and
 * a work-group reduction of c and c² (per channel) in local memory; facet_reduce (reduce.cl, a
 * program of its own: it depends on the precision alone) then sums the group partials of each
 * segment. Quantities, points and samplers: shared/model.h. The model is
 * specialized as in eval.cl (specialize.h); quantity, points and sampler likewise when
 * FACET_QUANTITY, FACET_POINTS, FACET_SAMPLER are defined. */
#include "brdf.h"
#include "math/divide.h"
#include "sampling/draw.h"
#include "sampling/sequences.h"
#include "specialize.h"

#ifdef FACET_QUANTITY
#define FACET_QUANTITY_ID FACET_QUANTITY
#define FACET_POINTS_ID FACET_POINTS
#define FACET_SAMPLER_ID FACET_SAMPLER
#else
#define FACET_QUANTITY_ID quantity
#define FACET_POINTS_ID points
#define FACET_SAMPLER_ID sampler
#endif

/* The record's widths clamped once more (a no-op on resolved widths). It was added as a codegen
 * choice while this kernel was scalar (its uniform and cosine samplers ran 7% faster with it,
 * bench_integrate); in eval the same clamp cost GGX 7%, so it lives here only. */
FACET_FN facet_lobe integrate_lobe(__constant const real* p) {
  facet_lobe a = facet_lobe_from_params(p);
  a.ax = width_clamp(a.ax);
  a.ay = width_clamp(a.ay);
  return a;
}

/* Pairwise sum of 8 values (three levels). */
FACET_FN real sum8_local(__local const real* x) {
  return ((x[0] + x[1]) + (x[2] + x[3])) + ((x[4] + x[5]) + (x[6] + x[7]));
}

/* The planes a work-group sums: c and c² per channel, or, where the build knows the three
 * channels equal (FACET_ONE_CHANNEL: a quantity of D alone, or an albedo of a grey material),
 * c.r and c.r², whose sums the host repeats for the other channels. Their work is then dead
 * code, and the reduction a third. partials holds FACET_PLANES values per group. */
#ifdef FACET_ONE_CHANNEL
#define FACET_PLANES 2u
#else
#define FACET_PLANES 6u
#endif

/* The work-group's sums of the planes, pairwise (error growth log2(n)), for n a power of two
 * >= 8 (the host checks; launch.h's rule gives 128 on PoCL). scratch holds 6n + 6n/8 values.
 * Three barrier-separated regions: the planes stored; lane i adds the 8 contiguous values at 8i
 * pairwise (block i % (n/8) of plane i / (n/8)); lane k < FACET_PLANES adds its plane's n/8 sums
 * pairwise in place. A halving loop over the work-group made log2(n) + 1 regions, each a pass
 * of the whole work-group for a few lanes' work: two thirds of mc-uniform's time
 * (bench_integrate). The depth of the additions is the same. */
FACET_FN void group_reduce(__local real* scratch, rgb c, __global real* partials) {
  const uint n = get_local_size(0), m = n / 8u;
  /* get_local_id read anew in each region, times 1 spelled so that clang cannot merge the three:
   * one local id kept across a barrier is saved per work-item as a 64-bit index, and that 64-bit
   * store limits the loop vectorizer to 4 lanes (docs/pocl.md, "Barriers"). */
  const uint one = get_local_size(0) != 0;
  uint lid = get_local_id(0);
#ifdef FACET_ONE_CHANNEL
  scratch[lid] = c.r;
  scratch[n + lid] = c.r * c.r;
#else
  scratch[lid] = c.r;
  scratch[n + lid] = c.g;
  scratch[2 * n + lid] = c.b;
  scratch[3 * n + lid] = c.r * c.r;
  scratch[4 * n + lid] = c.g * c.g;
  scratch[5 * n + lid] = c.b * c.b;
#endif
  barrier(CLK_LOCAL_MEM_FENCE);
  __local real* sums = scratch + 6u * n;
  lid = get_local_id(0) * one;
  if (lid < FACET_PLANES * m) sums[lid] = sum8_local(scratch + 8u * lid);
  barrier(CLK_LOCAL_MEM_FENCE);
  lid = get_local_id(0) * (one + one - 1u);
  if (lid < FACET_PLANES) {
    __local real* s = sums + lid * m;
    for (uint w = m / 2u; w > 0u; w /= 2u)
      for (uint t = 0; t < w; ++t) s[t] = s[2u * t] + s[2u * t + 1u];
    partials[get_group_id(0) * FACET_PLANES + lid] = s[0];
  }
}

/* Segments of `stride` work-items (a whole number of work-groups), each over points 0 .. count
 * of the rule or sequence, and facet_reduce sums each segment on its own. Segment s integrates
 * with the outgoing direction k = s / replicates (dirs holds x, y, z of each: one launch for the
 * integrals of a θ list or a table's row) and the seed seed + (s % replicates)·0x9e3779b9 (RQMC's
 * independent replicates). The segment is the work-group's, so the direction is loaded once per
 * group. qnodes holds the Gauss-Legendre rule on [0,1]: qn abscissae, then qn weights; point i
 * is (node i / qn, node i % qn). */
FACET_KERNEL void facet_integrate(__constant real* restrict params, int ndf, int masking, int fresnel, int diffuse,
                              int quantity, int points, int sampler, __constant real* restrict dirs, uint replicates,
                              __global const real* restrict qnodes, uint qn, uint seed, uint count, uint stride,
                              __local real* restrict scratch, __global real* restrict partials) {
  /* Integer divisions of the group's values, made once per work-group (udiv_small's float
   * quotient here sat beside the rule's node index one, a pair for the SLP pass). */
  const uint segment = (uint)get_group_id(0) / (stride / (uint)get_local_size(0));
  const uint idx = get_global_id(0) - segment * stride, k = segment / replicates;
  seed += (segment % replicates) * 0x9e3779b9u;
  const v3 o = v3_make(dirs[3u * k], dirs[3u * k + 1u], dirs[3u * k + 2u]);
  /* Locals, so that a specialized build compares constants without clang's warnings. */
  const int ndf_id = FACET_NDF_ID, masking_id = FACET_MASKING_ID, fresnel_id = FACET_FRESNEL_ID;
  const int diffuse_id = FACET_DIFFUSE_ID, compensate_id = FACET_COMPENSATE_ID;
  const int quantity_id = FACET_QUANTITY_ID, points_id = FACET_POINTS_ID, sampler_id = FACET_SAMPLER_ID;

  real u1, u2, w = R(1.0);
  if (points_id == FACET_POINTS_GAUSS_LEGENDRE) {
    const uint a0 = udiv_small(idx, qn), a = min(a0, qn - 1), b = idx - a0 * qn;
    u1 = qnodes[a];
    u2 = qnodes[b];
    w = qnodes[qn + a] * qnodes[qn + b];
  } else if (points_id == FACET_POINTS_SOBOL) {
    u1 = unit_from_bits(reverse_bits(idx) ^ pcg_hash(seed));
    u2 = unit_from_bits(sobol_dim1(idx) ^ pcg_hash(seed ^ 0x9e3779b9u));
  } else {
    u1 = unit_from_bits(pcg_hash(2u * idx ^ pcg_hash(seed)));
    u2 = unit_from_bits(pcg_hash((2u * idx + 1u) ^ pcg_hash(seed + 1u)));
  }

  real inv_pdf;
  v3 drawn_m;
  facet_material mat = facet_material_make(ndf_id, masking_id, fresnel_id, diffuse_id, compensate_id, params);
  mat.lobe = integrate_lobe(params);
  const v3 d = draw(sampler_id, ndf_id, mat.lobe, quantity_id, u1, u2, o, &inv_pdf, &drawn_m);

  rgb c;
  if (quantity_id == FACET_QUANTITY_NDF) {
    c = rgb_splat(d.z > R(0.0) ? mul_unpaired(facet_D(ndf_id, mat.lobe, d), d.z * inv_pdf * w) : R(0.0));
  } else if (quantity_id == FACET_QUANTITY_FURNACE) {
    /* o·m tied to 1/pdf (bounded: tie_to needs a finite value), so that G1's quotient follows the
     * density's: side by side, the V-cavity's 2 (n·m)(n·o)/(o·m) and the ndf or vndf sampler's
     * density quotient, each followed by a compare, were a pair for PoCL's SLP pass (docs/pocl.md). */
    const real om = tie_to(v3_dot(o, d), fmin(inv_pdf, (real)1e30f));
    const real g1 = facet_G1(masking_id, ndf_id, mat.lobe, o, d.z, fmax(om, (real)FACET_COS_MIN));
    const real D = facet_D(ndf_id, mat.lobe, d);
    c = rgb_splat(d.z > R(0.0) && om > R(0.0) ? mul_unpaired(g1 * om, mul_unpaired(D, inv_pdf * w / o.z)) : R(0.0));
  } else {
    /* The specular lobe through the sampler; the broad lobes (Lambert, Kulla-Conty) through
     * cosine-weighted points from the same (u1, u2): f cosθ / pdf = π f, which integrates a
     * constant exactly and the smooth f_ms with low variance. */
    /* A sampler that draws m evaluates at it (facet_brdf_half): |l + o| = 2 o·m for
     * l = reflect(o, m). Where m.z <= 0, l.z = 2 (o·m) m.z − o.z < 0 and the weight is 0. Chosen
     * by the sampler, not per lane: both evaluations side by side were twice the work, and their
     * alike halves a pair that PoCL's SLP pass packs (docs/pocl.md). */
    facet_material spec = mat;
    spec.diffuse = FACET_DIFFUSE_NONE;
    spec.compensate = 0;
    const int draws_m = (sampler_id != FACET_SAMPLER_UNIFORM) & (sampler_id != FACET_SAMPLER_COSINE);
    if (FACET_VNDF_WEIGHT_APPLIES(sampler_id, ndf_id, masking_id, quantity_id)) {
      /* f cos θl / pdf without D (draw.h): 1 quotient where D, G and 1/pdf took 6. */
      const real om = v3_dot(o, drawn_m);
      const int ok = (om > R(0.0)) & (d.z > (real)FACET_COS_MIN) & (o.z > (real)FACET_COS_MIN);
      const rgb F = facet_fresnel(spec, clamp(om, (real)FACET_COS_MIN, R(1.0)));
      const real s = ok ? ggx_vndf_masking_weight(masking_id, mat.lobe, d, o) * w : R(0.0);
      c = rgb_make(F.r * spec.tint.r * s, F.g * spec.tint.g * s, F.b * spec.tint.b * s);
    } else {
      facet_terms t;
      if (draws_m) {
        const real om = v3_dot(o, drawn_m);
        t = facet_brdf_half(spec, d, o, drawn_m, clamp(om, (real)FACET_COS_MIN, R(1.0)), R(4.0) * om * om);
      } else {
        t = facet_brdf(spec, d, o);
      }
      c = rgb_scale(t.f, d.z > R(0.0) ? d.z * inv_pdf * w : R(0.0));
    }
    if ((diffuse_id != FACET_DIFFUSE_NONE) | compensate_id) {
      const v3 lc = sample_cosine_hemisphere(u1, u2);
      const int ok = lc.z > (real)FACET_COS_MIN && o.z > (real)FACET_COS_MIN;
      const rgb b = facet_broad(mat, lc.z, o.z);
      c = rgb_add(c, rgb_scale(b, ok ? FACET_PI * w : R(0.0)));
    }
  }
  if (idx >= count) c = rgb_splat(R(0.0));
  group_reduce(scratch, c, partials);
}

/* Directions for the χ² tests of the samplers (tests/test_samplers.cpp): out holds 4 planes of
 * count values, x, y, z and the density (1/inv_pdf) of the direction in the quantity's domain. */
FACET_KERNEL void facet_sample(__constant real* params, int ndf, int quantity, int sampler, real ox, real oy, real oz,
                           uint seed, uint count, __global real* out) {
  const uint i = get_global_id(0);
  if (i >= count) return;
  const real u1 = unit_from_bits(pcg_hash(2u * i ^ pcg_hash(seed)));
  const real u2 = unit_from_bits(pcg_hash((2u * i + 1u) ^ pcg_hash(seed + 1u)));
  real inv_pdf;
  v3 drawn_m;
  const v3 d = draw(sampler, ndf, facet_lobe_from_params(params), quantity, u1, u2, v3_make(ox, oy, oz), &inv_pdf,
                    &drawn_m);
  out[i] = d.x;
  out[count + i] = d.y;
  out[2 * count + i] = d.z;
  out[3 * count + i] = inv_pdf > R(0.0) ? R(1.0) / inv_pdf : R(0.0);
}
