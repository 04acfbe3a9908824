// `multimat report`: a self-contained HTML page of a material (renders, maps, graph picture,
// CompactSBS text).
#include <cstdio>
#include <filesystem>

#include "app/material_report.h"
#include "cli/cli.h"
#include "cli/cli_util.h"
#include "core/file_util.h"
#include "engine/engine.h"
#include "graph/validate.h"

namespace mm {
namespace {

namespace fs = std::filesystem;

int run_report(const CliOptions& o) {
  if (o.positional.size() != 1) throw UsageError("report takes one GRAPH file");
  if (o.output.empty()) throw UsageError("report needs an output directory (-o DIR)");
  const fs::path graph_path = o.positional[0];
  const std::string file = graph_path.string();
  const bool show = cli::progress_enabled(o.quiet);
  const app::OpenedPackage pkg = app::open_package(graph_path, cli::open_options(o));
  const app::RunnableGraph rg = app::runnable_graph(pkg, pkg.pick(o.graph));
  const Graph& g = rg.graph;
  cli::print_diagnostics(rg.diagnostics);
  const Catalog& cat = Catalog::builtin();
  if (cli::report_validation_errors(g, file)) return kExitBadInput;

  std::error_code ec;
  if (fs::exists(o.output, ec) && !fs::is_directory(o.output, ec)) {
    Diagnostic d;
    d.file = o.output;
    d.message = "output path exists and is not a directory";
    throw UserError(d);
  }

  EvalOptions eo;
  eo.seed = o.seed;
  const int size = o.size.value_or(512);
  eo.size_log2 = Int2{cli::log2_ceil(size), cli::log2_ceil(size)};
  app::bind_sources(eo, pkg, rg);
  cli::progress(show, "evaluating " + file + " (" + std::to_string(g.nodes.size()) + " nodes)");
  Engine engine(cat);
  const EvalResult result = engine.evaluate(g, eo);
  // The page shows what did evaluate; failures are reported as warnings and on the page.
  Diagnostics eval_diags = result.diagnostics;
  for (auto& d : eval_diags) {
    if (d.file.empty()) d.file = file;
    if (d.severity == Severity::Error) d.severity = Severity::Warning;
  }
  cli::print_diagnostics(eval_diags);

  ReportOptions ro;
  ro.max_tokens = o.max_tokens;
  ro.source_name = graph_path.filename().string();
  const std::vector<ReportFile> files = build_report(g, cat, result, ro);
  fs::create_directories(o.output, ec);
  if (ec) {
    Diagnostic d;
    d.file = o.output;
    d.message = "cannot create output directory: " + ec.message();
    throw UserError(d);
  }
  for (const auto& f : files) write_file_atomic(fs::path(o.output) / f.name, f.bytes);
  cli::progress(show, "wrote " + (fs::path(o.output) / "index.html").string() + " and " +
                          std::to_string(files.size() - 1) + " files");
  return kExitOk;
}

Subcommand make_report() {
  Subcommand c;
  c.name = "report";
  c.summary = "write an HTML page of a material: renders, maps, graph picture, CompactSBS";
  c.usage = "GRAPH -o DIR [--graph NAME] [--size N] [--seed N] [--max-tokens N]";
  c.details =
      "Writes DIR/index.html with render_plane.png, render_sphere.png, the five maps "
      "(basecolor,\nnormal, roughness, metallic, height: those the graph outputs), graph.png and "
      "graph.yaml next\nto it. All links are relative: the folder can be moved or served as is. "
      "Maps are evaluated\nat --size (default 512).";
  c.example = "multimat report examples/brick_wall.yaml -o out/brick_wall_report";
  c.run = run_report;
  return c;
}

}  // namespace

Subcommand report_subcommand() {
  return make_report();
}

}  // namespace mm
