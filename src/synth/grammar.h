#pragma once
// Constrained decoding (docs/constrained_decoding.md): for one step of node-by-node synthesis,
// a grammar of ONE valid node definition as write_compact_node prints it — a catalog type, its
// slot and parameter names, values of each parameter's shape, inputs referencing nodes of the
// graph so far only — or the end-of-graph marker once the graph has its five PBR outputs. One
// internal grammar is emitted as GBNF (llama.cpp `grammar`; also the EBNF dialect of XGrammar
// behind vLLM `structured_outputs.grammar` and SGLang `ebnf`), Lark EBNF (vLLM's guidance
// backend) and a regular expression (vLLM `structured_outputs.regex`, SGLang `regex`).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "catalog/catalog.h"
#include "graph/graph.h"

namespace mm {

struct GrammarExpr {
  enum class Kind { Literal, CharClass, Seq, Alt, Opt, Star, Plus, Ref };
  Kind kind = Kind::Literal;
  // Literal: the exact text. CharClass: the bracket body in the syntax common to GBNF, Python
  // and Lark regexes ("0-9", "^\"\\\\\\n"). Ref: the rule name.
  std::string text;
  std::vector<GrammarExpr> items;  // Seq, Alt: the parts; Opt, Star, Plus: one item
};

// A context-free grammar without recursion (so it is also a regular expression). Rule names are
// lowercase letters and digits (valid in GBNF and Lark); rules[0] is the start rule.
struct Grammar {
  std::vector<std::pair<std::string, GrammarExpr>> rules;

  const GrammarExpr* find(const std::string& name) const;
  std::string to_gbnf() const;   // "root ::= ..." rules
  std::string to_lark() const;   // "start: ..." rules, character classes as /[...]/ terminals
  std::string to_regex() const;  // the start rule with every reference inlined
};

struct NodeGrammarOptions {
  std::string fresh_id;            // the new node's id; empty: fresh_node_id(graph)
  std::optional<bool> allow_end;   // unset: when the graph has outputs of the five PBR usages
  bool functions = true;           // numeric parameters may hold "=..." function expressions
  std::vector<std::string> types;  // restrict the types to these (empty: every usable type)
};

// The smallest "n<k>" (k >= 1) that is no node id of g.
std::string fresh_node_id(const Graph& g);
// Whether g has output nodes for baseColor, normal, roughness, metallic and height.
bool graph_has_pbr_outputs(const Graph& g);

// The grammar of the next node of `so_far`. Types offered: every catalog type a model may
// generate (NodeDef::generate other than `no`: not graph inputs, FX-maps, bitmap or SVG); types
// with a required input only once the graph has a node; `output` only for a PBR usage the graph
// still lacks, in the fixed form "output, usage: U, identifier: I, in: {inputNodeOutput: SRC}".
Grammar build_node_grammar(const Graph& so_far, const Catalog& catalog = Catalog::builtin(),
                           const NodeGrammarOptions& options = {});

}  // namespace mm
