// Reading of values in .sbs files (sbs_read_values.h): constants, parameters, parameter arrays,
// function graphs, FX-maps and graph parameters, with the XML helpers and the shared context.
#include "sbs/sbs_read_values.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cstring>
#include <map>

#include "fn/fn_canonical.h"

namespace mm::sbs_read {

// ---- The XML syntax ----

std::string_view vtext(pugi::xml_node e) {
  if (!e) return {};
  if (auto a = e.attribute("v")) return a.value();
  // Old syntax: <tag><value v="..."/></tag>.
  if (auto c = e.child("value"))
    if (auto a = c.attribute("v")) return a.value();
  return {};
}

bool has_v(pugi::xml_node e) {
  return e && (e.attribute("v") || e.child("value").attribute("v"));
}

std::string child_v(pugi::xml_node e, const char* name) {
  return std::string(vtext(e.child(name)));
}

std::vector<std::string_view> split_ws(std::string_view s) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    size_t j = i;
    while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

std::optional<float> parse_float(std::string_view s) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  float f = 0.f;
  auto r = std::from_chars(s.data(), s.data() + s.size(), f);
  if (r.ec == std::errc::result_out_of_range) {
    // Denormals and huge values: fall back to a double conversion.
    double d = 0;
    auto r2 = std::from_chars(s.data(), s.data() + s.size(), d);
    if (r2.ptr != s.data() + s.size()) return std::nullopt;
    return static_cast<float>(d);
  }
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return f;
}

std::optional<int32_t> parse_int(std::string_view s) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  int64_t v = 0;
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) {
    // Some files write integers as floats ("1.0").
    auto f = parse_float(s);
    if (!f || *f != static_cast<float>(static_cast<int64_t>(*f))) return std::nullopt;
    v = static_cast<int64_t>(*f);
  }
  // Unsigned values >= 2^31 wrap, as Substance reads them into int32.
  return static_cast<int32_t>(static_cast<uint32_t>(static_cast<uint64_t>(v)));
}

bool starts_with(std::string_view s, std::string_view p) {
  return s.substr(0, p.size()) == p;
}

bool is_dynamic_value(pugi::xml_node value) {
  return std::strcmp(value.name(), "dynamicValue") == 0;
}

pugi::xml_node value_child(pugi::xml_node wrapper) {
  for (auto c : wrapper.children())
    if (c.type() == pugi::node_element &&
        (starts_with(c.name(), "constantValue") || is_dynamic_value(c)))
      return c;
  return {};
}

// ---- What the reading shares ----

ReadContext::ReadContext(const std::string& file, const SbsReadOptions& opt)
    : file_(file), opt_(opt), cat_(opt.catalog ? *opt.catalog : Catalog::builtin()) {
  for (const auto& p : cat_.common_params()) common_names_.insert(p.name);
}

const ParamDef* ReadContext::common_def(const std::string& name) const {
  for (const auto& p : cat_.common_params())
    if (p.name == name) return &p;
  return nullptr;
}

void ReadContext::fail(const std::string& node, const std::string& field,
                       const std::string& msg) const {
  Diagnostic d;
  d.file = file_;
  d.graph = graph_;
  d.node = node;
  d.field = field;
  d.message = msg;
  throw UserError(d);
}

void ReadContext::note(const std::string& node, const std::string& msg) const {
  if (!opt_.notes) return;
  Diagnostic d;
  d.severity = Severity::Note;
  d.file = file_;
  d.graph = graph_;
  d.node = node;
  d.message = msg;
  opt_.notes->push_back(std::move(d));
}

void ReadContext::skipped(const std::string& what) {
  if (noted_.insert(what).second) note({}, "element <" + what + "> is not kept in the IR");
}

// ---- Values ----

namespace {

// A function node's value type; a number the IR has no type for is kept in the node's data (so
// that the writer gives it back) and read as a float.
ValueType fn_value_type(long number, FnNode& n) {
  if (auto t = sbs_value_type(number)) return *t;
  n.data[kFnRawTypeKey] = static_cast<int32_t>(number);
  return ValueType::Float;
}

// Node order inside a function graph carries no meaning in Substance; the IR keeps the
// canonical one (fn_canonical.h), so that every producer agrees and the CompactSBS text form
// round-trips exactly.
FunctionGraph canonical(const ReadContext& cx, FunctionGraph fg, const std::string& node,
                        const std::string& field) {
  try {
    canonicalize_function(fg);
  } catch (const UserError& e) {
    cx.fail(node, field, "function graph: " + e.diagnostic().message);
  }
  return fg;
}

}  // namespace

Value read_constant(const ReadContext& cx, pugi::xml_node cv, const std::string& node,
                    const std::string& field) {
  std::string_view tag = cv.name();
  std::string_view text = vtext(cv);
  auto bad = [&](const std::string& why) -> Value {
    cx.fail(node, field,
            "bad <" + std::string(tag) + "> value '" + std::string(text) + "': " + why);
  };
  // n numbers read by `parse` (parse_float or parse_int), named `plural` and `one` in errors.
  auto numbers = [&](size_t n, auto parse, const char* plural, const char* one) {
    auto parts = split_ws(text);
    if (parts.size() != n) bad("expected " + std::to_string(n) + " " + plural);
    std::array<typename decltype(parse(text))::value_type, 4> out{};
    for (size_t i = 0; i < n; ++i) {
      auto v = parse(parts[i]);
      if (!v) bad(std::string("not ") + one);
      out[i] = *v;
    }
    return out;
  };
  auto floats = [&](size_t n) { return numbers(n, parse_float, "numbers", "a number"); };
  auto ints = [&](size_t n) { return numbers(n, parse_int, "integers", "an integer"); };
  if (tag == "constantValueBool") {
    if (text == "1" || text == "true") return true;
    if (text == "0" || text == "false") return false;
    return bad("not a boolean");
  }
  if (tag == "constantValueInt32" || tag == "constantValueInt1") return ints(1)[0];
  if (tag == "constantValueInt2") {
    auto a = ints(2);
    return Int2{a[0], a[1]};
  }
  if (tag == "constantValueInt3") {
    auto a = ints(3);
    return Int3{a[0], a[1], a[2]};
  }
  if (tag == "constantValueInt4") return ints(4);
  if (tag == "constantValueFloat1") return floats(1)[0];
  if (tag == "constantValueFloat2") {
    auto a = floats(2);
    return Float2{a[0], a[1]};
  }
  if (tag == "constantValueFloat3") {
    auto a = floats(3);
    return Float3{a[0], a[1], a[2]};
  }
  if (tag == "constantValueFloat4") return floats(4);
  if (tag == "constantValueString") return std::string(text);
  cx.fail(node, field, "unknown value element <" + std::string(tag) + ">");
}

long parse_type_number(const ReadContext& cx, pugi::xml_node e, const std::string& node,
                       const std::string& field) {
  auto t = vtext(e);
  auto v = parse_int(t);
  if (!v) cx.fail(node, field, "bad type number '" + std::string(t) + "'");
  return *v;
}

FunctionGraph read_function_graph(const ReadContext& cx, pugi::xml_node dyn,
                                  const std::string& node, const std::string& field) {
  FunctionGraph fg;
  std::map<std::string, int> index;
  std::vector<pugi::xml_node> els;
  for (auto pn : dyn.child("paramNodes").children("paramNode")) {
    std::string uid = child_v(pn, "uid");
    if (!index.emplace(uid, static_cast<int>(els.size())).second)
      cx.fail(node, field, "function graph: duplicate node uid " + uid);
    els.push_back(pn);
  }
  fg.nodes.resize(els.size());
  for (size_t i = 0; i < els.size(); ++i) {
    auto pn = els[i];
    FnNode& fn = fg.nodes[i];
    fn.op = child_v(pn, "function");
    if (fn.op.empty()) cx.fail(node, field, "function graph: node without a function");
    if (auto t = pn.child("type"))
      fn.type = fn_value_type(parse_type_number(cx, t, node, field), fn);
    for (auto fd : pn.child("funcDatas").children("funcData")) {
      std::string name = child_v(fd, "name");
      auto cv = value_child(fd.child("constantValue"));
      if (!cv || is_dynamic_value(cv))
        cx.fail(node, field,
                "function node '" + fn.op + "': funcData '" + name + "' without a constant value");
      fn.data[name] = read_constant(cx, cv, node, field);
    }
    for (auto conns : {pn.child("connections"), pn.child("connexions")})
      for (auto c : conns.children()) {
        std::string slot = child_v(c, "identifier");
        std::string ref = child_v(c, "connRef");
        auto it = index.find(ref);
        if (it == index.end())
          cx.fail(node, field,
                  "function node '" + fn.op + "': operand '" + slot +
                      "' refers to missing node uid " + ref);
        if (!fn.inputs.emplace(slot, it->second).second)
          cx.fail(node, field,
                  "function node '" + fn.op + "': operand '" + slot + "' connected twice");
      }
  }
  std::string root = child_v(dyn, "rootnode");
  if (!root.empty()) {
    auto it = index.find(root);
    if (it == index.end())
      cx.fail(node, field, "function graph: root node uid " + root + " missing");
    fg.root = it->second;
  } else if (!fg.nodes.empty()) {
    cx.fail(node, field, "function graph without a root node");
  }
  return canonical(cx, std::move(fg), node, field);
}

std::pair<std::string, Param> read_parameter(const ReadContext& cx, pugi::xml_node p,
                                             const ParamDef* def, const std::string& node) {
  std::string name = child_v(p, "name");
  if (name.empty()) cx.fail(node, "parameter", "parameter without a name");
  Param param;
  auto vc = value_child(p.child("paramValue"));
  if (!vc) cx.fail(node, name, "parameter without a value");
  if (is_dynamic_value(vc)) {
    auto fg = std::make_shared<FunctionGraph>(read_function_graph(cx, vc, node, name));
    ValueType t = fg->root >= 0 ? fg->nodes[fg->root].type : ValueType::Float;
    param.value = def ? def->default_value : zero_value(t);
    param.function = std::move(fg);
  } else {
    param.value = read_constant(cx, vc, node, name);
    if (def && type_of(param.value) != def->type) {
      if (auto cv = convert_value(param.value, def->type)) param.value = *cv;
    }
  }
  if (cx.is_common(name) && p.child("relativeTo")) {
    auto r = parse_int(vtext(p.child("relativeTo")));
    if (!r || *r < 0 || *r > 2)
      cx.fail(node, name, "bad relativeTo '" + std::string(vtext(p.child("relativeTo"))) + "'");
    // 0 absolute, 1 relative to parent, 2 relative to input. The catalog's default
    // inheritance is left unset (the IR's canonical form; the writer writes it explicitly).
    Inherit inh = static_cast<Inherit>(*r);
    const ParamDef* cd = cx.common_def(name);
    if (!cd || cd->default_inherit != inh) param.inherit = inh;
  }
  return {name, std::move(param)};
}

Value read_params_array(const ReadContext& cx, pugi::xml_node a, const std::string& node) {
  std::string name = child_v(a, "name");
  bool gradient = starts_with(name, "gradient");
  Gradient grad;
  Curve curve;
  for (auto cell : a.child("paramsArrayCells").children("paramsArrayCell")) {
    std::map<std::string, Value> vals;
    for (auto p : cell.child("parameters").children("parameter")) {
      auto vc = value_child(p.child("paramValue"));
      std::string pn = child_v(p, "name");
      if (!vc || is_dynamic_value(vc))
        cx.fail(node, name, "paramsArray cell '" + pn + "' needs a constant value");
      vals[pn] = read_constant(cx, vc, node, name);
    }
    auto get = [&](const char* k, ValueType t, Value dflt) -> Value {
      auto it = vals.find(k);
      if (it == vals.end()) return dflt;
      auto cv = convert_value(it->second, t);
      if (!cv)
        cx.fail(node, name,
                std::string("paramsArray cell field '") + k + "' has type " + describe(it->second));
      return *cv;
    };
    if (gradient) {
      GradientKey k;
      k.position = std::get<float>(get("position", ValueType::Float, 0.f));
      k.midpoint = std::get<float>(get("midpoint", ValueType::Float, 0.5f));
      k.color = std::get<Float4>(get("value", ValueType::Float4, Float4{0, 0, 0, 1}));
      grad.push_back(k);
    } else {
      CurveKey k;
      k.position = std::get<Float2>(get("position", ValueType::Float2, Float2{0, 0}));
      k.left = std::get<Float2>(get("left", ValueType::Float2, k.position));
      k.right = std::get<Float2>(get("right", ValueType::Float2, k.position));
      k.left_broken = std::get<bool>(get("isLeftBroken", ValueType::Bool, false));
      k.right_broken = std::get<bool>(get("isRightBroken", ValueType::Bool, false));
      k.locked = std::get<bool>(get("isLocked", ValueType::Bool, true));
      curve.push_back(k);
    }
  }
  if (gradient) return grad;
  return curve;
}

std::shared_ptr<FxMap> read_fxmap(const ReadContext& cx, pugi::xml_node pg,
                                  const std::string& node) {
  auto fx = std::make_shared<FxMap>();
  std::map<std::string, pugi::xml_node> datas;
  for (auto d : pg.child("paramsGraphDatas").children("paramsGraphData"))
    datas[child_v(d, "uid")] = d;
  std::map<std::string, int> index;
  std::vector<pugi::xml_node> els;
  for (auto n : pg.child("paramsGraphNodes").children("paramsGraphNode")) {
    index[child_v(n, "uid")] = static_cast<int>(els.size());
    els.push_back(n);
  }
  fx->nodes.resize(els.size());
  std::map<std::string, FxNode> data_cache;
  for (size_t i = 0; i < els.size(); ++i) {
    FxNode& f = fx->nodes[i];
    std::string duid = child_v(els[i], "data");
    auto dit = datas.find(duid);
    if (dit == datas.end())
      cx.fail(node, "fxmap", "FX-map node refers to missing data uid " + duid);
    std::string type = child_v(dit->second, "type");
    size_t slots = 2;
    if (type == "paramset") {
      f.kind = FxNodeKind::Quadrant;
      slots = 4;
    } else if (type == "markov2") {
      f.kind = FxNodeKind::Switch;
    } else if (type == "addnode") {
      f.kind = FxNodeKind::Iterate;
    } else {
      cx.fail(node, "fxmap", "unknown FX-map node type '" + type + "'");
    }
    // Several FX-map nodes may share one data element: read it once, share its functions.
    auto cached = data_cache.find(duid);
    if (cached != data_cache.end()) {
      f.params = cached->second.params;
      f.dynamic = cached->second.dynamic;
    } else {
      for (auto p : dit->second.child("parameters").children("parameter")) {
        auto [name, param] = read_parameter(cx, p, nullptr, node);
        if (param.function)
          f.dynamic[name] = param.function;
        else
          f.params[name] = param.value;
      }
      data_cache[duid] = f;
    }
    f.children.assign(slots, -1);
    for (auto conns : {els[i].child("connections"), els[i].child("connexions")})
      for (auto c : conns.children()) {
        std::string slot = child_v(c, "identifier");
        if (!starts_with(slot, "output") || slot.size() < 7)
          cx.fail(node, "fxmap", "FX-map connection slot '" + slot + "' is not outputN");
        auto k = parse_int(std::string_view(slot).substr(6));
        if (!k || *k < 0 || *k > 15) cx.fail(node, "fxmap", "bad FX-map slot '" + slot + "'");
        std::string ref = child_v(c, "connRef");
        auto it = index.find(ref);
        if (it == index.end())
          cx.fail(node, "fxmap", "FX-map connection to missing node uid " + ref);
        if (static_cast<size_t>(*k) >= f.children.size()) f.children.resize(*k + 1, -1);
        f.children[*k] = it->second;
      }
  }
  std::string root = child_v(pg, "rootnode");
  if (!root.empty()) {
    auto it = index.find(root);
    if (it == index.end()) cx.fail(node, "fxmap", "FX-map root node uid " + root + " missing");
    fx->root = it->second;
  }
  return fx;
}

GraphParam read_graph_param(const ReadContext& cx, pugi::xml_node pi, ValueType type) {
  GraphParam gp;
  gp.id = child_v(pi, "identifier");
  gp.type = type;
  auto attrs = pi.child("attributes");
  gp.label = child_v(attrs, "label");
  gp.doc = child_v(attrs, "description");
  gp.group = child_v(pi, "group");
  auto dv = value_child(pi.child("defaultValue"));
  if (dv && !is_dynamic_value(dv)) {
    gp.default_value = read_constant(cx, dv, {}, "parameter " + gp.id);
    if (auto cv = convert_value(gp.default_value, type)) gp.default_value = *cv;
  } else {
    gp.default_value = zero_value(type);
  }
  auto w = pi.child("defaultWidget");
  gp.widget = child_v(w, "name");
  for (auto o : w.child("options").children("option")) {
    std::string on = child_v(o, "name");
    std::string ov(vtext(o.child("value")));
    auto first = [&]() -> std::optional<double> {
      auto parts = split_ws(ov);
      if (parts.empty()) return std::nullopt;
      auto f = parse_float(parts[0]);
      if (!f) return std::nullopt;
      return static_cast<double>(*f);
    };
    if (on == "min")
      gp.min = first();
    else if (on == "max")
      gp.max = first();
    else if (on == "step")
      gp.step = first();
    else if (on == "clamp")
      gp.clamp = ov == "1" || ov == "true";
    else if (on == "parameters") {
      // "<default>;<value>;<label>;<value>;<label>..."
      std::vector<std::string> f;
      size_t i = 0;
      while (i <= ov.size()) {
        size_t j = ov.find(';', i);
        if (j == std::string::npos) j = ov.size();
        f.push_back(ov.substr(i, j - i));
        i = j + 1;
      }
      for (size_t k = 1; k + 1 < f.size(); k += 2) {
        auto v = parse_int(f[k]);
        if (!v) cx.fail({}, "parameter " + gp.id, "bad combobox item value '" + f[k] + "'");
        gp.enum_items.emplace_back(*v, f[k + 1]);
      }
    }
  }
  return gp;
}

}  // namespace mm::sbs_read
