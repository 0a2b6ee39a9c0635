#pragma once
// Environment-lighting fixtures shared by the estimators' tests: maps written from a function,
// a row of pixels under one material, and the comparison with Cycles' env_spheres render.
#include <array>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "shade/shader.h"

namespace facet::test {

extern const std::string kEnvData;  // tests/data/blender_env/

// A w × w/2 map of value(u, v) at texel centres, written as an RGB float EXR.
std::filesystem::path write_map(const std::filesystem::path& path, int w,
                                const std::function<std::array<double, 3>(double u, double v)>& value);

EnvironmentSpec spec_of(const std::filesystem::path& map, double rotation = 0);

// A row of n pixels at the origin facing a camera at (0, 0, 10), the normal tilted towards +x by
// t_i = 1.45 i/(n − 1) rad; material id 1.
GBuffer facing_row(int n);
// The view in pixel i's frame (normal +z): (−sin t_i, 0, cos t_i).
std::array<double, 3> facing_row_view(int i, int n);

// A scene with the camera of facing_row, the map, and material 1 as JSON.
Scene furnace_scene(const std::filesystem::path& map, const std::string& material);

// facet's specular and diffuse AOVs against Cycles' GlossDir·GlossCol and DiffDir·DiffCol of
// env_spheres, over interior pixels (3 × 3 of one material) and channels above 1e-6.
struct CyclesComparison {
  std::vector<double> gloss, diffuse;                 // |relative difference|
  std::vector<double> gloss_signed, diffuse_signed;   // signed
};
CyclesComparison compare_with_cycles(const ShadeResult& s, const GBuffer& g);

double median(std::vector<double> v);

}  // namespace facet::test
