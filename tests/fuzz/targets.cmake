# The fuzz targets, each tests/fuzz/<name>.cpp with a seed corpus in tests/fuzz/corpus/<name>: built
# with libFuzzer by tests/fuzz/CMakeLists.txt (the fuzz preset), replayed by ctest through
# tests/fuzz/replay.cpp (tests/CMakeLists.txt).
set(FACET_FUZZ_TARGETS fuzz_scene fuzz_csv_pairs fuzz_cache fuzz_gbuffer fuzz_env_map)
