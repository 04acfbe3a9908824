#include "synth/search.h"

#include <gtest/gtest.h>

#include <cmath>

#include "compact/compact.h"
#include "engine/engine.h"
#include "eval/image_distance.h"
#include "render/pbr.h"
#include "render/preview.h"
#include "synth/prompt.h"
#include "synth/replay_model.h"
#include "synth/search_log.h"

namespace mm {
namespace {

using test::kSmallMaterial;
using test::ReplayModel;

Graph small() {
  return read_compact_graph(kSmallMaterial);
}

SearchOptions fast_options(SearchLog* log = nullptr) {
  SearchOptions o;
  o.exec_size_log2 = 6;  // 64²: the tests check the search, not the images
  o.candidates = 1;
  o.calls_per_step = 1;
  o.max_seconds = 30;
  o.graph_name = "small";
  o.log = log;
  return o;
}

std::string nodes_text(Graph g) {
  g.name = "x";
  return write_compact_graph(g);
}

std::vector<LogEntry> events(const SearchLog& log, const std::string& ev) {
  std::vector<LogEntry> out;
  for (const auto& e : log.entries())
    if (e.event == ev) out.push_back(e);
  return out;
}

TEST(Search, ReplaysACleanMaterialWithIncrementalExecution) {
  ReplayModel model(small());
  SearchLog log;
  SearchResult r = run_search(model, fast_options(&log));
  ASSERT_TRUE(r.valid) << r.failure;
  EXPECT_EQ(nodes_text(r.graph), nodes_text(small()));
  EXPECT_EQ(r.stats.generated, 10);
  EXPECT_EQ(r.stats.discarded, 0);
  EXPECT_EQ(r.stats.ner(), 0);
  EXPECT_EQ(r.stats.backtracks, 0);
  EXPECT_EQ(r.stats.samples, 11);  // ten nodes and END
  // Every accepted node ran alone: the engine executed exactly one node per step.
  auto attempts = events(log, "attempt");
  int accepted = 0;
  for (const auto& e : attempts)
    if (e.outcome == "accepted") {
      ++accepted;
      EXPECT_EQ(e.executed, 1) << e.candidate;
    }
  EXPECT_EQ(accepted, 10);
  EXPECT_EQ(r.stats.executed_nodes, 10);
}

// Records what the model is shown: per call the first node's preview and cached data URI.
class ShownModel : public ReplayModel {
 public:
  using ReplayModel::ReplayModel;
  std::vector<Candidate> next_nodes(const GenerationContext& ctx,
                                    const SampleOptions& options) override {
    if (!ctx.nodes.empty()) {
      first_previews.push_back(ctx.nodes[0].preview);
      first_uris.push_back(ctx.nodes[0].preview_uri);
    }
    last = ctx.nodes;
    return ReplayModel::next_nodes(ctx, options);
  }
  std::vector<ImagePtr> first_previews;
  std::vector<std::shared_ptr<const std::string>> first_uris;
  std::vector<NodeState> last;
};

TEST(Search, PreviewsPerModeAndTheirDataUrisAreEncodedOnce) {
  for (PromptMode mode : {PromptMode::Text, PromptMode::Mixed, PromptMode::Graph}) {
    ShownModel model(small());
    SearchOptions o = fast_options();
    o.mode = mode;
    ASSERT_TRUE(run_search(model, o).valid) << prompt_mode_name(mode);
    ASSERT_EQ(model.last.size(), 10u);
    ASSERT_GE(model.first_uris.size(), 2u);
    for (const NodeState& ns : model.last) {
      EXPECT_EQ(bool(ns.preview), mode != PromptMode::Text) << ns.id;
      // Only mixed prompts show previews as data URIs; the search encodes them.
      ASSERT_EQ(bool(ns.preview_uri), mode == PromptMode::Mixed) << ns.id;
      if (ns.preview_uri) {
        EXPECT_EQ(ns.preview->width(), kPreviewSize);
        EXPECT_EQ(*ns.preview_uri, png_data_uri(*ns.preview)) << ns.id;
      }
    }
    // The same encoded string is handed to every later call, not a fresh encoding.
    EXPECT_EQ(model.first_uris.front(), model.first_uris.back());
    EXPECT_EQ(model.first_previews.front(), model.first_previews.back());
  }
}

TEST(Search, RejectsGarbageAndResamples) {
  ReplayModel model(small());
  model.fault = [](int idx, int count) -> std::optional<std::string> {
    if (idx == 3 && count == 0) return std::string("- {id: rough, type: levels, in: {input1: ");
    if (idx == 4 && count == 0) return std::string("- {id: metal, type: no_such_node}");
    if (idx == 5 && count == 0)  // a reference to a node that does not exist
      return std::string(
          "- {id: basecolor, type: output, usage: baseColor, identifier: "
          "basecolor, in: {inputNodeOutput: nowhere}}");
    return std::nullopt;
  };
  SearchOptions o = fast_options();
  o.calls_per_step = 3;  // resample without backtracking
  SearchResult r = run_search(model, o);
  ASSERT_TRUE(r.valid) << r.failure;
  EXPECT_EQ(r.stats.generated, 13);
  EXPECT_EQ(r.stats.rejected, 3);
  EXPECT_EQ(r.stats.backtracks, 0);
  EXPECT_DOUBLE_EQ(r.stats.ner(), 3.0 / 13.0);
  EXPECT_EQ(nodes_text(r.graph), nodes_text(small()));
}

TEST(Search, BacktrackingDropsPowersOfTwo) {
  ReplayModel model(small());
  // Node 6 fails its first three candidates: the 1st, 2nd and 3rd backtracks drop 1, 2, 4.
  model.fault = [](int idx, int count) -> std::optional<std::string> {
    if (idx == 6 && count < 3) return std::string("garbage {{");
    return std::nullopt;
  };
  SearchLog log;
  SearchResult r = run_search(model, fast_options(&log));
  ASSERT_TRUE(r.valid) << r.failure;
  auto bts = events(log, "backtrack");
  ASSERT_EQ(bts.size(), 3u);
  EXPECT_EQ(bts[0].dropped, 1);
  EXPECT_EQ(bts[1].dropped, 2);
  EXPECT_EQ(bts[2].dropped, 4);
  EXPECT_EQ(bts[0].backtrack_index, 1);
  EXPECT_EQ(bts[2].backtrack_index, 3);
  EXPECT_EQ(bts[0].nodes, 5);
  EXPECT_EQ(bts[1].nodes, 4);
  EXPECT_EQ(bts[2].nodes, 2);
  EXPECT_EQ(r.stats.backtracks, 3);
  EXPECT_EQ(r.stats.dropped, 7);
  EXPECT_EQ(r.stats.rejected, 3);
  EXPECT_EQ(r.stats.discarded, 10);
  // Regenerated: 7 dropped nodes come back, 10 kept, 3 rejected.
  EXPECT_EQ(r.stats.generated, 20);
  EXPECT_EQ(nodes_text(r.graph), nodes_text(small()));
  // A backtrack returns to an ancestor state: the state reached with that many nodes.
  for (const auto& b : bts) EXPECT_LT(b.state, b.parent);
}

TEST(Search, EndBeforeTheFiveOutputsIsRefused) {
  ReplayModel model(small());
  model.fault = [](int idx, int count) -> std::optional<std::string> {
    if (idx == 7 && count == 0) return std::string(kEndOfGraph);
    return std::nullopt;
  };
  SearchOptions o = fast_options();
  o.calls_per_step = 2;
  SearchLog log;
  o.log = &log;
  SearchResult r = run_search(model, o);
  ASSERT_TRUE(r.valid) << r.failure;
  EXPECT_EQ(r.stats.end_rejected, 1);
  EXPECT_EQ(r.graph.outputs().size(), 5u);
  bool found = false;
  for (const auto& e : events(log, "attempt"))
    if (e.outcome == "end_rejected") {
      found = true;
      EXPECT_NE(e.error.find("roughness, metallic, height"), std::string::npos) << e.error;
    }
  EXPECT_TRUE(found);
}

TEST(Search, LimitsStopTheSearch) {
  {
    ReplayModel model(small());
    SearchOptions o = fast_options();
    o.max_nodes = 4;
    o.max_samples = 50;
    SearchResult r = run_search(model, o);
    EXPECT_FALSE(r.valid);
    EXPECT_LE(r.graph.nodes.size(), 4u);
    EXPECT_EQ(r.stats.samples, 50);
    EXPECT_NE(r.failure.find("sample limit"), std::string::npos) << r.failure;
  }
  {
    ReplayModel model(small());
    model.fault = [](int, int) -> std::optional<std::string> { return std::string("nonsense"); };
    SearchOptions o = fast_options();
    o.max_samples = 7;
    SearchResult r = run_search(model, o);
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(r.stats.samples, 7);
    EXPECT_EQ(model.calls, 7);
  }
  {
    ReplayModel model(small());
    SearchOptions o = fast_options();
    o.max_seconds = 0;
    SearchResult r = run_search(model, o);
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(model.calls, 0);
    EXPECT_NE(r.failure.find("time limit"), std::string::npos) << r.failure;
  }
}

TEST(Search, NodeLimitRejectsCandidates) {
  ReplayModel model(small());
  SearchOptions o = fast_options();
  o.max_nodes = 9;  // the tenth node never fits
  o.max_samples = 40;
  SearchLog log;
  o.log = &log;
  SearchResult r = run_search(model, o);
  EXPECT_FALSE(r.valid);
  bool found = false;
  for (const auto& e : events(log, "attempt"))
    if (e.error.find("limit: the graph would exceed 9 nodes") != std::string::npos) found = true;
  EXPECT_TRUE(found);
}

TEST(Search, RepairsAreCountedAndLogged) {
  ReplayModel model(small());
  model.fault = [&](int idx, int count) -> std::optional<std::string> {
    if (count > 0) return std::nullopt;
    if (idx == 3)  // a parameter levels does not have
      return std::string("- {id: rough, type: levels, in: {input1: noise}, params: {warmth: 2}}");
    if (idx == 2)  // colour into the normal node's gray input
      return std::string("- {id: nrm, type: normal, in: {input1: col}}");
    return std::nullopt;
  };
  SearchLog log;
  SearchResult r = run_search(model, fast_options(&log));
  ASSERT_TRUE(r.valid) << r.failure;
  EXPECT_EQ(r.stats.repaired_deletion, 1);
  EXPECT_EQ(r.stats.repaired_conversion, 1);
  EXPECT_DOUBLE_EQ(r.stats.repaired_deletion_pct(), 10.0);
  ASSERT_NE(r.graph.find("nrm_input1_gray"), nullptr);
  EXPECT_EQ(r.graph.nodes.size(), 11u);
  int kinds = 0;
  for (const auto& e : events(log, "attempt"))
    for (const auto& rep : e.repairs) {
      ++kinds;
      EXPECT_TRUE(rep.kind == "drop_param" || rep.kind == "gray_conversion") << rep.kind;
    }
  EXPECT_EQ(kinds, 2);
}

TEST(Search, LogParsesAndReplaysToTheResult) {
  ReplayModel model(small());
  model.fault = [](int idx, int count) -> std::optional<std::string> {
    if (idx == 5 && count < 2) return std::string("- {id: x}");
    if (idx == 2 && count == 0) return std::string("- {id: nrm, type: normal, in: {input1: col}}");
    return std::nullopt;
  };
  SearchLog log;
  SearchResult r = run_search(model, fast_options(&log));
  ASSERT_TRUE(r.valid) << r.failure;
  std::string text = log.jsonl();
  auto parsed = parse_search_log(text, "search.jsonl");
  ASSERT_EQ(parsed.size(), log.entries().size());
  EXPECT_EQ(parsed.front().event, "start");
  EXPECT_EQ(parsed.back().event, "summary");
  EXPECT_EQ(parsed.back().outcome, "valid");
  EXPECT_EQ(parsed.back().stats.at("generated"), r.stats.generated);
  EXPECT_GT(parsed.back().stats.at("backtracks"), 0);
  Graph replayed = replay_search_log(parsed);
  EXPECT_EQ(replayed.name, "small");
  EXPECT_EQ(write_compact_graph(replayed), write_compact_graph(r.graph));
  // Re-serializing the parsed log gives the same bytes.
  std::string again;
  for (const auto& e : parsed) again += log_entry_to_json(e) + "\n";
  EXPECT_EQ(again, text);
  EXPECT_THROW(parse_search_log("{\"event\": \"start\"}\nnot json\n", "f.jsonl"), UserError);
}

TEST(Search, ModelErrorsEndTheRunWithinBounds) {
  struct Failing : Model {
    int calls = 0;
    std::vector<Candidate> next_nodes(const GenerationContext&, const SampleOptions&) override {
      ++calls;
      throw UserError("", "server", "connection refused");
    }
    std::string name() const override { return "failing"; }
  } model;
  SearchOptions o = fast_options();
  o.max_model_errors = 3;
  SearchResult r = run_search(model, o);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(model.calls, 3);
  EXPECT_NE(r.failure.find("connection refused"), std::string::npos) << r.failure;
}

// Bad model output (text that does not read, a node that does not validate) is the model's
// fault: a rejection, counted, and the search goes on.
TEST(Search, MalformedProposalsAreCountedAsRejections) {
  ReplayModel model(small());
  model.fault = [](int idx, int count) -> std::optional<std::string> {
    if (idx == 2 && count == 0) return std::string("- {id: nrm, type: normal, in: {input1: ");
    if (idx == 5 && count == 0)  // an output without an identifier does not validate
      return std::string(
          "- {id: basecolor, type: output, usage: baseColor, in: {inputNodeOutput: col}}");
    return std::nullopt;
  };
  SearchLog log;
  SearchOptions o = fast_options(&log);
  o.calls_per_step = 3;
  SearchResult r = run_search(model, o);
  ASSERT_TRUE(r.valid) << r.failure;
  EXPECT_EQ(r.stats.rejected, 2);
  EXPECT_EQ(r.stats.model_errors, 0);
  EXPECT_EQ(r.stats.generated, 12);
  std::vector<std::string> errors;
  for (const auto& e : events(log, "attempt"))
    if (e.outcome == "rejected") errors.push_back(e.error);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].rfind("parse: ", 0), 0u) << errors[0];
  EXPECT_EQ(errors[1].rfind("check: ", 0), 0u) << errors[1];
}

// An internal error inside a step is a bug, not a model's invalid proposal or failure: it
// propagates out of the search instead of being counted.
TEST(Search, InternalErrorsInAStepAreNotSwallowed) {
  class Broken : public ReplayModel {
   public:
    using ReplayModel::ReplayModel;
    std::vector<Candidate> next_nodes(const GenerationContext& ctx,
                                      const SampleOptions& options) override {
      if (ctx.graph->nodes.size() == 3) throw InternalError("broken invariant in the model");
      return ReplayModel::next_nodes(ctx, options);
    }
  } model(small());
  SearchLog log;
  SearchOptions o = fast_options(&log);
  o.max_model_errors = 5;
  EXPECT_THROW(run_search(model, o), InternalError);
  EXPECT_EQ(model.calls, 3);  // three nodes accepted, then the fourth call failed
  EXPECT_TRUE(events(log, "model_error").empty());
  // The baseline lets it through as well.
  Broken again(small());
  o.tree_search = false;
  EXPECT_THROW(run_search(again, o), InternalError);
}

TEST(Search, NoTreeSearchSamplesWholeGraphs) {
  {
    ReplayModel model(small());
    SearchResult r = run_search(model, [] {
      auto o = fast_options();
      o.tree_search = false;
      return o;
    }());
    ASSERT_TRUE(r.valid) << r.failure;
    EXPECT_EQ(r.stats.graphs_sampled, 1);
    EXPECT_EQ(r.stats.samples, 11);
    EXPECT_EQ(nodes_text(r.graph), nodes_text(small()));
  }
  {
    // The first whole graph has a type mismatch (caught at the end), the second a parse error
    // at node 4; the third is the material.
    ReplayModel model(small());
    int graphs = 0;
    model.fault = [&](int idx, int count) -> std::optional<std::string> {
      if (idx == 2 && count == 0)
        return std::string("- {id: nrm, type: normal, in: {input1: col}}");
      if (idx == 4 && count == 1) return std::string("- {id: metal");
      (void)graphs;
      return std::nullopt;
    };
    SearchLog log;
    auto o = fast_options(&log);
    o.tree_search = false;
    SearchResult r = run_search(model, o);
    ASSERT_TRUE(r.valid) << r.failure;
    EXPECT_EQ(r.stats.graphs_sampled, 3);
    EXPECT_EQ(events(log, "restart").size(), 2u);
    EXPECT_EQ(r.stats.repaired_conversion, 0);  // no repair without the tree search
    EXPECT_EQ(write_compact_graph(replay_search_log(parse_search_log(log.jsonl()))),
              write_compact_graph(r.graph));
  }
}

TEST(Search, InverseBeamPrefersTheCandidateCloserToTheTarget) {
  Graph mat = small();
  // The target: the material's own render.
  Engine engine;
  EvalOptions eo;
  eo.size_log2 = Int2{6, 6};
  EvalResult er = engine.evaluate(mat, eo);
  ASSERT_TRUE(er.ok());
  RenderOptions ro;
  ro.scene = Scene::Capture;
  ro.size = 128;
  Image target = render_material(maps_from_outputs(mat, er), ro);

  // Two candidates for the colour node: a blue one first, the material's own second.
  ReplayModel model(mat);
  model.fault = [](int idx, int count) -> std::optional<std::string> {
    if (idx == 1 && count % 2 == 0)
      return std::string(
          "- {id: col, type: gradient, in: {input1: noise}, params: {gradientrgba: "
          "[[0, [0, 0, 1]], [1, [0, 0.2, 1]]]}}");
    return std::nullopt;
  };
  SearchOptions o = fast_options();
  o.target = &target;
  o.candidates = 2;
  o.beam_width = 1;
  o.score_size = 64;
  SearchResult r = run_search(model, o, &engine);
  ASSERT_TRUE(r.valid) << r.failure;
  EXPECT_EQ(nodes_text(r.graph), nodes_text(mat));
  EXPECT_GE(r.distance, 0);
  EXPECT_LT(r.distance, 0.1);
}

TEST(Search, StartsFromASeedAndLogsIt) {
  // The seed: the material without its outputs; the replay model adds the five outputs.
  Graph mat = small();
  Graph seed = mat;
  seed.nodes.resize(5);
  ReplayModel model(mat);
  SearchLog log;
  SearchOptions o = fast_options(&log);
  o.seeds = {seed};
  const SearchResult r = run_search(model, o);
  ASSERT_TRUE(r.valid) << r.failure;
  EXPECT_EQ(nodes_text(r.graph), nodes_text(mat));
  // The model was never asked for the seed's nodes: its first call saw all five.
  ASSERT_FALSE(model.asked_sizes.empty());
  EXPECT_EQ(model.asked_sizes.front(), 5);
  EXPECT_EQ(r.stats.generated, 5);
  const auto seeds = events(log, "seed");
  ASSERT_EQ(seeds.size(), 1u);
  EXPECT_EQ(seeds[0].nodes, 5);
  // The log replays to the result, seed included.
  const Graph replayed = replay_search_log(parse_search_log(log.jsonl()));
  EXPECT_EQ(nodes_text(replayed), nodes_text(mat));
}

TEST(Search, ASeedThatDoesNotExecuteIsLoggedAndLeftOut) {
  Graph mat = small();
  // A seed whose node reads a node that is not there.
  Graph bad;
  bad.name = "bad";
  Node a;
  a.id = "a";
  a.type = "levels";
  a.inputs["input1"] = Connection{"nowhere", ""};
  bad.nodes.push_back(a);
  ReplayModel model(mat);
  SearchLog log;
  SearchOptions o = fast_options(&log);
  o.seeds = {bad};
  const SearchResult r = run_search(model, o);
  ASSERT_TRUE(r.valid) << r.failure;
  EXPECT_EQ(nodes_text(r.graph), nodes_text(mat));
  ASSERT_EQ(events(log, "seed_rejected").size(), 1u);
  EXPECT_FALSE(events(log, "seed_rejected")[0].error.empty());
  EXPECT_TRUE(events(log, "seed").empty());
}

TEST(Search, InverseBeamStartsFromTheNearestSeeds) {
  // With a target, seeds join the first beam; the seed that is the target's own material
  // (without outputs) leads to the nearest result.
  Graph mat = small();
  Engine engine;
  EvalOptions eo;
  eo.size_log2 = Int2{6, 6};
  EvalResult er = engine.evaluate(mat, eo);
  ASSERT_TRUE(er.ok());
  RenderOptions ro;
  ro.scene = Scene::Capture;
  ro.size = 64;
  ro.supersample = 1;  // as the search scores
  Image target = render_material(maps_from_outputs(mat, er), ro);
  Graph seed = mat;
  seed.nodes.resize(5);
  ReplayModel model(mat);
  SearchLog log;
  SearchOptions o = fast_options(&log);
  o.target = &target;
  o.score_size = 64;
  o.beam_width = 2;
  o.seeds = {seed};
  const SearchResult r = run_search(model, o, &engine);
  ASSERT_TRUE(r.valid) << r.failure;
  EXPECT_LT(r.distance, 1e-6);
  ASSERT_EQ(events(log, "seed").size(), 1u);
  EXPECT_GE(events(log, "seed")[0].distance, 0);
}

TEST(ImageDistance, ZeroForIdenticalSymmetricAndGrowing) {
  Image a(64, 64, 4), b(64, 64, 4), c(64, 64, 4);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      float v = ((x / 8 + y / 8) % 2) ? 0.8f : 0.2f;
      float* pa = a.at(x, y);
      float* pb = b.at(x, y);
      float* pc = c.at(x, y);
      pa[0] = pa[1] = pa[2] = v;
      pb[0] = v, pb[1] = v * 0.8f, pb[2] = v * 0.6f;  // tinted
      pc[0] = 1.f, pc[1] = 0.f, pc[2] = 0.f;          // flat red
      pa[3] = pb[3] = pc[3] = 1.f;
    }
  EXPECT_EQ(image_distance(a, a).total, 0);
  auto ab = image_distance(a, b), ba = image_distance(b, a);
  EXPECT_DOUBLE_EQ(ab.total, ba.total);
  auto ac = image_distance(a, c);
  EXPECT_GT(ab.total, 0);
  EXPECT_GT(ac.total, ab.total);
  EXPECT_GT(ac.stats, ab.stats);  // the flat image lacks the checker's edges
  // A translated copy keeps the statistics (periodic gradients) but not the colour term.
  Image t(64, 64, 4);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      for (int k = 0; k < 4; ++k) t.at(x, y)[k] = a.at((x + 8) % 64, y)[k];
  auto at = image_distance(a, t);
  EXPECT_NEAR(at.stats, 0, 1e-9);
  EXPECT_GT(at.color, 0.1);
  // Colour term by hand: flat black vs flat white is Delta E 100.
  Image black(8, 8, 4, 0.f), white(8, 8, 4, 1.f);
  EXPECT_NEAR(image_distance(black, white).color, 1.0, 1e-3);
}

}  // namespace
}  // namespace mm
