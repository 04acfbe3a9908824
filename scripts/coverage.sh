#!/usr/bin/env bash
# Regenerates docs/corpus_execution.md (which corpus graphs execute, `multimat coverage`) and
# docs/prep_corpus.md (what `multimat prep` keeps and drops, and why).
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

prep_dir="$(mktemp -d)"
trap 'rm -rf "$prep_dir"' EXIT
# Run from the repository with a relative corpus path, so the report names files as ../shared/...
rel_corpus="$(realpath --relative-to="$root" "$corpus")"
(cd "$root" && "$bin" prep "$rel_corpus" --package-path "$rel_corpus" -q -o "$prep_dir")
install -m 644 "$prep_dir/report.md" "$root/docs/prep_corpus.md"
echo "wrote $root/docs/prep_corpus.md"
