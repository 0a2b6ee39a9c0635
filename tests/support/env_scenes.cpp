#include "support/env_scenes.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "io/exr_image.h"

namespace facet::test {

namespace fs = std::filesystem;

const std::string kEnvData = std::string(FACET_TEST_DATA) + "/blender_env/";

fs::path write_map(const fs::path& path, int w, const std::function<std::array<double, 3>(double, double)>& value) {
  Image img;
  img.width = w, img.height = w / 2, img.channels = {"R", "G", "B"};
  img.pixels.resize(size_t(img.width) * img.height * 3);
  for (int j = 0; j < img.height; ++j)
    for (int i = 0; i < w; ++i) {
      const auto c = value((i + 0.5) / w, 1 - (j + 0.5) / img.height);
      for (int k = 0; k < 3; ++k) img.pixels[(size_t(j) * w + i) * 3 + k] = float(c[k]);
    }
  write_exr(path, img, {false, "zip"});
  return path;
}

EnvironmentSpec spec_of(const fs::path& map, double rotation) {
  EnvironmentSpec s;
  s.map = map, s.rotation_deg = rotation;
  return s;
}

GBuffer facing_row(int n) {
  GBuffer g;
  g.width = n, g.height = 1;
  std::vector<std::vector<float>> N(3, std::vector<float>(n)), P(3, std::vector<float>(n, 0.f)), M(1, std::vector<float>(n, 1.f));
  for (int i = 0; i < n; ++i) {
    const double t = 1.45 * i / (n - 1);
    N[0][i] = float(std::sin(t)), N[2][i] = float(std::cos(t));
  }
  g.planes = {{Role::Normal, N}, {Role::Position, P}, {Role::Material, M}};
  return g;
}

std::array<double, 3> facing_row_view(int i, int n) {
  const double t = 1.45 * i / (n - 1);
  return {-std::sin(t), 0, std::cos(t)};
}

Scene furnace_scene(const fs::path& map, const std::string& material) {
  return parse_scene(R"({"camera": {"position": [0, 0, 10]}, "environment": {"map": ")" + map.string() +
                         R"("}, "materials": {"1": )" + material + "}}",
                     "furnace.json");
}

CyclesComparison compare_with_cycles(const ShadeResult& s, const GBuffer& g) {
  const Image ref = read_exr(kEnvData + "env_spheres.exr");
  std::map<std::string, int> index;
  for (size_t c = 0; c < ref.channels.size(); ++c) index[ref.channels[c]] = int(c);
  auto at = [&](const std::string& channel, size_t i) { return ref.pixels[i * ref.channels.size() + index.at(channel)]; };
  const size_t n = g.pixels();
  const int w = g.width, h = g.height;
  const auto& mat = g.planes.at(Role::Material)[0];
  CyclesComparison out;
  const char* rgb = "RGB";
  for (int y = 1; y < h - 1; ++y)
    for (int x = 1; x < w - 1; ++x) {
      const size_t i = size_t(y) * w + x;
      if (mat[i] < 0.5f) continue;
      bool interior = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) interior = interior && mat[i + dy * w + dx] == mat[i];
      if (!interior) continue;
      for (int c = 0; c < 3; ++c) {
        const std::string ch(1, rgb[c]);
        const double gl = double(at("ViewLayer.GlossDir." + ch, i)) * at("ViewLayer.GlossCol." + ch, i);
        const double df = double(at("ViewLayer.DiffDir." + ch, i)) * at("ViewLayer.DiffCol." + ch, i);
        const double sg = s.aov[(FACET_AOV_SPECULAR_R + c) * n + i], sd = s.aov[(FACET_AOV_DIFFUSE_R + c) * n + i];
        if (gl > 1e-6) out.gloss.push_back(std::abs(sg - gl) / gl), out.gloss_signed.push_back((sg - gl) / gl);
        if (df > 1e-6) out.diffuse.push_back(std::abs(sd - df) / df), out.diffuse_signed.push_back((sd - df) / df);
      }
    }
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return INFINITY;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace facet::test
