// `multimat optimize GRAPH --target IMG -o DIR`: fits the graph's parameters so that its capture
// render matches the target under the texture distance (src/optimize/param_fit.h).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/package_open.h"
#include "cli/cli.h"
#include "cli/cli_util.h"
#include "compact/compact.h"
#include "core/file_util.h"
#include "core/thread_pool.h"
#include "io/image_io.h"
#include "optimize/param_fit.h"
#include "render/preview.h"
#include "sbs/sbs_writer.h"

namespace mm {
namespace {

namespace fs = std::filesystem;

int run_optimize(const CliOptions& o) {
  if (o.positional.size() != 1) throw UsageError("optimize takes one GRAPH file");
  if (o.target.empty()) throw UsageError("optimize needs a target image (--target IMG)");
  if (o.output.empty()) throw UsageError("optimize needs an output directory (-o DIR)");
  const app::OpenedPackage pkg = app::open_package(o.positional[0], cli::open_options(o));
  const app::RunnableGraph rg = app::runnable_graph(pkg, pkg.pick(o.graph));
  cli::print_diagnostics(rg.diagnostics);
  const Image target = read_image(o.target);
  const bool show = cli::progress_enabled(o.quiet);

  std::unique_ptr<ThreadPool> pool;
  if (o.threads > 0) pool = std::make_unique<ThreadPool>(o.threads);
  EvalOptions eo;
  eo.seed = o.seed;
  eo.pool = pool.get();
  app::bind_sources(eo, pkg, rg);

  OptimizeOptions opts;
  opts.time_limit = o.time_limit_set ? o.time_limit : 60;
  opts.max_evaluations = o.max_evaluations;
  opts.discrete = !o.no_discrete;
  opts.only = o.fit_params;
  opts.seed = o.seed;
  opts.pool = pool.get();
  if (!o.optimize_sizes.empty()) opts.sizes = o.optimize_sizes;
  auto last = std::chrono::steady_clock::now();
  if (show)
    opts.progress = [&](const OptimizeProgress& p) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last < std::chrono::milliseconds(250)) return;
      last = now;
      std::fprintf(stderr,
                   "\rmultimat: optimize: stage %d/%d (%d px), %d evaluations, best %.4f, "
                   "%.0f/%.0f s   ",
                   p.stage + 1, p.stages, p.size, p.evaluations, p.best, p.seconds, p.time_limit);
    };
  const OptimizeResult r = optimize_graph(rg.graph, target, eo, opts);
  if (show) std::fprintf(stderr, "\n");

  // The result at the output size: maps, capture render, comparison picture, files.
  const fs::path out = o.output;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw UserError(out.string(), "", "cannot create output directory: " + ec.message());
  const int size = o.size.value_or(512);
  int log2 = 0;
  while ((1 << log2) < size) ++log2;
  auto evaluate = [&](const Graph& g, const std::map<std::string, Value>& exposed) {
    EvalOptions e = eo;
    e.size_log2 = Int2{log2, log2};
    for (const auto& [k, v] : exposed) e.params[k] = v;
    Engine engine(Catalog::builtin());
    return engine.evaluate(g, e);
  };
  const EvalResult before = evaluate(rg.graph, {});
  const EvalResult after = evaluate(r.graph, r.exposed);
  const Image before_capture = capture_render(rg.graph, before, size, eo.pool);
  const Image after_capture = capture_render(r.graph, after, size, eo.pool);
  const Graph saved = fitted_graph(r);
  write_file_atomic(out / "graph.yaml", write_compact_graph(saved));
  write_file_atomic(out / "graph.sbs", write_sbs(saved));
  for (const Node* n : r.graph.outputs()) {
    ImagePtr img = after.image(r.graph, n->id);
    if (img) write_image(out / (output_file_stem(*n) + ".png"), *img);
  }
  write_image(out / "render.png", after_capture);
  write_image(out / "compare.png",
              side_by_side({&target, &before_capture, &after_capture}, std::min(size, 256)));
  nlohmann::json j;
  j["graph"] = o.positional[0];
  j["target"] = o.target;
  j["distance_before"] = r.before;
  j["distance_after"] = r.after;
  j["analysis_size"] = r.stages.empty() ? 0 : r.stages.back().size;
  j["evaluations"] = r.evaluations;
  j["seconds"] = r.seconds;
  j["dimensions"] = static_cast<int>(r.dimensions.size());
  j["changes"] = r.changes;
  for (const auto& s : r.stages)
    j["stages"].push_back({{"size", s.size},
                           {"evaluations", s.evaluations},
                           {"before", s.before},
                           {"after", s.after}});
  write_file_atomic(out / "summary.json", j.dump(2) + "\n");
  if (!o.quiet)
    std::fprintf(stderr,
                 "multimat: %s: distance %.4f -> %.4f (%d evaluations, %.1f s, %zu parameters "
                 "changed); wrote %s\n",
                 o.positional[0].c_str(), r.before, r.after, r.evaluations, r.seconds,
                 r.changes.size(), out.string().c_str());
  return kExitOk;
}

Subcommand make_optimize() {
  Subcommand c;
  c.name = "optimize";
  c.summary = "fit a graph's parameters so that its render matches a target image";
  c.usage =
      "GRAPH --target IMG -o DIR [--time-limit S] [--max-evaluations N] [--params A,B,...] "
      "[--no-discrete] [--sizes 64,128,256] [--size N] [--seed N] [--graph NAME]";
  c.details =
      "The graph's capture render (orthographic, soft light, no highlight) is compared with the\n"
      "target by the texture distance (`multimat compare`); continuous parameters are fitted\n"
      "with BOBYQA on their catalog ranges, integers, enums and seeds by a discrete search\n"
      "(--no-discrete: only the continuous ones), from 64 px to 256 px (--sizes). Without\n"
      "--params the parameters that move the distance most are chosen. Writes graph.yaml,\n"
      "graph.sbs, the maps and render.png at --size (default 512), compare.png (target, before,\n"
      "after) and summary.json (distance before and after, evaluations, seconds, changes).";
  c.example =
      "multimat optimize materials/brick_running.yaml --target photos/brick.png -o out/opt "
      "--time-limit 30";
  c.run = run_optimize;
  return c;
}

}  // namespace

Subcommand optimize_subcommand() {
  return make_optimize();
}

}  // namespace mm
