// `multimat viz`: the graph picture (node boxes with previews, ports and edges) as PNG or SVG.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "cli/cli.h"
#include "cli/cli_util.h"
#include "core/file_util.h"
#include "engine/engine.h"
#include "graph/validate.h"
#include "viz/graph_picture.h"

namespace mm {
namespace {

namespace fs = std::filesystem;

int run_viz(const CliOptions& o) {
  if (o.positional.size() != 1) throw UsageError("viz takes one GRAPH file");
  if (o.output.empty()) throw UsageError("viz needs an output file (-o graph.png)");
  const fs::path graph_path = o.positional[0];
  const std::string file = graph_path.string();
  const bool show = cli::progress_enabled(o.quiet);
  const app::OpenedPackage pkg = app::open_package(graph_path, cli::open_options(o));
  const app::RunnableGraph rg = app::runnable_graph(pkg, pkg.pick(o.graph));
  const Graph& g = rg.graph;
  cli::print_diagnostics(rg.diagnostics);
  const Catalog& cat = Catalog::builtin();
  if (cli::report_validation_errors(g, file)) return kExitBadInput;

  EvalResult result;
  const bool previews = !o.no_previews;
  if (previews) {
    EvalOptions eo;
    eo.seed = o.seed;
    const int size = o.size.value_or(256);
    eo.size_log2 = Int2{cli::log2_ceil(size), cli::log2_ceil(size)};
    app::bind_sources(eo, pkg, rg);
    Engine engine(cat);
    result = engine.evaluate(g, eo);
    // The picture is drawn whatever failed (failed nodes get a red frame): report as warnings.
    for (auto& d : result.diagnostics) {
      if (d.file.empty()) d.file = file;
      if (d.severity == Severity::Error) d.severity = Severity::Warning;
    }
    cli::print_diagnostics(result.diagnostics);
  }
  GraphPictureOptions po;
  po.max_tokens = o.max_tokens;
  po.format = o.svg ? VizFormat::Svg : VizFormat::Png;
  po.previews = previews;
  const auto t0 = std::chrono::steady_clock::now();
  const VizPicture pic = graph_picture(g, cat, previews ? &result : nullptr, po);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const fs::path out = o.output;
  if (out.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(out.parent_path(), ec);
  }
  write_file_atomic(out, pic.bytes);
  char line[256];
  std::snprintf(line, sizeof line, "wrote %s (%dx%d, %zu nodes, drawn in %.0f ms)",
                out.string().c_str(), pic.width, pic.height, g.nodes.size(), ms);
  cli::progress(show, line);
  return kExitOk;
}

Subcommand make_viz() {
  Subcommand c;
  c.name = "viz";
  c.summary = "draw a graph: node boxes with previews, named ports, edges (PNG or SVG)";
  c.usage =
      "GRAPH -o FILE [--svg] [--max-tokens N] [--no-previews] [--graph NAME] [--size N] "
      "[--seed N]";
  c.details =
      "Evaluates the graph at --size (default 256) for the node previews (unless --no-previews), "
      "lays it\nout left to right (inputs left, outputs right) and draws it. The picture is at "
      "most --max-tokens\nvision tokens of 28x28 pixels (width*height <= N*784; larger graphs "
      "are scaled down).\nNodes that fail are drawn with a red frame and reported as warnings.";
  c.example = "multimat viz examples/brick_wall.yaml -o brick_wall_graph.png";
  c.run = run_viz;
  return c;
}

}  // namespace

Subcommand viz_subcommand() {
  return make_viz();
}

}  // namespace mm
