// `multimat render`: evaluates the graphs of a package (or CompactSBS file) and writes one image
// per graph output; a graph that cannot render is reported and the others still render.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <set>

#include "app/package_open.h"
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

std::string str_param(const Node& n, const char* key) {
  auto it = n.params.find(key);
  if (it == n.params.end()) return {};
  auto s = std::get_if<std::string>(&it->second.value);
  return s ? *s : std::string();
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

// What became of one graph.
struct GraphOutcome {
  bool evaluated = false;  // the evaluation ran (validation passed)
  int outputs = 0;         // output nodes
  int written = 0;         // output files written (or, with --list, that would be)
  std::string reason;      // first reason when not every output rendered
};

struct Renderer {
  const CliOptions& o;
  const app::OpenedPackage& pkg;
  const Catalog& cat = Catalog::builtin();
  bool show = false;
  std::unique_ptr<ThreadPool> pool;
  std::map<std::string, ImagePtr> inputs;  // --input images, read once

  std::string file() const { return pkg.file.string(); }

  void print_all(Diagnostics ds, const std::string& graph) const {
    for (auto& d : ds) {
      if (d.file.empty()) d.file = file();
      if (d.graph.empty()) d.graph = graph;
    }
    cli::print_diagnostics(ds);
  }

  EvalOptions eval_options(const app::RunnableGraph& rg) const {
    EvalOptions eo;
    eo.seed = o.seed;
    if (o.size) eo.size_log2 = Int2{log2_exact(*o.size), log2_exact(*o.size)};
    if (o.memory_budget_mib) eo.memory_budget = *o.memory_budget_mib << 20;
    // Only the outputs are written, unless every node gets a preview.
    eo.keep_intermediates = !o.previews.empty();
    eo.pool = pool.get();
    app::bind_sources(eo, pkg, rg);
    return eo;
  }

  // Renders graph `index` into `out_dir` (nothing is written with --list).
  GraphOutcome render(size_t index, const fs::path& out_dir, const fs::path& previews_dir) {
    GraphOutcome oc;
    const Graph& as_read = pkg.package.graphs[index];
    for (const Node& n : as_read.nodes) oc.outputs += n.type == "output";
    app::RunnableGraph rg = app::runnable_graph(pkg, index);
    const Graph& g = rg.graph;
    print_all(rg.diagnostics, g.name);
    Diagnostics diags = validate(g, cat);
    const bool invalid = has_errors(diags);
    if (invalid) {
      print_all(diags, g.name);  // otherwise the engine reports them with its own
      for (const auto& d : diags)
        if (d.severity == Severity::Error) {
          Diagnostic c = d;
          c.file.clear();
          c.graph.clear();
          oc.reason = c.to_string();
          break;
        }
      return oc;
    }
    if (oc.outputs == 0) {
      oc.reason = "the graph has no output node";
      return oc;
    }
    EvalOptions eo = eval_options(rg);
    // An --input binds the input of that name in every graph that has one.
    const std::set<std::string> input_ids = graph_input_ids(g, cat);
    for (const auto& [name, img] : inputs)
      if (input_ids.count(name)) eo.inputs[name] = img;

    cli::progress(show, "rendering " + file() + ": graph " + g.name + " (" +
                            std::to_string(g.nodes.size()) + " nodes" +
                            (o.size ? ", " + std::to_string(*o.size) + " px" : std::string()) +
                            ")");
    const auto t0 = std::chrono::steady_clock::now();
    Engine engine(cat);
    EvalResult r = engine.evaluate(g, eo);
    oc.evaluated = true;
    print_all(r.diagnostics, g.name);
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    char took[32];
    std::snprintf(took, sizeof took, "%.2f s", secs);
    cli::progress(show, "evaluated " + std::to_string(r.executed) + " nodes in " + took);

    // Every output that computed is written; the others are named with the first failure.
    struct Pending {
      fs::path path;
      ImagePtr image;
    };
    std::vector<Pending> pending;
    std::set<std::string> used;
    const std::string ext = o.format == "exr" ? ".exr" : ".png";
    std::string first_failure;
    for (const auto& d : r.diagnostics)
      if (d.severity == Severity::Error && first_failure.empty()) {
        Diagnostic c = d;
        c.file.clear();
        c.graph.clear();
        first_failure = c.to_string();
      }
    for (const Node* out : g.outputs()) {
      int idx = g.index_of(out->id);
      MM_INTERNAL_ASSERT(idx >= 0);
      const NodeResult& nr = r.nodes[idx];
      if (nr.outputs.empty() || !nr.outputs[0]) {
        const std::string id = str_param(*out, "identifier");
        Diagnostic d;
        d.file = file();
        d.graph = g.name;
        d.node = out->id;
        d.message = "output '" + (id.empty() ? out->id : id) + "' not written" +
                    (first_failure.empty() ? "" : ": " + first_failure);
        cli::print_diagnostic(d);
        if (oc.reason.empty()) oc.reason = first_failure.empty() ? d.message : first_failure;
        continue;
      }
      std::string stem = safe_stem(output_file_stem(*out));
      if (used.count(stem)) stem += "_" + safe_stem(out->id);
      used.insert(stem);
      pending.push_back({out_dir / (stem + ext), nr.outputs[0]});
    }
    oc.written = static_cast<int>(pending.size());
    if (o.list || pending.empty()) return oc;

    std::error_code ec;
    if (fs::exists(out_dir, ec) && !fs::is_directory(out_dir, ec))
      input_error(out_dir.string(), "", "output path exists and is not a directory");
    fs::create_directories(out_dir, ec);
    if (ec) input_error(out_dir.string(), "", "cannot create output directory: " + ec.message());
    const PngBits bits = o.format == "png16" ? PngBits::Sixteen : PngBits::Eight;
    for (const auto& p : pending) {
      write_image(p.path, *p.image, bits);
      cli::progress(show, "wrote " + p.path.string());
    }
    const RenderCliSettings settings{o.render_scene, o.render_size, o.env, o.normal_format,
                                     previews_dir.string()};
    std::vector<std::string> guessed;
    render_outputs(
        g, r, settings, out_dir, eo.pool, [&](const std::string& m) { cli::progress(show, m); },
        &guessed);
    if (!o.quiet)
      for (const auto& gu : guessed)
        std::fprintf(stderr, "multimat: note: %s: graph %s: render.png takes %s (no usage set)\n",
                     file().c_str(), g.name.c_str(), gu.c_str());
    return oc;
  }

  // --list: one block per graph.
  void describe(size_t index, const GraphOutcome& oc) const {
    const Graph& g = pkg.package.graphs[index];
    std::printf("graph %s: %zu nodes\n", g.name.c_str(), g.nodes.size());
    for (const Node& n : g.nodes) {
      if (n.type != "output") continue;
      const std::string usage = str_param(n, "usage");
      std::printf("  output %s%s -> %s\n", str_param(n, "identifier").c_str(),
                  usage.empty() ? " (no usage)" : (" (" + usage + ")").c_str(),
                  (safe_stem(output_file_stem(n)) + (o.format == "exr" ? ".exr" : ".png")).c_str());
    }
    for (const auto& id : graph_input_ids(g, cat)) std::printf("  input %s\n", id.c_str());
    std::set<std::string> deps;
    for (const Node& n : g.nodes)
      if (n.custom_def && n.custom_def->kind == NodeKind::Library)
        deps.insert(n.custom_def->sbs_package);
      else if (const NodeDef* d = node_def(n, cat); d && d->kind == NodeKind::Library)
        deps.insert(d->sbs_package);
    for (const auto& d : deps) std::printf("  uses %s\n", d.c_str());
    if (oc.evaluated && oc.reason.empty())
      std::printf("  renders: yes (%d of %d outputs)\n", oc.written, oc.outputs);
    else if (oc.written > 0)
      std::printf("  renders: partly (%d of %d outputs): %s\n", oc.written, oc.outputs,
                  oc.reason.c_str());
    else
      std::printf("  renders: no: %s\n", oc.reason.c_str());
  }
};

int run_render(const CliOptions& o) {
  if (o.positional.size() != 1)
    throw UsageError(o.positional.empty() ? "render needs a GRAPH file"
                                          : "render takes one GRAPH file, got " +
                                                std::to_string(o.positional.size()) + " arguments");
  if (o.output.empty() && !o.list) throw UsageError("render needs an output directory (-o DIR)");
  const fs::path graph_path = o.positional[0];
  const RenderCliSettings settings{o.render_scene, o.render_size, o.env, o.normal_format,
                                   o.previews};
  check_render_settings(settings);  // fail before anything is written

  const app::OpenedPackage pkg = app::open_package(graph_path, cli::open_options(o));
  const std::string file = pkg.file.string();
  if (pkg.package.graphs.empty())
    input_error(file, "",
                pkg.package.functions.empty() ? "the file holds no graph; nothing to render"
                                              : "the file holds no graph (only " +
                                                    std::to_string(pkg.package.functions.size()) +
                                                    " function definitions); nothing to render");
  std::vector<size_t> which;
  if (!o.graph.empty())
    which.push_back(pkg.pick(o.graph));
  else
    for (size_t i = 0; i < pkg.package.graphs.size(); ++i) which.push_back(i);

  Renderer rd{o, pkg};
  rd.show = cli::progress_enabled(o.quiet) && !o.list;
  // Every --input names an image input of a graph rendered; then the files are read.
  std::set<std::string> input_ids;
  for (size_t idx : which)
    for (const auto& id : graph_input_ids(pkg.package.graphs[idx], Catalog::builtin()))
      input_ids.insert(id);
  for (const auto& [name, f] : o.inputs)
    if (!input_ids.count(name)) {
      std::string known;
      for (const auto& id : input_ids) known += (known.empty() ? "" : ", ") + id;
      input_error(
          file, "--input",
          std::string(which.size() > 1 ? "no graph has" : "the graph has no") + " image input '" +
              name + "'" +
              (known.empty() ? " (it has no image inputs)" : " (its inputs: " + known + ")"));
    }
  for (const auto& [name, f] : o.inputs)
    rd.inputs[name] = std::make_shared<const Image>(read_image(f));
  if (o.threads > 0) rd.pool = std::make_unique<ThreadPool>(o.threads);
  // A package of several graphs without --graph: every graph into DIR/<graph name>/.
  const bool nested = which.size() > 1 || (o.graph.empty() && pkg.package.graphs.size() > 1);
  int rendered = 0, failed = 0, outputs = 0;
  std::set<std::string> used_dirs;
  for (size_t idx : which) {
    const Graph& g = pkg.package.graphs[idx];
    fs::path out_dir = o.output, previews = o.previews;
    if (nested) {
      std::string sub = safe_stem(g.name);
      for (int k = 2; used_dirs.count(sub); ++k) sub = safe_stem(g.name) + "_" + std::to_string(k);
      used_dirs.insert(sub);
      out_dir /= sub;
      if (!o.previews.empty()) previews /= sub;
    }
    GraphOutcome oc;
    try {
      oc = rd.render(idx, out_dir, previews);
    } catch (const UserError& e) {
      Diagnostic d = e.diagnostic();
      if (d.file.empty()) d.file = file;
      if (d.graph.empty()) d.graph = g.name;
      cli::print_diagnostic(d);
      Diagnostic c = d;
      c.file.clear();
      c.graph.clear();
      oc.reason = c.to_string();
    }
    if (o.list) rd.describe(idx, oc);
    outputs += oc.written;
    if (oc.written > 0) ++rendered;
    if (oc.written == 0 || !oc.reason.empty()) {
      ++failed;
      if (!o.list)
        std::fprintf(stderr, "multimat: error: %s: graph %s: %s: %s\n", file.c_str(),
                     g.name.c_str(), oc.written ? "rendered partly" : "not rendered",
                     oc.reason.c_str());
    }
  }
  if (!o.quiet && !o.list && (which.size() > 1 || failed))
    std::fprintf(stderr, "multimat: %s: %d of %zu graph%s rendered, %d output%s written\n",
                 file.c_str(), rendered, which.size(), which.size() == 1 ? "" : "s", outputs,
                 outputs == 1 ? "" : "s");
  if (rendered == 0) return kExitBadInput;
  return o.strict && failed ? kExitBadInput : kExitOk;
}

Subcommand make_render() {
  Subcommand c;
  c.name = "render";
  c.summary = "evaluate the graphs of a package or CompactSBS file and write their output maps";
  c.usage =
      "GRAPH -o DIR [--graph NAME] [--size N] [--seed N] [--input NAME=FILE]... [--format "
      "png8|png16|exr] [--render plane|sphere|none] [--render-size N] [--env FILE.exr] "
      "[--normal-format directx|opengl] [--previews DIR] [--package-path DIR]... [--sandbox "
      "DIR]... [--strict] [--list]";
  c.details =
      "Writes one file per graph output: basecolor, normal, roughness, metallic, height by usage,"
      "\nthe others (and outputs without usage) by identifier. A package of several graphs "
      "without\n--graph renders each graph into DIR/<graph name>/; a graph that cannot render is "
      "reported\n(file, graph, node, reason) and the others still render. Exit status 1 only when "
      "nothing\nrendered, or with --strict when anything failed. render.png assigns maps by usage, "
      "and by\nthe output's name where the usage is missing (the guesses are printed). "
      "Dependencies and\nbitmaps resolve as in Designer: relative to the package (../ included), "
      "then by file name\nunder the --package-path folders; an .sbs's local sub-graphs are "
      "inlined. --sandbox DIR\nconfines every read to DIR (and the package path).";
  c.example = "multimat render examples/brick_wall.yaml --size 1024 --seed 3 -o out/";
  c.run = run_render;
  return c;
}

}  // namespace

Subcommand render_subcommand() {
  return make_render();
}

}  // namespace mm
