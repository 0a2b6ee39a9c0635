#include "shade/scene.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "io/text_file.h"

namespace facet {

namespace {

using json = nlohmann::json;

struct Ctx {
  std::string file;
  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw std::runtime_error(fmt::format("{}: {}: {}", file, path, what));
  }
  const json& need(const json& j, const std::string& key, const std::string& path) const {
    if (!j.is_object() || !j.contains(key)) fail(path.empty() ? key : path + "." + key, "missing");
    return j.at(key);
  }
  double number(const json& j, const std::string& path) const {
    if (!j.is_number()) fail(path, "expected a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(path, "expected a finite number");
    return v;
  }
  std::array<double, 3> triple(const json& j, const std::string& path, bool allow_scalar) const {
    if (allow_scalar && j.is_number()) {
      const double v = number(j, path);
      return {v, v, v};
    }
    if (!j.is_array() || j.size() != 3) fail(path, allow_scalar ? "expected a number or [r, g, b]" : "expected [x, y, z]");
    return {number(j[0], path + "[0]"), number(j[1], path + "[1]"), number(j[2], path + "[2]")};
  }
  std::string string(const json& j, const std::string& path) const {
    if (!j.is_string()) fail(path, "expected a string");
    return j.get<std::string>();
  }
};

Material parse_material(const Ctx& c, const json& j, const std::string& path) {
  if (!j.is_object()) c.fail(path, "expected an object");
  static const char* kKnown[] = {"ndf", "masking", "fresnel", "alpha", "roughness", "alpha_y", "exponent", "nu", "nv",
                                 "f0",  "ior",     "eta",     "k",     "diffuse"};
  for (const auto& [k, v] : j.items())
    if (std::find_if(std::begin(kKnown), std::end(kKnown), [&](const char* s) { return k == s; }) == std::end(kKnown))
      c.fail(path + "." + k, "unknown field");
  Material m;
  auto wrap = [&](const std::string& field, auto fn) {
    try {
      fn();
    } catch (const std::invalid_argument& e) {
      c.fail(path + "." + field, e.what());
    }
  };
  wrap("ndf", [&] { m.ndf = parse_ndf(c.string(c.need(j, "ndf", path), path + ".ndf")); });
  const bool lobe = FACET_NDF_IS_LOBE(m.ndf);
  m.masking = lobe ? FACET_MASKING_NONE : FACET_MASKING_SMITH_CORRELATED;
  if (j.contains("masking")) wrap("masking", [&] { m.masking = parse_masking(c.string(j["masking"], path + ".masking")); });
  if (j.contains("fresnel")) wrap("fresnel", [&] { m.fresnel = parse_fresnel(c.string(j["fresnel"], path + ".fresnel")); });
  if (j.contains("alpha") && j.contains("roughness")) c.fail(path, "give alpha or roughness, not both");
  if (j.contains("alpha")) m.alpha_x = c.number(j["alpha"], path + ".alpha");
  if (j.contains("roughness")) {
    const double r = c.number(j["roughness"], path + ".roughness");
    m.alpha_x = r * r;
  }
  m.alpha_y = j.contains("alpha_y") ? c.number(j["alpha_y"], path + ".alpha_y") : m.alpha_x;
  if (j.contains("exponent")) m.exponent_x = m.exponent_y = c.number(j["exponent"], path + ".exponent");
  if (j.contains("nu")) m.exponent_x = c.number(j["nu"], path + ".nu");
  if (j.contains("nv")) m.exponent_y = c.number(j["nv"], path + ".nv");
  if (j.contains("f0")) m.f0 = c.triple(j["f0"], path + ".f0", true);
  if (j.contains("ior")) m.ior = c.number(j["ior"], path + ".ior");
  if (j.contains("eta")) m.eta = c.triple(j["eta"], path + ".eta", true);
  if (j.contains("k")) m.k = c.triple(j["k"], path + ".k", true);
  if (j.contains("diffuse")) m.diffuse = FACET_DIFFUSE_LAMBERT, m.diffuse_albedo = c.triple(j["diffuse"], path + ".diffuse", true);
  wrap("", [&] { validate(m); });
  return m;
}

uint64_t fnv1a(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char ch : s) h = (h ^ ch) * 1099511628211ull;
  return h;
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& name) {
  Ctx c{name};
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw std::runtime_error(fmt::format("{}: not valid JSON: {}", name, e.what()));
  }
  Scene s;
  s.source_hash = fmt::format("fnv1a64:{:016x}", fnv1a(text));
  const json& cam = c.need(j, "camera", "");
  if (cam.contains("matrix")) {
    const json& m = cam["matrix"];
    if (!m.is_array() || m.size() != 4) c.fail("camera.matrix", "expected 4 rows of 4 numbers");
    for (int r = 0; r < 4; ++r) {
      if (!m[r].is_array() || m[r].size() != 4) c.fail(fmt::format("camera.matrix[{}]", r), "expected 4 numbers");
      for (int k = 0; k < 4; ++k) s.camera_matrix[r][k] = c.number(m[r][k], fmt::format("camera.matrix[{}][{}]", r, k));
    }
    s.has_matrix = true;
    s.camera = {s.camera_matrix[0][3], s.camera_matrix[1][3], s.camera_matrix[2][3]};
    s.fov_deg = c.number(c.need(cam, "fov_deg", "camera"), "camera.fov_deg");
    if (!(s.fov_deg > 0 && s.fov_deg < 180)) c.fail("camera.fov_deg", "expected degrees in (0, 180)");
    if (cam.contains("position")) c.fail("camera", "give position or matrix, not both");
  } else {
    s.camera = c.triple(c.need(cam, "position", "camera"), "camera.position", false);
  }
  const json& lights = c.need(j, "lights", "");
  if (!lights.is_array() || lights.empty()) c.fail("lights", "expected a non-empty array");
  for (size_t i = 0; i < lights.size(); ++i) {
    const std::string p = fmt::format("lights[{}]", i);
    Light l;
    const std::string type = c.string(c.need(lights[i], "type", p), p + ".type");
    if (type == "directional") {
      l.vec = c.triple(c.need(lights[i], "direction", p), p + ".direction", false);
      const double len = std::sqrt(l.vec[0] * l.vec[0] + l.vec[1] * l.vec[1] + l.vec[2] * l.vec[2]);
      if (!(len > 0)) c.fail(p + ".direction", "expected a non-zero direction");
      for (double& v : l.vec) v /= len;
      l.rgb = c.triple(c.need(lights[i], "irradiance", p), p + ".irradiance", true);
    } else if (type == "point") {
      l.point = true;
      l.vec = c.triple(c.need(lights[i], "position", p), p + ".position", false);
      l.rgb = c.triple(c.need(lights[i], "intensity", p), p + ".intensity", true);
    } else {
      c.fail(p + ".type", fmt::format("'{}' is unknown; expected directional or point", type));
    }
    for (double v : l.rgb)
      if (v < 0) c.fail(p, "light power must be >= 0");
    s.lights.push_back(l);
  }
  const json& mats = c.need(j, "materials", "");
  if (!mats.is_object() || mats.empty()) c.fail("materials", "expected an object of material id → material");
  for (const auto& [key, value] : mats.items()) {
    char* end = nullptr;
    const long id = std::strtol(key.c_str(), &end, 10);
    if (key.empty() || *end || id < 1 || id > 65535) c.fail("materials." + key, "material ids are integers 1 to 65535");
    s.materials[int(id)] = parse_material(c, value, "materials." + key);
  }
  if (j.contains("channels")) {
    const json& ch = j["channels"];
    try {
      if (ch.contains("preset")) s.channels = channel_preset(c.string(ch["preset"], "channels.preset"));
      if (ch.contains("overrides"))
        for (const auto& [role, names] : ch["overrides"].items())
          apply_channel_override(s.channels, role + "=" + c.string(names, "channels.overrides." + role));
    } catch (const std::invalid_argument& e) {
      c.fail("channels", e.what());
    }
  }
  if (j.contains("output")) {
    const json& out = j["output"];
    if (!out.is_object()) c.fail("output", "expected an object");
    for (const auto& [k, v] : out.items()) {
      if (k == "float" || k == "aov") {
        if (!v.is_boolean()) c.fail("output." + k, "expected true or false");
        (k == "float" ? s.output.as_float : s.output.aov) = v.get<bool>();
      } else if (k == "compression") {
        s.output.compression = c.string(v, "output.compression");
      } else {
        c.fail("output." + k, "unknown field; expected float, compression, aov");
      }
    }
  }
  return s;
}

Scene read_scene(const std::filesystem::path& path) { return parse_scene(read_text_file(path), path.string()); }

}  // namespace facet
