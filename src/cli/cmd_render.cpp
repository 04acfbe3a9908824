// `multimat render`: evaluates a CompactSBS graph and writes one image per graph output.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <set>

#include "cli/cli.h"
#include "cli/cli_util.h"
#include "core/thread_pool.h"
#include "engine/engine.h"
#include "graph/validate.h"
#include "io/image_io.h"
#include "render/render_cli.h"

namespace mm {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void input_error(const std::string& file, const std::string& field,
                              const std::string& msg) {
  Diagnostic d;
  d.file = file;
  d.field = field;
  d.message = msg;
  throw UserError(d);
}

// Identifiers of the graph's image inputs.
std::set<std::string> graph_input_ids(const Graph& g, const Catalog& cat) {
  std::set<std::string> ids;
  for (const auto& n : g.nodes) {
    const NodeDef* def = node_def(n, cat);
    if (!def || def->kind != NodeKind::Input) continue;
    const Value* v = param_value(n, *def, "identifier");
    if (v && std::holds_alternative<std::string>(*v)) ids.insert(std::get<std::string>(*v));
  }
  return ids;
}

// Output identifiers come from the graph file: keep them to safe file-name characters.
std::string safe_stem(const std::string& s) {
  std::string out;
  for (char c : s) {
    bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
              c == '_' || c == '-' || c == '.';
    out += ok ? c : '_';
  }
  if (out.empty() || out[0] == '.') out.insert(out.begin(), '_');
  return out;
}

int log2_exact(int n) {
  int k = 0;
  while ((1 << k) < n) ++k;
  return k;
}

int render_graph(const CliOptions& o, const cli::LoadedGraph& loaded, const fs::path& graph_path);

int run_render(const CliOptions& o) {
  if (o.positional.size() != 1)
    throw UsageError(o.positional.empty() ? "render needs a GRAPH file"
                                          : "render takes one GRAPH file, got " +
                                                std::to_string(o.positional.size()) + " arguments");
  if (o.output.empty()) throw UsageError("render needs an output directory (-o DIR)");
  const fs::path graph_path = o.positional[0];
  const std::string graph_file = graph_path.string();

  // A package with several graphs and no --graph: every graph into DIR/<graph name>/.
  cli::LoadedGraph loaded = cli::load_package(graph_path, o.package_paths);
  // An .sbs's own sub-graphs (and those the package path resolves) execute inlined.
  cli::inline_local_sub_graphs(loaded, graph_path, o.package_paths, o.graph);
  if (o.graph.empty() && loaded.package.graphs.size() > 1) {
    const RenderCliSettings settings{o.render_scene, o.render_size, o.env, o.normal_format,
                                     o.previews};
    check_render_settings(settings);
    int status = kExitOk;
    for (size_t i = 0; i < loaded.package.graphs.size(); ++i) {
      loaded.index = i;
      const std::string sub = safe_stem(loaded.graph().name);
      CliOptions each = o;
      each.output = (fs::path(o.output) / sub).string();
      if (!o.previews.empty()) each.previews = (fs::path(o.previews) / sub).string();
      try {
        if (render_graph(each, loaded, graph_path) != kExitOk) status = kExitBadInput;
      } catch (const UserError& e) {
        Diagnostic d = e.diagnostic();
        if (d.file.empty()) d.file = graph_file;
        if (d.graph.empty()) d.graph = loaded.graph().name;
        cli::print_diagnostic(d);
        status = kExitBadInput;
      }
    }
    return status;
  }
  cli::pick_graph(loaded, o.graph, graph_file);
  return render_graph(o, loaded, graph_path);
}

int render_graph(const CliOptions& o, const cli::LoadedGraph& loaded, const fs::path& graph_path) {
  const std::string graph_file = graph_path.string();
  const bool show = cli::progress_enabled(o.quiet);
  const Catalog& cat = Catalog::builtin();
  const Graph& g = loaded.graph();
  Diagnostics diags = validate(g, cat);
  for (auto& d : diags)
    if (d.file.empty()) d.file = graph_file;
  if (cli::print_diagnostics(diags) > 0) return kExitBadInput;
  const RenderCliSettings render_settings{o.render_scene, o.render_size, o.env, o.normal_format,
                                          o.previews};
  check_render_settings(render_settings);  // fail before anything is written

  EvalOptions eo;
  eo.seed = o.seed;
  if (o.size) eo.size_log2 = Int2{log2_exact(*o.size), log2_exact(*o.size)};
  if (o.memory_budget_mib) eo.memory_budget = *o.memory_budget_mib << 20;
  // Only the outputs are written, unless every node gets a preview.
  eo.keep_intermediates = !o.previews.empty();

  const std::set<std::string> input_ids = graph_input_ids(g, cat);
  for (const auto& [name, file] : o.inputs) {
    if (!input_ids.count(name)) {
      std::string known;
      for (const auto& id : input_ids) known += (known.empty() ? "" : ", ") + id;
      input_error(
          graph_file, "--input",
          "the graph has no image input '" + name + "'" +
              (known.empty() ? " (it has no image inputs)" : " (its inputs: " + known + ")"));
    }
    eo.inputs[name] = std::make_shared<const Image>(read_image(file));
  }

  eo.load_resource = cli::make_resource_loader(graph_path, loaded.package);
  eo.functions = &loaded.package.functions;
  eo.resource_dir = graph_path.has_parent_path() ? graph_path.parent_path().string() : ".";

  std::unique_ptr<ThreadPool> pool;
  if (o.threads > 0) {
    pool = std::make_unique<ThreadPool>(o.threads);
    eo.pool = pool.get();
  }

  cli::progress(show, "rendering " + graph_file + " (" + std::to_string(g.nodes.size()) + " nodes" +
                          (o.size ? ", " + std::to_string(*o.size) + " px" : std::string()) + ")");
  const auto t0 = std::chrono::steady_clock::now();
  Engine engine(cat);
  EvalResult r = engine.evaluate(g, eo);
  for (auto& d : r.diagnostics)
    if (d.file.empty()) d.file = graph_file;
  cli::print_diagnostics(r.diagnostics);
  if (!r.ok()) {
    std::fprintf(stderr, "multimat: error: %s: graph %s: evaluation failed; nothing written\n",
                 graph_file.c_str(), g.name.c_str());
    return kExitBadInput;
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  char took[32];
  std::snprintf(took, sizeof took, "%.2f s", secs);
  cli::progress(show, "evaluated " + std::to_string(r.executed) + " nodes in " + took);

  // Gather every output before writing any, so a missing image writes nothing.
  struct Pending {
    fs::path path;
    ImagePtr image;
  };
  std::vector<Pending> pending;
  std::set<std::string> used;
  const std::string ext = o.format == "exr" ? ".exr" : ".png";
  for (const Node* out : g.outputs()) {
    int idx = g.index_of(out->id);
    MM_INTERNAL_ASSERT(idx >= 0);
    const NodeResult& nr = r.nodes[idx];
    if (nr.outputs.empty() || !nr.outputs[0])
      input_error(graph_file, "", "output node '" + out->id + "' produced no image");
    std::string stem = safe_stem(output_file_stem(*out));
    if (used.count(stem)) stem += "_" + safe_stem(out->id);
    used.insert(stem);
    pending.push_back({fs::path(o.output) / (stem + ext), nr.outputs[0]});
  }
  if (pending.empty()) input_error(graph_file, "", "the graph has no outputs; nothing to write");

  std::error_code ec;
  if (fs::exists(o.output, ec) && !fs::is_directory(o.output, ec))
    input_error(o.output, "", "output path exists and is not a directory");
  fs::create_directories(o.output, ec);
  if (ec) input_error(o.output, "", "cannot create output directory: " + ec.message());
  const PngBits bits = o.format == "png16" ? PngBits::Sixteen : PngBits::Eight;
  for (const auto& p : pending) {
    write_image(p.path, *p.image, bits);
    cli::progress(show, "wrote " + p.path.string());
  }
  render_outputs(g, r, render_settings, o.output, eo.pool,
                 [&](const std::string& m) { cli::progress(show, m); });
  return kExitOk;
}

Subcommand make_render() {
  Subcommand c;
  c.name = "render";
  c.summary = "evaluate a CompactSBS graph and write its output maps";
  c.usage =
      "GRAPH -o DIR [--graph NAME] [--size N] [--seed N] [--input NAME=FILE]... [--format "
      "png8|png16|exr] [--render plane|sphere|none] [--render-size N] [--env FILE.exr] "
      "[--normal-format directx|opengl] [--previews DIR] [--package-path DIR]...";
  c.details =
      "Writes one file per graph output: basecolor, normal, roughness, metallic, height (by "
      "usage),\nothers by identifier. A package of several graphs without --graph renders each "
      "graph into\nDIR/<graph name>/. Files are written only when the whole graph evaluated; "
      "each is written\natomically. Bitmap paths in the graph resolve relative to its folder and "
      "may not leave it.\nAn .sbs package's sub-graph instances of its own graphs and of local "
      ".sbs files are inlined;\nwith --package-path, also those of dependencies found there.";
  c.example = "multimat render examples/brick_wall.yaml --size 1024 --seed 3 -o out/";
  c.run = run_render;
  return c;
}

}  // namespace

MM_REGISTER_SUBCOMMAND(make_render());

}  // namespace mm
