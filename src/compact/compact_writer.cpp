// CompactSBS writer: our own emitter (not yaml-cpp's) so the bytes are fixed by this file alone:
// key order, number spelling (format_float) and quoting never depend on a library version.
#include <algorithm>
#include <functional>
#include <map>
#include <queue>
#include <set>

#include "compact/compact.h"
#include "compact/compact_text.h"
#include "fn/fn_text.h"

namespace mm {

namespace {

using namespace compact;

std::string join(const std::vector<std::string>& parts) {
  std::string s;
  for (size_t i = 0; i < parts.size(); ++i) {
    if (i) s += ", ";
    s += parts[i];
  }
  return s;
}

template <class A>
std::string list_text(const A& a) {
  std::string s = "[";
  for (size_t i = 0; i < a.size(); ++i) {
    if (i) s += ", ";
    if constexpr (std::is_same_v<typename A::value_type, float>)
      s += format_float(a[i]);
    else
      s += std::to_string(a[i]);
  }
  return s + "]";
}

// A literal string: a leading '=' would read as a dynamic value, so it is doubled.
std::string string_text(const std::string& s) {
  if (!s.empty() && s[0] == '=') return quote("=" + s);
  return quote(s);
}

std::string gradient_text(const Gradient& g) {
  std::vector<std::string> keys;
  for (const auto& k : g) {
    const auto& c = k.color;
    std::string color;
    // Common cases first: opaque gray as one number, opaque color as three.
    if (c[3] == 1.f && c[0] == c[1] && c[1] == c[2])
      color = format_float(c[0]);
    else if (c[3] == 1.f)
      color = list_text(Float3{c[0], c[1], c[2]});
    else
      color = list_text(c);
    std::string key = "[" + format_float(k.position) + ", " + color;
    if (k.midpoint != 0.f) key += ", " + format_float(k.midpoint);
    keys.push_back(key + "]");
  }
  return "[" + join(keys) + "]";
}

std::string curve_text(const Curve& c) {
  std::vector<std::string> keys;
  for (const auto& k : c) {
    std::string key = "[" + format_float(k.position[0]) + ", " + format_float(k.position[1]);
    if (k.left != k.position || k.right != k.position)
      key += ", " + list_text(k.left) + ", " + list_text(k.right);
    if (k.left_broken) key += ", lbroken";
    if (k.right_broken) key += ", rbroken";
    if (!k.locked) key += ", unlocked";
    keys.push_back(key + "]");
  }
  return "[" + join(keys) + "]";
}

// The bare text of a value; enum ints by label when `labels` knows them.
std::string value_text(const Value& v, const std::vector<std::string>* labels,
                       const std::vector<int>* label_values) {
  return std::visit(
      [&](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>) {
          return x ? "true" : "false";
        } else if constexpr (std::is_same_v<T, int32_t>) {
          if (labels) {
            if (!label_values || label_values->empty()) {
              if (x >= 0 && x < static_cast<int>(labels->size())) return quote((*labels)[x]);
            } else {
              for (size_t i = 0; i < label_values->size(); ++i)
                if ((*label_values)[i] == x) return quote((*labels)[i]);
            }
          }
          return std::to_string(x);
        } else if constexpr (std::is_same_v<T, float>) {
          return format_float(x);
        } else if constexpr (std::is_same_v<T, std::string>) {
          return string_text(x);
        } else if constexpr (std::is_same_v<T, Gradient>) {
          return gradient_text(x);
        } else if constexpr (std::is_same_v<T, Curve>) {
          return curve_text(x);
        } else {
          return list_text(x);
        }
      },
      v);
}

std::string def_value_text(const Value& v, const ParamDef& def) {
  return value_text(v, def.is_enum() ? &def.enum_labels : nullptr, &def.enum_values);
}

std::string port_type_text(PortType t) {
  return std::string(port_type_name(t));
}

class Writer {
 public:
  Writer(const Catalog& cat, std::string graph) : cat_(cat), graph_(std::move(graph)) {
    for (const auto& c : cat_.common_params()) common_names_.insert(c.name);
  }

  [[noreturn]] void fail(const std::string& node, const std::string& field,
                         const std::string& msg) const {
    Diagnostic d;
    d.graph = graph_;
    d.node = node;
    d.field = field;
    d.message = "cannot write CompactSBS: " + msg;
    throw UserError(std::move(d));
  }

  // The value of `p` in the parameter's type (converted when the IR holds another numeric kind).
  Value typed_value(const Value& v, const ParamDef& def, const std::string& node,
                    const std::string& field) const {
    if (type_of(v) == def.type) return v;
    auto c = convert_value(v, def.type);
    if (!c)
      fail(node, field,
           "value " + describe(v) + " does not fit the parameter type " +
               std::string(type_name(def.type)));
    return *c;
  }

  std::string function_text(const FunctionGraph& fn) const {
    return quote("=" + format_function(fn));
  }

  bool is_default(const Param& p, const ParamDef& def, const std::string& node) const {
    if (p.function) return false;
    if (p.inherit && *p.inherit != def.default_inherit) return false;
    return typed_value(p.value, def, node, def.name) == def.default_value;
  }

  std::string param_text(const Param& p, const ParamDef& def, const std::string& node,
                         const std::string& field) const {
    std::string core = p.function ? function_text(*p.function)
                                  : def_value_text(typed_value(p.value, def, node, field), def);
    if (p.inherit && *p.inherit != def.default_inherit)
      return "{" + std::string(inherit_key(*p.inherit)) + ": " + core + "}";
    return core;
  }

  std::string interface_text(const NodeDef& d, const std::string& node) const {
    std::vector<std::string> parts;
    if (d.kind != NodeKind::Library)
      parts.push_back("kind: " + std::string(node_kind_name(d.kind)));
    if (!d.sbs_filter.empty()) parts.push_back("filter: " + quote(d.sbs_filter));
    if (!d.sbs_package.empty()) parts.push_back("package: " + quote(d.sbs_package));
    if (!d.sbs_graph.empty()) parts.push_back("graph: " + quote(d.sbs_graph));
    auto ports = [](const std::vector<PortDef>& ps) {
      std::vector<std::string> s;
      for (const auto& p : ps) s.push_back(quote(p.name) + ": " + port_type_text(p.type));
      return "{" + join(s) + "}";
    };
    if (!d.inputs.empty()) parts.push_back("inputs: " + ports(d.inputs));
    if (!d.outputs.empty()) parts.push_back("outputs: " + ports(d.outputs));
    // Interfaces read from .sbs files end with the catalog's common parameters: those are
    // implied (the reader appends them) unless `common: false` says the type has none.
    const auto& common = cat_.common_params();
    size_t own = d.params.size();
    bool with_common = d.params.size() >= common.size();
    for (size_t i = 0; with_common && i < common.size(); ++i) {
      const ParamDef& p = d.params[d.params.size() - common.size() + i];
      with_common = p.name == common[i].name && p.type == common[i].type &&
                    p.default_value == common[i].default_value &&
                    p.enum_labels == common[i].enum_labels;
    }
    if (with_common) own -= common.size();
    std::vector<std::string> ps;
    for (size_t pi = 0; pi < own; ++pi) {
      const ParamDef& p = d.params[pi];
      std::string t(type_name(p.type));
      bool plain_default = p.default_value == zero_value(p.type);
      if (type_of(p.default_value) != p.type)
        fail(node, "interface.params." + p.name, "default does not match the parameter type");
      if (p.is_enum() || !plain_default) {
        std::vector<std::string> f{"type: " + t};
        if (!plain_default) f.push_back("default: " + def_value_text(p.default_value, p));
        if (p.is_enum()) {
          std::vector<std::string> l;
          for (const auto& x : p.enum_labels) l.push_back(quote(x));
          f.push_back("enum: [" + join(l) + "]");
          if (!p.enum_values.empty()) f.push_back("enum_values: " + list_text(p.enum_values));
        }
        ps.push_back(quote(p.name) + ": {" + join(f) + "}");
      } else {
        ps.push_back(quote(p.name) + ": " + t);
      }
    }
    if (!ps.empty()) parts.push_back("params: {" + join(ps) + "}");
    if (!with_common) parts.push_back("common: false");
    return "{" + join(parts) + "}";
  }

  // FX-map: the tree from the root in pre-order; a node reached again is written "@index".
  // A node's index is its pre-order position unless `n:` says otherwise (exact round trip of
  // any numbering); nodes not reachable from the root follow under fxmap_detached.
  void fxmap_text(const FxMap& m, const std::string& node, std::string& tree,
                  std::string& detached) const {
    const int n = static_cast<int>(m.nodes.size());
    if (m.root < -1 || m.root >= n) fail(node, "fxmap", "root index out of range");
    for (const auto& fx : m.nodes)
      for (int c : fx.children)
        if (c < -1 || c >= n) fail(node, "fxmap", "child index out of range");
    std::vector<int> pos(n, -1);
    int counter = 0;
    std::function<std::string(int, int)> walk = [&](int i, int depth) -> std::string {
      if (depth > kMaxFxDepth)
        fail(node, "fxmap", "tree deeper than " + std::to_string(kMaxFxDepth) + " levels");
      pos[i] = counter++;
      const FxNode& fx = m.nodes[i];
      std::string s = "{";
      if (pos[i] != i) s += "n: " + std::to_string(i) + ", ";
      s += std::string(fx_kind_name(fx.kind)) + ": {";
      std::set<std::string> names;
      for (const auto& [k, v] : fx.params) names.insert(k);
      for (const auto& [k, v] : fx.dynamic) names.insert(k);
      std::vector<std::string> ps;
      for (const auto& name : names) {
        std::string field = "fxmap." + name;
        auto d = fx.dynamic.find(name);
        if (d != fx.dynamic.end()) {
          if (!d->second) fail(node, field, "null function");
          ps.push_back(quote(name) + ": " + function_text(*d->second));
          continue;
        }
        const Value& v = fx.params.at(name);
        const FxParamInfo* info = fx_param_info(fx.kind, name);
        if (info && info->type == type_of(v)) {
          std::vector<std::string> labels;
          for (int j = 0; j < info->label_count; ++j) labels.emplace_back(info->labels[j]);
          ps.push_back(quote(name) + ": " +
                       value_text(v, info->labels ? &labels : nullptr, nullptr));
        } else {
          // Not the known type of this parameter: tag it so the reader keeps the exact kind.
          ps.push_back(quote(name) + ": {" + std::string(type_name(type_of(v))) + ": " +
                       value_text(v, nullptr, nullptr) + "}");
        }
      }
      s += join(ps) + "}";
      if (!fx.children.empty()) {
        std::vector<std::string> cs;
        for (int c : fx.children) {
          if (c < 0)
            cs.push_back("~");
          else if (pos[c] >= 0)
            cs.push_back("\"@" + std::to_string(c) + "\"");
          else
            cs.push_back(walk(c, depth + 1));
        }
        s += ", out: [" + join(cs) + "]";
      }
      return s + "}";
    };
    tree = m.root >= 0 ? walk(m.root, 0) : "~";
    std::vector<std::string> rest;
    for (int i = 0; i < n; ++i)
      if (pos[i] < 0) rest.push_back(walk(i, 0));
    detached = rest.empty() ? "" : "[" + join(rest) + "]";
  }

  // Reference text for input `c`; `g` null when writing one node on its own.
  std::string ref_text(const Connection& c, const Graph* g, const std::string& node,
                       const std::string& field) const {
    if (!is_valid_node_id(c.node)) fail(node, field, "invalid source node id '" + c.node + "'");
    if (!g) return quote(c.output.empty() ? c.node : c.node + "." + c.output);
    const Node* src = g->find(c.node);
    if (!src) fail(node, field, "refers to '" + c.node + "', which is not in the graph");
    const NodeDef* sd = node_def(*src, cat_);
    if (!sd) fail(c.node, "type", "unknown node type '" + src->type + "'");
    if (c.output.empty() || sd->outputs.size() <= 1) {
      if (!c.output.empty() && !sd->find_output(c.output))
        fail(node, field, "'" + c.node + "' has no output '" + c.output + "'");
      return quote(c.node);
    }
    if (!sd->find_output(c.output))
      fail(node, field, "'" + c.node + "' has no output '" + c.output + "'");
    return quote(c.node + "." + c.output);
  }

  // One node as a flow map. `declare` says whether a custom interface is written; `to_catalog`
  // that a catalog node follows a custom interface of its type name (`interface: catalog`).
  std::string node_text(const Node& n, const Graph* g, bool declare,
                        bool to_catalog = false) const {
    if (!is_valid_node_id(n.id))
      fail(n.id, "id", "node ids must be non-empty, without '.', spaces or quotes");
    const NodeDef* def = node_def(n, cat_);
    if (!def) fail(n.id, "type", "unknown node type '" + n.type + "'");
    if (n.custom_def && n.custom_def->name != n.type)
      fail(n.id, "interface", "custom interface name differs from the node type");
    std::vector<std::string> parts{"id: " + quote(n.id), "type: " + quote(n.type)};
    // The older form of a library graph the node was read in (its .sbs is written in it).
    const NodeVersion* version = nullptr;
    if (!n.version.empty()) {
      version = n.custom_def ? nullptr : def->find_version(n.version);
      if (!version)
        fail(n.id, "version", "node type '" + n.type + "' has no older form '" + n.version + "'");
      parts.push_back("version: " + quote(n.version));
    }
    if (n.custom_def && declare) parts.push_back("interface: " + interface_text(*def, n.id));
    if (!n.custom_def && to_catalog) parts.push_back("interface: catalog");
    for (const auto& [slot, c] : n.inputs)
      if (!def->find_input(slot) && !is_value_slot(slot))
        fail(n.id, "in." + slot, "node type '" + n.type + "' has no input '" + slot + "'");
    // Parameters of the older form with no current equivalent, kept as read.
    std::vector<std::string> kept;
    for (const auto& [name, p] : n.params) {
      if (def->find_param(name)) continue;
      const ParamMapping* m = version ? version->from_file(name) : nullptr;
      if (!m || !m->kept())
        fail(n.id, "params." + name, "node type '" + n.type + "' has no parameter '" + name + "'");
      ParamDef shape;
      shape.name = name;
      shape.type = m->type;
      shape.default_value = m->default_value;
      kept.push_back(quote(name) + ": " + param_text(p, shape, n.id, "params." + name));
    }
    // Output nodes: usage and identifier up front, where a reader looks first.
    const bool hoist = def->kind == NodeKind::Output;
    std::vector<std::string> ps;
    std::string usage, identifier;
    for (const auto& pd : def->params) {
      auto it = n.params.find(pd.name);
      // A custom node's own parameters are written even when equal to the interface's default:
      // that default is a placeholder (the library graph's own is not known), so an explicit
      // value is information. Common parameters have the catalog's defaults and are elided.
      bool own = n.custom_def && !common_names_.count(pd.name);
      if (it == n.params.end() || (!own && is_default(it->second, pd, n.id))) continue;
      std::string text = param_text(it->second, pd, n.id, "params." + pd.name);
      if (hoist && pd.name == "usage")
        usage = "usage: " + text;
      else if (hoist && pd.name == "identifier")
        identifier = "identifier: " + text;
      else
        ps.push_back(quote(pd.name) + ": " + text);
    }
    ps.insert(ps.end(), kept.begin(), kept.end());
    if (!usage.empty()) parts.push_back(usage);
    if (!identifier.empty()) parts.push_back(identifier);
    std::vector<std::string> ins;
    for (const auto& port : def->inputs) {
      auto it = n.inputs.find(port.name);
      if (it == n.inputs.end()) continue;
      ins.push_back(quote(port.name) + ": " + ref_text(it->second, g, n.id, "in." + port.name));
    }
    // Value connections ("#name") after the image ports; their declared types in `values`.
    for (const auto& [slot, c] : n.inputs)
      if (is_value_slot(slot) && !def->find_input(slot))
        ins.push_back(quote(slot) + ": " + ref_text(c, g, n.id, "in." + slot));
    std::vector<std::string> vals;
    for (const auto& [name, t] : n.value_inputs)
      vals.push_back(quote(name) + ": " + std::string(type_name(t)));
    if (!vals.empty()) parts.push_back("values: {" + join(vals) + "}");
    if (!ins.empty()) parts.push_back("in: {" + join(ins) + "}");
    if (!ps.empty()) parts.push_back("params: {" + join(ps) + "}");
    if (n.fxmap) {
      std::string tree, detached;
      fxmap_text(*n.fxmap, n.id, tree, detached);
      parts.push_back("fxmap: " + tree);
      if (!detached.empty()) parts.push_back("fxmap_detached: " + detached);
    }
    if (!n.comment.empty()) parts.push_back("comment: " + quote(n.comment));
    return "{" + join(parts) + "}";
  }

  std::string graph_param_text(const GraphParam& p) const {
    std::vector<std::string> f{"type: " + std::string(type_name(p.type))};
    Value dv = p.default_value;
    if (type_of(dv) != p.type) {
      auto c = convert_value(dv, p.type);
      if (!c) fail({}, "params." + p.id, "default " + describe(dv) + " does not fit its type");
      dv = *c;
    }
    if (!(dv == zero_value(p.type))) f.push_back("default: " + value_text(dv, nullptr, nullptr));
    if (p.min) f.push_back("min: " + format_double(*p.min));
    if (p.max) f.push_back("max: " + format_double(*p.max));
    if (p.step) f.push_back("step: " + format_double(*p.step));
    if (p.clamp) f.push_back("clamp: true");
    if (!p.widget.empty()) f.push_back("widget: " + quote(p.widget));
    if (!p.label.empty()) f.push_back("label: " + quote(p.label));
    if (!p.group.empty()) f.push_back("group: " + quote(p.group));
    if (!p.doc.empty()) f.push_back("doc: " + quote(p.doc));
    if (!p.enum_items.empty()) {
      std::vector<std::string> items;
      for (const auto& [v, l] : p.enum_items)
        items.push_back("[" + std::to_string(v) + ", " + quote(l) + "]");
      f.push_back("items: [" + join(items) + "]");
    }
    return "{" + join(f) + "}";
  }

  // Node indices in topological order, stable: among the nodes whose inputs are all placed,
  // the one that came first in `g` goes next (an already ordered graph keeps its order).
  std::vector<int> stable_order(const Graph& g) const {
    const int n = static_cast<int>(g.nodes.size());
    std::map<std::string_view, int> index;
    for (int i = 0; i < n; ++i)
      if (!index.emplace(g.nodes[i].id, i).second)
        fail(g.nodes[i].id, "id", "duplicate node id '" + g.nodes[i].id + "'");
    std::vector<int> pending(n, 0);
    std::vector<std::vector<int>> users(n);
    for (int i = 0; i < n; ++i) {
      std::set<int> deps;
      for (const auto& [slot, c] : g.nodes[i].inputs) {
        auto it = index.find(c.node);
        if (it == index.end())
          fail(g.nodes[i].id, "in." + slot,
               "refers to '" + c.node + "', which is not in the graph");
        deps.insert(it->second);
      }
      pending[i] = static_cast<int>(deps.size());
      for (int d : deps) users[d].push_back(i);
    }
    std::priority_queue<int, std::vector<int>, std::greater<int>> ready;
    for (int i = 0; i < n; ++i)
      if (!pending[i]) ready.push(i);
    std::vector<int> order;
    while (!ready.empty()) {
      int i = ready.top();
      ready.pop();
      order.push_back(i);
      for (int u : users[i])
        if (--pending[u] == 0) ready.push(u);
    }
    if (static_cast<int>(order.size()) != n) {
      std::vector<std::string> cycle;
      topological_order(g, &cycle);
      std::string ids;
      for (const auto& c : cycle) ids += (ids.empty() ? "" : " -> ") + c;
      fail({}, "nodes", "the graph has a cycle (" + ids + ")");
    }
    return order;
  }

  std::string graph_text(const Graph& g) const {
    std::string out = "graph: " + quote(g.name) + "\n";
    if (!g.doc.empty()) out += "doc: " + quote(g.doc) + "\n";
    if (!g.params.empty()) {
      std::set<std::string> seen;
      out += "params:\n";
      for (const auto& p : g.params) {
        if (!seen.insert(p.id).second) fail({}, "params." + p.id, "duplicate parameter id");
        if (p.id.empty()) fail({}, "params", "parameter with an empty id");
        out += "  " + quote(p.id) + ": " + graph_param_text(p) + "\n";
      }
    }
    if (!g.base_params.empty()) {
      std::vector<std::string> bs;
      for (const auto& pd : cat_.common_params()) {
        auto it = g.base_params.find(pd.name);
        if (it != g.base_params.end())
          bs.push_back(pd.name + ": " + param_text(it->second, pd, {}, "base_params." + pd.name));
      }
      for (const auto& entry : g.base_params)
        if (const std::string& name = entry.first;
            !std::any_of(cat_.common_params().begin(), cat_.common_params().end(),
                         [&](const ParamDef& d) { return d.name == name; }))
          fail({}, "base_params." + name, "'" + name + "' is not a base parameter");
      out += "base_params: {" + join(bs) + "}\n";
    }
    auto order = stable_order(g);
    if (order.empty()) return out + "nodes: []\n";
    out += "nodes:\n";
    // A custom interface is written where its type first appears (and again if it changes).
    std::map<std::string, const NodeDef*> declared;
    for (int i : order) {
      const Node& n = g.nodes[i];
      bool declare = false, to_catalog = false;
      if (n.custom_def) {
        auto it = declared.find(n.type);
        declare = it == declared.end() ||
                  interface_text(*it->second, n.id) != interface_text(*n.custom_def, n.id);
        declared[n.type] = n.custom_def.get();
      } else {
        // A catalog node after a custom interface of the same type name (a file's node with
        // extra parameters) says so, or the reader would give it the declared interface.
        to_catalog = declared.erase(n.type) > 0;
      }
      out += "- " + node_text(n, &g, declare, to_catalog) + "\n";
    }
    return out;
  }

 private:
  const Catalog& cat_;
  std::set<std::string> common_names_;
  std::string graph_;
};

}  // namespace

std::string write_compact_node(const Node& n, const Catalog& catalog) {
  return "- " + Writer(catalog, {}).node_text(n, nullptr, true) + "\n";
}

std::string write_compact_graph(const Graph& g, const Catalog& catalog) {
  return Writer(catalog, g.name).graph_text(g);
}

namespace {
bool trivial_header(const Package& p) {
  return p.identifier.empty() && p.format_version.empty() && p.dependencies.empty() &&
         p.functions.empty() && p.resources.empty();
}
}  // namespace

std::string write_compact_package(const Package& p, const Catalog& catalog) {
  if (p.graphs.size() == 1 && trivial_header(p)) return write_compact_graph(p.graphs[0], catalog);
  Writer w(catalog, {});
  std::string out = "package: " + compact::quote(p.identifier) + "\n";
  if (!p.format_version.empty())
    out += "format_version: " + compact::quote(p.format_version) + "\n";
  if (!p.dependencies.empty()) {
    out += "dependencies:\n";
    for (const auto& d : p.dependencies) {
      out += "- {path: " + compact::quote(d.path);
      if (!d.uid.empty()) out += ", uid: " + compact::quote(d.uid);
      out += "}\n";
    }
  }
  if (!p.resources.empty()) {
    out += "resources:\n";
    for (const auto& r : p.resources) {
      out += "- {identifier: " + compact::quote(r.identifier);
      if (!r.kind.empty()) out += ", kind: " + compact::quote(r.kind);
      if (!r.path.empty()) out += ", path: " + compact::quote(r.path);
      if (r.embedded) out += ", embedded: true";
      out += "}\n";
    }
  }
  if (!p.functions.empty()) {
    out += "functions:\n";
    for (const auto& f : p.functions) {
      std::vector<std::string> parts{"identifier: " + compact::quote(f.identifier),
                                     "type: " + std::string(type_name(f.type))};
      if (!f.inputs.empty()) {
        std::vector<std::string> ins;
        for (const auto& in : f.inputs)
          ins.push_back(compact::quote(in.id) + ": " + w.graph_param_text(in));
        parts.push_back("inputs: {" + join(ins) + "}");
      }
      parts.push_back("body: " + w.function_text(f.body));
      out += "- {" + join(parts) + "}\n";
    }
  }
  for (const auto& g : p.graphs) out += "---\n" + write_compact_graph(g, catalog);
  return out;
}

}  // namespace mm
