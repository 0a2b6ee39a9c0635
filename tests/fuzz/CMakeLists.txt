# libFuzzer targets of the parsers and readers (clang only: the "fuzz" preset builds facet_core
# with AddressSanitizer, UndefinedBehaviorSanitizer and the fuzzer's coverage). Each target has
# a seed corpus in corpus/<name>; scripts/fuzz.sh runs them.
set(FACET_FUZZ_TARGETS fuzz_scene fuzz_csv_pairs fuzz_cache fuzz_gbuffer fuzz_env_map)
foreach(name IN LISTS FACET_FUZZ_TARGETS)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE facet_core)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz UNITY_BUILD OFF)
endforeach()
