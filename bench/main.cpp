// Benchmark entry point: benchmarks that depend on the catalog and the node registry are
// registered here, after static initialization.
#include <benchmark/benchmark.h>

namespace mm {
void register_bench_nodes();
void register_bench_engine();
void register_bench_fn();
}  // namespace mm

int main(int argc, char** argv) {
  mm::register_bench_nodes();
  mm::register_bench_engine();
  mm::register_bench_fn();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
