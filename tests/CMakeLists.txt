find_package(GTest REQUIRED)
include(GoogleTest)

# Tests at -O1 in a release build: half the compile time of -O3; their own code compares and
# loops, while the references they call (facet_core) keep the build's optimization.
add_compile_options($<$<CONFIG:Release>:-O1>)

add_library(facet_test_support STATIC support/device.cpp support/grids.cpp support/compare.cpp support/cli_run.cpp
  support/shade_reference.cpp support/temp_dir.cpp support/env_scenes.cpp)
target_compile_definitions(facet_test_support PRIVATE FACET_BINARY="$<TARGET_FILE:facet>"
                                                  FACET_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_include_directories(facet_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# One object per helper, not one unity file: a test pulls only the helpers it calls (cli_run.cpp
# pulls the whole CLI, and with it OpenImageIO; see below).
set_target_properties(facet_test_support PROPERTIES UNITY_BUILD OFF)
# fmt before facet's libraries: the objects that include OpenImageIO's headers carry weak copies
# of fmt's exception vtables (its bundled header-only fmt), and a test that needs one would pull
# such an object, and with it OpenImageIO's few hundred shared libraries (about 0.9 s to start a
# test process), unless libfmt is found first: given as a linker argument, which CMake keeps in
# place, where the library itself would be moved after facet_core.
target_link_libraries(facet_test_support PUBLIC "-Wl,$<TARGET_LINKER_FILE:fmt::fmt>" facet_cli facet_core GTest::gtest
                      GTest::gtest_main)

# One precompiled header for every test file: GoogleTest, the OpenCL C++ bindings, nlohmann-json,
# fmt and the standard library are most of what each of them parses.
set(FACET_TEST_PCH <gtest/gtest.h> <nlohmann/json.hpp> <fmt/format.h> [["cl/opencl.h"]] <algorithm> <cmath>
    <filesystem> <fstream> <map> <string> <vector>)
# SPLIT: each TEST its own ctest entry (the vectorization guard's and the truth's, each long and
# independent, which ctest -j spreads). Otherwise the whole file is one entry, one process: a test
# process that links OpenImageIO spends about half a CPU-second loading its few hundred shared
# libraries before main, and the programs one test built serve the next from memory; run one
# process per TEST, these files took 463 CPU-s, run whole 353 (warm PoCL cache, this 2-core VM).
# One test: build/tests/test_cli --gtest_filter='Cli.PairJson'. COST: the seconds an entry takes
# warm, for the first run of a fresh clone, which has no timings of its own (ctest starts the
# costliest first; they would otherwise start last and run alone). TIMEOUT is for a hung test, not
# a time limit.
function(facet_test name)
  cmake_parse_arguments(T "SPLIT" "COST" "" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE facet_test_support)
  if(NOT TARGET facet_test_pch_owner)
    add_custom_target(facet_test_pch_owner)  # marks the first test as the header's owner
    set_property(GLOBAL PROPERTY FACET_TEST_PCH_FROM ${name})
    target_precompile_headers(${name} PRIVATE ${FACET_TEST_PCH})
  else()
    get_property(from GLOBAL PROPERTY FACET_TEST_PCH_FROM)
    target_precompile_headers(${name} REUSE_FROM ${from})
  endif()
  target_compile_definitions(${name} PRIVATE FACET_BINARY="$<TARGET_FILE:facet>"
                                             FACET_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                             FACET_GUARD_CACHE="${CMAKE_BINARY_DIR}/guard-cache"
                                             FACET_TEST_POCL_CACHE="${CMAKE_BINARY_DIR}/pocl-test-cache")
  if(NOT T_COST)
    set(T_COST 1)
  endif()
  if(T_SPLIT)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 COST ${T_COST})
  else()
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES TIMEOUT 1200 COST ${T_COST})
  endif()
endfunction()

facet_test(test_kernel_vs_reference COST 12)
facet_test(test_truth SPLIT COST 15)
facet_test(test_closed_forms COST 3)
facet_test(test_properties COST 3)
facet_test(test_specialization COST 7)
facet_test(test_gaussian_c)
facet_test(test_slice)
facet_test(test_integrate COST 10)
facet_test(test_tolerance COST 30)
facet_test(test_vectorization SPLIT COST 50)
facet_test(test_callfree)
facet_test(test_samplers COST 4)
facet_test(test_shade COST 3)
facet_test(test_shade_models COST 4)
facet_test(test_shade_env COST 20)
facet_test(test_shade_prefiltered COST 70)
add_dependencies(test_shade_prefiltered facet)
facet_test(test_batch COST 13)
add_dependencies(test_batch facet)
facet_test(test_batch_safety COST 33)
add_dependencies(test_batch_safety facet)
facet_test(test_stability COST 36)
facet_test(test_cli COST 36)
facet_test(test_parsers COST 1)
facet_test(test_outputs COST 2)
facet_test(test_cycles_lights COST 10)
add_dependencies(test_parsers facet)
add_dependencies(test_cli facet)

# Every fuzz target's corpus (its seeds and what long runs found) replayed once through its
# harness, built here against facet_core (tests/fuzz/replay.cpp): one entry per target.
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/targets.cmake)
add_executable(fuzz_replay fuzz/replay.cpp)
target_link_libraries(fuzz_replay PRIVATE facet_core)
foreach(name IN LISTS FACET_FUZZ_TARGETS)
  target_sources(fuzz_replay PRIVATE fuzz/${name}.cpp)
  set_source_files_properties(fuzz/${name}.cpp PROPERTIES COMPILE_DEFINITIONS LLVMFuzzerTestOneInput=${name}_one_input)
  add_test(NAME Fuzz.Replay.${name} COMMAND fuzz_replay ${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${name})
endforeach()

# facet shade as a Slurm array job on a single-node Slurm started by the test (exit 77 = skipped,
# with the reason, where Slurm cannot run).
add_test(NAME Slurm.ArrayJob COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array.sh $<TARGET_FILE:facet>
                                     ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(Slurm.ArrayJob PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 COST 60)  # waits, mostly: start it early

# facet shade onto a full tmpfs (exit 77 = skipped, with the reason, where none can be mounted).
add_test(NAME Batch.NoSpaceLeft COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/no_space.sh $<TARGET_FILE:facet>
                                        ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(Batch.NoSpaceLeft PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
