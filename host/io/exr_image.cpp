#include "io/exr_image.h"

#include <stdexcept>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include "io/atomic_file.h"

namespace facet {

void write_exr(const std::filesystem::path& path, const Image& img) {
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    auto out = OIIO::ImageOutput::create(tmp.string());
    if (!out) throw std::runtime_error(fmt::format("{}: cannot create an EXR writer: {}", path.string(), OIIO::geterror()));
    OIIO::ImageSpec spec(img.width, img.height, int(img.channels.size()), OIIO::TypeDesc::FLOAT);
    spec.channelnames = img.channels;
    spec.attribute("compression", "zip");
    spec.attribute("Software", "facet " FACET_VERSION);
    for (const auto& [k, v] : img.meta) spec.attribute(k, v);
    if (!out->open(tmp.string(), spec) || !out->write_image(OIIO::TypeDesc::FLOAT, img.pixels.data()) ||
        !out->close())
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

}  // namespace facet
