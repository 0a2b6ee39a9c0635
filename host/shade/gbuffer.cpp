#include "shade/gbuffer.h"

#include <stdexcept>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>
#include <fmt/ranges.h>

namespace facet {

const std::vector<RoleInfo>& roles() {
  static const std::vector<RoleInfo> r = {{Role::Normal, "normal", 3, true},
                                          {Role::Position, "position", 3, true},
                                          {Role::Material, "material", 1, false},
                                          {Role::Roughness, "roughness", 1, false},
                                          {Role::DiffuseColor, "diffuse", 3, false},
                                          {Role::SpecularColor, "specular", 3, false}};
  return r;
}

namespace {
std::vector<std::string> xyz(const std::string& layer) { return {layer + ".X", layer + ".Y", layer + ".Z"}; }
std::vector<std::string> rgb(const std::string& layer) { return {layer + ".R", layer + ".G", layer + ".B"}; }
}  // namespace

ChannelMap channel_preset(const std::string& name) {
  if (name == "blender")
    return {{Role::Normal, xyz("ViewLayer.Normal")},       {Role::Position, xyz("ViewLayer.Position")},
            {Role::Material, {"ViewLayer.IndexMA.X"}},    {Role::Roughness, {"ViewLayer.roughness.X"}},
            {Role::DiffuseColor, rgb("ViewLayer.DiffCol")}, {Role::SpecularColor, rgb("ViewLayer.GlossCol")}};
  if (name == "generic")
    return {{Role::Normal, xyz("N")},          {Role::Position, xyz("P")},
            {Role::Material, {"material.X"}},  {Role::Roughness, {"roughness.X"}},
            {Role::DiffuseColor, rgb("diffuse")}, {Role::SpecularColor, rgb("specular")}};
  if (name == "pbrt")
    return {{Role::Normal, xyz("N")}, {Role::Position, xyz("P")}, {Role::DiffuseColor, rgb("Albedo")}};
  throw std::invalid_argument(fmt::format("channel preset '{}' is unknown; expected blender, generic or pbrt", name));
}

void apply_channel_override(ChannelMap& map, const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos)
    throw std::invalid_argument(fmt::format("--channel '{}': expected ROLE=CHANNEL[,CHANNEL,...]", spec));
  const std::string role = spec.substr(0, eq);
  for (const auto& r : roles()) {
    if (role != r.name) continue;
    std::vector<std::string> names;
    size_t at = eq + 1;
    while (at <= spec.size()) {
      const size_t comma = spec.find(',', at);
      names.push_back(spec.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
      if (comma == std::string::npos) break;
      at = comma + 1;
    }
    if (int(names.size()) != r.components)
      throw std::invalid_argument(
          fmt::format("--channel '{}': role {} takes {} channel name(s)", spec, r.name, r.components));
    map[r.role] = names;
    return;
  }
  throw std::invalid_argument(fmt::format(
      "--channel '{}': role '{}' is unknown; expected normal, position, material, roughness, diffuse, specular", spec,
      role));
}

GBuffer read_gbuffer(const std::filesystem::path& path, const ChannelMap& map) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw std::runtime_error(fmt::format("{}: cannot read: {}", path.string(), OIIO::geterror()));
  // Where each channel name lives: (subimage, index).
  std::map<std::string, std::pair<int, int>> where;
  std::vector<std::string> found;
  GBuffer g;
  for (int sub = 0; in->seek_subimage(sub, 0); ++sub) {
    const OIIO::ImageSpec& spec = in->spec();
    if (sub == 0) g.width = spec.width, g.height = spec.height;
    if (spec.width != g.width || spec.height != g.height)
      throw std::runtime_error(fmt::format("{}: part {} is {}x{}, part 0 is {}x{}", path.string(), sub, spec.width,
                                           spec.height, g.width, g.height));
    for (int c = 0; c < spec.nchannels; ++c) {
      where.emplace(spec.channelnames[c], std::pair{sub, c});
      found.push_back(spec.channelnames[c]);
    }
  }
  for (const auto& r : roles()) {
    const auto it = map.find(r.role);
    if (it == map.end()) {
      if (r.required) throw std::runtime_error(fmt::format("{}: the channel map has no {} channels", path.string(), r.name));
      continue;
    }
    std::vector<std::vector<float>> planes;
    for (const auto& name : it->second) {
      const auto w = where.find(name);
      if (w == where.end()) {
        if (!r.required && planes.empty()) break;  // optional role absent: fine
        throw std::runtime_error(fmt::format("{}: channel {} ({} of role {}) is missing; the map expects {}; "
                                             "the file has: {}",
                                             path.string(), name, planes.size(), r.name, fmt::join(it->second, ", "),
                                             fmt::join(found, ", ")));
      }
      std::vector<float> plane(g.pixels());
      if (!in->read_image(w->second.first, 0, w->second.second, w->second.second + 1, OIIO::TypeDesc::FLOAT,
                          plane.data()))
        throw std::runtime_error(fmt::format("{}: reading channel {} failed: {}", path.string(), name, in->geterror()));
      planes.push_back(std::move(plane));
    }
    if (!planes.empty()) g.planes[r.role] = std::move(planes);
  }
  return g;
}

}  // namespace facet
