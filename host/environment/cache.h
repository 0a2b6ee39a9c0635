#pragma once
// The prefiltered estimator's disk cache: what precompute.h builds, kept between runs in files
// named by a hash of what decides them. A file is written whole or not at all
// (io/atomic_file.h) with a checksum of its data; one whose sizes do not match its length (checked
// before any allocation) or whose data fails the checksum is named on stderr, removed and built
// again. The folder is kept within $FACET_CACHE_MAX (default 2 GiB) by removing the records
// used least recently.
#include <filesystem>
#include <string>
#include <vector>

namespace facet {

// A lat-long image in levels: level k is width[k] × width[k]/2 texels of RGB at texel offset[k]
// (a record of no levels holds plain floats: the albedo tables).
struct LevelImage {
  std::vector<int> width;
  std::vector<size_t> offset;
  std::vector<float> rgb;
  double seconds = 0;       // device time to build it (0 when read from the cache)
  bool from_cache = false;
};

// The texels of a level w wide: its height is half its width (at least 1: a mip chain's last ones).
inline size_t level_texels(int w) { return size_t(w) * size_t(w / 2 > 1 ? w / 2 : 1); }

// Where the cache is: $FACET_CACHE_DIR, else $XDG_CACHE_HOME/facet, else ~/.cache/facet; empty
// when none is set (then nothing is kept).
std::filesystem::path prefilter_cache_dir();

// The file for what a record is made from (`what`: a description of everything that decides it),
// or empty when there is no cache folder.
std::filesystem::path cache_file(const std::string& what);

// Reads the record at p into img and marks it used; false when there is none, or it was damaged
// (then it is removed, with a warning naming it).
bool read_cached(const std::filesystem::path& p, LevelImage& img);

// Writes img to p, beside it first and renamed over it. A cache that cannot be written is left
// alone: the data is only built again next time.
void write_cached(const std::filesystem::path& p, const LevelImage& img);

}  // namespace facet
