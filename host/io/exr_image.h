#pragma once
// Float RGB(A) images written as EXR through OpenImageIO, atomically.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace facet {

struct Image {
  int width = 0, height = 0;
  std::vector<std::string> channels;        // e.g. R, G, B
  std::vector<float> pixels;                // interleaved, row 0 at the top
  std::map<std::string, std::string> meta;  // string attributes stored in the header
};

struct ExrOptions {
  bool half = false;                // store HALF (shaded output) instead of FLOAT
  std::string compression = "zip";  // none, zip, piz, dwaa, ...
};

// Writes atomically; throws naming the file on failure.
void write_exr(const std::filesystem::path& path, const Image& img, const ExrOptions& o = {});

// An 8-bit sRGB preview (PNG or any format OIIO writes), from linear RGB(A), atomically.
void write_preview(const std::filesystem::path& path, const Image& linear);

// Reads an EXR (all channels as float); throws naming the file on failure.
Image read_exr(const std::filesystem::path& path);

}  // namespace facet
