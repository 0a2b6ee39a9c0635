// libFuzzer target: the scene parser (shade/scene.h). Any input either parses or throws a
// std::exception with a message; nothing else (a crash, a leak, UB) is allowed.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "shade/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const facet::Scene s = facet::parse_scene(text, "fuzz.json");
    (void)s;
  } catch (const std::exception& e) {
    if (std::string(e.what()).empty()) __builtin_trap();  // every error says what is wrong
  }
  return 0;
}
