#pragma once
// FNV-1a, 64 bit: a fingerprint for files and option sets stored in output metadata (not a
// cryptographic hash).
#include <cstdint>
#include <string>

namespace facet {

inline uint64_t fnv1a(const std::string& s, uint64_t h = 1469598103934665603ull) {
  for (unsigned char ch : s) h = (h ^ ch) * 1099511628211ull;
  return h;
}

}  // namespace facet
