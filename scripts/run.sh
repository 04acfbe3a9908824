#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: installs what is missing, builds multimat and
# renders the shipped example material to its PBR maps in out/<material>/.
#   scripts/run.sh [MATERIAL.yaml] [SIZE]
set -euo pipefail
cd "$(dirname "$0")/.."
material=${1:-examples/brick_wall.yaml}
size=${2:-512}
scripts/install_deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)" --target multimat
name=$(basename "$material" .yaml)
build/release/multimat render "$material" --size "$size" -o "out/$name"
echo "multimat: wrote the maps of $name to out/$name/"
ls -1 "out/$name"
