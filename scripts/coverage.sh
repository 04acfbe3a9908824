#!/usr/bin/env bash
# Regenerates docs/corpus_execution.md: which corpus graphs execute (`multimat coverage`).
# Usage: scripts/coverage.sh [BUILD_DIR] [CORPUS_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build/release}"
corpus="${2:-$root/../shared/corpus/sbs}"
bin="$build/multimat"
if [[ ! -x "$bin" ]]; then
  echo "coverage.sh: no multimat binary at $bin (build first, or pass the build folder)" >&2
  exit 2
fi
out="$root/docs/corpus_execution.md"
tmp="$(mktemp "$root/docs/.corpus_execution.XXXXXX")"
trap 'rm -f "$tmp"' EXIT
# The corpus root is the package path: dependencies on compiled packages (X.sbsar) resolve to
# their source X.sbs where the corpus has it.
"$bin" coverage "$corpus" --package-path "$corpus" > "$tmp"
chmod 644 "$tmp"
mv "$tmp" "$out"
trap - EXIT
echo "wrote $out"
