// CompactSBS reader: yaml-cpp parses the text, this file checks its structure against the
// catalog and builds the IR. Structural problems (what the IR cannot represent, or what is
// ambiguous) are UserErrors with a line number; semantic checks are validate()'s job.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "compact/compact.h"
#include "compact/compact_text.h"
#include "fn/fn_canonical.h"
#include "fn/fn_text.h"

namespace mm {

namespace {

using namespace compact;

// Cheap scan before YAML parsing: bounds the nesting yaml-cpp will recurse into.
void check_limits(std::string_view text, const std::string& file) {
  auto fail = [&](size_t line, const std::string& msg) {
    Diagnostic d;
    d.file = file.empty() ? "line " + std::to_string(line) : file + ":" + std::to_string(line);
    d.message = msg;
    throw UserError(std::move(d));
  };
  if (text.size() > kMaxTextBytes)
    fail(1, "CompactSBS text too large (" + std::to_string(text.size()) + " bytes, limit " +
                std::to_string(kMaxTextBytes) + ")");
  int depth = 0;
  size_t line = 1;
  int indent = 0;
  bool at_line_start = true;
  char quote_char = 0;  // inside a quoted scalar
  bool comment = false;
  char prev = ' ';
  for (size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (c == '\n') {
      ++line;
      at_line_start = true;
      indent = 0;
      comment = false;
      prev = ' ';
      continue;
    }
    if (at_line_start) {
      if (c == ' ') {
        if (++indent > kMaxIndent)
          fail(line, "indentation deeper than " + std::to_string(kMaxIndent) + " columns");
        continue;
      }
      at_line_start = false;
    }
    if (comment) continue;
    if (quote_char) {
      if (quote_char == '"' && c == '\\') {
        ++i;  // escaped character
        if (i < text.size() && text[i] == '\n') ++line;
      } else if (c == quote_char) {
        quote_char = 0;
      }
      prev = c;
      continue;
    }
    bool after_sep =
        prev == ' ' || prev == '\t' || prev == '[' || prev == '{' || prev == ',' || prev == ':';
    if ((c == '"' || c == '\'') && after_sep)
      quote_char = c;
    else if (c == '#' && (prev == ' ' || prev == '\t'))
      comment = true;
    else if (c == '[' || c == '{') {
      if (++depth > kMaxFlowDepth)
        fail(line, "nesting deeper than " + std::to_string(kMaxFlowDepth) + " levels");
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
    prev = c;
  }
}

int line_of(const YAML::Node& y) {
  if (!y.IsDefined()) return -1;
  return y.Mark().line;
}

bool parse_int(std::string_view s, int32_t& out) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

template <class F>
bool parse_real(std::string_view s, F& out) {
  if (s == ".nan" || s == ".NaN" || s == ".NAN") {
    out = std::numeric_limits<F>::quiet_NaN();
    return true;
  }
  bool neg = false;
  std::string_view t = s;
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) {
    neg = t[0] == '-';
    t.remove_prefix(1);
  }
  if (t == ".inf" || t == ".Inf" || t == ".INF") {
    out = neg ? -std::numeric_limits<F>::infinity() : std::numeric_limits<F>::infinity();
    return true;
  }
  // Digits only from here: from_chars would also take "inf" and "nan", which YAML does not.
  if (t.empty() || !((t[0] >= '0' && t[0] <= '9') || t[0] == '.')) return false;
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  auto r = std::from_chars(s.data(), s.data() + s.size(), out, std::chars_format::general);
  if (r.ptr != s.data() + s.size()) return false;
  // Out of range: subnormal results are fine (from_chars reports them), overflow is not.
  if (r.ec == std::errc::result_out_of_range) {
    double d = 0;
    auto r2 = std::from_chars(s.data(), s.data() + s.size(), d, std::chars_format::general);
    if (r2.ec != std::errc() || std::isinf(static_cast<F>(d))) return false;
    out = static_cast<F>(d);
    return true;
  }
  return r.ec == std::errc();
}

// What one node definition may say.
constexpr const char* kNodeKeys[] = {"id",     "type",       "version",        "interface",
                                     "usage",  "identifier", "values",         "in",
                                     "params", "fxmap",      "fxmap_detached", "comment"};

struct GraphCtx {
  std::map<std::string, const NodeDef*> defined;  // id -> definition of the nodes read so far
  std::set<std::string> all_ids;                  // every id in the file (for "defined later")
  std::map<std::string, std::shared_ptr<const NodeDef>> custom;  // declared interfaces
};

class Reader {
 public:
  Reader(const Catalog& cat, std::string file, size_t text_size)
      : cat_(cat), file_(std::move(file)), work_limit_(16 * text_size + 100000) {}

  std::string graph_;
  std::string node_;
  int line_offset_ = 0;  // line of the current document in the whole text

  [[noreturn]] void fail(const YAML::Node& where, const std::string& field,
                         const std::string& msg) const {
    Diagnostic d;
    int line = line_of(where);
    if (line >= 0)
      d.file = file_.empty() ? "line " + std::to_string(line + 1)
                             : file_ + ":" + std::to_string(line + 1);
    else
      d.file = file_;
    d.graph = graph_;
    d.node = node_;
    d.field = field;
    d.message = msg;
    throw UserError(std::move(d));
  }

  // Counts visited YAML nodes: aliases can make a short text a huge tree.
  void tick(const YAML::Node& y) {
    if (++work_ > work_limit_) fail(y, {}, "document too complex (too many values)");
  }

  // ---- scalars ------------------------------------------------------------------------------

  const std::string& scalar(const YAML::Node& y, const std::string& field, const char* what) {
    tick(y);
    if (!y.IsScalar()) fail(y, field, std::string("expected ") + what);
    return y.Scalar();
  }
  std::string str(const YAML::Node& y, const std::string& field) {
    return scalar(y, field, "a string");
  }
  static bool is_quoted(const YAML::Node& y) { return y.Tag() == "!"; }

  float num_f(const YAML::Node& y, const std::string& field) {
    const std::string& s = scalar(y, field, "a number");
    float f;
    if (is_quoted(y) || !parse_real(s, f)) fail(y, field, "expected a number, got '" + s + "'");
    return f;
  }
  double num_d(const YAML::Node& y, const std::string& field) {
    const std::string& s = scalar(y, field, "a number");
    double d;
    if (is_quoted(y) || !parse_real(s, d)) fail(y, field, "expected a number, got '" + s + "'");
    return d;
  }
  int32_t num_i(const YAML::Node& y, const std::string& field) {
    const std::string& s = scalar(y, field, "an integer");
    int32_t v;
    if (is_quoted(y) || !parse_int(s, v))
      fail(y, field, "expected an integer (32 bit), got '" + s + "'");
    return v;
  }
  bool boolean(const YAML::Node& y, const std::string& field) {
    const std::string& s = scalar(y, field, "true or false");
    if (!is_quoted(y)) {
      if (s == "true" || s == "True" || s == "TRUE") return true;
      if (s == "false" || s == "False" || s == "FALSE") return false;
    }
    fail(y, field, "expected true or false, got '" + s + "'");
  }

  // Map entries in document order; keys must be plain strings, each once.
  std::vector<std::pair<std::string, YAML::Node>> entries(const YAML::Node& y,
                                                          const std::string& field) {
    tick(y);
    std::vector<std::pair<std::string, YAML::Node>> out;
    if (!y.IsDefined() || y.IsNull()) return out;
    if (!y.IsMap()) fail(y, field, "expected a map {key: value, ...}");
    std::set<std::string> seen;
    for (auto it = y.begin(); it != y.end(); ++it) {
      std::string k = scalar(it->first, field, "a key");
      if (!seen.insert(k).second)
        fail(it->first, field.empty() ? k : field + "." + k, "duplicate key '" + k + "'");
      out.emplace_back(std::move(k), it->second);
    }
    return out;
  }

  std::vector<YAML::Node> items(const YAML::Node& y, const std::string& field) {
    tick(y);
    std::vector<YAML::Node> out;
    if (!y.IsDefined() || y.IsNull()) return out;
    if (!y.IsSequence()) fail(y, field, "expected a list [...]");
    for (auto it = y.begin(); it != y.end(); ++it) out.push_back(*it);
    return out;
  }

  // ---- values -------------------------------------------------------------------------------

  template <class A>
  A vec(const YAML::Node& y, const std::string& field, ValueType t) {
    A a{};
    if (!y.IsSequence() || y.size() != a.size())
      fail(y, field,
           "expected a list of " + std::to_string(a.size()) + " numbers for " +
               std::string(type_name(t)));
    for (size_t i = 0; i < a.size(); ++i) {
      if constexpr (std::is_same_v<typename A::value_type, float>)
        a[i] = num_f(y[i], field);
      else
        a[i] = num_i(y[i], field);
    }
    return a;
  }

  Gradient gradient(const YAML::Node& y, const std::string& field) {
    Gradient g;
    for (const auto& k : items(y, field)) {
      if (!k.IsSequence() || k.size() < 2 || k.size() > 3)
        fail(k, field, "a gradient key is [position, color] or [position, color, midpoint]");
      GradientKey key;
      key.position = num_f(k[0], field);
      YAML::Node c = k[1];
      if (c.IsScalar()) {
        float v = num_f(c, field);
        key.color = {v, v, v, 1.f};
      } else if (c.IsSequence() && (c.size() == 3 || c.size() == 4)) {
        for (size_t i = 0; i < c.size(); ++i) key.color[i] = num_f(c[i], field);
        if (c.size() == 3) key.color[3] = 1.f;
      } else {
        fail(c, field, "a gradient color is a gray value, [r, g, b] or [r, g, b, a]");
      }
      if (k.size() == 3) key.midpoint = num_f(k[2], field);
      g.push_back(key);
    }
    return g;
  }

  Curve curve(const YAML::Node& y, const std::string& field) {
    Curve c;
    for (const auto& k : items(y, field)) {
      if (!k.IsSequence() || k.size() < 2 || k.size() > 7)
        fail(k, field, "a curve key is [x, y] or [x, y, [left x, y], [right x, y], flags...]");
      CurveKey key;
      key.position = {num_f(k[0], field), num_f(k[1], field)};
      key.left = key.right = key.position;
      int handles = 0;
      std::set<std::string> flags;
      for (size_t i = 2; i < k.size(); ++i) {
        YAML::Node e = k[i];
        if (e.IsSequence()) {
          if (handles == 2 || !flags.empty())
            fail(e, field, "a curve key has two handles, before its flags");
          (handles == 0 ? key.left : key.right) = vec<Float2>(e, field, ValueType::Float2);
          ++handles;
        } else {
          std::string f = scalar(e, field, "a curve key flag");
          if (f == "lbroken")
            key.left_broken = true;
          else if (f == "rbroken")
            key.right_broken = true;
          else if (f == "unlocked")
            key.locked = false;
          else
            fail(e, field, "unknown curve key flag '" + f + "' (lbroken, rbroken, unlocked)");
          if (!flags.insert(f).second) fail(e, field, "curve key flag '" + f + "' given twice");
        }
      }
      if (handles == 1) fail(k, field, "a curve key gives both handles or none");
      c.push_back(key);
    }
    return c;
  }

  Value value(const YAML::Node& y, ValueType t, const ParamDef* def, const std::string& field) {
    tick(y);
    switch (t) {
      case ValueType::Bool:
        return boolean(y, field);
      case ValueType::Int:
        if (def && def->is_enum() && y.IsScalar()) {
          int32_t v;
          if (!is_quoted(y) && parse_int(y.Scalar(), v)) return v;  // a raw index
          if (auto e = def->enum_value(y.Scalar())) return int32_t{*e};
          std::string labels;
          for (const auto& l : def->enum_labels) labels += (labels.empty() ? "" : ", ") + l;
          fail(y, field, "unknown value '" + y.Scalar() + "'; expected one of: " + labels);
        }
        return num_i(y, field);
      case ValueType::Int2:
        return vec<Int2>(y, field, t);
      case ValueType::Int3:
        return vec<Int3>(y, field, t);
      case ValueType::Int4:
        return vec<Int4>(y, field, t);
      case ValueType::Float:
        return num_f(y, field);
      case ValueType::Float2:
        return vec<Float2>(y, field, t);
      case ValueType::Float3:
        return vec<Float3>(y, field, t);
      case ValueType::Float4:
        return vec<Float4>(y, field, t);
      case ValueType::String: {
        std::string s = str(y, field);
        if (s.starts_with("==")) return s.substr(1);
        if (s.starts_with("="))
          fail(y, field, "a dynamic value (=...) is not allowed here; write == for a literal '='");
        return s;
      }
      case ValueType::Gradient:
        return gradient(y, field);
      case ValueType::Curve:
        return curve(y, field);
    }
    fail(y, field, "unsupported value type");
  }

  std::shared_ptr<const FunctionGraph> function(const YAML::Node& y, const std::string& text,
                                                const std::string& field) {
    try {
      // Hand-written text may bind a node used once or order operands otherwise; the IR keeps
      // the canonical order (what the writer's text parses to).
      FunctionGraph fg = parse_function(text);
      canonicalize_function(fg);
      return std::make_shared<const FunctionGraph>(std::move(fg));
    } catch (const UserError& e) {
      fail(y, field, "bad function expression: " + e.diagnostic().message);
    }
  }

  static bool is_dynamic(const YAML::Node& y, ValueType t) {
    if (!y.IsScalar()) return false;
    const std::string& s = y.Scalar();
    return s.starts_with("=") && !(t == ValueType::String && s.starts_with("=="));
  }

  Param param(const YAML::Node& y, const ParamDef& def, const std::string& field) {
    Param p;
    YAML::Node v = y;
    if (y.IsMap()) {
      auto e = entries(y, field);
      std::optional<Inherit> m;
      if (e.size() == 1) m = parse_inherit_key(e[0].first);
      if (!m)
        fail(y, field,
             "expected a value of type " +
                 (def.is_enum() ? std::string("enum") : std::string(type_name(def.type))) +
                 " (a map only sets the inheritance: {absolute: v}, {relative_to_parent: v} or "
                 "{relative_to_input: v})");
      if (*m != def.default_inherit) p.inherit = *m;
      v = e[0].second;
    }
    if (is_dynamic(v, def.type)) {
      p.function = function(v, v.Scalar().substr(1), field);
      p.value = def.default_value;
    } else {
      p.value = value(v, def.type, &def, field);
    }
    return p;
  }

  // ---- nodes --------------------------------------------------------------------------------

  std::shared_ptr<const NodeDef> interface(const YAML::Node& y, const std::string& type) {
    NodeDef d;
    d.name = type;
    d.kind = NodeKind::Library;
    d.doc = "custom node type declared in the file";
    auto ports = [&](const YAML::Node& m, std::vector<PortDef>& out, const std::string& field) {
      for (const auto& [name, t] : entries(m, field)) {
        PortDef p;
        p.name = name;
        std::string ts = str(t, field + "." + name);
        if (ts == "gray")
          p.type = PortType::Gray;
        else if (ts == "color")
          p.type = PortType::Color;
        else if (ts == "variant")
          p.type = PortType::Variant;
        else if (ts == "any")
          p.type = PortType::Any;
        else
          fail(t, field + "." + name, "unknown port type '" + ts + "' (gray, color, variant, any)");
        out.push_back(p);
      }
    };
    bool with_common = true;
    for (const auto& [k, v] : entries(y, "interface")) {
      std::string field = "interface." + k;
      if (k == "common") {
        with_common = boolean(v, field);
      } else if (k == "kind") {
        std::string s = str(v, field);
        if (s == "atomic")
          d.kind = NodeKind::Atomic;
        else if (s == "library")
          d.kind = NodeKind::Library;
        else if (s == "input")
          d.kind = NodeKind::Input;
        else if (s == "output")
          d.kind = NodeKind::Output;
        else
          fail(v, field, "unknown kind '" + s + "'");
      } else if (k == "filter") {
        d.sbs_filter = str(v, field);
      } else if (k == "package") {
        d.sbs_package = str(v, field);
      } else if (k == "graph") {
        d.sbs_graph = str(v, field);
      } else if (k == "inputs") {
        ports(v, d.inputs, field);
      } else if (k == "outputs") {
        ports(v, d.outputs, field);
      } else if (k == "params") {
        for (const auto& [name, pv] : entries(v, field)) {
          ParamDef p;
          p.name = name;
          std::string pf = field + "." + name;
          std::optional<YAML::Node> tnode = pv, dnode;
          if (pv.IsMap()) {
            tnode.reset();
            for (const auto& [pk, x] : entries(pv, pf)) {
              if (pk == "type")
                tnode = x;
              else if (pk == "default")
                dnode = x;
              else if (pk == "enum")
                for (const auto& l : items(x, pf + ".enum")) p.enum_labels.push_back(str(l, pf));
              else if (pk == "enum_values")
                for (const auto& l : items(x, pf + ".enum_values"))
                  p.enum_values.push_back(num_i(l, pf));
              else
                fail(x, pf, "unknown key '" + pk + "' (type, default, enum, enum_values)");
            }
            if (!tnode) fail(pv, pf, "parameter without a type");
          }
          std::string ts = str(*tnode, pf);
          auto t = parse_type_name(ts);
          if (!t) fail(*tnode, pf, "unknown type '" + ts + "'");
          p.type = *t;
          if (!p.enum_labels.empty() && p.type != ValueType::Int)
            fail(pv, pf, "an enum parameter has type int");
          if (!p.enum_values.empty() && p.enum_values.size() != p.enum_labels.size())
            fail(pv, pf, "enum_values must have one value per enum label");
          p.default_value = dnode ? value(*dnode, p.type, &p, pf + ".default") : zero_value(p.type);
          d.params.push_back(std::move(p));
        }
      } else {
        fail(v, field,
             "unknown key '" + k +
                 "' (kind, filter, package, graph, inputs, outputs, params, common)");
      }
    }
    if (with_common)
      for (const auto& c : cat_.common_params()) {
        if (d.find_param(c.name))
          fail(y, "interface.params." + c.name,
               "'" + c.name + "' is a common parameter (implied unless common: false)");
        d.params.push_back(c);
      }
    return std::make_shared<const NodeDef>(std::move(d));
  }

  Connection reference(const YAML::Node& y, const std::string& field, GraphCtx* g,
                       const std::string& self) {
    std::string s = str(y, field);
    Connection c;
    auto dot = s.find('.');
    c.node = s.substr(0, dot);
    if (dot != std::string::npos) {
      c.output = s.substr(dot + 1);
      if (c.output.empty()) fail(y, field, "'" + s + "': missing output name after '.'");
    }
    if (!is_valid_node_id(c.node)) fail(y, field, "invalid node reference '" + s + "'");
    if (!g) return c;
    if (c.node == self) fail(y, field, "node '" + self + "' cannot use its own output");
    auto it = g->defined.find(c.node);
    if (it == g->defined.end()) {
      if (g->all_ids.count(c.node))
        fail(y, field,
             "refers to '" + c.node +
                 "', which is defined later (a node may only use nodes defined before it)");
      fail(y, field, "refers to '" + c.node + "', which is not defined");
    }
    const NodeDef* src = it->second;
    if (!c.output.empty()) {
      if (!src->find_output(c.output)) {
        std::string outs;
        for (const auto& o : src->outputs) outs += (outs.empty() ? "" : ", ") + o.name;
        fail(y, field,
             "'" + c.node + "' (" + src->name + ") has no output '" + c.output + "'" +
                 (outs.empty() ? "" : "; its outputs: " + outs));
      }
      if (src->outputs.size() <= 1) c.output.clear();  // the IR's form for a single output
    }
    return c;
  }

  struct FxBuild {
    std::vector<std::pair<int, FxNode>> nodes;  // (index, node) in definition order
    std::set<int> defined;
  };

  Value fx_value(const YAML::Node& y, FxNodeKind kind, const std::string& name,
                 const std::string& field) {
    if (y.IsMap()) {
      auto e = entries(y, field);
      std::optional<ValueType> t;
      if (e.size() == 1) t = parse_type_name(e[0].first);
      if (!t) fail(y, field, "expected a value or a typed value such as {float: 0.5}");
      return value(e[0].second, *t, nullptr, field);
    }
    const FxParamInfo* info = fx_param_info(kind, name);
    if (!info)
      fail(y, field,
           "FX-map " + std::string(fx_kind_name(kind)) + " parameter '" + name +
               "' is not a known one; give its type, e.g. {float: 0.5}");
    ParamDef d;
    d.type = info->type;
    for (int i = 0; i < info->label_count; ++i) d.enum_labels.emplace_back(info->labels[i]);
    return value(y, info->type, &d, field);
  }

  int fx_tree(const YAML::Node& y, FxBuild& b, int depth) {
    tick(y);
    if (depth > kMaxFxDepth)
      fail(y, "fxmap", "FX-map tree deeper than " + std::to_string(kMaxFxDepth) + " levels");
    if (!y.IsMap()) fail(y, "fxmap", "an FX-map node is a map {quadrant: {...}, out: [...]}");
    std::optional<int> explicit_index;
    std::optional<FxNodeKind> kind;
    YAML::Node params;
    std::optional<YAML::Node> out;
    for (const auto& [k, v] : entries(y, "fxmap")) {
      if (k == "n") {
        explicit_index = num_i(v, "fxmap.n");
        if (*explicit_index < 0) fail(v, "fxmap.n", "negative FX-map node index");
      } else if (k == "out") {
        out = v;
      } else if (auto fk = parse_fx_kind(k)) {
        if (kind) fail(v, "fxmap", "an FX-map node has one kind (quadrant, switch or iterate)");
        kind = fk;
        params = v;
      } else {
        fail(v, "fxmap", "unknown key '" + k + "' (quadrant, switch, iterate, out, n)");
      }
    }
    if (!kind) fail(y, "fxmap", "FX-map node without a kind (quadrant, switch or iterate)");
    const int index = explicit_index ? *explicit_index : static_cast<int>(b.nodes.size());
    if (!b.defined.insert(index).second)
      fail(y, "fxmap", "FX-map node index " + std::to_string(index) + " defined twice");
    const size_t slot = b.nodes.size();
    b.nodes.emplace_back(index, FxNode{});
    FxNode fx;
    fx.kind = *kind;
    for (const auto& [name, v] : entries(params, "fxmap")) {
      std::string field = "fxmap." + name;
      if (v.IsScalar() && v.Scalar().starts_with("="))
        fx.dynamic[name] = function(v, v.Scalar().substr(1), field);
      else
        fx.params[name] = fx_value(v, *kind, name, field);
    }
    if (out) {
      for (const auto& c : items(*out, "fxmap.out")) {
        tick(c);
        if (c.IsNull()) {
          fx.children.push_back(-1);
        } else if (c.IsScalar()) {
          const std::string& s = c.Scalar();
          int32_t k;
          if (!s.starts_with("@") || !parse_int(std::string_view(s).substr(1), k) ||
              !b.defined.count(k))
            fail(c, "fxmap.out",
                 "'" + s + "' is not a reference @index to an FX-map node defined before");
          fx.children.push_back(k);
        } else {
          fx.children.push_back(fx_tree(c, b, depth + 1));
        }
      }
    }
    b.nodes[slot].second = std::move(fx);
    return index;
  }

  Node node(const YAML::Node& y, GraphCtx* g) {
    node_.clear();
    tick(y);
    if (!y.IsMap()) fail(y, {}, "a node definition is a map {id: ..., type: ..., ...}");
    // Name the node in errors about its other keys too.
    if (YAML::Node id = y["id"]; id.IsDefined() && id.IsScalar()) node_ = id.Scalar();
    std::map<std::string, YAML::Node> keys;
    for (auto& [k, v] : entries(y, {})) {
      if (std::find(std::begin(kNodeKeys), std::end(kNodeKeys), k) == std::end(kNodeKeys))
        fail(v, k,
             "unknown key '" + k +
                 "' (id, type, interface, usage, identifier, in, params, fxmap, fxmap_detached, "
                 "comment)");
      keys[k] = v;
    }
    // Absent keys: an invalid node (a default-constructed one would count as defined).
    YAML::Node holder;
    const YAML::Node absent = holder["absent"];
    auto get = [&](const char* k) {
      auto it = keys.find(k);
      return it == keys.end() ? absent : it->second;
    };
    Node n;
    if (!get("id").IsDefined()) fail(y, "id", "node without an id");
    n.id = str(get("id"), "id");
    if (!is_valid_node_id(n.id))
      fail(get("id"), "id", "invalid node id '" + n.id + "' (no '.', spaces or quotes)");
    node_ = n.id;
    if (g && g->defined.count(n.id)) fail(get("id"), "id", "duplicate node id '" + n.id + "'");
    if (!get("type").IsDefined()) fail(y, "type", "node without a type");
    n.type = str(get("type"), "type");
    if (n.type.empty()) fail(get("type"), "type", "empty node type");
    if (YAML::Node itf = get("interface"); itf.IsDefined() && itf.IsScalar()) {
      // `interface: catalog`: the catalog's type again after a custom interface of its name.
      if (is_quoted(itf) || itf.Scalar() != "catalog")
        fail(itf, "interface", "expected an interface map or 'catalog'");
      if (!cat_.find(n.type)) fail(itf, "interface", "'" + n.type + "' is not a catalog node type");
      if (g) g->custom.erase(n.type);
    } else if (itf.IsDefined()) {
      n.custom_def = interface(itf, n.type);
      if (g) g->custom[n.type] = n.custom_def;
    } else if (g && g->custom.count(n.type)) {
      n.custom_def = g->custom[n.type];
    }
    const NodeDef* def = n.custom_def ? n.custom_def.get() : cat_.find(n.type);
    if (!def) fail(get("type"), "type", "unknown node type '" + n.type + "'");
    const NodeVersion* version = nullptr;
    if (YAML::Node v = get("version"); v.IsDefined()) {
      n.version = str(v, "version");
      version = n.custom_def ? nullptr : def->find_version(n.version);
      if (!version) {
        std::string known;
        for (const auto& fv : def->versions) known += (known.empty() ? "" : ", ") + fv.id;
        fail(v, "version",
             "node type '" + n.type + "' has no older form '" + n.version + "'" +
                 (known.empty() ? " (it has none)" : " (its forms: " + known + ")"));
      }
    }

    for (const char* h : {"usage", "identifier"}) {
      YAML::Node v = get(h);
      if (!v.IsDefined()) continue;
      const ParamDef* pd = def->find_param(h);
      if (def->kind != NodeKind::Output || !pd)
        fail(v, h, std::string("'") + h + "' is a key of output nodes only; use params");
      n.params[h] = param(v, *pd, h);
    }
    for (const auto& [name, v] : entries(get("values"), "values")) {
      std::string field = "values." + name;
      if (!is_value_slot(name)) fail(v, field, "a value input name starts with '#'");
      auto t = parse_type_name(str(v, field));
      if (!t || component_count(*t) == 0)
        fail(v, field, "'" + str(v, field) + "' is not a value type (float, float2, int, bool...)");
      n.value_inputs[name] = *t;
    }
    for (const auto& [slot, v] : entries(get("in"), "in")) {
      std::string field = "in." + slot;
      if (!def->find_input(slot) && !is_value_slot(slot)) {
        std::string ins;
        for (const auto& p : def->inputs) ins += (ins.empty() ? "" : ", ") + p.name;
        fail(v, field,
             "node type '" + n.type + "' has no input '" + slot + "'" +
                 (ins.empty() ? "" : "; its inputs: " + ins));
      }
      n.inputs[slot] = reference(v, field, g, n.id);
    }
    for (const auto& [name, v] : entries(get("params"), "params")) {
      std::string field = "params." + name;
      const ParamDef* pd = def->find_param(name);
      ParamDef shape;
      if (const ParamMapping* m = !pd && version ? version->from_file(name) : nullptr;
          m && m->kept()) {
        // A parameter of the node's older form with no current equivalent, kept as read.
        shape.name = name;
        shape.type = m->type;
        shape.default_value = m->default_value;
        pd = &shape;
      }
      if (!pd) fail(v, field, "node type '" + n.type + "' has no parameter '" + name + "'");
      if (n.params.count(name)) fail(v, field, "'" + name + "' is given twice");
      n.params[name] = param(v, *pd, field);
    }
    if (YAML::Node fm = get("fxmap"); fm.IsDefined()) {
      FxBuild b;
      auto m = std::make_shared<FxMap>();
      m->root = fm.IsNull() ? -1 : fx_tree(fm, b, 0);
      for (const auto& t : items(get("fxmap_detached"), "fxmap_detached")) fx_tree(t, b, 0);
      const int total = static_cast<int>(b.nodes.size());
      m->nodes.resize(total);
      for (auto& [i, fx] : b.nodes) {
        if (i >= total)
          fail(fm, "fxmap",
               "FX-map node index " + std::to_string(i) + " out of range (" +
                   std::to_string(total) + " nodes)");
        m->nodes[i] = std::move(fx);
      }
      n.fxmap = std::move(m);
    } else if (get("fxmap_detached").IsDefined()) {
      fail(get("fxmap_detached"), "fxmap_detached", "fxmap_detached without fxmap");
    }
    if (YAML::Node c = get("comment"); c.IsDefined()) n.comment = str(c, "comment");
    if (g) g->defined[n.id] = def;
    return n;
  }

  // ---- graphs and packages ------------------------------------------------------------------

  GraphParam graph_param(const std::string& id, const YAML::Node& y) {
    GraphParam p;
    p.id = id;
    std::string field = "params." + id;
    auto e = entries(y, field);
    std::optional<YAML::Node> dnode;
    bool typed = false;
    for (const auto& [k, v] : e) {
      std::string f = field + "." + k;
      if (k == "type") {
        std::string ts = str(v, f);
        auto t = parse_type_name(ts);
        if (!t) fail(v, f, "unknown type '" + ts + "'");
        p.type = *t;
        typed = true;
      } else if (k == "default")
        dnode = v;
      else if (k == "min")
        p.min = num_d(v, f);
      else if (k == "max")
        p.max = num_d(v, f);
      else if (k == "step")
        p.step = num_d(v, f);
      else if (k == "clamp")
        p.clamp = boolean(v, f);
      else if (k == "widget")
        p.widget = str(v, f);
      else if (k == "label")
        p.label = str(v, f);
      else if (k == "group")
        p.group = str(v, f);
      else if (k == "doc")
        p.doc = str(v, f);
      else if (k == "items") {
        for (const auto& it : items(v, f)) {
          if (!it.IsSequence() || it.size() != 2) fail(it, f, "an item is [value, label]");
          p.enum_items.emplace_back(num_i(it[0], f), str(it[1], f));
        }
      } else {
        fail(v, f,
             "unknown key '" + k +
                 "' (type, default, min, max, step, clamp, widget, label, group, doc, items)");
      }
    }
    if (!typed) fail(y, field, "exposed parameter without a type");
    p.default_value =
        dnode ? value(*dnode, p.type, nullptr, field + ".default") : zero_value(p.type);
    return p;
  }

  Graph graph(const YAML::Node& doc) {
    Graph g;
    graph_.clear();
    node_.clear();
    auto e = entries(doc, {});
    bool named = false;
    for (const auto& [k, v] : e)
      if (k == "graph") {
        g.name = str(v, "graph");
        graph_ = g.name;
        named = true;
      }
    if (!named) fail(doc, "graph", "a graph document starts with 'graph: <name>'");
    for (const auto& [k, v] : e) {
      if (k == "graph") continue;
      if (k == "doc") {
        g.doc = str(v, "doc");
      } else if (k == "params") {
        for (const auto& [id, pv] : entries(v, "params")) g.params.push_back(graph_param(id, pv));
      } else if (k == "base_params") {
        for (const auto& [name, pv] : entries(v, "base_params")) {
          const ParamDef* pd = nullptr;
          for (const auto& c : cat_.common_params())
            if (c.name == name) pd = &c;
          if (!pd) fail(pv, "base_params." + name, "'" + name + "' is not a base parameter");
          g.base_params[name] = param(pv, *pd, "base_params." + name);
        }
      } else if (k == "nodes") {
        auto list = items(v, "nodes");
        GraphCtx ctx;
        for (const auto& n : list)
          if (n.IsMap())
            if (YAML::Node id = n["id"]; id.IsDefined() && id.IsScalar())
              ctx.all_ids.insert(id.Scalar());
        for (const auto& n : list) g.nodes.push_back(node(n, &ctx));
        node_.clear();
      } else {
        fail(v, k, "unknown key '" + k + "' (graph, doc, params, base_params, nodes)");
      }
    }
    return g;
  }

  void header(const YAML::Node& doc, Package& p) {
    for (const auto& [k, v] : entries(doc, {})) {
      if (k == "package") {
        p.identifier = str(v, "package");
      } else if (k == "format_version") {
        p.format_version = str(v, k);
      } else if (k == "dependencies") {
        for (const auto& d : items(v, k)) {
          Dependency dep;
          bool has_path = false;
          for (const auto& [dk, dv] : entries(d, k)) {
            if (dk == "path")
              dep.path = str(dv, k + ".path"), has_path = true;
            else if (dk == "uid")
              dep.uid = str(dv, k + ".uid");
            else
              fail(dv, k, "unknown key '" + dk + "' (path, uid)");
          }
          if (!has_path) fail(d, k, "dependency without a path");
          p.dependencies.push_back(dep);
        }
      } else if (k == "resources") {
        for (const auto& r : items(v, k)) {
          Resource res;
          bool has_id = false;
          for (const auto& [rk, rv] : entries(r, k)) {
            if (rk == "identifier")
              res.identifier = str(rv, k), has_id = true;
            else if (rk == "kind")
              res.kind = str(rv, k);
            else if (rk == "path")
              res.path = str(rv, k);
            else if (rk == "embedded")
              res.embedded = boolean(rv, k);
            else
              fail(rv, k, "unknown key '" + rk + "' (identifier, kind, path, embedded)");
          }
          if (!has_id) fail(r, k, "resource without an identifier");
          p.resources.push_back(res);
        }
      } else if (k == "functions") {
        for (const auto& f : items(v, k)) {
          FunctionDef fd;
          bool has_body = false, has_id = false;
          for (const auto& [fk, fv] : entries(f, k)) {
            std::string field = k + "." + fk;
            if (fk == "identifier")
              fd.identifier = str(fv, field), has_id = true;
            else if (fk == "type") {
              std::string ts = str(fv, field);
              auto t = parse_type_name(ts);
              if (!t) fail(fv, field, "unknown type '" + ts + "'");
              fd.type = *t;
            } else if (fk == "inputs") {
              for (const auto& [id, iv] : entries(fv, field))
                fd.inputs.push_back(graph_param(id, iv));
            } else if (fk == "body") {
              std::string s = str(fv, field);
              if (!s.starts_with("=")) fail(fv, field, "a function body is a \"=...\" expression");
              fd.body = *function(fv, s.substr(1), field);
              has_body = true;
            } else {
              fail(fv, field, "unknown key '" + fk + "' (identifier, type, inputs, body)");
            }
          }
          if (!has_id || !has_body) fail(f, k, "a function needs an identifier and a body");
          p.functions.push_back(std::move(fd));
        }
      } else {
        fail(v, k,
             "unknown key '" + k +
                 "' (package, format_version, dependencies, resources, functions)");
      }
    }
  }

  static bool is_header(const YAML::Node& doc) { return doc.IsMap() && doc["package"].IsDefined(); }

  template <class D>
  Package package(const std::vector<D>& docs) {
    Package p;
    if (docs.empty()) fail(YAML::Node(), {}, "empty CompactSBS text");
    size_t first = 0;
    line_offset_ = docs[0].first_line;
    if (is_header(docs[0].node)) {
      header(docs[0].node, p);
      first = 1;
    }
    for (size_t i = first; i < docs.size(); ++i) {
      line_offset_ = docs[i].first_line;
      if (is_header(docs[i].node))
        fail(docs[i].node, "package", "the package header must come first");
      p.graphs.push_back(graph(docs[i].node));
    }
    return p;
  }

 private:
  const Catalog& cat_;
  std::string file_;
  size_t work_ = 0;
  size_t work_limit_;
};

struct Doc {
  YAML::Node node;
  int first_line;  // 0-based line of the document's first line in the text
};

// Splits the stream at "---" lines and parses each document with YAML::Load: yaml-cpp 0.7's
// LoadAll can loop forever on some malformed input (found by fuzzing), Load parses once.
std::vector<Doc> load(std::string_view text, const std::string& file) {
  check_limits(text, file);
  std::vector<Doc> docs;
  size_t start = 0;
  int line = 0, start_line = 0;
  auto parse = [&](size_t end) {
    std::string piece(text.substr(start, end - start));
    try {
      YAML::Node n = YAML::Load(piece);
      if (!n.IsNull()) docs.push_back({n, start_line});
    } catch (const YAML::Exception& e) {
      Diagnostic d;
      std::string l = std::to_string(e.mark.line + start_line + 1);
      d.file = e.mark.line >= 0 ? (file.empty() ? "line " + l : file + ":" + l) : file;
      d.message = "malformed YAML: " + e.msg;
      throw UserError(std::move(d));
    }
  };
  for (size_t i = 0; i <= text.size();) {
    size_t eol = text.find('\n', i);
    if (eol == std::string_view::npos) eol = text.size();
    std::string_view l = text.substr(i, eol - i);
    if (l == "---" || l.starts_with("--- ") || l == "---\r") {
      parse(i);
      start = i + 3;  // the rest of a "--- x" line belongs to the next document
      start_line = line;
    }
    ++line;
    i = eol + 1;
  }
  parse(text.size());
  return docs;
}

// yaml-cpp reports conversion problems as exceptions; none should escape, but if one does it
// is still a problem with the input, reported as such.
template <class F>
auto guarded(const std::string& file, F f) {
  try {
    return f();
  } catch (const YAML::Exception& e) {
    Diagnostic d;
    d.file = file;
    d.message = "malformed CompactSBS: " + e.msg;
    throw UserError(std::move(d));
  }
}

}  // namespace

Package read_compact_package(std::string_view text, const Catalog& catalog,
                             const std::string& file) {
  auto docs = load(text, file);
  return guarded(file, [&] { return Reader(catalog, file, text.size()).package(docs); });
}

Graph read_compact_graph(std::string_view text, const Catalog& catalog, const std::string& file) {
  Package p = read_compact_package(text, catalog, file);
  if (p.graphs.size() != 1) {
    Diagnostic d;
    d.file = file;
    d.message = "expected one graph, the text holds " + std::to_string(p.graphs.size()) +
                " (read it as a package)";
    throw UserError(std::move(d));
  }
  return std::move(p.graphs[0]);
}

Node read_compact_node(std::string_view text, const Catalog& catalog) {
  auto docs = load(text, {});
  return guarded({}, [&] {
    Reader r(catalog, {}, text.size());
    if (docs.size() != 1) r.fail(YAML::Node(), {}, "expected one node definition");
    r.line_offset_ = docs[0].first_line;
    YAML::Node y = docs[0].node;
    if (y.IsSequence()) {
      if (y.size() != 1)
        r.fail(y, {}, "expected one node definition, got a list of " + std::to_string(y.size()));
      y = y[0];
    }
    return r.node(y, nullptr);
  });
}

}  // namespace mm
