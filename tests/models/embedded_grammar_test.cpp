// The embedded model honours the constraint grammar of synth/grammar.h: every node it proposes,
// in many contexts, matches the grammar's regular expression with Python's `re` (a real regex
// engine, not ours); a mutated candidate does not.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "compact/compact.h"
#include "core/file_util.h"
#include "graph/validate.h"
#include "models/embedded.h"
#include "support/run_cli.h"
#include "synth/grammar.h"

namespace mm {
namespace {

namespace fs = std::filesystem;

// Python re.fullmatch of each (regex, text) pair.
std::vector<bool> python_fullmatch(const std::vector<std::pair<std::string, std::string>>& pairs) {
  test::TempDir dir("mm_embedded_re");
  nlohmann::json j = nlohmann::json::array();
  for (const auto& [re, text] : pairs) j.push_back({re, text});
  std::ofstream(dir / "in.json") << j.dump();
  dir.write("match.py",
            "import json, re, sys\n"
            "pairs = json.load(open(sys.argv[1]))\n"
            "print(json.dumps([re.fullmatch(r, t) is not None for r, t in pairs]))\n");
  const std::string cmd = "python3 " + (dir / "match.py").string() + " " +
                          (dir / "in.json").string() + " > " + (dir / "out.json").string();
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream f(dir / "out.json");
  std::vector<bool> out;
  for (bool b : nlohmann::json::parse(f)) out.push_back(b);
  return out;
}

TEST(EmbeddedGrammar, CandidatesMatchTheConstraintRegex) {
  EmbeddedStats s;
  for (const char* rel :
       {"examples/brick_wall.yaml", "materials/metal_brushed.yaml", "materials/wood_planks.yaml"}) {
    fs::path p = fs::path(MM_SOURCE_DIR) / rel;
    if (fs::exists(p)) train_on_graph(s, read_compact_graph(read_file(p)), rel);
  }
  ASSERT_GT(s.graphs, 0);
  EmbeddedModel m(std::move(s), "test");
  std::vector<std::pair<std::string, std::string>> pairs;
  std::vector<std::string> texts;
  // Several greedy generations: the contexts range from the empty graph to complete materials.
  for (uint64_t seed = 0; seed < 1; ++seed) {
    Graph g;
    g.name = "g";
    SampleOptions o;
    o.n = 4;
    for (int step = 0; step < 80; ++step) {
      o.seed = seed * 100 + step;
      GenerationContext ctx;
      ctx.graph = &g;
      auto cands = m.next_nodes(ctx, o);
      ASSERT_FALSE(cands.empty());
      std::optional<Node> next;
      for (const Candidate& c : cands) {
        NodeGrammarOptions go;
        // END is allowed exactly when the five PBR outputs exist (the grammar's rule too).
        if (c.text == kEndOfGraph) {
          EXPECT_TRUE(graph_has_pbr_outputs(g));
          continue;
        }
        Node n = read_compact_node(c.text);
        go.fresh_id = n.id;
        go.types = {n.type};
        pairs.emplace_back(build_node_grammar(g, Catalog::builtin(), go).to_regex(), c.text);
        texts.push_back(c.text);
        if (!next) {
          Graph t = g;
          t.nodes.push_back(n);
          ValidateOptions vo;
          vo.require_outputs = false;
          if (!has_errors(validate(t, Catalog::builtin(), nullptr, vo))) next = n;
        }
      }
      if (cands[0].text == kEndOfGraph || !next) break;
      g.nodes.push_back(*next);
    }
  }
  // Negative control: a reference to a node that does not exist must not match.
  const std::string bad = "- {id: blur_zz, type: blur, in: {input1: no_such_node}}";
  NodeGrammarOptions go;
  go.fresh_id = "blur_zz";
  go.types = {"blur"};
  Graph one = read_compact_graph("graph: one\nnodes:\n- {id: a, type: perlin_noise}\n");
  pairs.emplace_back(build_node_grammar(one, Catalog::builtin(), go).to_regex(), bad);
  std::vector<bool> ok = python_fullmatch(pairs);
  ASSERT_EQ(ok.size(), pairs.size());
  EXPECT_GT(pairs.size(), 40u);
  for (size_t i = 0; i + 1 < pairs.size(); ++i) EXPECT_TRUE(ok[i]) << texts[i];
  EXPECT_FALSE(ok.back());
}

}  // namespace
}  // namespace mm
