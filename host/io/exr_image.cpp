#include "io/exr_image.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cctype>
#include <cmath>
#include <stdexcept>

// fmt before OpenImageIO: its headers bundle fmt header-only with exceptions off, and the weak
// copies of fmt::vformat that they would leave in this object replace libfmt's in every binary.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <OpenImageIO/imageio.h>

#include "core/hash.h"
#include "io/atomic_file.h"
#include "io/image_input.h"

namespace facet {

namespace {
bool is_dwa(const std::string& name) { return name == "dwaa" || name == "dwab"; }

// FNV-1a of the pixels as a reader decodes them to float (rounded to half first for a HALF
// file), channel by channel in the order of their names: OpenEXR stores channels sorted by name,
// and a reader may give them in another order than they were written.
std::string pixel_checksum(const std::vector<float>& px, const std::vector<std::string>& channels, bool half) {
  const size_t nc = channels.size(), n = nc ? px.size() / nc : 0;
  std::vector<size_t> order(nc);
  for (size_t c = 0; c < nc; ++c) order[c] = c;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return channels[a] < channels[b]; });
  uint64_t h = 1469598103934665603ull;
  std::array<float, 4096> buf, rounded;
  std::array<uint16_t, 4096> halves;
  for (size_t c : order) {
    h = fnv1a(channels[c], h);
    for (size_t i = 0; i < n; i += buf.size()) {
      const size_t m = std::min(buf.size(), n - i);
      for (size_t j = 0; j < m; ++j) buf[j] = px[(i + j) * nc + c];
      const float* v = buf.data();
      if (half) {  // OpenImageIO's conversions, as its EXR writer makes them
        OIIO::convert_pixel_values(OIIO::TypeDesc::FLOAT, buf.data(), OIIO::TypeDesc::HALF, halves.data(), int(m));
        OIIO::convert_pixel_values(OIIO::TypeDesc::HALF, halves.data(), OIIO::TypeDesc::FLOAT, rounded.data(), int(m));
        v = rounded.data();
      }
      h = fnv1a_words(v, m * sizeof(float), h);
    }
  }
  return fmt::format("fnv1a64w:{:016x}", h);
}

constexpr const char* kChecksum = "facet:pixel_checksum";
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

void write_exr_to(const std::filesystem::path& file, const Image& img, const ExrOptions& o,
                  const std::filesystem::path& named) {
  check_exr_compression(o.compression);
  // By format name, not by the file's extension: a temporary for a stream (-, /dev/null) has none.
  auto out = OIIO::ImageOutput::create("openexr");
  if (!out) throw std::runtime_error(fmt::format("{}: cannot create an EXR writer: {}", named.string(), OIIO::geterror()));
  OIIO::ImageSpec spec(img.width, img.height, int(img.channels.size()),
                       o.half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT);
  spec.channelnames = img.channels;
  if (img.channels.size() == 4 && img.channels[3] == "A") spec.alpha_channel = 3;
  spec.x = img.window.x, spec.y = img.window.y;
  if (img.window.full_width > 0) {
    spec.full_x = img.window.full_x, spec.full_y = img.window.full_y;
    spec.full_width = img.window.full_width, spec.full_height = img.window.full_height;
  } else {
    spec.full_x = spec.x, spec.full_y = spec.y, spec.full_width = spec.width, spec.full_height = spec.height;
  }
  spec.attribute("compression", o.compression);
  spec.attribute("Software", "facet " FACET_VERSION);
  for (const auto& [k, v] : img.meta) spec.attribute(k, v);
  spec.attribute(kChecksum, pixel_checksum(img.pixels, img.channels, o.half));
  if (!out->open(file.string(), spec) || !out->write_image(OIIO::TypeDesc::FLOAT, img.pixels.data()) ||
      !out->close())
    throw std::runtime_error(fmt::format("{}: writing failed: {}", named.string(), out->geterror()));
}

void check_exr_output_name(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".exr" || resolve_output(path).stream) return;
  throw std::invalid_argument(fmt::format("{}: facet writes images as OpenEXR; name a .exr file (an 8-bit format "
                                          "would hold the linear values clipped to [0, 1])",
                                          path.string()));
}

void write_exr(const std::filesystem::path& path, const Image& img, const ExrOptions& o) {
  check_exr_output_name(path);
  check_exr_compression(o.compression);
  write_atomically(path, [&](const std::filesystem::path& tmp) { write_exr_to(tmp, img, o, path); });
}

size_t write_preview(const std::filesystem::path& path, const Image& linear) {
  const int nc = std::min<int>(4, int(linear.channels.size()));
  std::vector<unsigned char> px(size_t(linear.width) * linear.height * nc);
  size_t clipped = 0;
  for (size_t i = 0; i < size_t(linear.width) * linear.height; ++i) {
    bool over = false;
    for (int c = 0; c < nc; ++c) {
      float v = linear.pixels[i * linear.channels.size() + c];
      over |= c < 3 && v > 1.0f;
      v = std::isfinite(v) ? std::min(std::max(v, 0.0f), 1.0f) : 0.0f;
      if (c < 3) v = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1 / 2.4f) - 0.055f;  // sRGB
      px[i * nc + c] = static_cast<unsigned char>(std::lround(v * 255));
    }
    clipped += over;
  }
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    auto out = OIIO::ImageOutput::create(tmp.string());
    if (!out) throw std::runtime_error(fmt::format("{}: cannot create a writer: {}", path.string(), OIIO::geterror()));
    OIIO::ImageSpec spec(linear.width, linear.height, nc, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", "sRGB");  // encoded so above, for a display
    if (!out->open(tmp.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, px.data()) || !out->close())
      throw std::runtime_error(fmt::format("{}: writing failed: {}", path.string(), out->geterror()));
  });
  return clipped;
}

bool exr_pixels_intact(const std::filesystem::path& path) {
  std::unique_ptr<OIIO::ImageInput> in;
  try {
    in = open_image(path, ImageFormat::OpenExr);
  } catch (const std::runtime_error&) {
    return false;
  }
  const OIIO::ImageSpec& spec = in->spec();
  const std::string want = spec.get_string_attribute(kChecksum);
  if (want.empty() || spec.nchannels <= 0 || spec.width <= 0 || spec.height <= 0) return false;
  std::vector<float> px(size_t(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data())) {
    in->geterror();
    return false;
  }
  return pixel_checksum(px, spec.channelnames, false) == want;
}

Image read_exr(const std::filesystem::path& path) {
  auto in = open_image(path, ImageFormat::OpenExr);
  const OIIO::ImageSpec& spec = in->spec();
  Image img;
  img.width = spec.width;
  img.height = spec.height;
  img.window = {spec.x, spec.y, spec.full_x, spec.full_y, spec.full_width, spec.full_height};
  img.channels = spec.channelnames;
  img.pixels.resize(size_t(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, img.pixels.data()))
    throw std::runtime_error(fmt::format("{}: reading failed: {}", path.string(), in->geterror()));
  for (const auto& a : spec.extra_attribs)
    if (a.type() == OIIO::TypeDesc::STRING) img.meta[a.name().string()] = a.get_string();
  return img;
}

std::map<std::string, std::string> read_exr_attributes(const std::filesystem::path& path) {
  auto in = open_image(path, ImageFormat::OpenExr);
  std::map<std::string, std::string> meta;
  for (const auto& a : in->spec().extra_attribs)
    if (a.type() == OIIO::TypeDesc::STRING) meta[a.name().string()] = a.get_string();
  return meta;
}

}  // namespace facet
