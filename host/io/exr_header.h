#pragma once
// A walk of an OpenEXR file's headers before OpenEXR reads them. OpenEXR 3.1 allocates what a
// header declares before it reads it: an attribute's size (a 90-byte file whose string attribute
// declared 1.8 GB took 2.2 GB) and an offset table of one 8-byte entry per chunk, from the data
// window. The walk reads only names, types and sizes (and the few values that give the chunk
// count), so that what OpenEXR will allocate for the header is bounded by the file's length.
// Layout: the OpenEXR file layout document (magic, version flags, attribute list, offset tables).
#include <cstdint>
#include <filesystem>
#include <string>

namespace facet {

// Empty when path is not an OpenEXR file (other formats are OpenImageIO's concern) or when its
// headers fit in it; otherwise what is wrong, e.g. "header attribute 'comments' (string)
// declares 1851614510 bytes where 50 remain".
// A part whose one chunk decodes to more than max_chunk_bytes (the reader's memory budget) is a
// problem too: OpenEXR allocates a chunk's buffer when it opens the file.
std::string exr_header_problem(const std::filesystem::path& path, size_t max_chunk_bytes = SIZE_MAX);

}  // namespace facet
