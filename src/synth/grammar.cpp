#include "synth/grammar.h"

#include <algorithm>
#include <functional>
#include <map>
#include <set>

#include "compact/compact_text.h"
#include "core/diagnostic.h"
#include "synth/model.h"

namespace mm {

namespace {

using K = GrammarExpr::Kind;

GrammarExpr lit(std::string s) {
  return {K::Literal, std::move(s), {}};
}
GrammarExpr cls(std::string s) {
  return {K::CharClass, std::move(s), {}};
}
GrammarExpr ref(std::string s) {
  return {K::Ref, std::move(s), {}};
}
GrammarExpr seq(std::vector<GrammarExpr> v) {
  if (v.size() == 1) return std::move(v[0]);
  return {K::Seq, {}, std::move(v)};
}
GrammarExpr alt(std::vector<GrammarExpr> v) {
  if (v.size() == 1) return std::move(v[0]);
  return {K::Alt, {}, std::move(v)};
}
GrammarExpr opt(GrammarExpr e) {
  return {K::Opt, {}, {std::move(e)}};
}
GrammarExpr star(GrammarExpr e) {
  return {K::Star, {}, {std::move(e)}};
}
GrammarExpr plus(GrammarExpr e) {
  return {K::Plus, {}, {std::move(e)}};
}
// item (", " item)*
GrammarExpr list_of(const GrammarExpr& item) {
  return seq({item, star(seq({lit(", "), item}))});
}

// ---- emitters ----

std::string quoted_literal(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\')
      out += '\\', out += c;
    else if (c == '\n')
      out += "\\n";
    else
      out += c;
  }
  return out + "\"";
}

std::string regex_literal(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (std::string_view(".^$|?*+()[]{}\\").find(c) != std::string_view::npos) out += '\\';
    if (c == '\n')
      out += "\\n";
    else
      out += c;
  }
  return out;
}

// How one output syntax prints the atoms and groups of an expression; print_expr does the rest
// (sequences, alternatives, quantifiers) the same way for GBNF, Lark and the regex.
struct SyntaxTable {
  std::function<std::string(const GrammarExpr&)> atom;  // Literal, CharClass, Ref
  std::function<bool(const GrammarExpr&)> needs_group;  // parentheses before a quantifier
  const char* seq_sep;
  const char* alt_sep;
};

std::string print_expr(const GrammarExpr& e, const SyntaxTable& t) {
  auto group = [&](const GrammarExpr& x) {
    const std::string s = print_expr(x, t);
    return t.needs_group(x) ? "(" + s + ")" : s;
  };
  switch (e.kind) {
    case K::Literal:
    case K::CharClass:
    case K::Ref:
      return t.atom(e);
    case K::Seq: {
      std::string s;
      for (const auto& x : e.items) {
        if (!s.empty()) s += t.seq_sep;
        s += x.kind == K::Alt ? "(" + print_expr(x, t) + ")" : print_expr(x, t);
      }
      return s;
    }
    case K::Alt: {
      std::string s;
      for (const auto& x : e.items) {
        if (!s.empty()) s += t.alt_sep;
        s += print_expr(x, t);
      }
      return s;
    }
    case K::Opt:
      return group(e.items[0]) + "?";
    case K::Star:
      return group(e.items[0]) + "*";
    case K::Plus:
      return group(e.items[0]) + "+";
  }
  return {};
}

enum class Syntax { Gbnf, Lark };

SyntaxTable bnf_syntax(Syntax syn) {
  SyntaxTable t;
  t.atom = [syn](const GrammarExpr& e) -> std::string {
    if (e.kind == K::Literal) return quoted_literal(e.text);
    if (e.kind == K::Ref) return syn == Syntax::Lark && e.text == "root" ? "start" : e.text;
    if (syn == Syntax::Gbnf) return "[" + e.text + "]";
    std::string body;
    for (char c : e.text) {
      if (c == '/') body += '\\';
      body += c;
    }
    return "/[" + body + "]/";
  };
  t.needs_group = [](const GrammarExpr& x) { return x.kind == K::Seq || x.kind == K::Alt; };
  t.seq_sep = " ";
  t.alt_sep = " | ";
  return t;
}

std::string emit_bnf(const GrammarExpr& e, Syntax syn) {
  return print_expr(e, bnf_syntax(syn));
}

class RegexEmitter {
 public:
  explicit RegexEmitter(const Grammar& g) : g_(g) {
    syntax_.atom = [this](const GrammarExpr& e) -> std::string {
      if (e.kind == K::Literal) return regex_literal(e.text);
      if (e.kind == K::CharClass) return "[" + e.text + "]";
      return rule(e.text);
    };
    syntax_.needs_group = [](const GrammarExpr& x) {
      return !(x.kind == K::CharClass || x.kind == K::Ref ||
               (x.kind == K::Literal && x.text.size() == 1));
    };
    syntax_.seq_sep = "";
    syntax_.alt_sep = "|";
  }
  std::string rule(const std::string& name) {
    auto it = memo_.find(name);
    if (it != memo_.end()) return it->second;
    const GrammarExpr* e = g_.find(name);
    if (!e) throw InternalError("grammar: reference to undefined rule '" + name + "'");
    if (!active_.insert(name).second)
      throw InternalError("grammar: rule '" + name + "' is recursive (no regular expression)");
    std::string s = print_expr(*e, syntax_);
    // Parenthesized unless atomic, so that a quantifier after a reference applies to all of it.
    if (!(e->kind == K::CharClass || (e->kind == K::Literal && e->text.size() == 1)))
      s = "(" + s + ")";
    active_.erase(name);
    return memo_[name] = s;
  }

 private:
  const Grammar& g_;
  SyntaxTable syntax_;
  std::map<std::string, std::string> memo_;
  std::set<std::string> active_;
};

// ---- the node grammar ----

constexpr const char* kPbrUsages[] = {"baseColor", "normal", "roughness", "metallic", "height"};

// Shared value rules (names are short: they are repeated thousands of times).
void add_value_rules(Grammar& g, bool functions) {
  auto& r = g.rules;
  // Digits: [0-9]+ (leading zeros are accepted: YAML reads 007 as 7; keeping the rule short
  // keeps the inlined regular expression small).
  const GrammarExpr digits = plus(cls("0-9"));
  const GrammarExpr uint = digits;
  // Integers: "-"? [0-9]+. Floats as format_float prints them (std::to_chars' shortest form:
  // 0.25, 1e-05, 1.5e+20) and the YAML spellings of the non-finite values.
  r.push_back({"vi", seq({opt(lit("-")), uint})});
  r.push_back({"vf", alt({seq({opt(lit("-")), uint, opt(seq({lit("."), digits})),
                               opt(seq({lit("e"), cls("-+"), digits}))}),
                          seq({opt(lit("-")), lit(".inf")}), lit(".nan")})});
  r.push_back({"vb", alt({lit("true"), lit("false")})});
  // Quoted scalar body: no raw quote, backslash or newline; escapes as the writer prints them.
  const GrammarExpr qchar = alt({cls("^\"\\\\\\n"), seq({lit("\\"), cls("^\\n")})});
  r.push_back({"vs", alt({seq({cls("a-zA-Z_"), star(cls("a-zA-Z0-9_./-"))}),
                          seq({lit("\""), star(qchar), lit("\"")})})});
  if (functions) r.push_back({"fn", seq({lit("\"="), star(qchar), lit("\"")})});
  for (int n = 2; n <= 4; ++n) {
    for (const char* base : {"vf", "vi"}) {
      std::vector<GrammarExpr> items{lit("["), ref(base)};
      for (int k = 1; k < n; ++k) items.push_back(lit(", ")), items.push_back(ref(base));
      items.push_back(lit("]"));
      r.push_back({std::string(base) + std::to_string(n), seq(std::move(items))});
    }
  }
  // Gradient keys [pos, colour(, midpoint)]: colour as one gray, [r, g, b] or [r, g, b, a].
  r.push_back(
      {"gc", alt({ref("vf"), seq({lit("["), ref("vf"), lit(", "), ref("vf"), lit(", "), ref("vf"),
                                  opt(seq({lit(", "), ref("vf")})), lit("]")})})});
  r.push_back({"gk", seq({lit("["), ref("vf"), lit(", "), ref("gc"),
                          opt(seq({lit(", "), ref("vf")})), lit("]")})});
  r.push_back({"vg", seq({lit("["), list_of(ref("gk")), lit("]")})});
  // Curve keys [x, y(, [lx, ly], [rx, ry])(, flag)*].
  r.push_back(
      {"ck", seq({lit("["), ref("vf"), lit(", "), ref("vf"),
                  opt(seq({lit(", "), ref("vf2"), lit(", "), ref("vf2")})),
                  star(seq({lit(", "), alt({lit("lbroken"), lit("rbroken"), lit("unlocked")})})),
                  lit("]")})});
  r.push_back({"vc", seq({lit("["), list_of(ref("ck")), lit("]")})});
}

std::string shape_rule(ValueType t) {
  switch (t) {
    case ValueType::Bool:
      return "vb";
    case ValueType::Int:
      return "vi";
    case ValueType::Int2:
      return "vi2";
    case ValueType::Int3:
      return "vi3";
    case ValueType::Int4:
      return "vi4";
    case ValueType::Float:
      return "vf";
    case ValueType::Float2:
      return "vf2";
    case ValueType::Float3:
      return "vf3";
    case ValueType::Float4:
      return "vf4";
    case ValueType::String:
      return "vs";
    case ValueType::Gradient:
      return "vg";
    case ValueType::Curve:
      return "vc";
  }
  return "vs";
}

GrammarExpr value_expr(const ParamDef& p, bool functions) {
  std::vector<GrammarExpr> alts;
  if (p.is_enum()) {
    for (const auto& l : p.enum_labels) alts.push_back(lit(compact::quote(l)));
  } else {
    alts.push_back(ref(shape_rule(p.type)));
    if (p.gray_type && *p.gray_type != p.type) alts.push_back(ref(shape_rule(*p.gray_type)));
  }
  const bool numeric =
      p.type != ValueType::String && p.type != ValueType::Gradient && p.type != ValueType::Curve;
  if (functions && numeric) alts.push_back(ref("fn"));
  GrammarExpr v = alt(std::move(alts));
  if (p.inheritable) {
    // {absolute: v} etc.: an inheritance mode other than the catalog's, as the writer wraps it.
    v = alt({v, seq({lit("{"),
                     alt({lit("absolute"), lit("relative_to_parent"), lit("relative_to_input")}),
                     lit(": "), v, lit("}")})});
  }
  return v;
}

GrammarExpr param_expr(const ParamDef& p, bool functions) {
  return seq({lit(compact::quote(p.name) + ": "), value_expr(p, functions)});
}

// The catalog types the grammar offers by name: those a model may generate (the catalog's
// `generate:` field, not `no`); outputs have their own fixed form.
bool offered_type(const NodeDef& d) {
  return d.generate != Generate::No && d.kind != NodeKind::Output;
}

std::string identifier_of_usage(const std::string& u) {
  std::string s = u;
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

const GrammarExpr* Grammar::find(const std::string& name) const {
  for (const auto& [n, e] : rules)
    if (n == name) return &e;
  return nullptr;
}

std::string Grammar::to_gbnf() const {
  std::string s;
  for (const auto& [name, e] : rules) s += name + " ::= " + emit_bnf(e, Syntax::Gbnf) + "\n";
  return s;
}

std::string Grammar::to_lark() const {
  std::string s;
  for (const auto& [name, e] : rules)
    s += (name == "root" ? std::string("start") : name) + ": " + emit_bnf(e, Syntax::Lark) + "\n";
  return s;
}

std::string Grammar::to_regex() const {
  if (rules.empty()) throw InternalError("grammar: no rules");
  RegexEmitter r(*this);
  return r.rule(rules[0].first);
}

std::string fresh_node_id(const Graph& g) {
  for (size_t k = 1;; ++k) {
    std::string id = "n" + std::to_string(k);
    if (!g.find(id)) return id;
  }
}

bool graph_has_pbr_outputs(const Graph& g) {
  std::set<std::string> have;
  for (const Node* o : g.outputs()) {
    auto it = o->params.find("usage");
    if (it != o->params.end() && std::holds_alternative<std::string>(it->second.value))
      have.insert(canonical_usage(std::get<std::string>(it->second.value)));
  }
  for (const char* u : kPbrUsages)
    if (!have.count(u)) return false;
  return true;
}

Grammar build_node_grammar(const Graph& so_far, const Catalog& catalog,
                           const NodeGrammarOptions& options) {
  const std::string id = options.fresh_id.empty() ? fresh_node_id(so_far) : options.fresh_id;
  if (!compact::is_valid_node_id(id) || so_far.find(id))
    throw UserError(id, "id", "'" + id + "' is not a fresh valid node id for the grammar");
  const bool allow_end = options.allow_end.value_or(graph_has_pbr_outputs(so_far));

  Grammar g;
  g.rules.push_back({"root", {}});  // filled last
  g.rules.push_back({"node", {}});
  add_value_rules(g, options.functions);

  // References to the nodes so far: `id`, and `id.output` for multi-output nodes.
  std::vector<GrammarExpr> srcs;
  for (const Node& n : so_far.nodes) {
    const NodeDef* d = node_def(n, catalog);
    if (d && d->kind == NodeKind::Output) continue;  // an output feeds nothing
    srcs.push_back(lit(compact::quote(n.id)));
    if (d && d->outputs.size() > 1)
      for (const auto& o : d->outputs) srcs.push_back(lit(compact::quote(n.id + "." + o.name)));
  }
  const bool have_src = !srcs.empty();
  if (have_src) g.rules.push_back({"src", alt(std::move(srcs))});

  // The common parameters, shared by every type that has exactly the catalog's set.
  std::vector<std::string> common_names;
  {
    std::vector<GrammarExpr> cs;
    for (const auto& p : catalog.common_params()) {
      common_names.push_back(p.name);
      cs.push_back(param_expr(p, options.functions));
    }
    if (!cs.empty()) g.rules.push_back({"pc", alt(std::move(cs))});
  }

  std::set<std::string> wanted(options.types.begin(), options.types.end());
  std::vector<GrammarExpr> types;
  int k = 0;
  for (const auto& dp : catalog.nodes()) {
    const NodeDef& d = *dp;
    if (!wanted.empty() && !wanted.count(d.name)) continue;
    if (!offered_type(d)) continue;
    const bool required_input =
        std::any_of(d.inputs.begin(), d.inputs.end(), [](const PortDef& p) { return p.required; });
    if (required_input && !have_src) continue;
    const std::string rn = "t" + std::to_string(k++);
    std::vector<GrammarExpr> parts{lit(compact::quote(d.name))};
    if (!d.inputs.empty() && have_src) {
      std::vector<GrammarExpr> slots;
      for (const auto& p : d.inputs)
        slots.push_back(seq({lit(compact::quote(p.name) + ": "), ref("src")}));
      GrammarExpr in = seq({lit(", in: {"), list_of(alt(std::move(slots))), lit("}")});
      parts.push_back(required_input ? std::move(in) : opt(std::move(in)));
    }
    std::vector<GrammarExpr> ps;
    std::vector<std::string> commons;
    for (const auto& p : d.params) {
      if (p.common)
        commons.push_back(p.name);
      else
        ps.push_back(param_expr(p, options.functions));
    }
    if (!commons.empty()) {
      if (commons == common_names) {
        ps.push_back(ref("pc"));
      } else {
        for (const auto& p : d.params)
          if (p.common) ps.push_back(param_expr(p, options.functions));
      }
    }
    if (!ps.empty()) {
      const std::string pn = "p" + rn.substr(1);
      g.rules.push_back({pn, alt(std::move(ps))});
      parts.push_back(opt(seq({lit(", params: {"), list_of(ref(pn)), lit("}")})));
    }
    g.rules.push_back({rn, seq(std::move(parts))});
    types.push_back(ref(rn));
  }

  // Outputs: one per PBR usage the graph still lacks.
  if (have_src && (wanted.empty() || wanted.count("output"))) {
    std::set<std::string> have;
    for (const Node* o : so_far.outputs()) {
      auto it = o->params.find("usage");
      if (it != o->params.end() && std::holds_alternative<std::string>(it->second.value))
        have.insert(canonical_usage(std::get<std::string>(it->second.value)));
    }
    std::vector<GrammarExpr> usages;
    for (const char* u : kPbrUsages)
      if (!have.count(u))
        usages.push_back(
            lit(std::string("usage: ") + u + ", identifier: " + identifier_of_usage(u)));
    if (!usages.empty()) {
      g.rules.push_back({"out", seq({lit("output, "), alt(std::move(usages)),
                                     lit(", in: {inputNodeOutput: "), ref("src"), lit("}")})});
      types.push_back(ref("out"));
    }
  }

  std::vector<GrammarExpr> roots;
  if (!types.empty()) {
    g.rules[1].second = alt(std::move(types));
    roots.push_back(seq({lit("- {id: " + compact::quote(id) + ", type: "), ref("node"), lit("}")}));
  } else {
    g.rules.erase(g.rules.begin() + 1);
  }
  if (allow_end) roots.push_back(lit(kEndOfGraph));
  if (roots.empty())
    throw UserError("", "grammar", "no node type is possible in this graph and END is not allowed");
  g.rules[0].second = alt(std::move(roots));
  return g;
}

}  // namespace mm
