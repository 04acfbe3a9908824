#!/usr/bin/env bash
# Rewrites material files (materials/*.yaml) in canonical CompactSBS form, keeping their leading
# header comment: the body becomes exactly what the CompactSBS writer emits for the graph, which
# tests/materials checks. Usage: scripts/format_material.sh [--bin MULTIMAT] FILE.yaml...
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/release/multimat
if [ "${1:-}" = "--bin" ]; then bin=$2; shift 2; fi
[ -x "$bin" ] || { echo "format_material: $bin not built (pass --bin)" >&2; exit 2; }
[ $# -gt 0 ] || { echo "usage: scripts/format_material.sh [--bin MULTIMAT] FILE.yaml..." >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for f in "$@"; do
  "$bin" convert -q "$f" "$tmp/body.yaml" --graph "$(basename "$f" .yaml)"
  { sed -n '/^#/!q;p' "$f"; cat "$tmp/body.yaml"; } >"$tmp/out.yaml"
  if ! cmp -s "$tmp/out.yaml" "$f"; then
    cp "$tmp/out.yaml" "$f"
    echo "formatted $f"
  fi
done
