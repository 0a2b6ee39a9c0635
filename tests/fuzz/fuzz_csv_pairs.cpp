// libFuzzer target: the CSV pairs reader (io/csv_pairs.h): parses, or throws with a message.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "io/csv_pairs.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const facet::Directions d = facet::parse_pairs_csv(text, "fuzz.csv");
    // What it returns is finite, one value per component.
    for (size_t i = 0; i < d.size(); ++i)
      if (!std::isfinite(d.lx[i] + d.ly[i] + d.lz[i] + d.vx[i] + d.vy[i] + d.vz[i])) __builtin_trap();
  } catch (const std::exception& e) {
    if (std::string(e.what()).empty()) __builtin_trap();
  }
  return 0;
}
