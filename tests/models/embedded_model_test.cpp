// The embedded model: counts learned from hand-written graphs, the model file, determinism,
// constraint checks of its candidates, held-out refusal, temperature 0.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <set>

#include "compact/compact.h"
#include "core/diagnostic.h"
#include "core/file_util.h"
#include "engine/engine.h"
#include "graph/validate.h"
#include "models/embedded.h"
#include "support/run_cli.h"

namespace mm {
namespace {

namespace fs = std::filesystem;

const char* kGraphA = R"(graph: a
nodes:
- {id: n, type: perlin_noise}
- {id: b, type: blur, in: {input1: n}, params: {intensity: 4}}
- {id: h, type: output, usage: height, identifier: height, in: {inputNodeOutput: b}}
)";
const char* kGraphB = R"(graph: b
nodes:
- {id: n, type: perlin_noise, params: {scale: 8}}
- {id: b, type: blur, in: {input1: n}, params: {intensity: 4}}
- {id: nm, type: normal, in: {input1: b}}
- {id: o, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: nm}}
)";

EmbeddedStats toy_stats() {
  EmbeddedStats s;
  train_on_graph(s, read_compact_graph(kGraphA), "a.yaml#a");
  train_on_graph(s, read_compact_graph(kGraphB), "b.yaml#b");
  return s;
}

// The repository's example plus the toy graphs: enough to generate complete materials.
EmbeddedStats example_stats() {
  EmbeddedStats s = toy_stats();
  fs::path brick = fs::path(MM_SOURCE_DIR) / "examples" / "brick_wall.yaml";
  train_on_graph(s, read_compact_graph(read_file(brick)), "brick_wall.yaml#brick_wall");
  return s;
}

TEST(EmbeddedTrain, CountsOfHandWrittenGraphs) {
  EmbeddedStats s = toy_stats();
  EXPECT_EQ(s.graphs, 2);
  EXPECT_EQ(s.nodes, 7);
  EXPECT_EQ(s.connections, 5);  // a: 2, b: 3
  EXPECT_EQ(s.sources, (std::vector<std::string>{"a.yaml#a", "b.yaml#b"}));
  // Node types, unconditionally and given the previous type and the outputs so far.
  EXPECT_EQ(s.count("type0", "", "perlin_noise"), 2);
  EXPECT_EQ(s.count("type0", "", "blur"), 2);
  EXPECT_EQ(s.count("type0", "", "normal"), 1);
  EXPECT_EQ(s.count("type0", "", "output"), 2);
  EXPECT_EQ(s.count("type0", "", "END"), 2);
  EXPECT_EQ(s.count("type2", "^ o0", "perlin_noise"), 2);
  EXPECT_EQ(s.count("type2", "perlin_noise o0", "blur"), 2);
  EXPECT_EQ(s.count("type2", "blur o0", "output"), 1);
  EXPECT_EQ(s.count("type2", "blur o0", "normal"), 1);
  EXPECT_EQ(s.count("type2", "output o1", "END"), 2);
  EXPECT_EQ(s.count("type3", "^ ^ o0", "perlin_noise"), 2);
  // Context with size and open ends: the first node sees nothing; blur sees one open gray end.
  EXPECT_EQ(s.count("type1", "o0 0 --", "perlin_noise"), 2);
  EXPECT_EQ(s.count("type1", "o0 1 g-", "blur"), 2);
  // Connections.
  EXPECT_EQ(s.count("src3", "blur|input1", "perlin_noise"), 2);
  EXPECT_EQ(s.count("src3", "normal|input1", "blur"), 1);
  EXPECT_EQ(s.count("slot", "blur|input1", "1"), 2);
  EXPECT_EQ(s.count("dist", "", "1"), 3);
  EXPECT_EQ(s.count("open", "", "open"), 3);
  EXPECT_EQ(s.count("feed", "height", "blur"), 1);
  EXPECT_EQ(s.count("feed", "normal", "normal"), 1);
  EXPECT_EQ(s.count("usage", "-", "height"), 1);
  EXPECT_EQ(s.count("usage", "-", "normal"), 1);
  // Parameter values as CompactSBS text; defaults are "not set".
  EXPECT_EQ(s.count("pval", "blur|intensity", "4"), 2);
  EXPECT_EQ(s.count("pset", "perlin_noise|scale", "1"), 1);
  EXPECT_EQ(s.count("pset", "perlin_noise|scale", "0"), 1);
  EXPECT_EQ(s.count("pval", "perlin_noise|scale", "8"), 1);
  EXPECT_EQ(s.count("pset", "normal|intensity", "0"), 1);
}

TEST(EmbeddedTrain, FunctionValuesAreKeptAsText) {
  EmbeddedStats s = example_stats();
  EXPECT_EQ(s.count("pval", "warp|intensity", "\"=get_float1('irregularity')\""), 1);
}

TEST(EmbeddedModelFile, RoundTripAndDeterministicBytes) {
  std::string a = embedded_stats_to_json(toy_stats());
  std::string b = embedded_stats_to_json(toy_stats());
  EXPECT_EQ(a, b);
  EmbeddedStats back = embedded_stats_from_json(a, "toy.json");
  EXPECT_EQ(embedded_stats_to_json(back), a);
  EXPECT_EQ(back.count("src3", "blur|input1", "perlin_noise"), 2);
}

TEST(EmbeddedModelFile, CorruptFileIsAUserErrorNamingTheFile) {
  test::TempDir dir("mm_embedded");
  std::string good = embedded_stats_to_json(toy_stats());
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"truncated.json", good.substr(0, good.size() / 2)},
      {"notmodel.json", "{\"format\": \"something-else\", \"version\": 1}"},
      {"version.json", "{\"format\": \"multimat-embedded-model\", \"version\": 99}"},
      {"negative.json",
       std::string(good).replace(good.find("\"type0\":{\"\":{") + 13, 0, "\"zz\":-3,")},
  };
  for (const auto& [name, text] : bad) {
    fs::path p = dir.write(name, text);
    try {
      load_embedded_model(p.string());
      ADD_FAILURE() << name << " loaded";
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("embedded model"), std::string::npos) << e.what();
    }
  }
  try {
    load_embedded_model((dir / "missing.json").string());
    ADD_FAILURE() << "a missing file loaded";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.json"), std::string::npos);
  }
}

GenerationContext context_of(const Graph& g) {
  GenerationContext ctx;
  ctx.graph = &g;
  return ctx;
}

std::string joined(const std::vector<Candidate>& cs) {
  std::string s;
  for (const auto& c : cs) s += c.text + "\n";
  return s;
}

TEST(EmbeddedModel, SameSeedSameCandidatesOtherSeedsDiffer) {
  EmbeddedModel m(example_stats(), "test");
  Graph g = read_compact_graph(kGraphB);
  g.nodes.resize(2);
  GenerationContext ctx = context_of(g);
  SampleOptions o;
  o.n = 4;
  o.seed = 11;
  std::string first = joined(m.next_nodes(ctx, o));
  EXPECT_FALSE(first.empty());
  EXPECT_EQ(joined(m.next_nodes(ctx, o)), first);
  EmbeddedModel again(example_stats(), "test");
  EXPECT_EQ(joined(again.next_nodes(ctx, o)), first);
  int differ = 0;
  for (uint64_t seed = 12; seed < 17; ++seed) {
    o.seed = seed;
    differ += joined(m.next_nodes(ctx, o)) != first;
  }
  EXPECT_GE(differ, 4);
}

TEST(EmbeddedModel, TemperatureZeroPicksTheMode) {
  EmbeddedModel m(toy_stats(), "test");
  Graph g = read_compact_graph(kGraphA);
  g.nodes.resize(1);  // after a perlin noise, both graphs continue with a blur
  GenerationContext ctx = context_of(g);
  auto dist = m.type_distribution(ctx);
  ASSERT_FALSE(dist.empty());
  EXPECT_EQ(dist[0].first, "blur");
  double total = 0;
  for (auto& [t, p] : dist) total += p;
  EXPECT_NEAR(total, 1.0, 1e-9);
  // An unseen but valid catalog type keeps a small probability; END does not (outputs missing).
  bool unseen = false, end = false;
  for (auto& [t, p] : dist) {
    unseen |= t == "warp" && p > 0;
    end |= t == "END";
  }
  EXPECT_TRUE(unseen);
  EXPECT_FALSE(end);
  SampleOptions o;
  o.temperature = 0;
  o.n = 3;
  for (uint64_t seed : {0, 1, 2}) {
    o.seed = seed;
    auto c = m.next_nodes(ctx, o);
    ASSERT_EQ(c.size(), 1u);
    // The most frequent value of each parameter too: intensity 4 was set in both graphs. The
    // proposal is the node itself (IR), its text the writer's line of it (which quotes "n").
    ASSERT_TRUE(c[0].node);
    EXPECT_EQ(*c[0].node, read_compact_node(
                              "- {id: blur, type: blur, in: {input1: n}, params: {intensity: 4}}"));
    EXPECT_EQ(c[0].text + "\n", write_compact_node(*c[0].node));
  }
}

// The model proposes exactly the atomic and library types the catalog marks `generate: yes`
// (each keeps a share of the base distribution), plus outputs; never the others.
TEST(EmbeddedModel, ProposesTheCatalogsProposedTypes) {
  EmbeddedModel m(toy_stats(), "test");
  Graph g = read_compact_graph(kGraphA);
  g.nodes.resize(1);
  std::set<std::string> proposed, want{"output"};
  for (auto& [t, p] : m.type_distribution(context_of(g))) proposed.insert(t);
  for (const auto& d : Catalog::builtin().nodes())
    if ((d->kind == NodeKind::Atomic || d->kind == NodeKind::Library) &&
        d->generate == Generate::Yes)
      want.insert(d->name);
  EXPECT_EQ(proposed, want);
  for (const char* never : {"fxmaps", "bitmap", "svg", "text", "valueprocessor", "input_color"})
    EXPECT_FALSE(proposed.count(never)) << never;
}

// Generates greedily (first candidate that reads, validates and executes at 64²) the way a
// search without backtracking would, checking every candidate against the constraints.
struct GreedyRun {
  Graph graph;
  int steps = 0, candidates = 0, rejected = 0;
  bool ended = false;
};
GreedyRun generate_checked(EmbeddedModel& m, uint64_t seed, Engine& engine) {
  GreedyRun run;
  Graph& g = run.graph;
  g.name = "generated";
  SampleOptions o;
  o.n = 3;
  EvalOptions eo;
  eo.size_log2 = Int2{6, 6};
  for (int step = 0; step < 128; ++step) {
    run.steps = step;
    o.seed = seed * 1000 + step;
    GenerationContext ctx = context_of(g);
    auto cands = m.next_nodes(ctx, o);
    EXPECT_FALSE(cands.empty());
    const Graph before = g;
    bool appended = false;
    for (const Candidate& c : cands) {
      ++run.candidates;
      if (c.text == kEndOfGraph) {
        if (appended) continue;
        run.ended = true;
        return run;
      }
      Node n = read_compact_node(c.text);  // throws on a malformed candidate: test fails
      const NodeDef* def = Catalog::builtin().find(n.type);
      EXPECT_NE(def, nullptr) << c.text;
      EXPECT_EQ(before.find(n.id), nullptr) << "duplicate id: " << c.text;
      for (const auto& [slot, src] : n.inputs) {
        EXPECT_NE(def->find_input(slot), nullptr) << c.text;
        EXPECT_NE(before.find(src.node), nullptr) << "dangling input: " << c.text;
      }
      for (const auto& [p, v] : n.params) EXPECT_NE(def->find_param(p), nullptr) << c.text;
      if (appended) continue;
      Graph next = before;
      next.nodes.push_back(n);
      ValidateOptions vo;
      vo.require_outputs = false;
      if (!has_errors(validate(next, Catalog::builtin(), nullptr, vo)) &&
          engine.evaluate(next, eo).ok()) {
        g = std::move(next);
        appended = true;
      } else {
        ++run.rejected;
      }
    }
  }
  return run;
}

std::set<std::string> usages_of(const Graph& g) {
  std::set<std::string> usages;
  for (const Node* o : g.outputs())
    usages.insert(std::get<std::string>(o->params.at("usage").value));
  return usages;
}
const std::set<std::string> kFive = {"baseColor", "normal", "roughness", "metallic", "height"};

TEST(EmbeddedModel, CandidatesPassTheConstraintsAndCompleteAMaterial) {
  EmbeddedModel m(example_stats(), "test");
  Engine engine;
  for (uint64_t seed = 0; seed < 6; ++seed) {
    GreedyRun run = generate_checked(m, seed, engine);
    const Graph& g = run.graph;
    EXPECT_TRUE(run.ended) << write_compact_graph(g);
    EXPECT_EQ(usages_of(g), kFive) << write_compact_graph(g);
    EXPECT_FALSE(has_errors(validate(g, Catalog::builtin()))) << write_compact_graph(g);
    // The normal output reads a normal map, not an arbitrary colour node.
    for (const Node* o : g.outputs())
      if (std::get<std::string>(o->params.at("usage").value) == "normal") {
        const Node* src = g.find(o->inputs.at("inputNodeOutput").node);
        ASSERT_NE(src, nullptr);
        EXPECT_EQ(src->type, "normal") << write_compact_graph(g);
      }
  }
}

// The default model alone (no search, no backtracking), 100 greedy runs: how often a complete
// five-output material comes out. The search (tests/synth) must make that all of them.
TEST(SlowEmbedded, HundredGreedyRunsWithTheDefaultModel) {
  auto m = load_embedded_model_file();
  Engine engine;
  int complete = 0, nodes = 0, candidates = 0, rejected = 0;
  auto t0 = std::chrono::steady_clock::now();
  for (uint64_t seed = 0; seed < 100; ++seed) {
    GreedyRun run = generate_checked(*m, seed, engine);
    bool ok = run.ended && usages_of(run.graph) == kFive &&
              !has_errors(validate(run.graph, Catalog::builtin()));
    complete += ok;
    nodes += static_cast<int>(run.graph.nodes.size());
    candidates += run.candidates;
    rejected += run.rejected;
    if (seed < 3 || !ok)
      std::printf("seed %d%s:\n%s\n", static_cast<int>(seed), ok ? "" : " (incomplete)",
                  write_compact_graph(run.graph).c_str());
  }
  double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("complete %d/100, mean nodes %.1f, candidates %d, rejected %d, %.1f s\n", complete,
              nodes / 100.0, candidates, rejected, s);
  EXPECT_GE(complete, 90);
}

TEST(EmbeddedModel, TargetPaletteBiasesColours) {
  EmbeddedModel m(example_stats(), "test");
  Graph g = read_compact_graph(read_file(fs::path(MM_SOURCE_DIR) / "examples" / "brick_wall.yaml"));
  g.nodes.resize(16);  // up to height_map: a gradient is a likely next node
  Image target(32, 32, 4);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      float* p = target.at(x, y);
      p[0] = 0.1f, p[1] = 0.3f, p[2] = 0.8f, p[3] = 1.f;
    }
  GenerationContext ctx = context_of(g);
  ctx.target = &target;
  SampleOptions o;
  o.n = 8;
  int with_target_colour = 0;
  for (uint64_t seed = 0; seed < 20; ++seed) {
    o.seed = seed;
    for (const Candidate& c : m.next_nodes(ctx, o))
      with_target_colour += c.text.find("[0.1, 0.3, 0.8]") != std::string::npos;
  }
  EXPECT_GT(with_target_colour, 0);
}

TEST(EmbeddedTrainFiles, HeldOutMaterialsAreRefused) {
  test::TempDir dir("mm_train");
  dir.write("data/secret.yaml", std::string(kGraphA));
  dir.write("data/open.yaml", std::string(kGraphB));
  dir.write("split.yaml", "held_out: [secret]\n");
  TrainOptions opts;
  opts.exclude_split = dir / "split.yaml";
  opts.inputs = {dir / "data"};
  TrainReport r = train_embedded_model(opts);
  EXPECT_EQ(r.stats.graphs, 1);
  EXPECT_EQ(r.stats.sources, (std::vector<std::string>{"open.yaml#b"}));
  EXPECT_EQ(r.held_out_skipped, (std::vector<std::string>{"secret.yaml#a"}));
  opts.inputs = {dir / "data" / "secret.yaml"};
  try {
    train_embedded_model(opts);
    ADD_FAILURE() << "a held-out material was trained on";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("held-out"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("secret.yaml"), std::string::npos) << e.what();
  }
  // The command line: refused with exit code 1; a folder trains and writes the model.
  auto run =
      test::run_multimat({"train", (dir / "data" / "secret.yaml").string(), "--exclude-split",
                          (dir / "split.yaml").string(), "-o", (dir / "m.json").string()});
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.err.find("held-out"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir / "m.json"));
  run = test::run_multimat({"train", (dir / "data").string(), "--exclude-split",
                            (dir / "split.yaml").string(), "-o", (dir / "m.json").string()});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("graphs 1"), std::string::npos) << run.err;
  auto model = load_embedded_model_file((dir / "m.json").string());
  EXPECT_EQ(model->stats().sources, (std::vector<std::string>{"open.yaml#b"}));
}

TEST(EmbeddedTrainFiles, SameInputsGiveIdenticalBytes) {
  TrainOptions opts;
  opts.inputs = {fs::path(MM_SOURCE_DIR) / "examples", fs::path(MM_SOURCE_DIR) / "materials"};
  fs::path split = fs::path(MM_SOURCE_DIR) / "materials" / "split.yaml";
  if (fs::exists(split)) opts.exclude_split = split;
  std::string a = embedded_stats_to_json(train_embedded_model(opts).stats);
  std::string b = embedded_stats_to_json(train_embedded_model(opts).stats);
  EXPECT_EQ(a, b);
}

TEST(EmbeddedDefaultModel, BuiltLoadsFastAndProposesQuickly) {
  std::string path = default_embedded_model_path();
  ASSERT_TRUE(fs::is_regular_file(path)) << "the build did not train " << path;
  auto t0 = std::chrono::steady_clock::now();
  auto m = load_embedded_model_file();
  double load_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GT(m->stats().graphs, 0);
  EXPECT_LT(load_s, 2.0);  // "well under a second" in release; generous for sanitizers
  Graph g;
  GenerationContext ctx = context_of(g);
  SampleOptions o;
  o.n = 4;
  auto c = m->next_nodes(ctx, o);
  EXPECT_FALSE(c.empty());
  // The default model's sources never include a held-out material.
  fs::path split = fs::path(MM_SOURCE_DIR) / "materials" / "split.yaml";
  if (fs::exists(split)) {
    for (const std::string& held : read_held_out_names(split)) {
      for (const std::string& s : m->stats().sources) {
        EXPECT_NE(s.substr(0, s.find('#')), held + ".yaml") << s;
      }
    }
  }
}

}  // namespace
}  // namespace mm
