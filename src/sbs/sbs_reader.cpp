#include "sbs/sbs_reader.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstring>
#include <map>
#include <set>

#include "catalog/catalog_versions.h"
#include "core/file_util.h"
#include "fn/fn_canonical.h"
#include "sbs/sbs_versions.h"

namespace mm {

int sbs_type_number(ValueType t) {
  switch (t) {
    case ValueType::Bool:
      return 4;
    case ValueType::Int:
      return 16;
    case ValueType::Int2:
      return 32;
    case ValueType::Int3:
      return 64;
    case ValueType::Int4:
      return 128;
    case ValueType::Float:
      return 256;
    case ValueType::Float2:
      return 512;
    case ValueType::Float3:
      return 1024;
    case ValueType::Float4:
      return 2048;
    case ValueType::String:
      return 16384;
    default:
      return 0;
  }
}

std::optional<ValueType> sbs_value_type(long n) {
  switch (n) {
    case 4:
      return ValueType::Bool;
    case 16:
      return ValueType::Int;
    case 32:
      return ValueType::Int2;
    case 64:
      return ValueType::Int3;
    case 128:
      return ValueType::Int4;
    case 256:
      return ValueType::Float;
    case 512:
      return ValueType::Float2;
    case 1024:
      return ValueType::Float3;
    case 2048:
      return ValueType::Float4;
    case 16384:
      return ValueType::String;
    default:
      return std::nullopt;
  }
}

namespace {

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

std::string sanitize_id(std::string_view s) {
  std::string r;
  for (char c : s) {
    unsigned char u = static_cast<unsigned char>(c);
    if (std::isalnum(u))
      r += static_cast<char>(std::tolower(u));
    else if (!r.empty() && r.back() != '_')
      r += '_';
  }
  while (!r.empty() && r.back() == '_') r.pop_back();
  if (r.empty() || std::isdigit(static_cast<unsigned char>(r[0]))) r = "n" + r;
  return r;
}

class Reader {
 public:
  Reader(const std::string& file, const SbsReadOptions& opt)
      : file_(file), opt_(opt), cat_(opt.catalog ? *opt.catalog : Catalog::builtin()) {
    for (const auto& p : cat_.common_params()) common_names_.insert(p.name);
  }

  Package read(const std::string& xml) {
    if (xml.size() > opt_.max_bytes)
      fail({}, {},
           "file is " + std::to_string(xml.size()) + " bytes, over the limit of " +
               std::to_string(opt_.max_bytes));
    pugi::xml_document doc;
    // parse_doctype keeps a DOCTYPE as a node so that it can be refused; pugixml never expands
    // entities other than the predefined and numeric ones.
    auto res = doc.load_buffer(xml.data(), xml.size(), pugi::parse_default | pugi::parse_doctype,
                               pugi::encoding_utf8);
    if (!res) {
      size_t off = std::min<size_t>(static_cast<size_t>(res.offset), xml.size());
      int line = 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + off, '\n'));
      fail({}, {},
           std::string("malformed XML at line ") + std::to_string(line) + ": " + res.description());
    }
    for (auto c : doc.children())
      if (c.type() == pugi::node_doctype)
        fail({}, {}, "DOCTYPE declarations are not allowed in .sbs files");
    check_depth(doc);
    auto pkg_el = doc.child("package");
    if (!pkg_el) fail({}, {}, "not a Substance package: no <package> root element");

    Package pkg;
    pkg.identifier = child_v(pkg_el, "identifier");
    pkg.format_version = child_v(pkg_el, "formatVersion");
    for (auto d : pkg_el.child("dependencies").children("dependency")) {
      Dependency dep;
      dep.path = child_v(d, "filename");
      dep.uid = child_v(d, "uid");
      deps_[dep.uid] = dep.path;
      pkg.dependencies.push_back(std::move(dep));
    }
    for (auto c : pkg_el.children()) {
      std::string_view n = c.name();
      if (n == "identifier" || n == "formatVersion" || n == "dependencies" || n == "content")
        continue;
      skipped("package/" + std::string(n));
    }
    read_content(pkg_el.child("content"), "", pkg);
    return pkg;
  }

 private:
  const std::string file_;
  const SbsReadOptions& opt_;
  const Catalog& cat_;
  std::set<std::string> common_names_;
  std::map<std::string, std::string> deps_;  // uid -> path
  std::set<std::string> noted_;
  std::string graph_;

  [[noreturn]] void fail(const std::string& node, const std::string& field,
                         const std::string& msg) const {
    Diagnostic d;
    d.file = file_;
    d.graph = graph_;
    d.node = node;
    d.field = field;
    d.message = msg;
    throw UserError(d);
  }

  const ParamDef* common_def(const std::string& name) const {
    for (const auto& p : cat_.common_params())
      if (p.name == name) return &p;
    return nullptr;
  }

  void note(const std::string& node, const std::string& msg) {
    if (!opt_.notes) return;
    Diagnostic d;
    d.severity = Severity::Note;
    d.file = file_;
    d.graph = graph_;
    d.node = node;
    d.message = msg;
    opt_.notes->push_back(std::move(d));
  }

  void skipped(const std::string& what) {
    if (noted_.insert(what).second) note({}, "element <" + what + "> is not kept in the IR");
  }

  void check_depth(const pugi::xml_document& doc) {
    // Iterative walk: the depth limit protects later recursive consumers of the tree.
    std::vector<std::pair<pugi::xml_node, int>> st{{doc.document_element(), 1}};
    while (!st.empty()) {
      auto [n, d] = st.back();
      st.pop_back();
      if (d > opt_.max_depth)
        fail({}, {}, "XML nesting deeper than " + std::to_string(opt_.max_depth) + " levels");
      for (auto c = n.first_child(); c; c = c.next_sibling())
        if (c.type() == pugi::node_element) st.emplace_back(c, d + 1);
    }
  }

  void read_content(pugi::xml_node content, const std::string& prefix, Package& pkg) {
    for (auto c : content.children()) {
      std::string_view n = c.name();
      if (n == "graph") {
        pkg.graphs.push_back(read_graph(c, prefix));
      } else if (n == "function") {
        pkg.functions.push_back(read_function_def(c, prefix));
      } else if (n == "resource") {
        pkg.resources.push_back(read_resource(c, prefix));
      } else if (n == "group") {
        std::string id = child_v(c, "identifier");
        read_content(c.child("content"), prefix + id + "/", pkg);
      } else if (c.type() == pugi::node_element) {
        skipped("content/" + std::string(n));
      }
    }
  }

  Resource read_resource(pugi::xml_node r, const std::string& prefix) {
    Resource res;
    res.identifier = prefix + child_v(r, "identifier");
    res.kind = child_v(r, "type");
    res.path = child_v(r, "filepath");
    res.embedded = static_cast<bool>(r.child("source").child("binembedded"));
    return res;
  }

  // ---- values ----

  Value read_constant(pugi::xml_node cv, const std::string& node, const std::string& field) {
    std::string_view tag = cv.name();
    std::string_view text = vtext(cv);
    auto bad = [&](const std::string& why) -> Value {
      fail(node, field, "bad <" + std::string(tag) + "> value '" + std::string(text) + "': " + why);
    };
    auto floats = [&](size_t n) {
      auto parts = split_ws(text);
      if (parts.size() != n) bad("expected " + std::to_string(n) + " numbers");
      std::array<float, 4> out{};
      for (size_t i = 0; i < n; ++i) {
        auto f = parse_float(parts[i]);
        if (!f) bad("not a number");
        out[i] = *f;
      }
      return out;
    };
    auto ints = [&](size_t n) {
      auto parts = split_ws(text);
      if (parts.size() != n) bad("expected " + std::to_string(n) + " integers");
      std::array<int32_t, 4> out{};
      for (size_t i = 0; i < n; ++i) {
        auto v = parse_int(parts[i]);
        if (!v) bad("not an integer");
        out[i] = *v;
      }
      return out;
    };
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
    fail(node, field, "unknown value element <" + std::string(tag) + ">");
  }

  // The constantValue*/dynamicValue child of a wrapper (paramValue, defaultValue, constantValue).
  static pugi::xml_node value_child(pugi::xml_node wrapper) {
    for (auto c : wrapper.children())
      if (c.type() == pugi::node_element &&
          (starts_with(c.name(), "constantValue") || std::strcmp(c.name(), "dynamicValue") == 0))
        return c;
    return {};
  }

  ValueType fn_value_type(long number, FnNode& n) {
    if (auto t = sbs_value_type(number)) return *t;
    n.data[kFnRawTypeKey] = static_cast<int32_t>(number);
    return ValueType::Float;
  }

  long parse_type_number(pugi::xml_node e, const std::string& node, const std::string& field) {
    auto t = vtext(e);
    auto v = parse_int(t);
    if (!v) fail(node, field, "bad type number '" + std::string(t) + "'");
    return *v;
  }

  FunctionGraph read_function_graph(pugi::xml_node dyn, const std::string& node,
                                    const std::string& field) {
    FunctionGraph fg;
    std::map<std::string, int> index;
    std::vector<pugi::xml_node> els;
    for (auto pn : dyn.child("paramNodes").children("paramNode")) {
      std::string uid = child_v(pn, "uid");
      if (!index.emplace(uid, static_cast<int>(els.size())).second)
        fail(node, field, "function graph: duplicate node uid " + uid);
      els.push_back(pn);
    }
    fg.nodes.resize(els.size());
    for (size_t i = 0; i < els.size(); ++i) {
      auto pn = els[i];
      FnNode& fn = fg.nodes[i];
      fn.op = child_v(pn, "function");
      if (fn.op.empty()) fail(node, field, "function graph: node without a function");
      if (auto t = pn.child("type")) fn.type = fn_value_type(parse_type_number(t, node, field), fn);
      for (auto fd : pn.child("funcDatas").children("funcData")) {
        std::string name = child_v(fd, "name");
        auto cv = value_child(fd.child("constantValue"));
        if (!cv || std::strcmp(cv.name(), "dynamicValue") == 0)
          fail(node, field,
               "function node '" + fn.op + "': funcData '" + name + "' without a constant value");
        fn.data[name] = read_constant(cv, node, field);
      }
      for (auto conns : {pn.child("connections"), pn.child("connexions")})
        for (auto c : conns.children()) {
          std::string slot = child_v(c, "identifier");
          std::string ref = child_v(c, "connRef");
          auto it = index.find(ref);
          if (it == index.end())
            fail(node, field,
                 "function node '" + fn.op + "': operand '" + slot +
                     "' refers to missing node uid " + ref);
          if (!fn.inputs.emplace(slot, it->second).second)
            fail(node, field,
                 "function node '" + fn.op + "': operand '" + slot + "' connected twice");
        }
    }
    std::string root = child_v(dyn, "rootnode");
    if (!root.empty()) {
      auto it = index.find(root);
      if (it == index.end())
        fail(node, field, "function graph: root node uid " + root + " missing");
      fg.root = it->second;
    } else if (!fg.nodes.empty()) {
      fail(node, field, "function graph without a root node");
    }
    return canonical(std::move(fg), node, field);
  }

  // Node order inside a function graph carries no meaning in Substance; the IR keeps the
  // canonical one (fn_canonical.h), so that every producer agrees and the CompactSBS text form
  // round-trips exactly.
  FunctionGraph canonical(FunctionGraph fg, const std::string& node, const std::string& field) {
    try {
      canonicalize_function(fg);
    } catch (const UserError& e) {
      fail(node, field, "function graph: " + e.diagnostic().message);
    }
    return fg;
  }

  // A <parameter>: name and Param (constant or dynamic). `def` may be null.
  std::pair<std::string, Param> read_parameter(pugi::xml_node p, const ParamDef* def,
                                               const std::string& node) {
    std::string name = child_v(p, "name");
    if (name.empty()) fail(node, "parameter", "parameter without a name");
    Param param;
    auto vc = value_child(p.child("paramValue"));
    if (!vc) fail(node, name, "parameter without a value");
    if (std::strcmp(vc.name(), "dynamicValue") == 0) {
      auto fg = std::make_shared<FunctionGraph>(read_function_graph(vc, node, name));
      ValueType t = fg->root >= 0 ? fg->nodes[fg->root].type : ValueType::Float;
      param.value = def ? def->default_value : zero_value(t);
      param.function = std::move(fg);
    } else {
      param.value = read_constant(vc, node, name);
      if (def && type_of(param.value) != def->type) {
        if (auto cv = convert_value(param.value, def->type)) param.value = *cv;
      }
    }
    if (common_names_.count(name) && p.child("relativeTo")) {
      auto r = parse_int(vtext(p.child("relativeTo")));
      if (!r || *r < 0 || *r > 2)
        fail(node, name, "bad relativeTo '" + std::string(vtext(p.child("relativeTo"))) + "'");
      // 0 absolute, 1 relative to parent, 2 relative to input. The catalog's default
      // inheritance is left unset (the IR's canonical form; the writer writes it explicitly).
      Inherit inh = static_cast<Inherit>(*r);
      const ParamDef* cd = common_def(name);
      if (!cd || cd->default_inherit != inh) param.inherit = inh;
    }
    return {name, std::move(param)};
  }

  Value read_params_array(pugi::xml_node a, const std::string& node) {
    std::string name = child_v(a, "name");
    bool gradient = starts_with(name, "gradient");
    Gradient grad;
    Curve curve;
    for (auto cell : a.child("paramsArrayCells").children("paramsArrayCell")) {
      std::map<std::string, Value> vals;
      for (auto p : cell.child("parameters").children("parameter")) {
        auto vc = value_child(p.child("paramValue"));
        std::string pn = child_v(p, "name");
        if (!vc || std::strcmp(vc.name(), "dynamicValue") == 0)
          fail(node, name, "paramsArray cell '" + pn + "' needs a constant value");
        vals[pn] = read_constant(vc, node, name);
      }
      auto get = [&](const char* k, ValueType t, Value dflt) -> Value {
        auto it = vals.find(k);
        if (it == vals.end()) return dflt;
        auto cv = convert_value(it->second, t);
        if (!cv)
          fail(node, name,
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

  std::shared_ptr<FxMap> read_fxmap(pugi::xml_node pg, const std::string& node) {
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
      if (dit == datas.end()) fail(node, "fxmap", "FX-map node refers to missing data uid " + duid);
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
        fail(node, "fxmap", "unknown FX-map node type '" + type + "'");
      }
      // Several FX-map nodes may share one data element: read it once, share its functions.
      auto cached = data_cache.find(duid);
      if (cached != data_cache.end()) {
        f.params = cached->second.params;
        f.dynamic = cached->second.dynamic;
      } else {
        for (auto p : dit->second.child("parameters").children("parameter")) {
          auto [name, param] = read_parameter(p, nullptr, node);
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
            fail(node, "fxmap", "FX-map connection slot '" + slot + "' is not outputN");
          auto k = parse_int(std::string_view(slot).substr(6));
          if (!k || *k < 0 || *k > 15) fail(node, "fxmap", "bad FX-map slot '" + slot + "'");
          std::string ref = child_v(c, "connRef");
          auto it = index.find(ref);
          if (it == index.end())
            fail(node, "fxmap", "FX-map connection to missing node uid " + ref);
          if (static_cast<size_t>(*k) >= f.children.size()) f.children.resize(*k + 1, -1);
          f.children[*k] = it->second;
        }
    }
    std::string root = child_v(pg, "rootnode");
    if (!root.empty()) {
      auto it = index.find(root);
      if (it == index.end()) fail(node, "fxmap", "FX-map root node uid " + root + " missing");
      fx->root = it->second;
    }
    return fx;
  }

  // ---- graph parameters ----

  GraphParam read_graph_param(pugi::xml_node pi, ValueType type) {
    GraphParam gp;
    gp.id = child_v(pi, "identifier");
    gp.type = type;
    auto attrs = pi.child("attributes");
    gp.label = child_v(attrs, "label");
    gp.doc = child_v(attrs, "description");
    gp.group = child_v(pi, "group");
    auto dv = value_child(pi.child("defaultValue"));
    if (dv && std::strcmp(dv.name(), "dynamicValue") != 0) {
      gp.default_value = read_constant(dv, {}, "parameter " + gp.id);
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
          if (!v) fail({}, "parameter " + gp.id, "bad combobox item value '" + f[k] + "'");
          gp.enum_items.emplace_back(*v, f[k + 1]);
        }
      }
    }
    return gp;
  }

  FunctionDef read_function_def(pugi::xml_node f, const std::string& prefix) {
    FunctionDef fd;
    fd.identifier = prefix + child_v(f, "identifier");
    graph_ = fd.identifier;
    std::string field = "function";
    for (auto pi : f.child("paraminputs").children("paraminput")) {
      long tn = parse_type_number(pi.child("type"), {}, "paraminput");
      auto t = sbs_value_type(tn);
      if (!t)
        fail({}, "paraminput " + child_v(pi, "identifier"),
             "unsupported type " + std::to_string(tn));
      fd.inputs.push_back(read_graph_param(pi, *t));
    }
    if (auto t = f.child("type")) {
      long tn = parse_type_number(t, {}, "type");
      auto vt = sbs_value_type(tn);
      if (!vt) fail({}, "type", "unsupported function type " + std::to_string(tn));
      fd.type = *vt;
    }
    auto dyn = f.child("paramValue").child("dynamicValue");
    if (dyn) fd.body = read_function_graph(dyn, {}, field);
    graph_.clear();
    return fd;
  }

  // ---- graphs ----

  Graph read_graph(pugi::xml_node ge, const std::string& prefix) {
    Graph g;
    g.name = prefix + child_v(ge, "identifier");
    graph_ = g.name;
    g.doc = child_v(ge.child("attributes"), "description");

    // Exposed parameters; image inputs become input nodes when their bridge is read.
    std::map<std::string, pugi::xml_node> image_inputs, value_inputs;
    for (auto pi : ge.child("paraminputs").children("paraminput")) {
      long tn = parse_type_number(pi.child("type"), {}, "paraminput " + child_v(pi, "identifier"));
      if (tn == 1 || tn == 2) {
        image_inputs[child_v(pi, "uid")] = pi;
        continue;
      }
      auto t = sbs_value_type(tn);
      if (!t)
        fail({}, "paraminput " + child_v(pi, "identifier"),
             "unsupported type " + std::to_string(tn));
      g.params.push_back(read_graph_param(pi, *t));
      value_inputs[child_v(pi, "uid")] = pi;
    }
    std::map<std::string, pugi::xml_node> outputs;
    for (auto go : ge.child("graphOutputs").children("graphoutput"))
      outputs[child_v(go, "uid")] = go;

    for (auto p : ge.child("baseParameters").children("parameter")) {
      auto [name, param] = read_parameter(p, nullptr, {});
      g.base_params[name] = std::move(param);
    }

    // (node index, compOutput uid) -> output name; output uids are only unique per node (an
    // instance reuses the uids of its graph's outputs).
    std::map<std::pair<int, std::string>, std::string> out_refs;
    std::map<std::string, int> node_by_uid;
    std::vector<pugi::xml_node> node_els;
    std::map<std::string, int> id_counters;
    std::set<std::string> used_ids;
    std::set<std::string> bridged_outputs, bridged_inputs;

    for (auto cn : ge.child("compNodes").children("compNode")) {
      std::string uid = child_v(cn, "uid");
      std::string where = "compNode uid " + uid;
      if (!node_by_uid.emplace(uid, static_cast<int>(g.nodes.size())).second)
        fail(where, "uid", "duplicate node uid");
      node_els.push_back(cn);
      Node node = read_node(cn, where, image_inputs, value_inputs, outputs, bridged_inputs,
                            bridged_outputs);
      drop_default_params(node);
      // Readable, deterministic ids: <type>_<k> in file order.
      std::string prefix_id;
      if (node.custom_def && node.custom_def->kind != NodeKind::Input) {
        const auto& d = *node.custom_def;
        std::string base = d.kind == NodeKind::Atomic ? d.sbs_filter : d.sbs_graph;
        auto slash = base.rfind('/');
        prefix_id = sanitize_id(slash == std::string::npos ? base : base.substr(slash + 1));
      } else {
        prefix_id = sanitize_id(node.type);
      }
      std::string id;
      do {
        id = prefix_id + "_" + std::to_string(++id_counters[prefix_id]);
      } while (used_ids.count(id));
      used_ids.insert(id);
      node.id = id;
      if (auto gp = cn.child("GUILayout").child("gpos")) {
        auto parts = split_ws(vtext(gp));
        if (parts.size() >= 2) {
          auto x = parse_float(parts[0]), y = parse_float(parts[1]);
          if (x && y) node.gui_pos = Float2{*x, *y};
        }
      }
      // Register outputs by compOutput uid.
      const NodeDef* def = node_def(node, cat_);
      int k = 0;
      auto outs = cn.child("compOutputs").children("compOutput");
      for (auto co : outs) {
        std::string ouid = child_v(co, "uid");
        std::string oname;
        if (def && def->outputs.size() > 1) {
          oname = bridge_name(cn, ouid);
          const NodeVersion* nv =
              node.version.empty() || node.custom_def ? nullptr : def->find_version(node.version);
          if (nv) {
            if (auto cur = nv->output_from_file(oname, *def); cur && !cur->empty()) oname = *cur;
          } else if (!node.custom_def) {
            if (const PortDef* od = def->find_output_or_alias(oname)) oname = od->name;
          }
          if (oname.empty() && k < static_cast<int>(def->outputs.size()))
            oname = def->outputs[k].name;
        }
        out_refs[{static_cast<int>(g.nodes.size()), ouid}] = oname;
        ++k;
      }
      g.nodes.push_back(std::move(node));
    }
    for (auto& [uid, pi] : image_inputs)
      if (!bridged_inputs.count(uid))
        note({}, "image input '" + child_v(pi, "identifier") + "' has no input node; not kept");
    for (auto& [uid, go] : outputs)
      if (!bridged_outputs.count(uid))
        note({}, "graph output '" + child_v(go, "identifier") + "' has no output node; not kept");

    // Connections, now that every node and output uid is known.
    for (size_t i = 0; i < node_els.size(); ++i) {
      Node& node = g.nodes[i];
      for (auto conns : {node_els[i].child("connections"), node_els[i].child("connexions")})
        for (auto c : conns.children()) {
          std::string slot = child_v(c, "identifier");
          // A former slot name (catalog input `aliases`, or the node's form) maps to the
          // current one.
          if (!node.custom_def)
            if (const NodeDef* nd = node_def(node, cat_)) {
              const NodeVersion* nv =
                  node.version.empty() ? nullptr : nd->find_version(node.version);
              if (is_value_slot(slot)) {
              } else if (nv) {
                if (auto cur = nv->input_from_file(slot, *nd)) slot = *cur;
              } else if (const PortDef* in = nd->find_input_or_alias(slot)) {
                slot = in->name;
              }
            }
          std::string ref = child_v(c, "connRef");
          auto it = node_by_uid.find(ref);
          if (it == node_by_uid.end()) fail(node.id, slot, "connection to missing node uid " + ref);
          Connection conn;
          conn.node = g.nodes[it->second].id;
          if (has_v(c.child("connRefOutput"))) {
            std::string ouid = child_v(c, "connRefOutput");
            auto ot = out_refs.find({it->second, ouid});
            if (ot == out_refs.end())
              fail(node.id, slot,
                   "connection to missing output uid " + ouid + " of node " + conn.node);
            conn.output = ot->second;
          }
          if (!node.inputs.emplace(slot, conn).second)
            fail(node.id, slot, "input slot connected twice");
        }
    }
    // GUI comments attached to nodes become node comments.
    for (auto go : ge.child("GUIObjects").children("GUIObject")) {
      std::string dep = child_v(go, "GUIDependency");
      if (child_v(go, "type") == "COMMENT" && starts_with(dep, "NODE?")) {
        auto it = node_by_uid.find(dep.substr(5));
        if (it != node_by_uid.end() && g.nodes[it->second].comment.empty()) {
          g.nodes[it->second].comment = child_v(go, "GUIName");
          continue;
        }
      }
      skipped("GUIObject " + child_v(go, "type"));
    }
    for (auto c : ge.children()) {
      std::string_view n = c.name();
      static const std::set<std::string_view> kept = {
          "identifier",     "uid",        "attributes", "paraminputs", "graphOutputs", "compNodes",
          "baseParameters", "GUIObjects", "root"};
      if (!kept.count(n)) skipped("graph/" + std::string(n));
    }
    graph_.clear();
    return g;
  }

  // Output name given by the instance's outputBridgings for compOutput `ouid` ("" if none).
  static std::string bridge_name(pugi::xml_node cn, const std::string& ouid) {
    for (auto impl : cn.child("compImplementation").children())
      for (auto ob : impl.child("outputBridgings").children("outputBridging"))
        if (child_v(ob, "uid") == ouid) return child_v(ob, "identifier");
    return {};
  }

  // Does the file's interface of a node fit the catalog definition in form `v` (null: the
  // current form, former names of `aliases` included)? Names the form lacks go to `unknown`.
  static bool fits(const NodeDef& def, const NodeVersion* v, pugi::xml_node cn,
                   const std::vector<std::string>& out_names, pugi::xml_node impl,
                   std::vector<std::string>* unknown = nullptr) {
    bool ok = true;
    auto miss = [&](const std::string& what) {
      ok = false;
      if (unknown) unknown->push_back(what);
    };
    auto param_known = [&](const std::string& name, pugi::xml_node p) {
      if (v) {
        if (const ParamMapping* m = v->from_file(name)) {
          if (!m->to.empty() && !m->identity() && p &&
              std::strcmp(value_child(p.child("paramValue")).name(), "dynamicValue") == 0 &&
              (m->component >= 0 || m->splat))
            return false;  // a function of a vector lane or a splat: no function form
          if (!m->enum_map.empty() && p &&
              std::strcmp(value_child(p.child("paramValue")).name(), "dynamicValue") != 0) {
            auto vc = value_child(p.child("paramValue"));
            auto n = parse_int(vtext(vc));
            if (!n || !m->enum_map.count(static_cast<int>(*n))) return false;
          }
          return true;
        }
        if (v->exclusive) return false;
      }
      return def.find_param_or_alias(name) != nullptr;
    };
    for (auto p : impl.child("parameters").children("parameter")) {
      const std::string name = child_v(p, "name");
      if (!param_known(name, p)) miss("parameter " + name);
    }
    for (auto a : impl.child("paramsArrays").children("paramsArray")) {
      const std::string name = child_v(a, "name");
      if (!param_known(name, {})) miss("parameter " + name);
    }
    for (auto conns : {cn.child("connections"), cn.child("connexions")})
      for (auto c : conns.children()) {
        std::string slot = child_v(c, "identifier");
        if (is_value_slot(slot)) continue;
        bool known = v ? v->input_from_file(slot, def).has_value()
                       : def.find_input_or_alias(slot) != nullptr;
        if (!known) miss("input " + slot);
      }
    if (out_names.size() > def.outputs.size())
      miss("outputs (" + std::to_string(out_names.size()) + ")");
    if (def.outputs.size() > 1)
      for (const auto& n : out_names) {
        if (n.empty()) continue;
        bool known =
            v ? v->output_from_file(n, def).has_value() : def.find_output_or_alias(n) != nullptr;
        if (!known) miss("output " + n);
      }
    return ok;
  }

  // An input node of a connectable value parameter (the parameter itself is a GraphParam): a
  // node of kind Input with a custom definition named after the value type.
  Node read_value_input_node(pugi::xml_node cn, pugi::xml_node impl, pugi::xml_node pi,
                             const std::string& where) {
    Node node;
    if (const NodeDef* def = cat_.find(kValueInputType)) {
      // The catalog's node: its value type is the graph parameter's, its only own parameter
      // the identifier; the bridge carries the common parameters.
      node.type = def->name;
      node.params["identifier"].value = child_v(pi, "identifier");
      for (auto p : impl.child("parameters").children("parameter")) {
        auto [name, param] = read_parameter(p, def->find_param(child_v(p, "name")), where);
        if (!def->find_param(name))
          fail(where, "parameters", "value input node has no parameter '" + name + "'");
        node.params[name] = std::move(param);
      }
      return node;
    }
    auto cd = std::make_shared<NodeDef>();
    cd->kind = NodeKind::Input;
    auto vt = sbs_value_type(parse_type_number(pi.child("type"), where, "type"));
    cd->name = kValueInputType;
    cd->label = "Input Value";
    cd->category = "graph";
    cd->doc = "Input node of a connectable value parameter of the graph";
    PortDef out;
    out.name = "output";
    out.type = vtext(cn.child("compOutputs").child("compOutput").child("comptype")) == "2"
                   ? PortType::Gray
                   : PortType::Color;
    cd->outputs.push_back(out);
    ParamDef id;
    id.name = "identifier";
    id.type = ValueType::String;
    id.default_value = std::string();
    id.doc = "Identifier of the graph parameter (" + std::string(vt ? type_name(*vt) : "?") + ")";
    cd->params.push_back(id);
    for (const auto& c : cat_.common_params()) cd->params.push_back(c);
    node.params["identifier"].value = child_v(pi, "identifier");
    for (auto p : impl.child("parameters").children("parameter")) {
      auto [name, param] = read_parameter(p, cd->find_param(child_v(p, "name")), where);
      node.params[name] = std::move(param);
    }
    node.type = cd->name;
    node.custom_def = cd;
    return node;
  }

  // A parameter equal to its default with the default inheritance carries no meaning: the IR
  // leaves it out (its canonical form, which CompactSBS writes and reads back exactly). Custom
  // nodes keep their own parameters: the file's interface is made of them and its defaults are
  // placeholders, not the library graph's; their common parameters have the catalog's defaults.
  void drop_default_params(Node& node) const {
    const NodeDef* def = node_def(node, cat_);
    if (!def) return;
    for (auto it = node.params.begin(); it != node.params.end();) {
      if (node.custom_def && !common_names_.count(it->first)) {
        ++it;
        continue;
      }
      const ParamDef* pd = def->find_param(it->first);
      const Param& p = it->second;
      bool is_default = pd && !p.function && !p.inherit && type_of(p.value) == pd->type &&
                        p.value == pd->default_value;
      it = is_default ? node.params.erase(it) : std::next(it);
    }
  }

  Node read_node(pugi::xml_node cn, const std::string& where,
                 const std::map<std::string, pugi::xml_node>& image_inputs,
                 const std::map<std::string, pugi::xml_node>& value_inputs,
                 const std::map<std::string, pugi::xml_node>& outputs,
                 std::set<std::string>& bridged_inputs, std::set<std::string>& bridged_outputs) {
    Node node;
    auto impl_wrap = cn.child("compImplementation");
    pugi::xml_node impl;
    for (auto c : impl_wrap.children())
      if (c.type() == pugi::node_element) {
        impl = c;
        break;
      }
    if (!impl) fail(where, "compImplementation", "node without an implementation");
    std::string kind = impl.name();

    if (kind == "compOutputBridge") {
      std::string ouid = child_v(impl, "output");
      auto it = outputs.find(ouid);
      if (it == outputs.end())
        fail(where, "output", "output bridge to missing graph output uid " + ouid);
      bridged_outputs.insert(ouid);
      node.type = "output";
      auto go = it->second;
      node.params["identifier"].value = child_v(go, "identifier");
      auto set_if = [&](const char* name, std::string v) {
        if (!v.empty()) node.params[name].value = std::move(v);
      };
      set_if("usage", child_v(go.child("usages").child("usage"), "name"));
      set_if("label", child_v(go.child("attributes"), "label"));
      set_if("group", child_v(go, "group"));
      return node;
    }

    if (kind == "compInputBridge") {
      std::string iuid = child_v(impl, "entry");
      if (iuid.empty()) iuid = child_v(impl, "input");
      auto it = image_inputs.find(iuid);
      if (it == image_inputs.end()) {
        auto vt = value_inputs.find(iuid);
        if (vt == value_inputs.end())
          fail(where, "entry", "input bridge to missing input uid " + iuid);
        return read_value_input_node(cn, impl, vt->second, where);
      }
      bridged_inputs.insert(iuid);
      auto pi = it->second;
      bool color = vtext(pi.child("type")) == "1";
      node.type = color ? "input_color" : "input_grayscale";
      const NodeDef* def = cat_.find(node.type);
      MM_INTERNAL_ASSERT(def);
      node.params["identifier"].value = child_v(pi, "identifier");
      std::string label = child_v(pi.child("attributes"), "label");
      if (!label.empty()) node.params["label"].value = label;
      auto dv = value_child(pi.child("defaultValue"));
      if (dv && std::strcmp(dv.name(), "dynamicValue") != 0) {
        Value v = read_constant(dv, where, "default");
        if (auto cv = convert_value(v, color ? ValueType::Float4 : ValueType::Float)) v = *cv;
        node.params["default"].value = v;
      }
      std::shared_ptr<NodeDef> extended;
      for (auto p : impl.child("parameters").children("parameter")) {
        auto [name, param] = read_parameter(p, def->find_param(child_v(p, "name")), where);
        if (!def->find_param(name)) {
          // A parameter the catalog's input node lacks: keep it in a copy of the definition.
          if (!extended) extended = std::make_shared<NodeDef>(*def);
          ParamDef pd;
          pd.name = name;
          pd.type = type_of(param.value);
          pd.default_value = zero_value(pd.type);
          pd.doc = "As found in the file";
          // Before the catalog's common parameters, which stay last (so CompactSBS writes the
          // interface with the common ones implied, inheritance defaults included).
          size_t n_common = cat_.common_params().size();
          auto at = extended->params.size() >= n_common ? extended->params.end() - n_common
                                                        : extended->params.end();
          extended->params.insert(at, pd);
        }
        node.params[name] = std::move(param);
      }
      if (extended) {
        note(where, "input node has parameters the catalog lacks; kept with the file's interface");
        node.custom_def = extended;
      }
      return node;
    }

    // Output names as the file gives them (bridgings for instances).
    std::vector<std::string> out_names;
    std::vector<PortType> out_types;
    std::map<std::string, std::string> bridging;
    for (auto ob : impl.child("outputBridgings").children("outputBridging"))
      bridging[child_v(ob, "uid")] = child_v(ob, "identifier");
    for (auto co : cn.child("compOutputs").children("compOutput")) {
      std::string ouid = child_v(co, "uid");
      auto b = bridging.find(ouid);
      if (kind == "compInstance" && b == bridging.end())
        fail(where, "outputBridgings", "output uid " + ouid + " has no output bridging");
      out_names.push_back(b == bridging.end() ? std::string() : b->second);
      out_types.push_back(vtext(co.child("comptype")) == "2" ? PortType::Gray : PortType::Color);
    }

    const NodeDef* def = nullptr;
    std::string custom_name, filter, dep_path, graph_path;
    NodeKind custom_kind = NodeKind::Atomic;
    if (kind == "compFilter") {
      filter = child_v(impl, "filter");
      if (filter.empty()) fail(where, "filter", "compFilter without a filter id");
      def = cat_.find_atomic(filter);
      custom_name = filter;
    } else if (kind == "compInstance") {
      std::string path = child_v(impl, "path");
      std::string rest;
      if (starts_with(path, "pkg:///"))
        rest = path.substr(7);
      else if (starts_with(path, "pkg://"))
        rest = path.substr(6);
      else
        fail(where, "path", "instance path '" + path + "' is not a pkg:// path");
      auto q = rest.find('?');
      graph_path = rest.substr(0, q);
      std::string dep_uid;
      if (q != std::string::npos) {
        std::string query = rest.substr(q + 1);
        if (!starts_with(query, "dependency="))
          fail(where, "path", "instance path '" + path + "' has no dependency");
        dep_uid = query.substr(11);
      }
      auto d = deps_.find(dep_uid);
      if (d == deps_.end())
        fail(where, "path",
             "instance of '" + graph_path + "' refers to missing dependency uid " + dep_uid);
      dep_path = d->second;
      if (graph_path.empty()) fail(where, "path", "instance path '" + path + "' names no graph");
      custom_kind = NodeKind::Library;
      if (starts_with(dep_path, "sbs://")) def = cat_.find_library(graph_path);
      custom_name = dep_path + "/" + graph_path;
    } else {
      fail(where, "compImplementation", "unknown implementation <" + kind + ">");
    }
    const NodeVersion* version = nullptr;
    std::string no_form;  // why no form of the catalog fits (set when one was looked for)
    if (kind == "compInstance" && starts_with(dep_path, "sbs://")) {
      // The forms this instance may be in: those of its own package first (the current form,
      // then the versions in catalog order), then the current form of any entry of that graph.
      struct Form {
        const NodeDef* def;
        const NodeVersion* version;
      };
      std::vector<Form> forms;
      for (const auto& n : cat_.nodes()) {
        if (n->kind != NodeKind::Library) continue;
        if (n->sbs_graph == graph_path && n->sbs_package == dep_path)
          forms.push_back({n.get(), nullptr});
      }
      for (const auto& n : cat_.nodes())
        for (const auto& v : n->versions)
          if (v.graph == graph_path && v.package == dep_path) forms.push_back({n.get(), &v});
      for (const auto& n : cat_.nodes())
        if (n->kind == NodeKind::Library && n->sbs_graph == graph_path &&
            n->sbs_package != dep_path)
          forms.push_back({n.get(), nullptr});
      def = nullptr;
      size_t best_missing = SIZE_MAX;
      std::string best_name, best_list;
      for (const Form& f : forms) {
        std::vector<std::string> unknown;
        if (fits(*f.def, f.version, cn, out_names, impl, &unknown)) {
          def = f.def;
          version = f.version;
          break;
        }
        if (unknown.size() < best_missing) {
          best_missing = unknown.size();
          best_name = f.def->name + (f.version ? " (form " + f.version->id + ")" : "");
          best_list.clear();
          for (size_t k = 0; k < unknown.size() && k < 8; ++k)
            best_list += (k ? ", " : "") + unknown[k];
          if (unknown.size() > 8) best_list += ", ...";
        }
      }
      if (!def && !forms.empty())
        no_form = "its interface fits no form of catalog type " + best_name + " (" + best_list +
                  " differ); the other forms known are listed by `multimat catalog --versions`";
    } else if (def && !fits(*def, nullptr, cn, out_names, impl)) {
      note(where, "'" + custom_name + "' does not match catalog type '" + def->name +
                      "' (slots, outputs or parameters differ); kept with the file's interface");
      def = nullptr;
    }
    if (!no_form.empty()) note(where, "'" + custom_name + "': " + no_form);

    for (auto p : impl.child("parameters").children("parameter")) {
      std::string name = child_v(p, "name");
      const ParamMapping* m = version ? version->from_file(name) : nullptr;
      const ParamDef* pd = nullptr;
      if (def && m && !m->to.empty())
        pd = def->find_param(m->to);
      else if (def && !m)
        pd = def->find_param_or_alias(name);
      auto [pname, param] = read_parameter(p, m ? nullptr : pd, where);
      if (m) {
        if (m->kept()) {
          // Kept under the file's name (no effect here, or the other lanes of a split vector).
          Param kept = param;
          if (!kept.function && type_of(kept.value) != m->type)
            if (auto cv = convert_value(kept.value, m->type)) kept.value = *cv;
          node.params[name] = kept;
        }
        if (m->to.empty()) continue;
        pname = m->to;
        if (!param.function) {
          auto cv = value_from_file(*m, *pd, param.value);
          if (!cv) fail(where, name, "value has no equivalent in catalog type " + def->name);
          param.value = *cv;
        } else {
          // The file's function, wrapped to compute the current units (the writer unwraps it).
          auto wrapped = function_from_file(*m, *pd, *param.function);
          if (!wrapped)
            fail(where, name, "function has no equivalent in catalog type " + def->name);
          param.function = std::move(wrapped);
          param.value = pd->default_value;
        }
      } else if (pd) {
        pname = pd->name;  // a former name maps to the current one
      }
      if (node.params.count(pname))
        note(where, "parameter '" + pname + "' set twice; the last value is kept");
      node.params[pname] = std::move(param);
    }
    for (auto a : impl.child("paramsArrays").children("paramsArray")) {
      std::string name = child_v(a, "name");
      const ParamMapping* m = version ? version->from_file(name) : nullptr;
      if (m && !m->to.empty())
        name = m->to;
      else if (const ParamDef* pd = def && !m ? def->find_param_or_alias(name) : nullptr)
        name = pd->name;
      Param param;
      param.value = read_params_array(a, where);
      if (!node.params.emplace(name, std::move(param)).second)
        fail(where, name, "parameter set twice");
    }
    // The form's own defaults, where the file leaves a parameter unset.
    if (version)
      for (const auto& [name, value] : version->defaults)
        if (!node.params.count(name)) node.params[name].value = value;
    if (auto pg = impl.child("paramsGraphs").child("paramsGraph"))
      node.fxmap = read_fxmap(pg, where);
    // Declared value inputs ("#name"); value connections of those slots feed the functions.
    for (auto iv : cn.child("inputValues").children("compInputValue")) {
      std::string name = child_v(iv, "identifier");
      if (!is_value_slot(name))
        fail(where, "inputValues", "value input '" + name + "' does not start with '#'");
      long tn = parse_type_number(iv.child("type"), where, "inputValues " + name);
      auto vt = sbs_value_type(tn);
      if (!vt)
        fail(where, "inputValues " + name, "unsupported value input type " + std::to_string(tn));
      node.value_inputs[name] = *vt;
    }

    if (def) {
      node.type = def->name;
      if (version) node.version = version->id;
      return node;
    }
    // Keep the file's interface as a custom definition.
    auto cd = std::make_shared<NodeDef>();
    cd->unavailable = no_form;
    cd->name = custom_name;
    cd->kind = custom_kind;
    cd->sbs_filter = filter;
    cd->sbs_package = dep_path;
    cd->sbs_graph = graph_path;
    cd->label = custom_kind == NodeKind::Atomic ? filter : graph_path;
    cd->category = "custom";
    cd->doc = "Not in the catalog; interface as found in " + file_;
    std::set<std::string> slots;
    for (auto conns : {cn.child("connections"), cn.child("connexions")})
      for (auto c : conns.children())
        if (!is_value_slot(child_v(c, "identifier"))) slots.insert(child_v(c, "identifier"));
    for (const auto& s : slots) {
      PortDef pd;
      pd.name = s;
      // Each input of a graph instance has its own type (the sub-graph's input node decides
      // it, and Designer converts gray and colour at that boundary [uncertain]), so the inputs
      // of an instance do not have to agree with each other: port type any. An unknown atomic
      // filter keeps the variant rule of atomic nodes.
      pd.type = custom_kind == NodeKind::Library ? PortType::Any : PortType::Variant;
      cd->inputs.push_back(pd);
    }
    for (size_t i = 0; i < out_names.size(); ++i) {
      PortDef pd;
      pd.name = out_names[i].empty()
                    ? (out_names.size() == 1 ? "output" : "output" + std::to_string(i))
                    : out_names[i];
      pd.type = out_types[i];
      cd->outputs.push_back(pd);
    }
    for (const auto& [name, param] : node.params) {
      if (common_names_.count(name)) continue;
      ParamDef pd;
      pd.name = name;
      pd.type = type_of(param.value);
      pd.default_value = zero_value(pd.type);
      pd.doc = "As found in the file";
      cd->params.push_back(pd);
    }
    for (const auto& c : cat_.common_params()) cd->params.push_back(c);
    node.type = cd->name;
    node.custom_def = cd;
    if (no_form.empty())
      note(where,
           "type '" + custom_name + "' is not in the catalog; kept with the file's interface");
    return node;
  }
};

}  // namespace

Package read_sbs(const std::string& xml, const std::string& file_for_errors,
                 const SbsReadOptions& options) {
  Reader r(file_for_errors, options);
  return r.read(xml);
}

Package read_sbs_file(const std::filesystem::path& path, const SbsReadOptions& options) {
  std::string xml = read_file(path, options.max_bytes);
  return read_sbs(xml, path.string(), options);
}

}  // namespace mm
