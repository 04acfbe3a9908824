// `multimat generate`: node-by-node synthesis of materials with the tree search (synth/search.h),
// unconditional or from a target image, with the embedded model or an OpenAI-compatible server.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/cli.h"
#include "cli/cli_util.h"
#include "compact/compact.h"
#include "core/file_util.h"
#include "core/hash.h"
#include "engine/engine.h"
#include "eval/image_distance.h"
#include "io/image_io.h"
#include "models/load_model.h"
#include "render/pbr.h"
#include "render/preview.h"
#include "sbs/sbs_writer.h"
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
bool write_sample(const fs::path& dir, const SearchResult& r, const SearchLog& log, Engine& engine,
                  const CliOptions& o, int size, const Image* target, nlohmann::json& info) {
  fs::create_directories(dir);
  write_file_atomic(dir / "search.jsonl", log.jsonl());
  write_file_atomic(dir / "graph.yaml", write_compact_graph(r.graph));
  if (!r.valid) return false;
  write_file_atomic(dir / "graph.sbs", write_sbs(r.graph));
  EvalOptions eo;
  eo.size_log2 = Int2{cli::log2_ceil(size), cli::log2_ceil(size)};
  eo.seed = 0;
  EvalResult er = engine.evaluate(r.graph, eo);
  if (!er.ok()) {
    info["failure"] = "the graph does not execute at " + std::to_string(size) + " px";
    return false;
  }
  for (const Node* out : r.graph.outputs()) {
    int idx = r.graph.index_of(out->id);
    if (idx < 0 || er.nodes[idx].outputs.empty() || !er.nodes[idx].outputs[0]) continue;
    write_file_atomic(dir / (output_file_stem(*out) + ".png"),
                      encode_png(*er.nodes[idx].outputs[0]));
  }
  RenderOptions ro;
  Image render = render_material(maps_from_outputs(r.graph, er), ro);
  write_file_atomic(dir / "render.png", encode_png(render));
  if (target) info["distance_512"] = image_distance(render, *target).total;
  VizPicture pic = graph_picture(r.graph, Catalog::builtin(), &er);
  write_file_atomic(dir / "graph.png", pic.bytes);
  (void)o;
  return true;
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
  nlohmann::json summary = nlohmann::json::array();
  int valid = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < o.num; ++i) {
    SearchLog log;
    SearchOptions so;
    so.mode = mode;
    // --beam 0: the search runs unconditionally; the target only scores the result.
    so.target = target && o.beam > 0 ? &*target : nullptr;
    so.tree_search = !o.no_tree_search;
    so.max_nodes = o.max_nodes;
    so.max_seconds = o.time_limit;
    so.beam_width = o.beam;
    so.seed = hash_u64(o.seed, static_cast<uint64_t>(i));
    char name[32];
    std::snprintf(name, sizeof name, "sample_%03d", i);
    so.graph_name = name;
    so.log = &log;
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
    SearchResult r = run_search(*model, so, &engine);
    nlohmann::json info = stats_json(r);
    info["sample"] = name;
    bool ok =
        write_sample(out_dir / name, r, log, engine, o, size, target ? &*target : nullptr, info);
    if (ok) ++valid;
    if (!ok && r.valid) info["valid"] = false;
    summary.push_back(std::move(info));
    if (!r.valid) {
      if (show) std::fprintf(stderr, "\n");
      std::fprintf(stderr, "multimat: %s: no valid material: %s\n", name, r.failure.c_str());
    }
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
      "-o DIR [--target IMAGE] [--model embedded|PATH | --server URL --model-name NAME] "
      "[options]";
  c.example = "multimat generate --num 4 --seed 1 -o out/";
  c.details =
      "Writes DIR/sample_NNN/ per sample: graph.yaml, graph.sbs, basecolor/normal/roughness/"
      "metallic/height.png, render.png, graph.png and search.jsonl (draw it with `multimat "
      "trace`), and DIR/summary.json with the statistics of every sample (validity, NER, repairs, "
      "samples, time). Exit status 1 when a sample found no valid material. See "
      "docs/synthesis.md.";
  c.run = run_generate;
  return c;
}

}  // namespace

Subcommand generate_subcommand() {
  return make_cmd();
}

}  // namespace mm
