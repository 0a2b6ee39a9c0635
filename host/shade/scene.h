#pragma once
// A scene file (JSON): camera, lights, materials by G-buffer material id, channel mapping.
//   {
//     "camera":    {"position": [0.5, -10, 3]}   or   {"matrix": [[4 rows of 4]], "fov_deg": 43.6},
//     "lights":    [{"type": "directional", "direction": [x, y, z], "irradiance": 4.0},
//                   {"type": "point", "position": [x, y, z], "intensity": [r, g, b]},
//                   {"type": "spot", "position": [x, y, z], "points_to": [x, y, z], "power": 500,
//                    "spot_size": 0.9, "spot_blend": 0.3}],
//     "materials": {"1": {"ndf": "ggx", "masking": "smith", "fresnel": "none", "roughness": 0.05,
//                         "diffuse": [0.6, 0.1, 0.1]}, ...},
//     "channels":  {"preset": "blender", "overrides": {"roughness": "ViewLayer.roughness.X"}},
//     "output":    {"float": false, "compression": "zip", "aov": false},
//     "environment": {"map": "sky.exr", "intensity": 1.0, "rotation_deg": 0}
//   }
// Directions point from the surface towards the light; irradiance is on a surface facing it.
// A spot is Blender's: power in W (its intensity Φ/(4π) W/sr on the axis), aimed by "points_to"
// (a point on its axis) or "direction" (the axis itself), spot_size the cone's full angle in
// radians in Blender's range [1°, 180°], spot_blend in [0, 1] the fraction of the cone's cosine
// range that fades.
// camera.matrix is world-from-camera (row-major; the camera looks along its −Z, up +Y, as in
// Blender); with fov_deg (horizontal) it lets a depth channel (distance along −Z) stand in for
// positions.
// environment: an equirectangular (lat-long, 2:1) EXR in Blender Cycles' convention (Z up; see
// environment/map.h), its path relative to the scene file; intensity scales it (Cycles'
// strength), rotation_deg turns it about +Z. With an environment, lights may be left out.
// Material fields: ndf, masking, fresnel, alpha | roughness, alpha_y, exponent, nu, nv, f0, ior,
// eta, k, diffuse (adds Lambert), compensate (true: Kulla-Conty's multiple-scattering lobe, from
// facet's own table at the material's width and Fresnel; so not with a roughness, anisotropy or
// metallic channel); channels override them per pixel (roughness: α = r²). Their ranges
// are limits:: of model/material.h; a Blinn-Phong material given alpha or roughness and no exponent
// gets e = 2/α² − 2, as on the command line. Unknown fields are errors everywhere.
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "model/material.h"
#include "shade/gbuffer.h"

namespace facet {

struct Light {
  facet_light_type type = FACET_LIGHT_DIRECTIONAL;
  std::array<double, 3> vec{0, 0, 1};  // direction towards the light, or position
  std::array<double, 3> rgb{1, 1, 1};  // irradiance (directional), intensity (point) or power in W (spot)
  // Spot: the unit axis it points along, the cone's full angle in radians and the blend, as
  // Blender's spot_size and spot_blend (defaults Blender's: 45°, 0.15).
  std::array<double, 3> axis{0, 0, -1};
  double spot_size = M_PI / 4, spot_blend = 0.15;
};

struct EnvironmentSpec {
  std::filesystem::path map;  // resolved against the scene file's folder
  double intensity = 1;
  double rotation_deg = 0;
};

struct Scene {
  std::array<double, 3> camera{0, 0, 0};
  bool has_matrix = false;
  std::array<std::array<double, 4>, 4> camera_matrix{};  // world from camera
  double fov_deg = 0;                                    // horizontal
  std::vector<Light> lights;
  bool has_environment = false;
  EnvironmentSpec environment;
  std::map<int, Material> materials;  // id >= 1
  ChannelMap channels = channel_preset("generic");
  std::string source_hash;            // FNV-1a of the file, for output metadata
  std::filesystem::path source;       // the scene file (empty for a scene given as text)
  struct {                            // output defaults; command-line flags override them
    bool as_float = false, aov = false;
    std::string compression = "zip";
  } output;
};

// Throws std::runtime_error naming the file and the field's path ("materials.3.f0[1]") for an
// unknown model or field, a missing or malformed field, or a value outside its range (with the
// value and the range).
Scene read_scene(const std::filesystem::path& path);
Scene parse_scene(const std::string& text, const std::string& name);
// One material as a scene file's "materials" entry spells it (the Python package's Material):
// the same fields, defaults, ranges and messages, each field's path prefixed by `path`.
Material parse_material_json(const std::string& text, const std::string& name, const std::string& path);

}  // namespace facet
