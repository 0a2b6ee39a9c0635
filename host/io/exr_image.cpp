#include "io/exr_image.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "io/atomic_file.h"

namespace facet {

namespace {
bool is_dwa(const std::string& name) { return name == "dwaa" || name == "dwab"; }
}  // namespace

void check_exr_compression(const std::string& compression, const std::string& what) {
  static const std::vector<std::string> kNames = {"none", "rle", "zips", "zip", "piz", "pxr24", "b44", "b44a",
                                                  "dwaa", "dwab"};
  const auto colon = compression.find(':');
  std::string name = compression.substr(0, colon);
  for (auto& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  bool ok = std::find(kNames.begin(), kNames.end(), name) != kNames.end();
  if (ok && colon != std::string::npos) {
    const std::string level = compression.substr(colon + 1);
    char* end = nullptr;
    const double v = std::strtod(level.c_str(), &end);
    ok = is_dwa(name) && !level.empty() && *end == '\0' && v > 0 && std::isfinite(v);
  }
  if (ok) return;
  std::vector<std::string> expected;
  for (const auto& n : kNames) expected.push_back(is_dwa(n) ? n + "[:LEVEL]" : n);
  throw std::invalid_argument(fmt::format("{}'{}' is unknown; expected one of {} (LEVEL a number > 0)",
                                          what.empty() ? "" : what + " ", compression, fmt::join(expected, ", ")));
}

void write_exr(const std::filesystem::path& path, const Image& img, const ExrOptions& o) {
  check_exr_compression(o.compression);
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    auto out = OIIO::ImageOutput::create(tmp.string());
    if (!out) throw std::runtime_error(fmt::format("{}: cannot create an EXR writer: {}", path.string(), OIIO::geterror()));
    OIIO::ImageSpec spec(img.width, img.height, int(img.channels.size()),
                         o.half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT);
    spec.channelnames = img.channels;
    if (img.channels.size() == 4 && img.channels[3] == "A") spec.alpha_channel = 3;
    spec.attribute("compression", o.compression);
    spec.attribute("Software", "facet " FACET_VERSION);
    for (const auto& [k, v] : img.meta) spec.attribute(k, v);
    if (!out->open(tmp.string(), spec) || !out->write_image(OIIO::TypeDesc::FLOAT, img.pixels.data()) ||
        !out->close())
      throw std::runtime_error(fmt::format("{}: writing failed: {}", path.string(), out->geterror()));
  });
}

void write_preview(const std::filesystem::path& path, const Image& linear) {
  const int nc = std::min<int>(4, int(linear.channels.size()));
  std::vector<unsigned char> px(size_t(linear.width) * linear.height * nc);
  for (size_t i = 0; i < size_t(linear.width) * linear.height; ++i)
    for (int c = 0; c < nc; ++c) {
      float v = linear.pixels[i * linear.channels.size() + c];
      v = std::isfinite(v) ? std::min(std::max(v, 0.0f), 1.0f) : 0.0f;
      if (c < 3) v = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1 / 2.4f) - 0.055f;  // sRGB
      px[i * nc + c] = static_cast<unsigned char>(std::lround(v * 255));
    }
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    auto out = OIIO::ImageOutput::create(tmp.string());
    if (!out) throw std::runtime_error(fmt::format("{}: cannot create a writer: {}", path.string(), OIIO::geterror()));
    OIIO::ImageSpec spec(linear.width, linear.height, nc, OIIO::TypeDesc::UINT8);
    if (!out->open(tmp.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, px.data()) || !out->close())
      throw std::runtime_error(fmt::format("{}: writing failed: {}", path.string(), out->geterror()));
  });
}

Image read_exr(const std::filesystem::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw std::runtime_error(fmt::format("{}: cannot read: {}", path.string(), OIIO::geterror()));
  const OIIO::ImageSpec& spec = in->spec();
  Image img;
  img.width = spec.width;
  img.height = spec.height;
  img.channels = spec.channelnames;
  img.pixels.resize(size_t(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, img.pixels.data()))
    throw std::runtime_error(fmt::format("{}: reading failed: {}", path.string(), in->geterror()));
  for (const auto& a : spec.extra_attribs)
    if (a.type() == OIIO::TypeDesc::STRING) img.meta[a.name().string()] = a.get_string();
  return img;
}

std::map<std::string, std::string> read_exr_attributes(const std::filesystem::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw std::runtime_error(fmt::format("{}: cannot read: {}", path.string(), OIIO::geterror()));
  std::map<std::string, std::string> meta;
  for (const auto& a : in->spec().extra_attribs)
    if (a.type() == OIIO::TypeDesc::STRING) meta[a.name().string()] = a.get_string();
  return meta;
}

}  // namespace facet
