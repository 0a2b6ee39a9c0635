find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)

add_executable(bench_eval bench_eval.cpp cpu_scalar.cpp cpu_fastmath.cpp)
target_link_libraries(bench_eval PRIVATE facet_core benchmark::benchmark Threads::Threads)
set_source_files_properties(cpu_scalar.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-tree-vectorize")
set_source_files_properties(cpu_fastmath.cpp PROPERTIES COMPILE_OPTIONS "-O3;-ffast-math;-march=native")
set_target_properties(bench_eval PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_executable(bench_integrate bench_integrate.cpp)
target_link_libraries(bench_integrate PRIVATE facet_core benchmark::benchmark)
set_target_properties(bench_integrate PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_executable(bench_shade bench_shade.cpp)
target_link_libraries(bench_shade PRIVATE facet_core)
set_target_properties(bench_shade PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
