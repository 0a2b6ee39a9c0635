#include "cl/vector_width.h"

#include <dlfcn.h>
#include <link.h>

#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace facet {

namespace {

bool is_pocl(const DeviceInfo& d) { return d.platform_name.find("Portable Computing Language") != std::string::npos; }

// The LLVM library already loaded in this process (PoCL's): LLVMParseCommandLineOptions of it,
// or null. RTLD_NOLOAD: never a second copy, whose options PoCL would not see.
using ParseOptions = void (*)(int, const char* const*, const char*);
ParseOptions loaded_llvm_parser() {
  std::string path;
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* out) {
        const char* name = info->dlpi_name;
        if (name && std::strstr(name, "/libLLVM")) {
          *static_cast<std::string*>(out) = name;
          return 1;
        }
        return 0;
      },
      &path);
  if (path.empty()) return nullptr;
  void* lib = dlopen(path.c_str(), RTLD_NOW | RTLD_NOLOAD);
  return lib ? reinterpret_cast<ParseOptions>(dlsym(lib, "LLVMParseCommandLineOptions")) : nullptr;
}

unsigned requested_width(const DeviceInfo& d) {
  const char* env = std::getenv("FACET_POCL_VECTOR_WIDTH");
  if (!env || !*env) return d.is_cpu && is_pocl(d) && __builtin_cpu_supports("avx512f") ? 16 : 0;
  const std::string v = env;
  if (v == "0") return 0;
  if (v == "16") return 16;
  throw std::invalid_argument(fmt::format("FACET_POCL_VECTOR_WIDTH='{}' is invalid: expected 16 or 0", v));
}

}  // namespace

unsigned pocl_vector_width(const DeviceInfo& d) {
  const unsigned want = requested_width(d);
  if (want == 0 || !is_pocl(d)) return 0;
  // LLVM's options are the process's: set once, for every device of the process. An option given
  // twice is an error of LLVM's parser.
  static std::once_flag once;
  static bool set = false;
  std::call_once(once, [&] {
    if (const ParseOptions parse = loaded_llvm_parser()) {
      const std::string width = fmt::format("-force-vector-width={}", want);
      const char* argv[] = {"facet", width.c_str()};
      parse(2, argv, nullptr);
      set = true;
    }
  });
  return set ? want : 0;
}

}  // namespace facet
