// The fuzz harnesses without libFuzzer: every file of a target's corpus run once through the same
// harness, built with the main compiler against facet_core (as OSS-Fuzz projects replay their
// corpora in regular CI). The corpora hold the seeds and every input a long run found, so a reader
// that breaks again on one fails ctest; under the sanitize preset ASan and UBSan watch each run.
// Each harness is compiled with its LLVMFuzzerTestOneInput renamed (tests/CMakeLists.txt).
//   fuzz_replay TARGET DIR...
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#define FACET_FUZZ_TARGET_LIST(X) X(fuzz_scene) X(fuzz_csv_pairs) X(fuzz_cache) X(fuzz_gbuffer) X(fuzz_env_map)

#define FACET_DECLARE(name) extern "C" int name##_one_input(const uint8_t* data, size_t size);
FACET_FUZZ_TARGET_LIST(FACET_DECLARE)
#undef FACET_DECLARE

int main(int argc, char** argv) {
  using Harness = int (*)(const uint8_t*, size_t);
  Harness harness = nullptr;
#define FACET_PICK(name) \
  if (argc > 1 && std::strcmp(argv[1], #name) == 0) harness = name##_one_input;
  FACET_FUZZ_TARGET_LIST(FACET_PICK)
#undef FACET_PICK
  if (!harness || argc < 3) {
    std::fprintf(stderr, "usage: fuzz_replay TARGET DIR... (TARGET: fuzz_scene, fuzz_csv_pairs, fuzz_cache, "
                         "fuzz_gbuffer or fuzz_env_map)\n");
    return 2;
  }
  size_t replayed = 0;
  for (int a = 2; a < argc; ++a) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(argv[a]))
      if (entry.is_regular_file()) files.push_back(entry.path());
    if (files.empty()) {
      std::fprintf(stderr, "fuzz_replay: %s holds no inputs\n", argv[a]);
      return 2;
    }
    for (const auto& file : files) {
      std::ifstream in(file, std::ios::binary);
      const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      std::printf("%s: %s (%zu bytes)\n", argv[1], file.c_str(), bytes.size());
      std::fflush(stdout);  // a crash names its input
      harness(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
      ++replayed;
    }
  }
  std::printf("%s: %zu inputs replayed\n", argv[1], replayed);
  return 0;
}
