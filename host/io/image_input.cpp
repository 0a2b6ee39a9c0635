// fmt before OpenImageIO's headers (io/exr_image.cpp says why), so before this file's own.
#include <fmt/format.h>

#include "io/image_input.h"
#include "io/exr_header.h"

namespace facet {

std::unique_ptr<OIIO::ImageInput> open_image(const std::filesystem::path& path, ImageFormat format) {
  auto fail = [&](const std::string& why) {
    return std::runtime_error(fmt::format("{}: cannot read: {}", path.string(), why));
  };
  const std::string problem = exr_header_problem(path);
  if (!problem.empty()) throw fail(problem);
  if (format == ImageFormat::Any) {
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) throw fail(OIIO::geterror());
    return in;
  }
  // By the plugin's name: OpenImageIO would otherwise try each of its formats on a file that
  // OpenEXR refuses (LibRaw's among them, which costs more than the read).
  if (!std::filesystem::exists(path)) throw fail("no such file");
  if (!is_openexr(path)) throw fail("not an OpenEXR file");
  auto in = OIIO::ImageInput::create("openexr");
  OIIO::ImageSpec spec;
  if (!in || !in->open(path.string(), spec)) throw fail(in ? in->geterror() : OIIO::geterror());
  return in;
}

}  // namespace facet
