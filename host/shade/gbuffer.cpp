#include "shade/gbuffer.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>

// fmt before OpenImageIO: its headers bundle fmt header-only with exceptions off, and the weak
// copies of fmt::vformat that they would leave in this object replace libfmt's in every binary.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <OpenImageIO/imageio.h>

#include "core/field_error.h"
#include "core/memory.h"
#include "core/parse.h"
#include "io/image_input.h"

namespace facet {

const std::vector<RoleInfo>& roles() {
#define FACET_ROLE_INFO_(e, host, s, components) {Role::host, s, components, Role::host == Role::Normal},
  static const std::vector<RoleInfo> r = {FACET_ROLE_LIST(FACET_ROLE_INFO_)};
#undef FACET_ROLE_INFO_
  return r;
}

const char* role_name(Role r) { return roles()[size_t(r)].name; }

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

// "[x0, x1) x [y0, y1)" of a data window, for messages.
std::string window_text(int width, int height, const PixelWindow& w) {
  return fmt::format("[{}, {}) x [{}, {})", w.x, w.x + width, w.y, w.y + height);
}

// One file's channels of interest, read by name from whichever part holds them.
struct FileChannels {
  std::string path;
  int width = 0, height = 0;
  PixelWindow window;
  std::vector<std::string> names;                     // every channel of the file
  std::map<std::string, std::vector<float>> planes;   // the wanted ones it has
};

// Reads the wanted channels of one part. Each read_image or read_scanlines call decodes every
// compressed block it touches in full (a ZIP block holds all channels of 16 scanlines), so the
// part is read once, in bands of scanlines covering the range of wanted channels, and each band
// is split into the planes: one decode per block, and only a band's worth of other channels in
// memory. Tiled parts are read whole over the same channel range.
void read_part(OIIO::ImageInput& in, int sub, const std::string& path, const std::vector<int>& chans,
               std::vector<std::vector<float>*>& planes) {
  const OIIO::ImageSpec& spec = in.spec();
  const int c0 = *std::min_element(chans.begin(), chans.end()), c1 = *std::max_element(chans.begin(), chans.end()) + 1;
  const size_t width = size_t(spec.width), span = size_t(c1 - c0);
  const int band = spec.tile_width > 0 ? spec.height : 256;  // a multiple of ZIP's 16 and PIZ's 32 scanlines
  std::vector<float> buf(width * size_t(std::min(band, spec.height)) * span);
  for (int y0 = 0; y0 < spec.height; y0 += band) {
    const int y1 = std::min(spec.height, y0 + band);
    const bool ok = spec.tile_width > 0
                        ? in.read_image(sub, 0, c0, c1, OIIO::TypeDesc::FLOAT, buf.data())
                        : in.read_scanlines(sub, 0, spec.y + y0, spec.y + y1, 0, c0, c1, OIIO::TypeDesc::FLOAT, buf.data());
    if (!ok)
      throw std::runtime_error(fmt::format("{}: reading part {} failed: {}", path, sub, in.geterror()));
    // Pixel by pixel, so that the band is read in order once (not once per plane, strided).
    const size_t count = size_t(y1 - y0) * width, off = size_t(y0) * width;
    std::vector<float*> dst(chans.size());
    for (size_t k = 0; k < chans.size(); ++k) dst[k] = planes[k]->data() + off;
    for (size_t i = 0; i < count; ++i) {
      const float* px = buf.data() + i * span - c0;
      for (size_t k = 0; k < chans.size(); ++k) dst[k][i] = px[chans[k]];
    }
  }
}

// `budget` is what the planes of this file may take (SIZE_MAX: no bound); it shrinks by what they
// take, down to 0, which admits nothing more.
FileChannels read_channels(const std::filesystem::path& path, const std::vector<std::string>& wanted, size_t& budget) {
  FileChannels f;
  f.path = path.string();
  auto in = open_image(path, ImageFormat::OpenExr, budget);
  for (int sub = 0; in->seek_subimage(sub, 0); ++sub) {
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.deep)
      throw std::runtime_error(fmt::format("{}: part {} is a deep image; facet shades flat G-buffers (flatten it "
                                           "first, e.g. oiiotool {} --flatten -o flat.exr)",
                                           f.path, sub, f.path));
    const PixelWindow w{spec.x, spec.y, spec.full_x, spec.full_y, spec.full_width, spec.full_height};
    if (sub == 0) f.width = spec.width, f.height = spec.height, f.window = w;
    if (spec.width != f.width || spec.height != f.height)
      throw std::runtime_error(fmt::format("{}: part {} is {}x{}, part 0 is {}x{}", f.path, sub, spec.width,
                                           spec.height, f.width, f.height));
    // Parts are joined pixel by pixel: only parts over the same pixels can be.
    if (!(w == f.window))
      throw std::runtime_error(fmt::format("{}: part {} covers pixels {} and part 0 {}: facet joins parts over the "
                                           "same data window only",
                                           f.path, sub, window_text(spec.width, spec.height, w),
                                           window_text(f.width, f.height, f.window)));
    std::vector<int> chans;
    for (int c = 0; c < spec.nchannels; ++c) {
      const std::string& name = spec.channelnames[c];
      f.names.push_back(name);
      if (std::find(wanted.begin(), wanted.end(), name) == wanted.end() || f.planes.count(name)) continue;
      if (std::find_if(chans.begin(), chans.end(), [&](int k) { return spec.channelnames[k] == name; }) == chans.end())
        chans.push_back(c);
    }
    if (chans.empty()) continue;
    // Checked against the header before any allocation (a small file may declare a huge image).
    const double need = double(spec.width) * double(spec.height) * double(chans.size()) * sizeof(float);
    if (need > double(budget))
      throw OverBudget(fmt::format("{}: declares {}x{} pixels; its {} wanted channels need {} decoded, over "
                                   "the memory budget of {} left for this frame",
                                           f.path, spec.width, spec.height, chans.size(), format_bytes(need),
                                           format_bytes(double(budget))));
    budget -= size_t(need);
    std::vector<std::vector<float>*> planes;
    for (int c : chans)
      planes.push_back(&f.planes.emplace(spec.channelnames[c], std::vector<float>(size_t(f.width) * f.height)).first->second);
    read_part(*in, sub, f.path, chans, planes);
    // OpenImageIO converts integer channels to float normalized (id 4 of a UINT channel would
    // read as 9.3e-10); read those again as UINT and take their values (exact up to 2^24).
    for (size_t k = 0; k < chans.size(); ++k) {
      if (spec.channelformat(chans[k]).basetype != OIIO::TypeDesc::UINT) continue;
      std::vector<uint32_t> u(planes[k]->size());
      if (!in->read_image(sub, 0, chans[k], chans[k] + 1, OIIO::TypeDesc::UINT, u.data()))
        throw std::runtime_error(fmt::format("{}: reading channel {} failed: {}", f.path, spec.channelnames[chans[k]],
                                             in->geterror()));
      std::transform(u.begin(), u.end(), planes[k]->begin(), [](uint32_t v) { return float(v); });
    }
  }
  return f;
}

}  // namespace

GBuffer read_gbuffer(const std::vector<std::filesystem::path>& paths, const ChannelMap& map, size_t max_bytes) {
  std::vector<std::string> wanted;
  for (const auto& [role, names] : map.names) wanted.insert(wanted.end(), names.begin(), names.end());
  std::vector<FileChannels> files;
  size_t budget = max_bytes ? max_bytes : SIZE_MAX;
  for (const auto& p : paths) {
    files.push_back(read_channels(p, wanted, budget));
    if (files.back().width != files.front().width || files.back().height != files.front().height)
      throw std::runtime_error(fmt::format("{} is {}x{} but {} is {}x{}: per-pass files must match in size",
                                           files.back().path, files.back().width, files.back().height,
                                           files.front().path, files.front().width, files.front().height));
    if (!(files.back().window == files.front().window))
      throw std::runtime_error(fmt::format("{} covers pixels {} but {} covers {}: per-pass files must cover the same "
                                           "data window",
                                           files.back().path, window_text(files.back().width, files.back().height, files.back().window),
                                           files.front().path, window_text(files.front().width, files.front().height, files.front().window)));
  }
  GBuffer g;
  g.width = files.front().width, g.height = files.front().height;
  g.window = files.front().window;
  std::vector<std::string> found;
  for (const auto& f : files) found.insert(found.end(), f.names.begin(), f.names.end());
  const std::string where = paths.size() == 1 ? paths[0].string() : fmt::format("{} (+{} files)", paths[0].string(), paths.size() - 1);
  std::map<std::string, int> uses;
  for (const auto& [role, names] : map.names)
    for (const auto& name : names) ++uses[name];
  for (const auto& r : roles()) {
    const auto it = map.names.find(r.role);
    if (it == map.names.end()) {
      if (r.required) throw std::runtime_error(fmt::format("{}: the channel map has no {} channels", where, r.name));
      continue;
    }
    auto find_plane = [&](const std::string& name) -> std::vector<float>* {
      for (auto& f : files)
        if (auto p = f.planes.find(name); p != f.planes.end()) return &p->second;
      return nullptr;
    };
    const bool overridden = map.overridden.count(r.role) > 0;
    // A preset's optional role is absent as a whole or present as a whole: one with only some of
    // its channels is an error naming the missing one (never dropped without a word).
    if (!r.required && !overridden &&
        std::none_of(it->second.begin(), it->second.end(), [&](const std::string& n) { return find_plane(n); })) {
      if (r.role == Role::Material)
        g.warnings.push_back(fmt::format("{}: no material channel ({}): every pixel is shaded as material 1", where,
                                         fmt::join(it->second, ", ")));
      continue;
    }
    std::vector<std::vector<float>> planes;
    for (const auto& name : it->second) {
      std::vector<float>* plane = find_plane(name);
      if (!plane) {
        throw std::runtime_error(fmt::format("{}: channel {} (role {}{}) is missing; the map expects {}; found: {}",
                                             where, name, r.name, overridden ? ", from an override" : "",
                                             fmt::join(it->second, ", "), fmt::join(found, ", ")));
      }
      // Moved on its last use (a channel may serve two roles): a 1080p plane is 8 MB.
      if (--uses[name] == 0) planes.push_back(std::move(*plane));
      else planes.push_back(*plane);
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

GBuffer read_gbuffer(const std::filesystem::path& path, const ChannelMap& map, size_t max_bytes) {
  return read_gbuffer(std::vector<std::filesystem::path>{path}, map, max_bytes);
}

}  // namespace facet
