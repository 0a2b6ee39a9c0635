# libFuzzer targets of the parsers and readers (clang only: the "fuzz" preset builds them with
# AddressSanitizer, UndefinedBehaviorSanitizer and the fuzzer's coverage). Each target has a seed
# corpus in corpus/<name>; scripts/fuzz.sh runs them. They link the readers' own sources (20 of
# facet_core's 64 files, 67 CPU-s to build here at the preset's -O1), not all of facet_core: a
# reader that comes to need another file fails to link until it is listed.
add_library(facet_fuzz_core STATIC
  ${CMAKE_SOURCE_DIR}/host/core/parse.cpp ${CMAKE_SOURCE_DIR}/host/core/memory.cpp
  ${CMAKE_SOURCE_DIR}/host/core/interrupt.cpp
  ${CMAKE_SOURCE_DIR}/host/model/material.cpp ${CMAKE_SOURCE_DIR}/host/model/fields.cpp
  ${CMAKE_SOURCE_DIR}/host/model/resolved.cpp ${CMAKE_SOURCE_DIR}/host/model/gaussian_c.cpp
  ${CMAKE_SOURCE_DIR}/host/io/atomic_file.cpp ${CMAKE_SOURCE_DIR}/host/io/csv_pairs.cpp
  ${CMAKE_SOURCE_DIR}/host/io/exr_header.cpp ${CMAKE_SOURCE_DIR}/host/io/exr_image.cpp
  ${CMAKE_SOURCE_DIR}/host/io/image_input.cpp ${CMAKE_SOURCE_DIR}/host/io/png_chunks.cpp
  ${CMAKE_SOURCE_DIR}/host/io/text_file.cpp
  ${CMAKE_SOURCE_DIR}/host/shade/scene.cpp ${CMAKE_SOURCE_DIR}/host/shade/lights.cpp
  ${CMAKE_SOURCE_DIR}/host/shade/gbuffer.cpp
  ${CMAKE_SOURCE_DIR}/host/environment/map.cpp ${CMAKE_SOURCE_DIR}/host/environment/cache.cpp
  ${CMAKE_SOURCE_DIR}/host/environment/types.cpp)
target_include_directories(facet_fuzz_core PUBLIC ${CMAKE_SOURCE_DIR}/host ${CMAKE_SOURCE_DIR}/kernels)
target_link_libraries(facet_fuzz_core PUBLIC OpenCL::OpenCL PkgConfig::OIIO glm::glm fmt::fmt
  nlohmann_json::nlohmann_json Boost::headers)
target_compile_definitions(facet_fuzz_core PUBLIC FACET_VERSION="${PROJECT_VERSION}")
set_target_properties(facet_fuzz_core PROPERTIES UNITY_BUILD OFF)
include(${CMAKE_CURRENT_SOURCE_DIR}/targets.cmake)
foreach(name IN LISTS FACET_FUZZ_TARGETS)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE facet_fuzz_core)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz UNITY_BUILD OFF)
endforeach()
add_custom_target(fuzz_targets DEPENDS ${FACET_FUZZ_TARGETS})
