#!/usr/bin/env bash
# Builds multimat and runs every test. Installs missing Debian packages first.
#   scripts/test.sh            release build, all tests except those labelled `slow`
#   scripts/test.sh --all      include the slow suites
#   scripts/test.sh --asan     address + undefined-behaviour sanitizer build (clang), unit tests
# Test naming: gtest suites named Slow* count as slow (like the `slow` label); suites named Heavy*
# run in the release pass but not under the sanitizers (about 5x slower there).
set -euo pipefail
cd "$(dirname "$0")/.."

preset=release
ctest_args=(-LE slow -E '(^|/)Slow')
for a in "$@"; do
  case "$a" in
    --all) ctest_args=() ;;
    # The asan preset runs each test executable as a few gtest shards whose filter leaves out
    # Slow* and Heavy* suites (MM_TEST_FILTER in CMakePresets.json).
    --asan) preset=asan ctest_args=() ;;
    *) echo "usage: scripts/test.sh [--all] [--asan]" >&2; exit 2 ;;
  esac
done

scripts/install_deps.sh
jobs=$(nproc)
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j"$jobs"
if [ "$preset" = asan ]; then
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
fi
ctest --preset "$preset" -j"$jobs" "${ctest_args[@]}"
