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
  std::string compression = "zip";  // see check_exr_compression
};

// OpenImageIO's OpenEXR compressions: none, rle, zips, zip, piz, pxr24, b44, b44a, dwaa, dwab
// (any case); dwaa and dwab take an optional ":LEVEL", a number > 0 (default 45). Throws
// std::invalid_argument naming `what` (the flag or field) and the value.
void check_exr_compression(const std::string& compression, const std::string& what = "compression");

// Writes atomically; throws naming the file on failure (std::invalid_argument for a bad compression).
void write_exr(const std::filesystem::path& path, const Image& img, const ExrOptions& o = {});

// An 8-bit sRGB preview (PNG or any format OIIO writes), from linear RGB(A), atomically.
void write_preview(const std::filesystem::path& path, const Image& linear);

// Reads an EXR (all channels as float); throws naming the file on failure.
Image read_exr(const std::filesystem::path& path);

// The string attributes of an EXR's header, without reading its pixels; throws naming the file.
std::map<std::string, std::string> read_exr_attributes(const std::filesystem::path& path);

}  // namespace facet
