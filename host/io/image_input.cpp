// fmt before OpenImageIO's headers (io/exr_image.cpp says why), so before this file's own.
#include <fmt/format.h>

#include <fstream>
#include <string>
#include <string_view>

#include "io/image_input.h"
#include "io/exr_header.h"
#include "io/png_chunks.h"

namespace facet {

namespace {

// The OpenImageIO plugin of the formats facet reads, by the file's signature; "" for none.
std::string plugin_by_signature(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char b[10] = {};
  in.read(b, sizeof b);
  const std::string_view head(b, size_t(in.gcount()));
  auto starts = [&](std::string_view sig) { return head.substr(0, sig.size()) == sig; };
  if (starts(std::string_view("\x76\x2f\x31\x01", 4))) return "openexr";
  if (starts("#?RADIANCE") || starts("#?RGBE")) return "hdr";
  if (starts("\x89PNG\r\n\x1a\n")) return "png";
  if (starts("\xff\xd8\xff")) return "jpeg";
  if (starts(std::string_view("II*\0", 4)) || starts(std::string_view("MM\0*", 4))) return "tiff";
  return "";
}

}  // namespace

std::unique_ptr<OIIO::ImageInput> open_image(const std::filesystem::path& path, ImageFormat format, size_t max_bytes) {
  auto fail = [&](const std::string& why) {
    return std::runtime_error(fmt::format("{}: cannot read: {}", path.string(), why));
  };
  if (!std::filesystem::exists(path)) throw fail("no such file");
  const std::string problem = exr_header_problem(path, max_bytes);
  if (!problem.empty()) throw fail(problem);
  const std::string plugin = plugin_by_signature(path);
  if (format == ImageFormat::OpenExr && plugin != "openexr") throw fail("not an OpenEXR file");
  if (plugin.empty()) throw fail("not an OpenEXR, Radiance HDR, PNG, JPEG or TIFF file");
  if (plugin == "png")
    if (const std::string chunks = png_chunks_problem(path); !chunks.empty()) throw fail(chunks);
  auto in = OIIO::ImageInput::create(plugin);
  OIIO::ImageSpec spec;
  if (!in || !in->open(path.string(), spec)) throw fail(in ? in->geterror() : OIIO::geterror());
  return in;
}

}  // namespace facet
