#pragma once
// A walk of a PNG file's chunks before libpng reads them. libpng 1.6 as Debian builds it allocates
// a chunk's declared length before it reads the chunk: a 355-byte file whose text chunk declared
// 1.8 GB (the map fuzzer's) took 2.1 GB. The walk reads each chunk's length and type only (the PNG
// specification, section 5.3: 4-byte big-endian length, 4-byte type, data, 4-byte CRC), so that
// what libpng allocates for a chunk is bounded by the file's length.
#include <filesystem>
#include <string>

namespace facet {

// Empty when path is not a PNG file or when every chunk up to IEND fits in it; otherwise what is
// wrong, e.g. "PNG chunk 'tEXt' declares 1814048045 bytes where 200 remain".
std::string png_chunks_problem(const std::filesystem::path& path);

}  // namespace facet
