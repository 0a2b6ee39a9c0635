#!/usr/bin/env bash
# Builds the libFuzzer targets (CMake preset "fuzz": clang-15, AddressSanitizer and UBSan) and
# runs each on a copy of its seed corpus (tests/fuzz/corpus/<target>) for SECONDS (default 10),
# in build-fuzz/runs/<target>. Exit status: non-zero when a target found a crash, a leak or UB
# (its input is then in build-fuzz/runs/<target>/, named crash-*, leak-* or oom-*). Leaks in
# the libraries facet reads through are suppressed by tests/fuzz/lsan.supp, each with its reason.
# TARGETS (default all five) picks some: TARGETS="fuzz_gbuffer fuzz_env_map" scripts/fuzz.sh 600.
# `scripts/fuzz.sh build` builds them and runs nothing (scripts/test.sh, beside ctest).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-10}"
cmake --preset fuzz > /dev/null
cmake --build --preset fuzz --target fuzz_targets  # the readers alone, not all of facet_core
[ "$seconds" = build ] && exit 0
status=0
for target in ${TARGETS:-fuzz_scene fuzz_csv_pairs fuzz_cache fuzz_gbuffer fuzz_env_map}; do
  run="build-fuzz/runs/$target"
  mkdir -p "$run/corpus"
  cp -n tests/fuzz/corpus/$target/* "$run/corpus/" 2>/dev/null || true
  echo "fuzz: $target for ${seconds} s"
  asan=detect_leaks=1
  # The map loader reads PNGs: the one suppression (lsan.supp) needs whole allocation stacks.
  [ "$target" = fuzz_env_map ] && asan=$asan:fast_unwind_on_malloc=0
  if ! (cd "$run" && ASAN_OPTIONS=$asan UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
        LSAN_OPTIONS=suppressions="$PWD/../../../tests/fuzz/lsan.supp" \
        ../../fuzz/$target -max_total_time="$seconds" -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
        corpus ../../../tests/fuzz/corpus/$target > log.txt 2>&1); then
    echo "fuzz: $target FAILED (build-fuzz/runs/$target/log.txt):"; tail -30 "$run/log.txt"; status=1
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$run/log.txt" | sed "s/^/  /"
done
exit $status
