// `multimat generate`: node-by-node synthesis of materials with the tree search (synth/search.h),
// unconditional or from a target image, with the embedded model or an OpenAI-compatible server.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "app/index_build.h"
#include "cli/cli.h"
#include "cli/cli_util.h"
#include "compact/compact.h"
#include "core/file_util.h"
#include "core/hash.h"
#include "engine/engine.h"
#include "io/image_io.h"
#include "models/load_model.h"
#include "optimize/param_fit.h"
#include "render/pbr.h"
#include "render/preview.h"
#include "sbs/sbs_writer.h"
#include "synth/inverse.h"
#include "synth/search.h"
#include "viz/graph_picture.h"

namespace mm {
namespace {

namespace fs = std::filesystem;

std::unique_ptr<Model> make_model(const CliOptions& o) {
  ModelOptions mo;
  mo.model = o.model;
  mo.server = o.server;
  mo.model_name = o.model_name;
  mo.server_flavour = o.server_flavour;
  mo.api_key_env = o.api_key_env;
  mo.completions = o.completions;
  if (std::string why = model_options_conflict(mo); !why.empty()) throw UsageError(why);
  return load_model(mo);
}

// The target as the conditioning expects it: a 512x512 RGBA image.
Image load_target(const std::string& path) {
  Image img = read_image(path);
  if (img.channels() != 4) img = convert_channels(img, 4);
  if (img.width() != 512 || img.height() != 512) img = box_resize(img, 512, 512);
  return img;
}

std::string fmt_seconds(double s) {
  char buf[32];
  if (s >= 90)
    std::snprintf(buf, sizeof buf, "%dm%02ds", int(s) / 60, int(s) % 60);
  else
    std::snprintf(buf, sizeof buf, "%.1fs", s);
  return buf;
}

nlohmann::json stats_json(const SearchResult& r) {
  const SearchStats& s = r.stats;
  return {{"valid", r.valid},
          {"failure", r.failure},
          {"nodes", r.graph.nodes.size()},
          {"generated", s.generated},
          {"rejected", s.rejected},
          {"dropped", s.dropped},
          {"discarded", s.discarded},
          {"ner", s.ner()},
          {"repaired_deletion", s.repaired_deletion},
          {"repaired_conversion", s.repaired_conversion},
          {"repaired_deletion_pct", s.repaired_deletion_pct()},
          {"repaired_conversion_pct", s.repaired_conversion_pct()},
          {"end_rejected", s.end_rejected},
          {"samples", s.samples},
          {"model_calls", s.model_calls},
          {"backtracks", s.backtracks},
          {"graphs_sampled", s.graphs_sampled},
          {"seconds", s.seconds},
          {"model_seconds", s.model_seconds},
          {"distance", r.distance}};
}

// Writes one sample's files; every file atomically. Returns false when the maps could not be
// computed (the graph and log are written anyway).
bool write_sample(const fs::path& dir, const Graph& graph, bool valid, const SearchLog& log,
                  Engine& engine, int size, nlohmann::json& info) {
  fs::create_directories(dir);
  write_file_atomic(dir / "search.jsonl", log.jsonl());
  write_file_atomic(dir / "graph.yaml", write_compact_graph(graph));
  if (!valid) return false;
  write_file_atomic(dir / "graph.sbs", write_sbs(graph));
  EvalOptions eo;
  eo.size_log2 = Int2{cli::log2_ceil(size), cli::log2_ceil(size)};
  eo.seed = 0;
  EvalResult er = engine.evaluate(graph, eo);
  if (!er.ok()) {
    info["failure"] = "the graph does not execute at " + std::to_string(size) + " px";
    return false;
  }
  for (const Node* out : graph.outputs()) {
    int idx = graph.index_of(out->id);
    if (idx < 0 || er.nodes[idx].outputs.empty() || !er.nodes[idx].outputs[0]) continue;
    write_file_atomic(dir / (output_file_stem(*out) + ".png"),
                      encode_png(*er.nodes[idx].outputs[0]));
  }
  RenderOptions ro;
  Image render = render_material(maps_from_outputs(graph, er), ro);
  write_file_atomic(dir / "render.png", encode_png(render));
  VizPicture pic = graph_picture(graph, Catalog::builtin(), &er);
  write_file_atomic(dir / "graph.png", pic.bytes);
  return true;
}

// The capture render of `g` at 256 px (for the comparison picture); a black square when the
// graph gives none.
Image capture_of(const Graph& g, Engine& engine) {
  EvalOptions eo;
  eo.size_log2 = Int2{8, 8};
  const EvalResult r = engine.evaluate(g, eo);
  try {
    if (r.ok()) return capture_render(g, r, 256);
  } catch (const UserError&) {
  }
  return Image(256, 256, 4, 0.f);
}

nlohmann::json candidate_json(const InverseCandidate& c) {
  if (c.distance < 0) return nullptr;
  return {{"origin", c.origin}, {"distance", c.distance}};
}

// Inverse generation of one sample: retrieval, search, optimization (synth/inverse.h); the
// sample's files plus compare.png (target | retrieved | after search | after optimization).
bool generate_for_target(const CliOptions& o, Model& model, const TextureIndex& index,
                         const Image& target, SearchOptions so, const fs::path& dir, int size,
                         Engine& engine, nlohmann::json& info) {
  SearchLog log;
  so.log = &log;
  InverseOptions io;
  io.time_limit = o.time_limit_set ? o.time_limit : 60;
  io.search_options = so;
  io.search = so.beam_width > 0;
  io.optimize = !o.no_optimize;
  io.retrieved = o.no_retrieval ? 0 : io.retrieved;
  io.optimize_options.seed = so.seed;
  if (cli::progress_enabled(o.quiet))
    io.progress = [&](const std::string& line) {
      std::fprintf(stderr, "\rmultimat: %s: %s\n", so.graph_name.c_str(), line.c_str());
    };
  const InverseResult r = run_inverse(model, index, target, io, &engine);
  info = stats_json(r.search);
  const bool found = r.best.distance >= 0;
  info["valid"] = found;
  if (!found) info["failure"] = "no candidate executed: " + r.search.failure;
  info["distance"] = found ? r.best.distance : -1;
  info["origin"] = found ? r.best.origin : "";
  info["retrieved"] = candidate_json(r.retrieved);
  info["searched"] = candidate_json(r.searched);
  info["candidates"] = static_cast<int>(r.candidates.size());
  info["optimized"] = nlohmann::json::array();
  for (const auto& opt : r.optimized)
    info["optimized"].push_back({{"before", opt.before},
                                 {"after", opt.after},
                                 {"evaluations", opt.evaluations},
                                 {"seconds", opt.seconds},
                                 {"changes", opt.changes.size()}});
  info["seconds"] = r.seconds;
  info["retrieval_seconds"] = r.retrieval_seconds;
  info["search_seconds"] = r.search_seconds;
  info["optimize_seconds"] = r.optimize_seconds;
  Graph best = r.best.graph;
  best.name = so.graph_name;
  const bool ok = write_sample(dir, best, found, log, engine, size, info);
  if (ok) {
    // target | retrieved | after search | after optimization (the best, whatever made it).
    const Image none(256, 256, 4, 0.f);
    const Image a = r.retrieved.distance >= 0 ? capture_of(r.retrieved.graph, engine) : none;
    const Image b = r.searched.distance >= 0 ? capture_of(r.searched.graph, engine) : none;
    const Image c = capture_of(r.best.graph, engine);
    write_file_atomic(dir / "compare.png", encode_png(side_by_side({&target, &a, &b, &c}, 256)));
  }
  return ok;
}

int run_generate(const CliOptions& o) {
  if (!o.positional.empty())
    throw UsageError("generate takes no positional arguments (got '" + o.positional[0] + "')");
  if (o.output.empty()) throw UsageError("generate needs an output directory (-o DIR)");
  const PromptMode mode = parse_prompt_mode(o.synth_mode, "--mode");
  std::optional<Image> target;
  if (!o.target.empty()) target = load_target(o.target);
  std::unique_ptr<Model> model = make_model(o);
  const fs::path out_dir = o.output;
  fs::create_directories(out_dir);
  const int size = o.size.value_or(512);
  const bool show = cli::progress_enabled(o.quiet);

  Engine engine;
  engine.set_cache_budget(1ull << 30);
  // Inverse generation reads the retrieval index (built once, then cached).
  TextureIndex index;
  if (target && !o.no_retrieval) {
    if (!o.index.empty()) {
      // An index the user names is used as it is (it may be built from other graphs).
      index = load_index(o.index);
    } else {
      const fs::path file = app::default_index_path();
      if (show) std::fprintf(stderr, "multimat: reading the retrieval index %s\n", file.c_str());
      bool rebuilt = false;
      index = app::load_or_build_index(app::default_index_options(), file, &rebuilt);
      if (show && rebuilt)
        std::fprintf(stderr, "multimat: built the retrieval index (%zu entries)\n",
                     index.entries.size());
    }
  }
  nlohmann::json summary = nlohmann::json::array();
  int valid = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < o.num; ++i) {
    SearchOptions so;
    so.mode = mode;
    so.tree_search = !o.no_tree_search;
    so.max_nodes = o.max_nodes;
    so.max_seconds = o.time_limit;
    so.beam_width = o.beam;
    so.seed = hash_u64(o.seed, static_cast<uint64_t>(i));
    char name[32];
    std::snprintf(name, sizeof name, "sample_%03d", i);
    so.graph_name = name;
    if (show)
      so.progress = [&, i](const SearchProgress& p) {
        double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::string eta = i > 0 ? fmt_seconds(elapsed / i * (o.num - i)) : "?";
        std::fprintf(stderr,
                     "\rmultimat: sample %d/%d: %d nodes, %d backtracks, %d samples%s, "
                     "ETA %s   ",
                     i + 1, o.num, p.nodes, p.backtracks, p.samples,
                     p.graphs > 1 ? (", " + std::to_string(p.graphs) + " graphs").c_str() : "",
                     eta.c_str());
        std::fflush(stderr);
      };
    nlohmann::json info;
    bool ok = false;
    if (target) {
      ok = generate_for_target(o, *model, index, *target, so, out_dir / name, size, engine, info);
    } else {
      SearchLog log;
      so.log = &log;
      const SearchResult r = run_search(*model, so, &engine);
      info = stats_json(r);
      ok = write_sample(out_dir / name, r.graph, r.valid, log, engine, size, info);
      if (!ok && r.valid) info["valid"] = false;
    }
    info["sample"] = name;
    if (ok) ++valid;
    if (!ok) {
      if (show) std::fprintf(stderr, "\n");
      std::fprintf(stderr, "multimat: %s: no valid material: %s\n", name,
                   info.value("failure", std::string("the graph does not execute")).c_str());
    }
    summary.push_back(std::move(info));
  }
  if (show) std::fprintf(stderr, "\n");
  write_file_atomic(out_dir / "summary.json", summary.dump(1) + "\n");
  if (!o.quiet)
    std::printf("%d of %d samples valid, written to %s\n", valid, o.num, out_dir.string().c_str());
  return valid == o.num ? kExitOk : kExitBadInput;
}

Subcommand make_cmd() {
  Subcommand c;
  c.name = "generate";
  c.summary = "generate materials node by node with the tree search (embedded model or a server)";
  c.usage =
      "-o DIR [--target IMAGE [--no-optimize] [--no-retrieval] [--index FILE]] [--model "
      "embedded|PATH | --server URL --model-name NAME] [options]";
  c.details =
      "Writes DIR/sample_NNN/ per sample: graph.yaml, graph.sbs, basecolor/normal/roughness/"
      "metallic/height.png, render.png, graph.png and search.jsonl (draw it with `multimat "
      "trace`), and DIR/summary.json with the statistics of every sample (validity, NER, repairs, "
      "samples, time). Exit status 1 when a sample found no valid material. See "
      "docs/synthesis.md.\n"
      "With --target IMAGE (inverse generation, docs/inverse.md): the nearest graphs of the "
      "retrieval index (`multimat index`, built on first use), the tree search seeded by them "
      "and scored by the texture distance of the capture render, then the parameters of the "
      "best two optimized; --time-limit (default 60 s) covers the three steps. Each sample "
      "also gets compare.png (target | retrieved | after search | after optimization) and its "
      "summary the distances and seconds of each step.";
  c.example = "multimat generate --target photo.png -o out/";
  c.run = run_generate;
  return c;
}

}  // namespace

Subcommand generate_subcommand() {
  return make_cmd();
}

}  // namespace mm
