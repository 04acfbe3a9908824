#!/usr/bin/env bash
# Runs the benchmarks on this machine and regenerates docs/benchmarks.md from one run.
#   scripts/bench.sh [extra Google Benchmark flags]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)" --target multimat_bench multimat
mkdir -p build/release/bench-results
json=build/release/bench-results/bench.json
build/release/bench/multimat_bench --benchmark_out="$json" --benchmark_out_format=json \
  --benchmark_min_time=0.2 "$@"
python3 tools/bench_report.py "$json" > docs/benchmarks.md.tmp
mv docs/benchmarks.md.tmp docs/benchmarks.md
echo "bench: wrote docs/benchmarks.md"
