#!/usr/bin/env bash
# Runs every libFuzzer target for a bounded time. The targets are built in the sanitizer build
# (preset asan, shared with `scripts/test.sh --asan`), so CI compiles the library with clang once.
#   scripts/fuzz.sh [SECONDS_PER_TARGET]   (default 30)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
scripts/install_deps.sh
cmake --preset asan >/dev/null
targets=$(cd fuzz && ls *.cpp | sed 's/\.cpp$//; s/^/fuzz_/')
cmake --build --preset asan -j"$(nproc)" --target $targets
export ASAN_OPTIONS=detect_leaks=1
status=0
for t in $targets; do
  bin=build/asan/fuzz/$t
  stem=${t#fuzz_}
  stem=${stem%_fuzz}
  work=$(mktemp -d)
  for dir in "fuzz/corpus/$stem" "fuzz/corpus/${stem%%_*}"; do
    if [ -d "$dir" ]; then cp -r "$dir"/. "$work"/; break; fi
  done
  echo "fuzz: $t for ${seconds}s (seed corpus: $(ls "$work" | wc -l) files)"
  if ! "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="build/asan/fuzz/${t}_" "$work" > "build/asan/fuzz/$t.log" 2>&1; then
    echo "fuzz: $t found a problem; see build/asan/fuzz/$t.log and its artifact" >&2
    tail -n 30 "build/asan/fuzz/$t.log" >&2
    status=1
  else
    grep -E 'stat::number_of_executed_units|Done' "build/asan/fuzz/$t.log" | tail -n 2
  fi
  rm -rf "$work"
done
exit $status
