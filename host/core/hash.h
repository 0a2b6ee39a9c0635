#pragma once
// FNV-1a, 64 bit: a fingerprint for files and option sets stored in output metadata (not a
// cryptographic hash).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace facet {

inline uint64_t fnv1a(const std::string& s, uint64_t h = 1469598103934665603ull) {
  for (unsigned char ch : s) h = (h ^ ch) * 1099511628211ull;
  return h;
}

// The same recurrence over 64-bit words (a tail shorter than a word zero-padded): eight times
// fewer steps, for pixel data.
inline uint64_t fnv1a_words(const void* data, size_t bytes, uint64_t h = 1469598103934665603ull) {
  const unsigned char* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < bytes; i += 8) {
    uint64_t w = 0;
    std::memcpy(&w, p + i, bytes - i < 8 ? bytes - i : 8);
    h = (h ^ w) * 1099511628211ull;
  }
  return h;
}

}  // namespace facet
