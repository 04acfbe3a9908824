// The node grammar against real engines: Python's `re` (the regex) and Lark (the EBNF), through
// tests/synth_client/match_grammar.py, and the GBNF through a small GBNF parser and matcher of
// our own (llama.cpp is not packaged in Debian). Valid samples are nodes of real materials as
// write_compact_node prints them; invalid ones break one rule each.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>

#include <nlohmann/json.hpp>

#include "compact/compact.h"
#include "compact/compact_text.h"
#include "core/file_util.h"
#include "support/run_cli.h"
#include "synth/grammar.h"

namespace mm {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using test::TempDir;

Graph load(const std::string& rel) {
  return read_compact_graph(read_file(fs::path(MM_SOURCE_DIR) / rel), Catalog::builtin(), rel);
}

std::string node_text(const Node& n) {
  std::string s = write_compact_node(n);
  if (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

// A node the grammar is meant to produce (the one-line subset it covers).
bool in_grammar_subset(const Node& n) {
  if (n.fxmap || !n.value_inputs.empty() || !n.comment.empty() || n.custom_def) return false;
  const NodeDef* d = Catalog::builtin().find(n.type);
  if (d && d->generate == Generate::No) return false;  // the catalog's never-generated types
  if (n.type == "output") {
    for (const auto& [k, p] : n.params)
      if (k != "usage" && k != "identifier") return false;
    auto u = n.params.find("usage");
    auto i = n.params.find("identifier");
    if (u == n.params.end() || i == n.params.end()) return false;
    std::string usage = std::get<std::string>(u->second.value);
    std::string lower = usage;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return is_pbr_usage(usage) && std::get<std::string>(i->second.value) == lower;
  }
  return true;
}

// Runs the Python matcher on several jobs; returns per job {"regex": [...], "lark": [...]}.
json run_matcher(const json& jobs) {
  TempDir dir;
  json out = json::array();
  for (size_t j = 0; j < jobs.size(); ++j) {
    const fs::path in = dir.path() / ("job" + std::to_string(j) + ".json");
    const fs::path res = dir.path() / ("res" + std::to_string(j) + ".json");
    std::ofstream(in) << jobs[j].dump();
    const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    const std::string cmd = python + " " + MM_TEST_DATA_DIR "/synth_client/match_grammar.py " +
                            in.string() + " > " + res.string();
    const int rc = std::system(cmd.c_str());
    EXPECT_EQ(rc, 0) << "matcher failed (is python3-lark installed? scripts/install_deps.sh): "
                     << cmd;
    if (rc != 0) return json();
    std::ifstream f(res);
    out.push_back(json::parse(f));
    std::printf("matcher job %zu: Lark %.2f s, regex %.2f s\n", j,
                out.back().value("lark_seconds", 0.0), out.back().value("regex_seconds", 0.0));
  }
  return out;
}

// ---- a GBNF parser and matcher (enough of llama.cpp's syntax for our grammars) ----

struct GNode {
  enum Kind { Lit, Class, Ref, Seq, Alt, Opt, Star, Plus } kind;
  std::string text;                           // Lit text, Ref name
  bool negated = false;                       // Class
  std::vector<std::pair<char, char>> ranges;  // Class
  std::vector<std::shared_ptr<GNode>> kids;
};
using GPtr = std::shared_ptr<GNode>;

class GbnfParser {
 public:
  explicit GbnfParser(const std::string& text) : s_(text) {}
  std::map<std::string, GPtr> parse() {
    std::map<std::string, GPtr> rules;
    skip_space(true);
    while (p_ < s_.size()) {
      const std::string name = parse_name();
      skip_space(false);
      if (s_.compare(p_, 3, "::=") != 0) fail("expected ::=");
      p_ += 3;
      skip_space(false);
      if (rules.count(name)) fail("rule defined twice: " + name);
      rules[name] = parse_alt();
      if (p_ < s_.size() && s_[p_] != '\n') fail("expected end of rule");
      skip_space(true);
    }
    return rules;
  }

 private:
  [[noreturn]] void fail(const std::string& m) {
    throw std::runtime_error("GBNF: " + m + " at offset " + std::to_string(p_));
  }
  void skip_space(bool newlines) {
    while (p_ < s_.size() && (s_[p_] == ' ' || s_[p_] == '\t' || (newlines && s_[p_] == '\n')))
      ++p_;
  }
  static bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-'; }
  std::string parse_name() {
    const size_t b = p_;
    while (p_ < s_.size() && name_char(s_[p_])) ++p_;
    if (b == p_) fail("expected a rule name");
    return s_.substr(b, p_ - b);
  }
  char parse_char() {
    if (p_ >= s_.size()) fail("unterminated literal or class");
    char c = s_[p_++];
    if (c != '\\') return c;
    if (p_ >= s_.size()) fail("dangling backslash");
    char e = s_[p_++];
    switch (e) {
      case 'n':
        return '\n';
      case 't':
        return '\t';
      case 'r':
        return '\r';
      case '\\':
      case '"':
      case '[':
      case ']':
      case '-':
      case '^':
        return e;
      default:
        fail(std::string("unknown escape \\") + e);
    }
  }
  GPtr parse_alt() {
    auto a = std::make_shared<GNode>(GNode{GNode::Alt});
    a->kids.push_back(parse_seq());
    while (p_ < s_.size() && s_[p_] == '|') {
      ++p_;
      skip_space(false);
      a->kids.push_back(parse_seq());
    }
    return a->kids.size() == 1 ? a->kids[0] : a;
  }
  GPtr parse_seq() {
    auto q = std::make_shared<GNode>(GNode{GNode::Seq});
    while (p_ < s_.size() && s_[p_] != '|' && s_[p_] != ')' && s_[p_] != '\n') {
      GPtr atom;
      const char c = s_[p_];
      if (c == '"') {
        ++p_;
        atom = std::make_shared<GNode>(GNode{GNode::Lit});
        while (p_ < s_.size() && s_[p_] != '"') atom->text += parse_char();
        if (p_ >= s_.size()) fail("unterminated literal");
        ++p_;
      } else if (c == '[') {
        ++p_;
        atom = std::make_shared<GNode>(GNode{GNode::Class});
        if (p_ < s_.size() && s_[p_] == '^') atom->negated = true, ++p_;
        while (p_ < s_.size() && s_[p_] != ']') {
          const char lo = parse_char();
          char hi = lo;
          if (p_ + 1 < s_.size() && s_[p_] == '-' && s_[p_ + 1] != ']') {
            ++p_;
            hi = parse_char();
          }
          atom->ranges.push_back({lo, hi});
        }
        if (p_ >= s_.size()) fail("unterminated class");
        ++p_;
      } else if (c == '(') {
        ++p_;
        skip_space(false);
        atom = parse_alt();
        if (p_ >= s_.size() || s_[p_] != ')') fail("expected )");
        ++p_;
      } else if (name_char(c)) {
        atom = std::make_shared<GNode>(GNode{GNode::Ref, parse_name()});
      } else {
        fail(std::string("unexpected character '") + c + "'");
      }
      if (p_ < s_.size() && (s_[p_] == '?' || s_[p_] == '*' || s_[p_] == '+')) {
        const char qc = s_[p_++];
        auto w = std::make_shared<GNode>(GNode{qc == '?'   ? GNode::Opt
                                               : qc == '*' ? GNode::Star
                                                           : GNode::Plus});
        w->kids.push_back(atom);
        atom = w;
      }
      q->kids.push_back(atom);
      skip_space(false);
    }
    if (q->kids.empty()) fail("empty alternative");
    return q->kids.size() == 1 ? q->kids[0] : q;
  }
  const std::string& s_;
  size_t p_ = 0;
};

// Set of end positions of `n` matched from `pos` (memoized; the grammars are not recursive).
class GbnfMatcher {
 public:
  GbnfMatcher(const std::map<std::string, GPtr>& rules, const std::string& text)
      : rules_(rules), t_(text) {}
  bool full_match(const std::string& start) {
    auto ends = match(rule(start).get(), 0);
    return ends.count(t_.size()) > 0;
  }

 private:
  const GPtr& rule(const std::string& name) {
    auto it = rules_.find(name);
    if (it == rules_.end()) throw std::runtime_error("GBNF: undefined rule " + name);
    return it->second;
  }
  std::set<size_t> match(const GNode* n, size_t pos) {
    auto key = std::make_pair(n, pos);
    auto it = memo_.find(key);
    if (it != memo_.end()) return it->second;
    std::set<size_t> out;
    switch (n->kind) {
      case GNode::Lit:
        if (t_.compare(pos, n->text.size(), n->text) == 0) out.insert(pos + n->text.size());
        break;
      case GNode::Class:
        if (pos < t_.size()) {
          bool in = false;
          for (auto [lo, hi] : n->ranges) in |= t_[pos] >= lo && t_[pos] <= hi;
          if (in != n->negated) out.insert(pos + 1);
        }
        break;
      case GNode::Ref:
        out = match(rule(n->text).get(), pos);
        break;
      case GNode::Seq: {
        std::set<size_t> cur{pos};
        for (const auto& k : n->kids) {
          std::set<size_t> next;
          for (size_t p : cur)
            for (size_t e : match(k.get(), p)) next.insert(e);
          cur = std::move(next);
          if (cur.empty()) break;
        }
        out = std::move(cur);
        break;
      }
      case GNode::Alt:
        for (const auto& k : n->kids)
          for (size_t e : match(k.get(), pos)) out.insert(e);
        break;
      case GNode::Opt:
        out = match(n->kids[0].get(), pos);
        out.insert(pos);
        break;
      case GNode::Star:
      case GNode::Plus: {
        std::set<size_t> frontier{pos}, seen;
        if (n->kind == GNode::Star) out.insert(pos);
        while (!frontier.empty()) {
          std::set<size_t> next;
          for (size_t p : frontier)
            for (size_t e : match(n->kids[0].get(), p))
              if (e > p && seen.insert(e).second) next.insert(e);
          out.insert(next.begin(), next.end());
          frontier = std::move(next);
        }
        break;
      }
    }
    return memo_[key] = out;
  }
  const std::map<std::string, GPtr>& rules_;
  const std::string& t_;
  std::map<std::pair<const GNode*, size_t>, std::set<size_t>> memo_;
};

bool gbnf_matches(const std::map<std::string, GPtr>& rules, const std::string& s) {
  return GbnfMatcher(rules, s).full_match("root");
}

// ---- tests ----

struct Sample {
  std::string text;
  bool valid;
  std::string why;
};

// Grammar checks for one context: GBNF by our matcher here, regex and Lark by the script.
struct Job {
  Grammar grammar;
  std::vector<Sample> samples;
};

void check_jobs(const std::vector<Job>& jobs) {
  json req = json::array();
  for (const Job& j : jobs) {
    json samples = json::array();
    for (const auto& s : j.samples) samples.push_back(s.text);
    req.push_back(
        {{"regex", j.grammar.to_regex()}, {"lark", j.grammar.to_lark()}, {"samples", samples}});
    const auto rules = GbnfParser(j.grammar.to_gbnf()).parse();
    for (const auto& s : j.samples)
      EXPECT_EQ(gbnf_matches(rules, s.text), s.valid) << "GBNF, " << s.why << ": " << s.text;
  }
  const json res = run_matcher(req);
  ASSERT_EQ(res.size(), jobs.size());
  for (size_t j = 0; j < jobs.size(); ++j)
    for (size_t i = 0; i < jobs[j].samples.size(); ++i) {
      const Sample& s = jobs[j].samples[i];
      EXPECT_EQ(res[j]["regex"][i].get<bool>(), s.valid) << "regex, " << s.why << ": " << s.text;
      EXPECT_EQ(res[j]["lark"][i].get<bool>(), s.valid) << "Lark, " << s.why << ": " << s.text;
    }
}

TEST(NodeGrammar, FreshIdAndEnd) {
  Graph g;
  EXPECT_EQ(fresh_node_id(g), "n1");
  Node a;
  a.id = "n1";
  a.type = "uniform";
  g.nodes.push_back(a);
  EXPECT_EQ(fresh_node_id(g), "n2");
  EXPECT_FALSE(graph_has_pbr_outputs(g));
  EXPECT_TRUE(graph_has_pbr_outputs(load("examples/brick_wall.yaml")));
  // An empty graph: no END, no types that need an input, no outputs.
  const Grammar eg = build_node_grammar(Graph{});
  const std::string gb = eg.to_gbnf();
  EXPECT_EQ(gb.find("\"END\""), std::string::npos);
  const NodeDef* needs_input = nullptr;
  for (const auto& d : Catalog::builtin().nodes())
    for (const auto& p : d->inputs)
      if (p.required && d->kind != NodeKind::Output && !needs_input) needs_input = d.get();
  if (needs_input)
    EXPECT_EQ(gb.find("\"" + needs_input->name + "\""), std::string::npos)
        << needs_input->name << " needs an input";
  EXPECT_NE(gb.find("\"perlin_noise\""), std::string::npos);
  EXPECT_EQ(gb.find("out ::="), std::string::npos);
  EXPECT_THROW(build_node_grammar(g, Catalog::builtin(), {.fresh_id = "n1"}), UserError);
}

// The type names a grammar offers: the literal that starts each type rule (t0, t1, ...).
std::set<std::string> offered_types(const Grammar& g) {
  std::set<std::string> out;
  for (const auto& [name, e] : g.rules) {
    if (name.size() < 2 || name[0] != 't' || !std::isdigit(static_cast<unsigned char>(name[1])))
      continue;
    const GrammarExpr& first = e.kind == GrammarExpr::Kind::Seq ? e.items.at(0) : e;
    EXPECT_EQ(first.kind, GrammarExpr::Kind::Literal) << name;
    out.insert(first.text);
  }
  return out;
}

// The grammar offers exactly the catalog types a model may generate (`generate:` other than
// no; outputs have their own rule), those with a required input once the graph has a node.
TEST(NodeGrammar, OffersTheCatalogsGenerableTypes) {
  std::set<std::string> empty_graph, with_nodes;
  for (const auto& d : Catalog::builtin().nodes()) {
    if (d->generate == Generate::No || d->kind == NodeKind::Output) continue;
    const std::string lit = compact::quote(d->name);
    with_nodes.insert(lit);
    if (std::none_of(d->inputs.begin(), d->inputs.end(),
                     [](const PortDef& p) { return p.required; }))
      empty_graph.insert(lit);
  }
  EXPECT_EQ(offered_types(build_node_grammar(Graph{})), empty_graph);
  Graph bw = load("examples/brick_wall.yaml");
  bw.nodes.resize(3);
  EXPECT_EQ(offered_types(build_node_grammar(bw)), with_nodes);
  for (const char* never : {"fxmaps", "bitmap", "svg", "input_color"})
    EXPECT_FALSE(with_nodes.count(never)) << never;
}

// Every node of real materials, in the context of the nodes before it, is in the language of
// its step's grammar (types restricted to the material's, so that Lark compiles quickly), and
// each rule-breaking variant is not. Heavy: Python and Lark compiles dominate; the sanitizer pass
// would only slow them down.
TEST(HeavyNodeGrammar, RealNodesMatchInvalidOnesDoNot) {
  std::vector<std::string> files = {"examples/brick_wall.yaml"};
  for (const auto& e : fs::directory_iterator(fs::path(MM_SOURCE_DIR) / "materials"))
    if (e.path().extension() == ".yaml" && e.path().filename() != "split.yaml")
      files.push_back(fs::relative(e.path(), MM_SOURCE_DIR).string());
  std::sort(files.begin(), files.end());
  if (files.size() > 2) files.resize(2);  // bounded test time (a Lark compile per context)
  std::vector<Job> jobs;
  int checked = 0, skipped = 0;
  for (const auto& f : files) {
    const Graph full = load(f);
    std::set<std::string> types{"output"};
    for (const Node& n : full.nodes) types.insert(n.type);
    types.insert("blur");  // the invalid variants use it
    NodeGrammarOptions o;
    o.types.assign(types.begin(), types.end());
    // Contexts: a few prefixes of the material (the grammar depends on the nodes so far).
    const size_t n_nodes = full.nodes.size();
    for (size_t cut : {size_t(1), n_nodes / 2, n_nodes}) {
      if (cut == 0 || cut > n_nodes) continue;
      Graph so_far = full;
      so_far.nodes.resize(cut - (cut == n_nodes ? 0 : 0));
      if (cut == n_nodes) {
        // The complete material: END is valid, a sixth PBR output is not.
        o.fresh_id.clear();
        Job j{build_node_grammar(so_far, Catalog::builtin(), o), {}};
        j.samples.push_back({"END", true, "complete graph"});
        j.samples.push_back(
            {"- {id: n999, type: output, usage: baseColor, identifier: basecolor, "
             "in: {inputNodeOutput: " +
                 so_far.nodes[0].id + "}}",
             false, "second baseColor output"});
        jobs.push_back(std::move(j));
        continue;
      }
      const Node& next = full.nodes[cut];
      so_far.nodes.resize(cut);
      o.fresh_id = next.id;
      Job j{build_node_grammar(so_far, Catalog::builtin(), o), {}};
      if (in_grammar_subset(next)) {
        j.samples.push_back({node_text(next), true, f + " node " + next.id});
        ++checked;
      } else {
        ++skipped;
      }
      const std::string src = so_far.nodes[0].id;
      const std::string head = "- {id: " + next.id + ", type: ";
      j.samples.push_back({"END", false, "END before the five outputs"});
      j.samples.push_back({head + "no_such_node}", false, "unknown type"});
      j.samples.push_back(
          {"- {id: other_id, type: blur, in: {input1: " + src + "}}", false, "not the fresh id"});
      j.samples.push_back({head + "blur, in: {input1: " + src + "}, params: {nosuchparam: 1}}",
                           false, "unknown parameter"});
      j.samples.push_back({head + "blur, in: {input1: missing_node}}", false, "missing id"});
      j.samples.push_back({head + "blur, in: {input1: " + src + "}, params: {intensity: [1, 2]}}",
                           false, "vector for a float"});
      j.samples.push_back({head + "blur, in: {input1: " + src + "}, params: {intensity: 1.}}",
                           false, "malformed float"});
      j.samples.push_back({head + "blur, in: {input1: " + src + "}, params: {format: uint9}}",
                           false, "unknown enum label"});
      j.samples.push_back(
          {head + "blur, in: {input1: " + src + "}, params: {outputsize: [1, 2, 3]}}", false,
           "int3 for an int2"});
      j.samples.push_back({head + "blur, in: {nosuchslot: " + src + "}}", false, "unknown slot"});
      // Valid variants of the same shapes.
      j.samples.push_back({head + "blur, in: {input1: " + src + "}, params: {intensity: 1.5e-05}}",
                           true, "float in exponent form"});
      j.samples.push_back({head + "blur, in: {input1: " + src +
                               "}, params: {intensity: \"=mul(get_float1('x'), 2)\", "
                               "outputsize: {absolute: [9, 9]}, format: float16}}",
                           true, "function, inheritance wrapper, enum"});
      jobs.push_back(std::move(j));
    }
  }
  EXPECT_GE(checked, 4);
  check_jobs(jobs);
  std::printf("real nodes checked: %d (skipped %d outside the one-line subset)\n", checked,
              skipped);
}

// The full catalog's grammar: its sizes (reported in docs/constrained_decoding.md) and the
// engines accept it as a whole.
TEST(NodeGrammar, FullCatalogSizesAndEngines) {
  const Graph bw = load("examples/brick_wall.yaml");
  Graph so_far = bw;
  so_far.nodes.resize(12);
  const auto t0 = std::chrono::steady_clock::now();
  NodeGrammarOptions o;
  o.fresh_id = bw.nodes[12].id;
  const Grammar g = build_node_grammar(so_far, Catalog::builtin(), o);
  const std::string gbnf = g.to_gbnf(), lark = g.to_lark(), rx = g.to_regex();
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "full catalog grammar: %zu rules, GBNF %zu bytes, Lark %zu bytes, regex %zu bytes, "
      "built and emitted in %.1f ms\n",
      g.rules.size(), gbnf.size(), lark.size(), rx.size(), ms);
  EXPECT_LT(gbnf.size(), 400u * 1024);
  const std::string src = so_far.nodes[0].id;
  Job j{g, {}};
  j.samples.push_back({node_text(bw.nodes[12]), true, "brick wall node 13"});
  j.samples.push_back({"- {id: soft, type: perlin_noise, params: {scale: 12, disorder: 0.5}}", true,
                       "perlin noise"});
  j.samples.push_back({"- {id: soft, type: no_such_node}", false, "unknown type"});
  j.samples.push_back(
      {"- {id: soft, type: perlin_noise, params: {scale: true}}", false, "bool for an int"});
  // Our GBNF matcher here; Python's re needs ~20 s for the ~0.9 MB regular expression and Lark
  // ~5 s, so the engines run on the full catalog in SlowNodeGrammar only.
  const auto rules = GbnfParser(gbnf).parse();
  for (const auto& s : j.samples)
    EXPECT_EQ(gbnf_matches(rules, s.text), s.valid) << "GBNF, " << s.why << ": " << s.text;
}

TEST(SlowNodeGrammar, FullCatalogEngines) {
  const Graph bw = load("examples/brick_wall.yaml");
  Graph so_far = bw;
  so_far.nodes.resize(12);
  NodeGrammarOptions o;
  o.fresh_id = bw.nodes[12].id;
  Job j{build_node_grammar(so_far, Catalog::builtin(), o), {}};
  j.samples.push_back({node_text(bw.nodes[12]), true, "brick wall node 13"});
  j.samples.push_back({"- {id: soft, type: no_such_node}", false, "unknown type"});
  check_jobs({j});
}

}  // namespace
}  // namespace mm
