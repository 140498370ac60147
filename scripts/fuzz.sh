#!/usr/bin/env bash
# Builds the fuzz preset (clang, libFuzzer, ASan + UBSan), runs the
# hostile-input tests under those sanitizers, then fuzzes every reader for
# SECONDS each (default 60) from the seeds in tests/fuzz/corpus/<target>/.
# A crash, a sanitizer report, an input that takes more than 2 s or more than
# 1 GiB fails the run; the input is kept in build/fuzz/findings/<target>/.
# Usage: scripts/fuzz.sh [SECONDS]   (0: build and test only)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
ctest --preset fuzz -j 2
[ "$seconds" = 0 ] && exit 0
status=0
for target in fuzz_mesh fuzz_project fuzz_recipe fuzz_sweep; do
  corpus="build/fuzz/corpus/$target" findings="build/fuzz/findings/$target"
  mkdir -p "$corpus" "$findings"
  cp -n tests/fuzz/corpus/"$target"/* "$corpus"/ 2>/dev/null || true  # the seeds; the repo's copy stays as it is
  echo "== $target: ${seconds} s"
  if ! ASAN_OPTIONS=detect_leaks=0 build/fuzz/bin/"$target" "$corpus" -max_total_time="$seconds" -timeout=2 \
      -rss_limit_mb=1024 -max_len=65536 -print_final_stats=1 -artifact_prefix="$findings/" 2>"build/fuzz/$target.log"; then
    echo "FAILED: $target (see build/fuzz/$target.log and $findings/)"
    tail -n 40 "build/fuzz/$target.log"
    status=1
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "build/fuzz/$target.log" || true
done
exit "$status"
