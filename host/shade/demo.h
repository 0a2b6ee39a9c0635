#pragma once
// The built-in demo: a procedural G-buffer of five spheres of increasing roughness and different
// models on a plane, ray-traced analytically, with its scene file.
#include <string>

#include "shade/gbuffer.h"

namespace facet {

// Channels named by the "generic" preset (N.X, P.X, material.X, roughness.X, diffuse.R, specular.R).
struct DemoGBuffer {
  int width = 0, height = 0;
  std::vector<std::string> channels;
  std::vector<float> pixels;  // interleaved
};
DemoGBuffer make_demo_gbuffer(int width, int height);

// The scene file (JSON text) that goes with it.
std::string demo_scene_json();

// The same materials lit by an environment map alone (no lights): `map` as the scene names it.
std::string demo_env_scene_json(const std::string& map);

}  // namespace facet
