#include "environment/precompute.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include <fmt/format.h>

#include "cl/buffers.h"
#include "cl/kernel_sources.h"
#include "cl/launch.h"
#include "core/hash.h"
#include "integrate/quantities.h"
#include "model/resolved.h"

namespace facet {

namespace fs = std::filesystem;

namespace {


// The map's mip chain (level m: w >> m by h >> m), each texel the mean of the 2 × 2 above it
// weighted by their rows' solid angle (cos latitude); all levels down to a height of 1.
LevelImage mip_chain(const EnvironmentMap& env) {
  LevelImage m;
  int w = env.width, h = env.height;
  m.width.push_back(w), m.offset.push_back(0);
  m.rgb = env.rgb;
  while (h > 1 && w > 1) {
    const int pw = w, ph = h;
    const size_t base = m.offset.back();
    w /= 2, h /= 2;
    m.offset.push_back(m.rgb.size() / 3);
    m.width.push_back(w);
    m.rgb.resize(m.rgb.size() + size_t(w) * size_t(h) * 3);
    auto cos_lat = [&](int row) { return std::cos(((row + 0.5) / ph - 0.5) * M_PI); };
    for (int j = 0; j < h; ++j) {
      const double c0 = cos_lat(2 * j), c1 = cos_lat(std::min(2 * j + 1, ph - 1)), cs = c0 + c1;
      for (int i = 0; i < w; ++i)
        for (int c = 0; c < 3; ++c) {
          auto at = [&](int x, int y) { return double(m.rgb[(base + size_t(y) * pw + std::min(x, pw - 1)) * 3 + c]); };
          const int y1 = std::min(2 * j + 1, ph - 1);
          const double v = c0 * (at(2 * i, 2 * j) + at(2 * i + 1, 2 * j)) + c1 * (at(2 * i, y1) + at(2 * i + 1, y1));
          m.rgb[(m.offset.back() + size_t(j) * w + i) * 3 + c] = float(cs > 0 ? v / (2 * cs) : 0);
        }
    }
  }
  return m;
}

// What decides the data besides the map or the model: this code's kernel and facet's version.
std::string code_key() {
  return fmt::format("{}|{:016x}|{:016x}", FACET_VERSION, fnv1a(std::string(kernel_source("environment/prefilter.cl"))),
                     fnv1a(std::string(kernel_source("environment/prefiltered.cl"))));
}

}  // namespace

std::vector<int> prefilter_widths(int map_width) {
  std::vector<int> w{map_width};
  for (int k = 1; k < FACET_PF_LEVELS; ++k) {
    const double r = double(k) / (FACET_PF_LEVELS - 1), alpha = r * r;
    int p = 32;
    while (p < map_width && M_PI / p > alpha) p *= 2;
    w.push_back(std::min(p, map_width));
  }
  return w;
}

int prefilter_samples(size_t texels) {
  int s = 16;  // about 2^22 samples a level (the wide levels are small), 16 to 1024 a texel
  while (s < 1024 && size_t(2 * s) * texels <= (size_t(1) << 22)) s *= 2;
  return s;
}

LevelImage Prefilter::build(const EnvironmentMap& env, int ndf, bool cosine) {
  const LevelImage mips = mip_chain(env);
  LevelImage out;
  out.width = cosine ? std::vector<int>{std::min(128, env.width)} : prefilter_widths(env.width);
  const cl::Buffer src = upload(rt_, mips.rgb);
  const cl::Buffer src_off = upload(rt_, std::vector<cl_int>(mips.offset.begin(), mips.offset.end()));
  const ProgramKey key{"environment/prefilter.cl", {{"FACET_PF_NDF", std::to_string(ndf)}, {"FACET_PF_COSINE", cosine ? "1" : "0"}}};
  const cl::Program& program = cache_.get(key);
  const size_t local = work_group(rt_, program, "facet_prefilter_sample", 64);
  Launched events;
  std::vector<std::vector<float>> acc(out.width.size());
  std::vector<cl::Buffer> bufs(out.width.size());
  std::vector<size_t> strides(out.width.size());
  for (size_t k = cosine ? 0 : 1; k < out.width.size(); ++k) {
    const int w = out.width[k], h = std::max(1, w / 2);
    const size_t n = size_t(w) * h;
    const size_t stride = strides[k] = (n + local - 1) / local * local;  // acc's plane length
    const cl_uint samples = cosine ? 1024 : cl_uint(prefilter_samples(n));
    // Slices: samples a launch (a power of two, as samples), about 2^18 work-items each (the
    // host sums them), so that the small levels are not a thousand launches.
    cl_uint slices = 1;
    while (slices < samples && 2 * slices * stride <= (size_t(1) << 18)) slices *= 2;
    bufs[k] = cl::Buffer(rt_.context, CL_MEM_READ_WRITE, size_t(slices) * 4 * stride * sizeof(float));
    rt_.queue.enqueueFillBuffer(bufs[k], 0.0f, 0, size_t(slices) * 4 * stride * sizeof(float));
    const double r = double(k) / (FACET_PF_LEVELS - 1);
    for (cl_uint s = 0; s < samples; s += slices) {
      KernelArgs args;
      args.buffer("mips", src)
          .buffer("mip_off", src_off)
          .i32("src_w", env.width)
          .i32("src_h", env.height)
          .i32("n_mips", mips.width.size())
          .i32("w", w)
          .i32("h", h)
          .i32("ndf_arg", ndf)
          .f32("alpha", std::max(r * r, double(FACET_ALPHA_MIN)))
          .i32("cosine_arg", cosine)
          .u32("first", s)
          .u32("samples", samples)
          .u32("stride", stride)
          .buffer("acc", bufs[k]);
      events += launch(rt_, program, "facet_prefilter_sample", slices * stride, local, args);
    }
    acc[k].resize(size_t(slices) * 4 * stride);
    rt_.queue.enqueueReadBuffer(bufs[k], CL_FALSE, 0, acc[k].size() * sizeof(float), acc[k].data());
  }
  rt_.queue.finish();
  out.seconds = events.seconds();
  size_t total = 0;
  for (int w : out.width) out.offset.push_back(total), total += level_texels(w);
  out.rgb.resize(3 * total);
  if (!cosine) std::copy(env.rgb.begin(), env.rgb.end(), out.rgb.begin());  // level 0: the map
  for (size_t k = cosine ? 0 : 1; k < out.width.size(); ++k) {
    const size_t n = level_texels(out.width[k]), stride = strides[k];
    const size_t slices = acc[k].size() / (4 * stride);
    for (size_t i = 0; i < n; ++i) {
      double sum[4] = {0, 0, 0, 0};
      for (size_t g = 0; g < slices; ++g)
        for (int c = 0; c < 4; ++c) sum[c] += acc[k][(g * 4 + size_t(c)) * stride + i];
      for (int c = 0; c < 3; ++c) out.rgb[(out.offset[k] + i) * 3 + c] = sum[3] > 0 ? float(sum[c] / sum[3]) : 0.0f;
    }
  }
  return out;
}

LevelImage Prefilter::levels(const EnvironmentMap& env, int ndf) {
  const fs::path file = cache_file(fmt::format("levels|{}|{}|{}", env.key, ndf, code_key()));
  LevelImage img;
  if (read_cached(file, img) && img.width == prefilter_widths(env.width)) {
    // Level 0 is the map, stored as it is.
    img.from_cache = true;
    return img;
  }
  img = build(env, ndf, false);
  write_cached(file, img);
  return img;
}

LevelImage Prefilter::irradiance(const EnvironmentMap& env) {
  const fs::path file = cache_file(fmt::format("irradiance|{}|{}", env.key, code_key()));
  LevelImage img;
  if (read_cached(file, img) && img.width.size() == 1) {
    img.from_cache = true;
    return img;
  }
  img = build(env, FACET_NDF_GGX, true);
  write_cached(file, img);
  return img;
}

std::vector<float> Prefilter::albedo_tables(const Material& base, double* seconds, bool* cached) {
  Material m = base;
  m.diffuse = FACET_DIFFUSE_NONE;
  m.compensate = false;
  const bool own = m.fresnel == FACET_FRESNEL_DIELECTRIC || m.fresnel == FACET_FRESNEL_CONDUCTOR;
  // 48 × 48 Gauss-Legendre nodes over the slope map per node (tests/test_shade_prefiltered.cpp:
  // tables and their interpolation against the double reference under a white map).
  Effort effort;
  effort.estimator = parse_estimator("quadrature");
  effort.samples = 48 * 48;
  effort.options.comparison_rule = false;  // the tables keep values, not error estimates
  std::string what = fmt::format("tables|{}|{}|{}|{}|{}|{}|", int(m.ndf), int(m.masking), int(m.fresnel), code_key(),
                                 table_nodes_name(TableNodes::EndPoints), effort.samples);
  if (own)  // the parameters of its own Fresnel (the tables span the widths)
    for (double v : {m.ior, m.eta[0], m.eta[1], m.eta[2], m.k[0], m.k[1], m.k[2]}) what += fmt::format("{:.9g},", v);
  const fs::path file = cache_file(what);
  constexpr int N = FACET_PF_TABLE_SIZE;
  LevelImage img;
  if (read_cached(file, img) && img.rgb.size() == size_t(FACET_PF_TABLE_COUNT) * N * N) return img.rgb;
  if (cached) *cached = false;
  std::vector<float> out(size_t(FACET_PF_TABLE_COUNT) * N * N);
  auto fill = [&](const Material& mm, std::initializer_list<int> tables) {
    const AlbedoTable t = albedo_table(integrator_, mm, N, N, effort, TableNodes::EndPoints, false);
    if (seconds) *seconds += t.seconds;
    int c = 0;
    for (int tab : tables) {
      for (size_t i = 0; i < t.cells.size(); ++i) out[size_t(tab) * N * N + i] = float(t.cells[i].e.value[c]);
      ++c;
    }
  };
  // Schlick's F with F0 = 1 is 1 exactly: both tables from one program variant.
  Material one = m, zero = m;
  one.fresnel = zero.fresnel = FACET_FRESNEL_SCHLICK;
  one.f0 = {1, 1, 1}, zero.f0 = {0, 0, 0};
  fill(one, {FACET_PF_TABLE_E1});
  fill(zero, {FACET_PF_TABLE_E0});
  if (own)
    fill(m, {FACET_PF_TABLE_OWN_R, FACET_PF_TABLE_OWN_G, FACET_PF_TABLE_OWN_B});
  else
    for (int c = 0; c < 3; ++c)
      std::copy_n(out.begin(), N * N, out.begin() + size_t(FACET_PF_TABLE_OWN_R + c) * N * N);
  img.width.clear();  // a file of no levels: the tables' floats alone
  img.rgb = out;
  write_cached(file, img);
  return out;
}

}  // namespace facet
