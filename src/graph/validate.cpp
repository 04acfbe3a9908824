#include "graph/validate.h"

#include <cmath>
#include <map>
#include <set>

namespace mm {

namespace {

std::string quote(std::string_view s) {
  return "'" + std::string(s) + "'";
}

struct Checker {
  const Graph& g;
  const Catalog& cat;
  Diagnostics diags;
  GraphTypes types;

  void add(Severity sev, const std::string& node, const std::string& field, std::string msg) {
    Diagnostic d;
    d.severity = sev;
    d.graph = g.name;
    d.node = node;
    d.field = field;
    d.message = std::move(msg);
    diags.push_back(std::move(d));
  }
  void err(const std::string& node, const std::string& field, std::string msg) {
    add(Severity::Error, node, field, std::move(msg));
  }
  void warn(const std::string& node, const std::string& field, std::string msg) {
    add(Severity::Warning, node, field, std::move(msg));
  }

  // Type of the output a connection points at; nullopt when unknown.
  std::optional<PortType> source_type(const Connection& c, const std::map<std::string, int>& idx) {
    auto it = idx.find(c.node);
    if (it == idx.end()) return std::nullopt;
    const auto& outs = types.outputs[it->second];
    if (outs.empty()) return std::nullopt;
    const Node& src = g.nodes[it->second];
    const NodeDef* def = node_def(src, cat);
    if (!def) return std::nullopt;
    int oi = c.output.empty() ? 0 : def->output_index(c.output);
    if (oi < 0 || oi >= static_cast<int>(outs.size())) return std::nullopt;
    // A value output carries a value, not an image: any port reads it (a gray one through the
    // mean of its components) and it does not decide a variant node's mode.
    if (oi < static_cast<int>(def->outputs.size()) && def->outputs[oi].value) return std::nullopt;
    return outs[oi];
  }

  void resolve_node(int i, const std::map<std::string, int>& idx, bool report) {
    const Node& n = g.nodes[i];
    const NodeDef* def = node_def(n, cat);
    if (!def) return;
    PortType mode = def->variant_default;
    bool decided = false;
    if (!def->mode_param.empty()) {
      const Value* v = param_value(n, *def, def->mode_param);
      if (v && std::holds_alternative<bool>(*v)) {
        mode = std::get<bool>(*v) ? PortType::Color : PortType::Gray;
        decided = true;
      }
    }
    // Variant inputs: all connected ones must agree with each other (and with the mode param).
    std::string first_slot;
    for (const auto& port : def->inputs) {
      if (port.type != PortType::Variant) continue;
      auto it = n.inputs.find(port.name);
      if (it == n.inputs.end()) continue;
      auto t = source_type(it->second, idx);
      if (!t || *t == PortType::Variant) continue;
      if (!decided) {
        mode = *t;
        decided = true;
        first_slot = port.name;
      } else if (*t != mode && report) {
        std::string why =
            first_slot.empty()
                ? "the node is in " + std::string(port_type_name(mode)) + " mode (parameter " +
                      def->mode_param + ")"
                : "input " + quote(first_slot) + " is " + std::string(port_type_name(mode));
        err(n.id, "inputs." + port.name,
            "gray/color mismatch: " + quote(it->second.node) + " gives " +
                std::string(port_type_name(*t)) + " but " + why);
      }
    }
    types.mode[i] = mode;
    auto& outs = types.outputs[i];
    outs.clear();
    for (const auto& o : def->outputs) outs.push_back(o.type == PortType::Variant ? mode : o.type);
  }

  void check_inputs(int i, const std::map<std::string, int>& idx) {
    const Node& n = g.nodes[i];
    const NodeDef* def = node_def(n, cat);
    if (!def) return;
    for (const auto& [slot, c] : n.inputs) {
      const PortDef* port = def->find_input(slot);
      std::string field = "inputs." + slot;
      if (!port && is_value_slot(slot)) {
        // A value connection: feeds the node's functions, not an image port.
        if (!idx.count(c.node))
          err(n.id, field, "connected to " + quote(c.node) + ", which is not a node of this graph");
        else if (idx.at(c.node) == i)
          err(n.id, field, "node is connected to itself");
        continue;
      }
      if (!port) {
        err(n.id, field, "node type " + quote(n.type) + " has no input " + quote(slot));
        continue;
      }
      auto it = idx.find(c.node);
      if (it == idx.end()) {
        err(n.id, field, "connected to " + quote(c.node) + ", which is not a node of this graph");
        continue;
      }
      if (it->second == i) {
        err(n.id, field, "node is connected to itself");
        continue;
      }
      const Node& src = g.nodes[it->second];
      const NodeDef* sdef = node_def(src, cat);
      if (!sdef) continue;
      if (sdef->outputs.empty()) {
        err(n.id, field, quote(src.id) + " (" + src.type + ") has no output to connect");
        continue;
      }
      if (!c.output.empty() && sdef->output_index(c.output) < 0) {
        std::string names;
        for (const auto& o : sdef->outputs) names += (names.empty() ? "" : ", ") + o.name;
        err(n.id, field,
            quote(src.id) + " (" + src.type + ") has no output " + quote(c.output) +
                " (outputs: " + names + ")");
        continue;
      }
      if (port->type == PortType::Variant || port->type == PortType::Any)
        continue;  // variant: checked in resolve_node; any takes both
      auto t = source_type(c, idx);
      if (t && *t != PortType::Variant && *t != port->type)
        err(n.id, field,
            "gray/color mismatch: input " + quote(slot) + " takes " +
                std::string(port_type_name(port->type)) + " but " + quote(c.node) + " gives " +
                std::string(port_type_name(*t)));
    }
    // Designer renders an open required input as black, with a warning; so does the engine.
    for (const auto& port : def->inputs)
      if (port.required && !n.inputs.count(port.name))
        warn(n.id, "inputs." + port.name,
             "input " + quote(port.name) + " is not connected; it renders as black");
  }

  void check_params(const Node& n, const NodeDef& def) {
    const NodeVersion* version = nullptr;
    if (!n.version.empty() && !n.custom_def) {
      version = def.find_version(n.version);
      if (!version) {
        std::string known;
        for (const auto& v : def.versions) known += (known.empty() ? "" : ", ") + v.id;
        err(n.id, "version",
            "node type " + quote(n.type) + " has no older form " + quote(n.version) +
                (known.empty() ? " (it has none)" : " (its forms: " + known + ")"));
      }
    }
    for (const auto& [name, p] : n.params) {
      const ParamDef* pd = def.find_param(name);
      std::string field = "params." + name;
      // A parameter of the node's older form that has no current equivalent: kept as read.
      if (const ParamMapping* m = version && !pd ? version->from_file(name) : nullptr;
          m && m->kept()) {
        if (!p.function && type_of(p.value) != m->type)
          err(n.id, field,
              "wrong value type " + std::string(type_name(type_of(p.value))) + " (form " +
                  version->id + " keeps it as " + std::string(type_name(m->type)) + ")");
        continue;
      }
      if (!pd) {
        err(n.id, field, "node type " + quote(n.type) + " has no parameter " + quote(name));
        continue;
      }
      Diagnostics local;
      check_param_value(*pd, p.value, local);
      for (auto& d : local) {
        d.graph = g.name;
        d.node = n.id;
        d.field = field;
        diags.push_back(std::move(d));
      }
      if (p.inherit && !pd->inheritable)
        err(n.id, field, "parameter " + quote(name) + " cannot be inherited");
    }
  }

  void check_output_node(const Node& n, std::map<std::string, std::string>& identifiers) {
    auto str = [&](const char* k) -> std::string {
      auto it = n.params.find(k);
      if (it == n.params.end()) return {};
      auto s = std::get_if<std::string>(&it->second.value);
      return s ? *s : std::string{};
    };
    std::string ident = str("identifier");
    if (ident.empty()) err(n.id, "params.identifier", "output node has no identifier");
    // Most outputs of real files carry no usage; they are written by identifier.
    if (str("usage").empty())
      warn(n.id, "params.usage",
           "output node has no usage (baseColor, normal, roughness, metallic, height, ...); it "
           "is written by its identifier");
    if (!ident.empty()) {
      auto [it, fresh] = identifiers.emplace(ident, n.id);
      if (!fresh)
        err(n.id, "params.identifier",
            "output identifier " + quote(ident) + " is also used by node " + quote(it->second));
    }
  }

  void run(const ValidateOptions& opts) {
    const int n = static_cast<int>(g.nodes.size());
    types.outputs.assign(n, {});
    types.mode.assign(n, PortType::Color);
    std::map<std::string, int> idx;
    for (int i = 0; i < n; ++i) {
      const Node& node = g.nodes[i];
      if (node.id.empty()) err("#" + std::to_string(i), "id", "node without an id");
      auto [it, fresh] = idx.emplace(node.id, i);
      if (!fresh)
        err(node.id, "id", "duplicate node id (also node #" + std::to_string(it->second) + ")");
      const NodeDef* def = node_def(node, cat);
      if (!def) {
        err(node.id, "type", "unknown node type " + quote(node.type));
        continue;
      }
      check_params(node, *def);
    }
    std::set<std::string> pids;
    for (const auto& p : g.params) {
      if (!pids.insert(p.id).second)
        err("", "params." + p.id, "exposed parameter " + quote(p.id) + " is defined twice");
      if (p.id.empty()) err("", "params", "exposed parameter without an identifier");
      if (type_of(p.default_value) != p.type)
        err("", "params." + p.id,
            "default value is " + describe(p.default_value) + ", expected " +
                std::string(type_name(p.type)));
    }
    std::vector<std::string> cycle;
    auto order = topological_order(g, &cycle);
    if (!order) {
      std::string path;
      for (const auto& c : cycle) path += c + " -> ";
      if (!cycle.empty()) path += cycle.front();
      err(cycle.empty() ? "" : cycle.front(), "inputs", "cycle: " + path);
      order.emplace();
      for (int i = 0; i < n; ++i) order->push_back(i);
    }
    for (int i : *order) resolve_node(i, idx, true);
    for (int i = 0; i < n; ++i) check_inputs(i, idx);
    std::map<std::string, std::string> identifiers;
    int outputs = 0;
    for (const auto& node : g.nodes)
      if (node.type == "output") {
        ++outputs;
        check_output_node(node, identifiers);
      }
    if (outputs == 0 && opts.require_outputs) err("", "outputs", "graph has no output node");
  }
};

}  // namespace

void check_param_value(const ParamDef& def, const Value& v, Diagnostics& out) {
  auto add = [&](Severity s, std::string msg) {
    Diagnostic d;
    d.severity = s;
    d.message = std::move(msg);
    out.push_back(std::move(d));
  };
  if (type_of(v) != def.type) {
    add(Severity::Error,
        "wrong value type: got " + describe(v) + ", expected " +
            (def.is_enum() ? std::string("enum") : std::string(type_name(def.type))));
    return;
  }
  if (def.is_enum()) {
    int x = std::get<int32_t>(v);
    if (!def.enum_label(x)) {
      std::string labels;
      for (const auto& l : def.enum_labels) labels += (labels.empty() ? "" : ", ") + l;
      add(Severity::Error, "value " + std::to_string(x) + " is not one of " + labels);
    }
    return;
  }
  int n = component_count(def.type);
  for (int i = 0; i < n; ++i) {
    double c = component(v, i);
    if (!std::isfinite(c)) {
      add(Severity::Error, "value is not a finite number: " + describe(v));
      return;
    }
    if ((def.hard_min && c < *def.hard_min) || (def.hard_max && c > *def.hard_max)) {
      add(Severity::Error, "value " + describe(v) + " is outside the allowed range [" +
                               (def.hard_min ? format_float(float(*def.hard_min)) : "-inf") + ", " +
                               (def.hard_max ? format_float(float(*def.hard_max)) : "inf") + "]");
      return;
    }
  }
  for (int i = 0; i < n; ++i) {
    double c = component(v, i);
    if ((def.min && c < *def.min) || (def.max && c > *def.max)) {
      add(Severity::Warning, "value " + describe(v) + " is outside the usual range [" +
                                 format_float(float(def.min.value_or(c))) + ", " +
                                 format_float(float(def.max.value_or(c))) + "]");
      return;
    }
  }
  if (const auto* grad = std::get_if<Gradient>(&v)) {
    for (const auto& k : *grad)
      for (float f : k.color)
        if (!std::isfinite(f) || !std::isfinite(k.position)) {
          add(Severity::Error, "gradient key is not finite");
          return;
        }
  }
  if (const auto* curve = std::get_if<Curve>(&v)) {
    for (const auto& k : *curve)
      if (!std::isfinite(k.position[0]) || !std::isfinite(k.position[1]) ||
          !std::isfinite(k.left[0]) || !std::isfinite(k.left[1]) || !std::isfinite(k.right[0]) ||
          !std::isfinite(k.right[1])) {
        add(Severity::Error, "curve key is not finite");
        return;
      }
  }
}

Diagnostics validate(const Graph& g, const Catalog& catalog, GraphTypes* types,
                     const ValidateOptions& opts) {
  Checker c{g, catalog, {}, {}};
  c.run(opts);
  if (types) *types = std::move(c.types);
  return std::move(c.diags);
}

GraphTypes infer_types(const Graph& g, const Catalog& catalog) {
  Checker c{g, catalog, {}, {}};
  const int n = static_cast<int>(g.nodes.size());
  c.types.outputs.assign(n, {});
  c.types.mode.assign(n, PortType::Color);
  std::map<std::string, int> idx;
  for (int i = 0; i < n; ++i) idx.emplace(g.nodes[i].id, i);
  auto order = topological_order(g);
  if (!order) {
    order.emplace();
    for (int i = 0; i < n; ++i) order->push_back(i);
  }
  for (int i : *order) c.resolve_node(i, idx, false);
  return std::move(c.types);
}

}  // namespace mm
