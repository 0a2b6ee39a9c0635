#pragma once
// The one way facet opens an image it reads (G-buffers and pass files, environment maps, its own
// outputs when it certifies them): an OpenEXR file's headers are walked first (io/exr_header.h),
// so that a damaged or hostile header is refused before OpenEXR allocates what it declares.
#include <cstdint>
#include <filesystem>
#include <memory>

#include <OpenImageIO/imageio.h>

namespace facet {

// OpenExr: the file must be OpenEXR (G-buffers, pass files, facet's outputs); Map: OpenEXR,
// Radiance HDR, PNG, JPEG or TIFF (environment maps). Either way the format is told by the file's
// first bytes and read by that one OpenImageIO plugin: left to find it, OpenImageIO tries each of
// its few dozen formats on a file the first refuses (LibRaw's, DICOM's, FFmpeg's among them),
// which costs more than the read and exposes every one of those decoders to a hostile file.
enum class ImageFormat { OpenExr, Map };

// Throws std::runtime_error "PATH: cannot read: WHY" where the file cannot be opened. max_bytes:
// the reader's memory budget, which an OpenEXR chunk's decoded size must not exceed.
std::unique_ptr<OIIO::ImageInput> open_image(const std::filesystem::path& path, ImageFormat format,
                                             size_t max_bytes = SIZE_MAX);

}  // namespace facet
