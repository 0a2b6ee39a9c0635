// fmt before OpenImageIO's headers (io/exr_image.cpp says why), so before this file's own.
#include <fmt/format.h>

#include "io/image_input.h"
#include "io/exr_header.h"

namespace facet {

std::unique_ptr<OIIO::ImageInput> open_image(const std::filesystem::path& path) {
  const std::string problem = exr_header_problem(path);
  if (!problem.empty()) throw std::runtime_error(fmt::format("{}: cannot read: {}", path.string(), problem));
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw std::runtime_error(fmt::format("{}: cannot read: {}", path.string(), OIIO::geterror()));
  return in;
}

}  // namespace facet
