#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: installs what is missing, builds multimat (and its
# default embedded model) and generates a material node by node with the embedded model into
# out/generated/sample_000/ (graph.yaml, graph.sbs, the five PBR maps, render.png, graph.png,
# search.jsonl).
#   scripts/run.sh                   one material, seed 0
#   scripts/run.sh --seed 7 --num 3  any further `multimat generate` options
#   scripts/run.sh --target photo.png  inverse generation towards a 512² render or photo
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)" --target multimat default_model
build/release/multimat generate --model embedded -o out/generated "$@"
echo "multimat: wrote the generated material(s) to out/generated/"
ls -1 out/generated/sample_000
