#!/usr/bin/env bash
# Regenerates every golden reference image (tests/golden_data/*.exr): builds the tests, then
# reruns each test binary with MM_UPDATE_GOLDENS=1 so expect_golden() writes instead of comparing.
# Review the changed images (git status tests/golden_data) before committing them.
#
#   scripts/update_goldens.sh [BUILD_DIR] [-- gtest args, e.g. --gtest_filter=Render.*]
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build/goldens}"
[[ $# -gt 0 ]] && shift
[[ "${1:-}" == "--" ]] && shift

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMM_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j"${MM_JOBS:-2}"

status=0
shopt -s nullglob
for bin in "$build"/tests/test_*; do
  [[ -x "$bin" && -f "$bin" ]] || continue
  echo "== $(basename "$bin")"
  # Skips are expected (that is how written goldens are reported); failures are not.
  if ! (cd "$root" && MM_UPDATE_GOLDENS=1 "$bin" --gtest_brief=1 "$@"); then
    echo "!! $(basename "$bin") failed while updating goldens" >&2
    status=1
  fi
done

echo
echo "Changed references:"
git -C "$root" status --short -- tests/golden_data || true
exit $status
