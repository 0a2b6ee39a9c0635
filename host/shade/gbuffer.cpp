#include "shade/gbuffer.h"

#include <algorithm>
#include <stdexcept>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/field_error.h"
#include "core/parse.h"

namespace facet {

const std::vector<RoleInfo>& roles() {
#define FACET_ROLE_INFO_(e, host, s, components) {Role::host, s, components, Role::host == Role::Normal},
  static const std::vector<RoleInfo> r = {FACET_ROLE_LIST(FACET_ROLE_INFO_)};
#undef FACET_ROLE_INFO_
  return r;
}

namespace {
std::vector<std::string> xyz(const std::string& layer) { return {layer + ".X", layer + ".Y", layer + ".Z"}; }
std::vector<std::string> rgb(const std::string& layer) { return {layer + ".R", layer + ".G", layer + ".B"}; }
}  // namespace

ChannelMap channel_preset(const std::string& name) {
  ChannelMap m;
  if (name == "blender")
    m.names = {{Role::Normal, xyz("ViewLayer.Normal")},       {Role::Position, xyz("ViewLayer.Position")},
               {Role::Material, {"ViewLayer.IndexMA.X"}},    {Role::Roughness, {"ViewLayer.roughness.X"}},
               {Role::DiffuseColor, rgb("ViewLayer.DiffCol")}, {Role::SpecularColor, rgb("ViewLayer.GlossCol")},
               {Role::Depth, {"ViewLayer.Depth.Z"}}};
  else if (name == "generic")
    m.names = {{Role::Normal, xyz("N")},          {Role::Position, xyz("P")},
               {Role::Material, {"material.X"}},  {Role::Roughness, {"roughness.X"}},
               {Role::DiffuseColor, rgb("diffuse")}, {Role::SpecularColor, rgb("specular")},
               {Role::Depth, {"depth.Z"}}, {Role::View, xyz("view")}, {Role::BaseColor, rgb("base")},
               {Role::Metallic, {"metallic.X"}}, {Role::Anisotropy, {"anisotropy.X"}}, {Role::Tangent, xyz("T")}};
  else if (name == "pbrt")
    m.names = {{Role::Normal, xyz("N")}, {Role::Position, xyz("P")}, {Role::DiffuseColor, rgb("Albedo")}};
  else
    throw std::invalid_argument(fmt::format("channel preset '{}' is unknown; expected blender, generic or pbrt", name));
  return m;
}

void override_channels(ChannelMap& map, const std::string& role, const std::string& channels) {
  for (const auto& r : roles()) {
    if (role != r.name) continue;
    const std::vector<std::string> names = split(channels, ',');
    if (int(names.size()) != r.components)
      throw std::invalid_argument(
          fmt::format("role {} takes {} channel name{}", r.name, r.components, r.components == 1 ? "" : "s"));
    if (std::find(names.begin(), names.end(), "") != names.end())
      throw std::invalid_argument("a channel name is empty");
    map.names[r.role] = names;
    map.overridden.insert(r.role);
    return;
  }
  std::vector<std::string> known;
  for (const auto& r : roles()) known.push_back(r.name);
  throw std::invalid_argument(fmt::format("role '{}' is unknown; expected {}", role, fmt::join(known, ", ")));
}

void apply_channel_override(ChannelMap& map, const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos)
    throw FieldError("channel override", fmt::format("'{}': expected ROLE=CHANNEL[,CHANNEL,...]", spec));
  try {
    override_channels(map, spec.substr(0, eq), spec.substr(eq + 1));
  } catch (const std::invalid_argument& e) {
    throw FieldError("channel override", fmt::format("'{}': {}", spec, e.what()));
  }
}

namespace {

// One file's channels of interest, read by name from whichever part holds them.
struct FileChannels {
  std::string path;
  int width = 0, height = 0;
  std::vector<std::string> names;                     // every channel of the file
  std::map<std::string, std::vector<float>> planes;   // the wanted ones it has
};

FileChannels read_channels(const std::filesystem::path& path, const std::vector<std::string>& wanted) {
  FileChannels f;
  f.path = path.string();
  auto in = OIIO::ImageInput::open(f.path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot read: {}", f.path, OIIO::geterror()));
  for (int sub = 0; in->seek_subimage(sub, 0); ++sub) {
    const OIIO::ImageSpec& spec = in->spec();
    if (sub == 0) f.width = spec.width, f.height = spec.height;
    if (spec.width != f.width || spec.height != f.height)
      throw std::runtime_error(fmt::format("{}: part {} is {}x{}, part 0 is {}x{}", f.path, sub, spec.width,
                                           spec.height, f.width, f.height));
    for (int c = 0; c < spec.nchannels; ++c) {
      const std::string& name = spec.channelnames[c];
      f.names.push_back(name);
      if (std::find(wanted.begin(), wanted.end(), name) == wanted.end() || f.planes.count(name)) continue;
      std::vector<float> plane(size_t(f.width) * f.height);
      if (!in->read_image(sub, 0, c, c + 1, OIIO::TypeDesc::FLOAT, plane.data()))
        throw std::runtime_error(fmt::format("{}: reading channel {} failed: {}", f.path, name, in->geterror()));
      f.planes.emplace(name, std::move(plane));
    }
  }
  return f;
}

}  // namespace

GBuffer read_gbuffer(const std::vector<std::filesystem::path>& paths, const ChannelMap& map) {
  std::vector<std::string> wanted;
  for (const auto& [role, names] : map.names) wanted.insert(wanted.end(), names.begin(), names.end());
  std::vector<FileChannels> files;
  for (const auto& p : paths) {
    files.push_back(read_channels(p, wanted));
    if (files.back().width != files.front().width || files.back().height != files.front().height)
      throw std::runtime_error(fmt::format("{} is {}x{} but {} is {}x{}: per-pass files must match in size",
                                           files.back().path, files.back().width, files.back().height,
                                           files.front().path, files.front().width, files.front().height));
  }
  GBuffer g;
  g.width = files.front().width, g.height = files.front().height;
  std::vector<std::string> found;
  for (const auto& f : files) found.insert(found.end(), f.names.begin(), f.names.end());
  const std::string where = paths.size() == 1 ? paths[0].string() : fmt::format("{} (+{} files)", paths[0].string(), paths.size() - 1);
  for (const auto& r : roles()) {
    const auto it = map.names.find(r.role);
    if (it == map.names.end()) {
      if (r.required) throw std::runtime_error(fmt::format("{}: the channel map has no {} channels", where, r.name));
      continue;
    }
    std::vector<std::vector<float>> planes;
    for (const auto& name : it->second) {
      const std::vector<float>* plane = nullptr;
      for (const auto& f : files)
        if (auto p = f.planes.find(name); p != f.planes.end()) {
          plane = &p->second;
          break;
        }
      if (!plane) {
        const bool overridden = map.overridden.count(r.role) > 0;
        if (!r.required && !overridden && planes.empty()) break;  // a preset's optional role that is absent: fine
        throw std::runtime_error(fmt::format("{}: channel {} (role {}{}) is missing; the map expects {}; found: {}",
                                             where, name, r.name, overridden ? ", from an override" : "",
                                             fmt::join(it->second, ", "), fmt::join(found, ", ")));
      }
      planes.push_back(*plane);
    }
    if (!planes.empty()) g.planes[r.role] = std::move(planes);
  }
  if (!g.has(Role::Position) && !g.has(Role::Depth) && !g.has(Role::View)) {
    const auto it = map.names.find(Role::Position);
    throw std::runtime_error(fmt::format("{}: no position channels ({}), depth or view direction; found: {}", where,
                                         it == map.names.end() ? std::string("none mapped") : fmt::format("{}", fmt::join(it->second, ", ")),
                                         fmt::join(found, ", ")));
  }
  return g;
}

GBuffer read_gbuffer(const std::filesystem::path& path, const ChannelMap& map) {
  return read_gbuffer(std::vector<std::filesystem::path>{path}, map);
}

}  // namespace facet
