#include "environment/map.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

// fmt before OpenImageIO: its headers bundle fmt header-only with exceptions off, and the weak
// copies of fmt::vformat that they would leave in this object replace libfmt's in every binary.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <OpenImageIO/color.h>
#include <OpenImageIO/imageio.h>

#include "core/hash.h"
#include "core/luminance.h"
#include "core/memory.h"
#include "io/image_input.h"

namespace facet {

namespace fs = std::filesystem;

namespace {

// The channel named c ("R"), or a layer's ("diffuse.R"), or -1.
int find_channel(const OIIO::ImageSpec& spec, const std::string& c) {
  for (int k = 0; k < spec.nchannels; ++k) {
    const std::string& n = spec.channelnames[k];
    if (n == c || (n.size() > c.size() && n.compare(n.size() - c.size() - 1, std::string::npos, "." + c) == 0)) return k;
  }
  return -1;
}

double luminance(const float* p) { return facet::luminance(p[0], p[1], p[2]); }  // in float

// Vose's alias method: q[i] the probability of keeping texel i when it is drawn uniformly, alias[i]
// the texel taken otherwise; the resulting probabilities are p (Σ = 1).
void build_alias(const std::vector<double>& p, std::vector<float>& q, std::vector<uint32_t>& alias) {
  const size_t n = p.size();
  q.assign(n, 1.0f);
  alias.resize(n);
  std::vector<double> s(n);
  std::vector<uint32_t> small, large;
  for (size_t i = 0; i < n; ++i) {
    s[i] = p[i] * double(n);
    alias[i] = uint32_t(i);
    (s[i] < 1 ? small : large).push_back(uint32_t(i));
  }
  while (!small.empty() && !large.empty()) {
    const uint32_t a = small.back(), b = large.back();
    small.pop_back();
    q[a] = float(s[a]);
    alias[a] = b;
    s[b] -= 1 - s[a];
    if (s[b] < 1) {
      large.pop_back();
      small.push_back(b);
    }
  }
  // What is left has s = 1 up to rounding: always kept.
}

struct Lookup {
  double u, v;  // the map's coordinates of a direction
  double cos_lat;
};

Lookup coordinates(const EnvironmentMap& env, const std::array<double, 3>& d) {
  const double r = env.rotation_deg * M_PI / 180, c = std::cos(r), s = std::sin(r);
  const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  const double x = (c * d[0] + s * d[1]) / len, y = (-s * d[0] + c * d[1]) / len, z = std::clamp(d[2] / len, -1.0, 1.0);
  return {0.5 - std::atan2(y, x) / (2 * M_PI), 0.5 + std::asin(z) / M_PI, std::sqrt(std::max(0.0, 1 - z * z))};
}

}  // namespace

std::string environment_key(const EnvironmentSpec& spec) {
  std::error_code ec;
  if (!fs::is_regular_file(spec.map, ec))
    throw std::runtime_error(fmt::format("environment.map: {} does not exist (or is not a file)", spec.map.string()));
  const auto mtime = fs::last_write_time(spec.map, ec).time_since_epoch().count();
  return fmt::format("{}|{}|{}|{:.17g}|{:.17g}", fs::absolute(spec.map).string(), fs::file_size(spec.map, ec),
                     (long long)mtime, spec.intensity, spec.rotation_deg);
}

namespace {

// An 8-bit or sRGB-tagged map (PNG, JPEG) holds display values: converted to linear through
// OpenImageIO's colour management (OpenColorIO where it is configured), or refused naming its
// colour space. A file without a tag is linear when it holds floats, sRGB when it holds integers.
void linearize(const OIIO::ImageSpec& sp, const std::string& path, std::vector<float>& pixels) {
  std::string space = sp.get_string_attribute("oiio:ColorSpace");
  if (space.empty()) space = sp.format.is_floating_point() ? "linear" : "sRGB";
  static const OIIO::ColorConfig config;
  if (config.isColorSpaceLinear(space) || space == "linear" || space == "Linear" || space == "scene_linear") return;
  const OIIO::ColorProcessorHandle to_linear = config.createColorProcessor(space, "linear");
  if (!to_linear)
    throw std::runtime_error(fmt::format("environment.map: {}: is in colour space '{}', which OpenImageIO cannot "
                                         "convert to linear here; give a linear map (EXR or HDR)",
                                         path, space));
  if (to_linear->isNoOp()) return;
  const int nc = sp.nchannels;
  to_linear->apply(pixels.data(), sp.width, sp.height, std::min(nc, 3), sizeof(float), OIIO::stride_t(nc * sizeof(float)),
                   OIIO::stride_t(size_t(sp.width) * nc * sizeof(float)));
}

}  // namespace

EnvironmentMap load_environment(const EnvironmentSpec& spec, size_t max_bytes) {
  EnvironmentMap env;
  env.path = spec.map.string();
  env.rotation_deg = spec.rotation_deg;
  environment_key(spec);  // the file exists
  const size_t budget = max_bytes ? max_bytes : std::max<size_t>(physical_memory_bytes() / 2, size_t(1) << 30);
  std::unique_ptr<OIIO::ImageInput> in;
  try {
    in = open_image(env.path, ImageFormat::Map, budget);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(fmt::format("environment.map: {}", e.what()));
  }
  const OIIO::ImageSpec& sp = in->spec();
  if (sp.width != 2 * sp.height || sp.height < 2)
    throw std::runtime_error(fmt::format("environment.map: {}: is {}x{}; an equirectangular map is twice as wide as it "
                                         "is high (at least 4x2)",
                                         env.path, sp.width, sp.height));
  const int ch[3] = {find_channel(sp, "R"), find_channel(sp, "G"), find_channel(sp, "B")};
  if (ch[0] < 0 || ch[1] < 0 || ch[2] < 0)
    throw std::runtime_error(fmt::format("environment.map: {}: has no R, G, B channels (it has {})", env.path,
                                         fmt::join(sp.channelnames, ", ")));
  // The file's floats, the map, the luminance and its 3x3 maxima (double), the sampling tables.
  const double need = double(sp.width) * sp.height * (4.0 * sp.nchannels + 12 + 16 + 12);
  if (need > double(budget))
    throw std::runtime_error(fmt::format("environment.map: {}: is {}x{}; loading it needs {}, over the memory budget "
                                         "of {}",
                                         env.path, sp.width, sp.height, format_bytes(need), format_bytes(double(budget))));
  env.width = sp.width, env.height = sp.height;
  const size_t n = size_t(env.width) * env.height, nc = size_t(sp.nchannels);
  std::vector<float> all(n * nc);
  if (!in->read_image(0, 0, 0, sp.nchannels, OIIO::TypeDesc::FLOAT, all.data()))
    throw std::runtime_error(fmt::format("environment.map: {}: reading failed: {}", env.path, in->geterror()));
  linearize(sp, env.path, all);
  env.rgb.resize(n * 3);
  for (size_t i = 0; i < n; ++i) {
    bool bad_finite = false, bad_sign = false;
    for (int c = 0; c < 3; ++c) {
      float v = all[i * nc + size_t(ch[c])];
      if (!std::isfinite(v)) bad_finite = true, v = 0;
      if (v < 0) bad_sign = true, v = 0;
      env.rgb[i * 3 + c] = float(v * spec.intensity);
    }
    env.nonfinite += bad_finite;
    env.negative += bad_sign && !bad_finite;
  }
  // Weights: the largest luminance of the 3×3 texels around (the bilinear lookup's support), less
  // the map's mean luminance per solid angle (MIS compensation: Karlík et al. 2019, "MIS
  // compensation: optimizing sampling techniques in multiple importance sampling"; pbrt-v4's image
  // light does the same), times the row's cos(latitude). Where the map is no brighter than its mean,
  // the BSDF's sampler alone serves; a flat map is not sampled at all.
  const int W = env.width, H = env.height;
  std::vector<double> lum(n), m3(n), cos_lat(static_cast<size_t>(H));
  for (size_t i = 0; i < n; ++i) lum[i] = luminance(&env.rgb[i * 3]);
  double mean = 0, area = 0, brightest = 0;
  for (int j = 0; j < H; ++j) {
    cos_lat[size_t(j)] = std::cos((0.5 - (j + 0.5) / H) * M_PI);
    for (int i = 0; i < W; ++i) {
      double m = 0;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int jj = std::clamp(j + dj, 0, H - 1), ii = (i + di + W) % W;
          m = std::max(m, lum[size_t(jj) * W + ii]);
        }
      m3[size_t(j) * W + i] = m;
      mean += lum[size_t(j) * W + i] * cos_lat[size_t(j)], area += cos_lat[size_t(j)];
      brightest = std::max(brightest, m);
    }
  }
  mean /= area;
  env.black = !(brightest > 0);
  double total = 0;
  std::vector<double> p(n, 0.0);
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      const size_t k = size_t(j) * W + i;
      p[k] = std::max(0.0, m3[k] - mean) * cos_lat[size_t(j)];
      total += p[k];
    }
  env.sampled = total > 0;
  for (auto& x : p) x = env.sampled ? x / total : 1.0 / double(n);  // the table of a flat map is never used
  env.texel_p.resize(n);
  for (size_t i = 0; i < n; ++i) env.texel_p[i] = env.sampled ? float(p[i]) : 0.0f;
  build_alias(p, env.alias_q, env.alias);
  env.key = environment_key(spec);
  return env;
}

std::array<double, 3> environment_radiance(const EnvironmentMap& env, const std::array<double, 3>& d) {
  const Lookup l = coordinates(env, d);
  const int W = env.width, H = env.height;
  const double x = l.u * W - 0.5, y = (1 - l.v) * H - 0.5;
  const double x0 = std::floor(x), y0 = std::floor(y), fx = x - x0, fy = y - y0;
  const int i0 = ((int(x0) % W) + W) % W, i1 = (i0 + 1) % W;
  const int j0 = std::clamp(int(y0), 0, H - 1), j1 = std::clamp(int(y0) + 1, 0, H - 1);
  std::array<double, 3> out{};
  for (int c = 0; c < 3; ++c) {
    auto at = [&](int i, int j) { return double(env.rgb[(size_t(j) * W + i) * 3 + c]); };
    out[c] = (1 - fy) * ((1 - fx) * at(i0, j0) + fx * at(i1, j0)) + fy * ((1 - fx) * at(i0, j1) + fx * at(i1, j1));
  }
  return out;
}

double environment_pdf(const EnvironmentMap& env, const std::array<double, 3>& d) {
  if (!env.sampled) return 0;
  const Lookup l = coordinates(env, d);
  const int W = env.width, H = env.height;
  const int i = std::clamp(int(std::floor(l.u * W)), 0, W - 1), j = std::clamp(int(std::floor((1 - l.v) * H)), 0, H - 1);
  return l.cos_lat > 0 ? env.texel_p[size_t(j) * W + i] * double(W) * H / (2 * M_PI * M_PI * l.cos_lat) : 0;
}

}  // namespace facet
