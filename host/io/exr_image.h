#pragma once
// Float RGB(A) images written as EXR through OpenImageIO, atomically.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace facet {

// Where an image's pixels lie: its data window's origin and the display window (OpenEXR's terms),
// kept from a G-buffer to its shaded output. full_width 0: the display window is the data window.
struct PixelWindow {
  int x = 0, y = 0;
  int full_x = 0, full_y = 0, full_width = 0, full_height = 0;
  bool operator==(const PixelWindow& o) const {
    return x == o.x && y == o.y && full_x == o.full_x && full_y == o.full_y && full_width == o.full_width &&
           full_height == o.full_height;
  }
};

struct Image {
  int width = 0, height = 0;
  PixelWindow window;
  std::vector<std::string> channels;        // e.g. R, G, B
  std::vector<float> pixels;                // interleaved, row 0 at the top
  std::map<std::string, std::string> meta;  // string attributes stored in the header
};

struct ExrOptions {
  bool half = false;                // store HALF (shaded output) instead of FLOAT
  std::string compression = "zip";  // see check_exr_compression
};

// OpenImageIO's OpenEXR compressions: none, rle, zips, zip, piz, pxr24, b44, b44a, dwaa, dwab
// (any case); dwaa and dwab take an optional ":LEVEL", a number > 0 (default 45). Throws
// std::invalid_argument naming `what` (the flag or field) and the value.
void check_exr_compression(const std::string& compression, const std::string& what = "compression");

// Throws std::invalid_argument naming path unless it names an OpenEXR file (.exr, any case) or a
// stream (a character device, a FIFO, "-"): an image written by a PNG or JPEG writer would be the
// linear values clipped to [0, 1] in 8 bits. For checks before any work.
void check_exr_output_name(const std::filesystem::path& path);

// Writes atomically (check_exr_output_name first); throws naming the file on failure
// (std::invalid_argument for a bad compression or name).
void write_exr(const std::filesystem::path& path, const Image& img, const ExrOptions& o = {});
// Writes straight to `file` (a temporary of io/atomic_file.h's writers); messages name `named`.
void write_exr_to(const std::filesystem::path& file, const Image& img, const ExrOptions& o,
                  const std::filesystem::path& named);

// An 8-bit sRGB display preview (PNG or any format OIIO writes), from linear RGB(A), atomically.
// Returns how many pixels had a colour channel above 1 (clipped to white in the preview).
size_t write_preview(const std::filesystem::path& path, const Image& linear);

// Whether the file at path decodes whole to the pixels facet wrote there: every pixel read, and
// their checksum equal to the one write_exr put in the header (facet:pixel_checksum). False for
// a file facet did not write, a truncated one, or one whose pixel data was changed. It costs
// one decode of the image.
bool exr_pixels_intact(const std::filesystem::path& path);

// Reads an EXR (all channels as float); throws naming the file on failure.
Image read_exr(const std::filesystem::path& path);

// The string attributes of an EXR's header, without reading its pixels; throws naming the file.
std::map<std::string, std::string> read_exr_attributes(const std::filesystem::path& path);

}  // namespace facet
