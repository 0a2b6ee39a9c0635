#include "shade/scene.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "core/field_error.h"
#include "core/hash.h"
#include "core/parse.h"
#include "model/fields.h"
#include "shade/lights.h"
#include "io/exr_image.h"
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
  const json& object(const json& j, const std::string& path) const {
    if (!j.is_object()) fail(path, "expected an object");
    return j;
  }
  // Rejects keys outside `known`, listing them: a misspelt field must not pass silently.
  void only(const json& j, const std::string& path, std::initializer_list<const char*> known) const {
    for (const auto& item : j.items()) {
      const std::string& k = item.key();  // not a structured binding: clang 15 cannot capture one
      if (std::find_if(known.begin(), known.end(), [&](const char* s) { return k == s; }) == known.end())
        fail(path.empty() ? k : path + "." + k, fmt::format("unknown field; expected {}", fmt::join(known, ", ")));
    }
  }
  // Coordinates and light powers stay finite in the float kernels.
  void in_range(double v, double lo, double hi, const std::string& path) const {
    if (!(v >= lo && v <= hi)) fail(path, fmt::format("{} is out of range: expected a value in [{:g}, {:g}]", v, lo, hi));
  }
  std::array<double, 3> point(const json& j, const std::string& path) const {
    const auto p = triple(j, path, false);
    for (int i = 0; i < 3; ++i) in_range(p[i], -kFar, kFar, fmt::format("{}[{}]", path, i));
    return p;
  }
  std::array<double, 3> direction(const json& j, const std::string& path) const {
    const auto d = triple(j, path, false);
    glm::dvec3 u;
    if (!unit_direction({d[0], d[1], d[2]}, u)) fail(path, "expected a non-zero direction");
    return {u.x, u.y, u.z};
  }
  static constexpr double kFar = 1e30;
};

// A "materials" entry: its fields by type (an error names the field's path), then the rules of
// build_material, whose errors name the field under path.
Material parse_material(const Ctx& c, const json& j, const std::string& path) {
  if (!j.is_object()) c.fail(path, "expected an object");
  c.only(j, path, {"ndf", "masking", "fresnel", "alpha", "roughness", "alpha_y", "exponent", "nu", "nv", "f0", "ior",
                   "eta", "k", "diffuse", "compensate"});
  MaterialFields f;
  auto at = [&](const char* key) { return path + "." + key; };
  f.ndf = c.string(c.need(j, "ndf", path), at("ndf"));
  for (auto [key, field] : {std::pair{"masking", &f.masking}, {"fresnel", &f.fresnel}})
    if (j.contains(key)) *field = c.string(j[key], at(key));
  for (auto [key, field] : {std::pair{"alpha", &f.alpha}, {"roughness", &f.roughness}, {"alpha_y", &f.alpha_y},
                            {"exponent", &f.exponent}, {"nu", &f.nu}, {"nv", &f.nv}, {"ior", &f.ior}})
    if (j.contains(key)) *field = c.number(j[key], at(key));
  for (auto [key, field] : {std::pair{"f0", &f.f0}, {"eta", &f.eta}, {"k", &f.k}, {"diffuse", &f.diffuse}})
    if (j.contains(key)) *field = c.triple(j[key], at(key), true);
  if (j.contains("compensate")) {
    if (!j["compensate"].is_boolean()) c.fail(at("compensate"), "expected true or false");
    f.compensate = j["compensate"].get<bool>();
  }
  try {
    return build_material(f);
  } catch (const ParameterError& e) {
    c.fail(path + "." + e.field + (e.component >= 0 ? fmt::format("[{}]", e.component) : ""), e.problem());
  } catch (const FieldConflict& e) {
    c.fail(path, e.what());
  } catch (const FieldError& e) {
    c.fail(path + "." + e.field, e.detail);
  }
}

// A "lights" entry: its type's fields by FACET_LIGHT_TYPE_LIST (the place, then the power).
Light parse_light(const Ctx& c, const json& j, const std::string& path) {
  c.object(j, path);
  const std::string name = c.string(c.need(j, "type", path), path + ".type");
  const std::optional<facet_light_type> type = light_type_named(name);
  if (!type) c.fail(path + ".type", fmt::format("'{}' is unknown; expected {}", name, fmt::join(light_type_names(), " or ")));
  const bool positioned = light_needs_position(*type);
  const char* place = positioned ? "position" : "direction";
  const char* power = light_power_name(*type);
  if (*type == FACET_LIGHT_SPOT)
    c.only(j, path, {"type", place, power, "points_to", "direction", "spot_size", "spot_blend"});
  else
    c.only(j, path, {"type", place, power});
  Light l;
  l.type = *type;
  const json& v = c.need(j, place, path);
  l.vec = positioned ? c.point(v, path + "." + place) : c.direction(v, path + "." + place);
  l.rgb = c.triple(c.need(j, power, path), path + "." + power, true);
  for (int k = 0; k < 3; ++k) c.in_range(l.rgb[k], 0, Ctx::kFar, fmt::format("{}.{}[{}]", path, power, k));
  if (*type == FACET_LIGHT_SPOT) {
    if (j.contains("points_to") == j.contains("direction"))
      c.fail(path, "a spot needs exactly one of points_to (a point on its axis) and direction (its axis)");
    if (j.contains("direction")) {
      l.axis = c.direction(j["direction"], path + ".direction");
    } else {
      const auto to = c.point(j["points_to"], path + ".points_to");
      l.axis = c.direction(json::array({to[0] - l.vec[0], to[1] - l.vec[1], to[2] - l.vec[2]}), path + ".points_to");
    }
    if (j.contains("spot_size")) {
      l.spot_size = c.number(j["spot_size"], path + ".spot_size");
      // Blender's range: a narrower cone is below what the float kernels' cosines resolve.
      if (!(l.spot_size >= M_PI / 180 && l.spot_size <= M_PI))
        c.fail(path + ".spot_size", fmt::format("{} is out of range: expected the cone's full angle in radians, "
                                                "in [0.0174533, 3.14159] (1° to 180°)",
                                                l.spot_size));
    }
    if (j.contains("spot_blend")) {
      l.spot_blend = c.number(j["spot_blend"], path + ".spot_blend");
      c.in_range(l.spot_blend, 0, 1, path + ".spot_blend");
    }
  }
  return l;
}

// Finds a key given twice in one object (nlohmann's DOM keeps the last silently). A SAX pass of
// its own, not a parser callback: the callback parser scans an object's members for a discarded
// one each time a member object ends, which made 65,535 materials a quadratic 76 s.
struct DuplicateKeys : nlohmann::json_sax<json> {
  struct Open {
    bool array;
    std::string name;  // the key it is the value of ("" for an array's elements)
    std::set<std::string> keys;
  };
  const std::string& file;
  std::vector<Open> open;
  std::string last_key;
  explicit DuplicateKeys(const std::string& f) : file(f) {}
  bool start(bool array) {
    const bool in_array = !open.empty() && open.back().array;
    open.push_back({array, in_array ? "" : last_key, {}});
    return true;
  }
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return start(false); }
  bool start_array(std::size_t) override { return start(true); }
  bool end_object() override { return open.pop_back(), true; }
  bool end_array() override { return open.pop_back(), true; }
  bool key(string_t& k) override {
    last_key = k;
    if (!open.back().keys.insert(k).second) {
      std::string where;
      for (size_t i = 1; i < open.size(); ++i)
        if (!open[i].name.empty()) where += open[i].name + ".";
      throw std::runtime_error(fmt::format("{}: {}{} appears twice; each key may be given once", file, where, k));
    }
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
    throw std::runtime_error(fmt::format("{}: not valid JSON: {}", file, e.what()));
  }
};

}  // namespace

// JSON that means one thing: UTF-8 only (utf8_text), and no key twice in one object.
json parse_json_once(const std::string& raw, const std::string& name) {
  const std::string text = utf8_text(raw, name);
  DuplicateKeys check(name);
  json::sax_parse(text, &check);
  try {
    return json::parse(text);
  } catch (const json::exception& e) {  // numbers beyond double (1e400)
    throw std::runtime_error(fmt::format("{}: not valid JSON: {}", name, e.what()));
  }
}

Material parse_material_json(const std::string& text, const std::string& name, const std::string& path) {
  return parse_material(Ctx{name}, parse_json_once(text, name), path);
}

Scene parse_scene(const std::string& text, const std::string& name) {
  Ctx c{name};
  const json j = parse_json_once(text, name);
  c.object(j, "(top level)");
  c.only(j, "", {"camera", "lights", "materials", "channels", "output", "environment"});
  Scene s;
  s.source_hash = fmt::format("fnv1a64:{:016x}", fnv1a(text));
  const json& cam = c.object(c.need(j, "camera", ""), "camera");
  c.only(cam, "camera", {"position", "matrix", "fov_deg"});
  if (cam.contains("fov_deg")) {
    s.fov_deg = c.number(cam["fov_deg"], "camera.fov_deg");
    if (!(s.fov_deg > 0 && s.fov_deg < 180))
      c.fail("camera.fov_deg", fmt::format("{} is out of range: expected degrees in (0, 180)", s.fov_deg));
  }
  if (cam.contains("matrix")) {
    const json& m = cam["matrix"];
    if (!m.is_array() || m.size() != 4) c.fail("camera.matrix", "expected 4 rows of 4 numbers");
    for (int r = 0; r < 4; ++r) {
      if (!m[r].is_array() || m[r].size() != 4) c.fail(fmt::format("camera.matrix[{}]", r), "expected 4 numbers");
      for (int k = 0; k < 4; ++k) {
        const std::string at = fmt::format("camera.matrix[{}][{}]", r, k);
        s.camera_matrix[r][k] = c.number(m[r][k], at);
        c.in_range(s.camera_matrix[r][k], -Ctx::kFar, Ctx::kFar, at);
      }
    }
    const auto& M = s.camera_matrix;
    if (M[3][0] != 0 || M[3][1] != 0 || M[3][2] != 0 || M[3][3] != 1)
      c.fail("camera.matrix[3]", "expected [0, 0, 0, 1]: an affine world-from-camera matrix");
    const double det = M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
                       M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
    if (!(std::abs(det) > 1e-12)) c.fail("camera.matrix", fmt::format("its 3x3 part is singular (determinant {:g})", det));
    s.has_matrix = true;
    s.camera = {M[0][3], M[1][3], M[2][3]};
    c.need(cam, "fov_deg", "camera");
    if (cam.contains("position")) c.fail("camera", "give position or matrix, not both");
  } else {
    s.camera = c.point(c.need(cam, "position", "camera"), "camera.position");
  }
  if (j.contains("environment")) {
    const json& e = c.object(j["environment"], "environment");
    c.only(e, "environment", {"map", "intensity", "rotation_deg"});
    const std::string map = c.string(c.need(e, "map", "environment"), "environment.map");
    if (map.empty()) c.fail("environment.map", "expected the path of an equirectangular EXR");
    const std::filesystem::path p(map);
    s.environment.map = p.is_absolute() ? p : std::filesystem::path(name).parent_path() / p;
    if (e.contains("intensity")) {
      s.environment.intensity = c.number(e["intensity"], "environment.intensity");
      c.in_range(s.environment.intensity, 0, Ctx::kFar, "environment.intensity");
    }
    if (e.contains("rotation_deg")) {
      s.environment.rotation_deg = c.number(e["rotation_deg"], "environment.rotation_deg");
      c.in_range(s.environment.rotation_deg, -360, 360, "environment.rotation_deg");
    }
    s.has_environment = true;
  }
  static const json kNoLights = json::array();
  const json& lights = s.has_environment && !j.contains("lights") ? kNoLights : c.need(j, "lights", "");
  if (!lights.is_array() || (lights.empty() && !s.has_environment))
    c.fail("lights", s.has_environment ? "expected an array" : "expected a non-empty array (or give an environment)");
  for (size_t i = 0; i < lights.size(); ++i) s.lights.push_back(parse_light(c, lights[i], fmt::format("lights[{}]", i)));
  const json& mats = c.need(j, "materials", "");
  if (!mats.is_object() || mats.empty()) c.fail("materials", "expected an object of material id → material");
  std::map<long, std::string> id_keys;
  for (const auto& [key, value] : mats.items()) {
    char* end = nullptr;
    const long id = std::strtol(key.c_str(), &end, 10);
    if (key.empty() || *end || id < 1 || id > 65535 || !std::isdigit(static_cast<unsigned char>(key[0])))
      c.fail("materials." + key, "material ids are integers 1 to 65535");
    if (auto [it, fresh] = id_keys.emplace(id, key); !fresh)  // "1" and "01" are one id
      c.fail("materials." + key, fmt::format("is the same material id as materials.{} ({}); each id may be given once",
                                             it->second, id));
    s.materials[int(id)] = parse_material(c, value, "materials." + key);
  }
  if (j.contains("channels")) {
    const json& ch = c.object(j["channels"], "channels");
    c.only(ch, "channels", {"preset", "overrides"});
    if (ch.contains("overrides")) c.object(ch["overrides"], "channels.overrides");
    if (ch.contains("preset")) {
      const std::string preset = c.string(ch["preset"], "channels.preset");
      try {
        s.channels = channel_preset(preset);
      } catch (const std::invalid_argument& e) {
        c.fail("channels.preset", e.what());
      }
    }
    if (ch.contains("overrides"))
      for (const auto& [role, value] : ch["overrides"].items()) {
        const std::string path = "channels.overrides." + role, names = c.string(value, path);
        try {
          override_channels(s.channels, role, names);
        } catch (const std::invalid_argument& e) {
          c.fail(path, fmt::format("'{}': {}", names, e.what()));
        }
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
        try {
          check_exr_compression(s.output.compression, "");
        } catch (const std::invalid_argument& e) {
          c.fail("output.compression", e.what());
        }
      } else {
        c.fail("output." + k, "unknown field; expected float, compression, aov");
      }
    }
  }
  return s;
}

Scene read_scene(const std::filesystem::path& path) {
  Scene s = parse_scene(read_text_file(path), path.string());
  s.source = path;
  return s;
}

}  // namespace facet
