#pragma once
// The one way facet opens an image it reads (G-buffers and pass files, environment maps, its own
// outputs when it certifies them): an OpenEXR file's headers are walked first (io/exr_header.h),
// so that a damaged or hostile header is refused before OpenEXR allocates what it declares.
#include <filesystem>
#include <memory>

#include <OpenImageIO/imageio.h>

namespace facet {

// OpenExr: the file must be OpenEXR, read by that plugin alone (G-buffers, pass files, facet's
// outputs); Any: OpenImageIO finds the format (environment maps: EXR, HDR, PNG, JPEG, ...).
enum class ImageFormat { OpenExr, Any };

// Throws std::runtime_error "PATH: cannot read: WHY" where the file cannot be opened.
std::unique_ptr<OIIO::ImageInput> open_image(const std::filesystem::path& path, ImageFormat format);

}  // namespace facet
