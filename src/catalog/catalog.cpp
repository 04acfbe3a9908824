#include "catalog/catalog.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>

#include "catalog/catalog_data.h"

namespace mm {

std::string_view port_type_name(PortType t) {
  switch (t) {
    case PortType::Gray:
      return "gray";
    case PortType::Color:
      return "color";
    case PortType::Variant:
      return "variant";
    case PortType::Any:
      return "any";
  }
  return "?";
}

std::string_view node_kind_name(NodeKind k) {
  switch (k) {
    case NodeKind::Atomic:
      return "atomic";
    case NodeKind::Library:
      return "library";
    case NodeKind::Input:
      return "input";
    case NodeKind::Output:
      return "output";
  }
  return "?";
}

std::string_view generate_name(Generate g) {
  switch (g) {
    case Generate::Yes:
      return "yes";
    case Generate::Allowed:
      return "allowed";
    case Generate::No:
      return "no";
  }
  return "?";
}

std::optional<int> ParamDef::enum_value(std::string_view label) const {
  for (size_t i = 0; i < enum_labels.size(); ++i)
    if (enum_labels[i] == label) return enum_values.empty() ? static_cast<int>(i) : enum_values[i];
  return std::nullopt;
}

const std::string* ParamDef::enum_label(int v) const {
  if (enum_values.empty()) {
    if (v >= 0 && v < static_cast<int>(enum_labels.size())) return &enum_labels[v];
    return nullptr;
  }
  for (size_t i = 0; i < enum_values.size(); ++i)
    if (enum_values[i] == v) return &enum_labels[i];
  return nullptr;
}

const ParamDef* NodeDef::find_param(std::string_view n) const {
  for (const auto& p : params)
    if (p.name == n) return &p;
  return nullptr;
}
const PortDef* NodeDef::find_input(std::string_view n) const {
  for (const auto& p : inputs)
    if (p.name == n) return &p;
  return nullptr;
}
const PortDef* NodeDef::find_output(std::string_view n) const {
  for (const auto& p : outputs)
    if (p.name == n) return &p;
  return nullptr;
}
const ParamDef* NodeDef::find_param_or_alias(std::string_view n) const {
  if (const ParamDef* p = find_param(n)) return p;
  for (const auto& p : params)
    if (std::find(p.aliases.begin(), p.aliases.end(), n) != p.aliases.end()) return &p;
  return nullptr;
}
const PortDef* NodeDef::find_output_or_alias(std::string_view n) const {
  if (const PortDef* p = find_output(n)) return p;
  for (const auto& p : outputs)
    if (std::find(p.aliases.begin(), p.aliases.end(), n) != p.aliases.end()) return &p;
  return nullptr;
}
const PortDef* NodeDef::find_input_or_alias(std::string_view n) const {
  if (const PortDef* p = find_input(n)) return p;
  for (const auto& p : inputs)
    if (std::find(p.aliases.begin(), p.aliases.end(), n) != p.aliases.end()) return &p;
  return nullptr;
}
int NodeDef::input_index(std::string_view n) const {
  for (size_t i = 0; i < inputs.size(); ++i)
    if (inputs[i].name == n) return static_cast<int>(i);
  return -1;
}
int NodeDef::output_index(std::string_view n) const {
  for (size_t i = 0; i < outputs.size(); ++i)
    if (outputs[i].name == n) return static_cast<int>(i);
  return -1;
}
const PortDef* NodeDef::primary_input() const {
  for (const auto& p : inputs)
    if (p.primary) return &p;
  return inputs.empty() ? nullptr : &inputs.front();
}

const NodeVersion* NodeDef::find_version(std::string_view id) const {
  for (const auto& v : versions)
    if (v.id == id) return &v;
  return nullptr;
}

const ParamMapping* NodeVersion::from_file(std::string_view file_name) const {
  for (const auto& m : params)
    if (m.file_name == file_name) return &m;
  return nullptr;
}

const ParamMapping* NodeVersion::to_current(std::string_view name) const {
  for (const auto& m : params)
    if (!m.to.empty() && m.to == name) return &m;
  return nullptr;
}

namespace {
// Is `current` reached through a rename of `names` (then its own name is not the file's)?
bool renamed_to(const std::map<std::string, std::string>& names, std::string_view current) {
  for (const auto& [from, to] : names)
    if (to == current && from != current) return true;
  return false;
}
}  // namespace

std::optional<std::string> NodeVersion::output_from_file(std::string_view file_name,
                                                         const NodeDef& def) const {
  if (auto it = outputs.find(std::string(file_name)); it != outputs.end()) return it->second;
  if (!exclusive && !renamed_to(outputs, file_name))
    if (const PortDef* p = def.find_output_or_alias(file_name)) return p->name;
  return std::nullopt;
}

std::string NodeVersion::output_to_file(std::string_view current) const {
  for (const auto& [from, to] : outputs)
    if (to == current) return from;
  return std::string(current);
}

std::optional<std::string> NodeVersion::input_from_file(std::string_view file_slot,
                                                        const NodeDef& def) const {
  if (auto it = inputs.find(std::string(file_slot)); it != inputs.end()) return it->second;
  if (!exclusive && !renamed_to(inputs, file_slot))
    if (const PortDef* p = def.find_input_or_alias(file_slot)) return p->name;
  return std::nullopt;
}

std::string NodeVersion::input_to_file(std::string_view current) const {
  for (const auto& [from, to] : inputs)
    if (to == current) return from;
  return std::string(current);
}

const NodeDef* Catalog::find(std::string_view name) const {
  auto it = by_name_.find(name);
  return it == by_name_.end() ? nullptr : nodes_[it->second].get();
}

const NodeDef* Catalog::find_atomic(std::string_view filter) const {
  for (const auto& n : nodes_)
    if (n->kind == NodeKind::Atomic && n->sbs_filter == filter) return n.get();
  return nullptr;
}

const NodeDef* Catalog::find_library(std::string_view graph) const {
  for (const auto& n : nodes_)
    if (n->kind == NodeKind::Library && n->sbs_graph == graph) return n.get();
  return nullptr;
}

void Catalog::add(NodeDef def) {
  auto it = by_name_.find(def.name);
  auto ptr = std::make_shared<const NodeDef>(std::move(def));
  if (it != by_name_.end()) {
    nodes_[it->second] = ptr;
  } else {
    by_name_.emplace(ptr->name, nodes_.size());
    nodes_.push_back(ptr);
  }
}

// ---------------------------------------------------------------------------------------------
// YAML loading

namespace {

struct Loader {
  Diagnostics diags;
  std::string file;
  std::string node;

  void error(const std::string& field, const std::string& msg, const YAML::Node& where) {
    Diagnostic d;
    d.file = file;
    if (where.IsDefined() && where.Mark().line >= 0)
      d.file += ":" + std::to_string(where.Mark().line + 1);
    d.node = node;
    d.field = field;
    d.message = msg;
    diags.push_back(std::move(d));
  }

  std::optional<PortType> port_type(const std::string& s) {
    if (s == "gray") return PortType::Gray;
    if (s == "color") return PortType::Color;
    if (s == "variant") return PortType::Variant;
    if (s == "any") return PortType::Any;
    return std::nullopt;
  }

  std::optional<Value> parse_value(const YAML::Node& y, ValueType t, const ParamDef& p,
                                   const std::string& field) {
    try {
      switch (t) {
        case ValueType::Bool:
          return y.as<bool>();
        case ValueType::Int:
          if (p.is_enum() && y.IsScalar()) {
            auto s = y.as<std::string>();
            if (auto v = p.enum_value(s)) return int32_t{*v};
          }
          return y.as<int32_t>();
        case ValueType::Float:
          return y.as<float>();
        case ValueType::String:
          return y.as<std::string>();
        case ValueType::Gradient: {
          Gradient g;
          for (const auto& k : y) {
            GradientKey key;
            key.position = k[0].as<float>();
            auto c = k[1];
            for (int i = 0; i < 4; ++i) key.color[i] = c[i].as<float>();
            if (k.size() > 2) key.midpoint = k[2].as<float>();
            g.push_back(key);
          }
          return g;
        }
        case ValueType::Curve: {
          Curve c;
          for (const auto& k : y) {
            CurveKey key;
            key.position = {k[0].as<float>(), k[1].as<float>()};
            key.left = key.right = key.position;
            c.push_back(key);
          }
          return c;
        }
        default: {
          int n = component_count(t);
          if (!y.IsSequence() || static_cast<int>(y.size()) != n) {
            error(field,
                  "expected a list of " + std::to_string(n) + " numbers for " +
                      std::string(type_name(t)),
                  y);
            return std::nullopt;
          }
          if (is_int_type(t)) {
            Int4 v{};
            for (int i = 0; i < n; ++i) v[i] = y[i].as<int32_t>();
            return convert_value(v, t);
          }
          Float4 v{};
          for (int i = 0; i < n; ++i) v[i] = y[i].as<float>();
          return convert_value(v, t);
        }
      }
    } catch (const YAML::Exception& e) {
      error(field, std::string("bad value for type ") + std::string(type_name(t)) + ": " + e.msg,
            y);
    }
    return std::nullopt;
  }

  void parse_aliases(const YAML::Node& y, std::vector<std::string>& out, const std::string& field) {
    auto a = y["aliases"];
    if (!a) return;
    if (!a.IsSequence()) {
      error(field + ".aliases", "aliases must be a list of former names", a);
      return;
    }
    for (const auto& n : a) out.push_back(n.as<std::string>());
  }

  std::optional<ParamDef> parse_param(const YAML::Node& y, bool common) {
    ParamDef p;
    p.common = common;
    if (!y.IsMap()) {
      error("params", "a parameter must be a map", y);
      return std::nullopt;
    }
    if (!y["name"]) {
      error("params", "parameter without a name", y);
      return std::nullopt;
    }
    p.name = y["name"].as<std::string>();
    std::string field = "params." + p.name;
    std::string type = y["type"] ? y["type"].as<std::string>() : "";
    if (y["enum"]) {
      for (const auto& l : y["enum"]) p.enum_labels.push_back(l.as<std::string>());
      if (y["enum_values"])
        for (const auto& v : y["enum_values"]) p.enum_values.push_back(v.as<int>());
      if (!p.enum_values.empty() && p.enum_values.size() != p.enum_labels.size())
        error(field, "enum_values must have one value per enum label", y);
      if (type.empty() || type == "enum") type = "int";
    }
    auto t = parse_type_name(type);
    if (!t) {
      error(field, "unknown type '" + type + "'", y);
      return std::nullopt;
    }
    p.type = *t;
    if (y["gray_type"]) {
      auto gt = parse_type_name(y["gray_type"].as<std::string>());
      if (!gt || component_count(*gt) != 1 || component_count(p.type) < 2)
        error(field + ".gray_type", "gray_type must be a one-component type of a vector parameter",
              y);
      else
        p.gray_type = *gt;
    }
    if (y["min"]) p.min = y["min"].as<double>();
    if (y["max"]) p.max = y["max"].as<double>();
    if (y["hard_min"]) p.hard_min = y["hard_min"].as<double>();
    if (y["hard_max"]) p.hard_max = y["hard_max"].as<double>();
    if (y["doc"]) p.doc = y["doc"].as<std::string>();
    parse_aliases(y, p.aliases, field);
    if (y["inherit"]) {
      auto s = y["inherit"].as<std::string>();
      p.inheritable = true;
      if (s == "absolute")
        p.default_inherit = Inherit::Absolute;
      else if (s == "relative_to_parent")
        p.default_inherit = Inherit::RelativeToParent;
      else if (s == "relative_to_input")
        p.default_inherit = Inherit::RelativeToInput;
      else
        error(field, "unknown inherit mode '" + s + "'", y);
    }
    if (y["default"]) {
      auto v = parse_value(y["default"], p.type, p, field + ".default");
      if (!v) return std::nullopt;
      p.default_value = *v;
    } else {
      p.default_value = zero_value(p.type);
    }
    if (p.is_enum()) {
      int v = std::get<int32_t>(p.default_value);
      if (!p.enum_label(v)) error(field, "default is not one of the enum values", y);
    }
    return p;
  }

  void parse_ports(const YAML::Node& y, std::vector<PortDef>& out, const std::string& field) {
    if (!y) return;
    for (const auto& e : y) {
      PortDef port;
      if (!e["name"]) {
        error(field, "port without a name", e);
        continue;
      }
      port.name = e["name"].as<std::string>();
      auto ts = e["type"] ? e["type"].as<std::string>() : "variant";
      auto t = port_type(ts);
      if (!t)
        error(field + "." + port.name, "unknown port type '" + ts + "'", e);
      else
        port.type = *t;
      port.primary = e["primary"] && e["primary"].as<bool>();
      port.required = e["required"] && e["required"].as<bool>();
      port.value = e["value"] && e["value"].as<bool>();
      if (port.value && field != "outputs")
        error(field + "." + port.name, "'value' marks outputs only", e);
      if (e["doc"]) port.doc = e["doc"].as<std::string>();
      parse_aliases(e, port.aliases, field + "." + port.name);
      if (port.type == PortType::Any && field == "outputs")
        error(field + "." + port.name, "port type 'any' is for inputs only", e);
      out.push_back(port);
    }
  }

  std::optional<NodeDef> parse_node(const YAML::Node& y, const std::vector<ParamDef>& common) {
    NodeDef d;
    node.clear();
    if (!y["name"]) {
      error("name", "node entry without a name", y);
      return std::nullopt;
    }
    d.name = y["name"].as<std::string>();
    node = d.name;
    std::string kind = y["kind"] ? y["kind"].as<std::string>() : "";
    if (kind == "atomic")
      d.kind = NodeKind::Atomic;
    else if (kind == "library")
      d.kind = NodeKind::Library;
    else if (kind == "input")
      d.kind = NodeKind::Input;
    else if (kind == "output")
      d.kind = NodeKind::Output;
    else
      error("kind", "unknown kind '" + kind + "' (atomic, library, input, output)", y);
    if (y["label"]) d.label = y["label"].as<std::string>();
    if (y["doc"])
      d.doc = y["doc"].as<std::string>();
    else
      error("doc", "every node needs a one-line doc", y);
    if (y["category"]) d.category = y["category"].as<std::string>();
    if (y["filter"]) d.sbs_filter = y["filter"].as<std::string>();
    if (y["package"]) d.sbs_package = y["package"].as<std::string>();
    if (y["graph"]) d.sbs_graph = y["graph"].as<std::string>();
    if (d.kind == NodeKind::Atomic && d.sbs_filter.empty())
      error("filter", "atomic node needs its Substance filter id", y);
    if (d.kind == NodeKind::Library && (d.sbs_package.empty() || d.sbs_graph.empty()))
      error("package", "library node needs its sbs:// package and graph identifier", y);
    if (y["note"]) d.implementation_note = y["note"].as<std::string>();
    parse_generate(y, d);
    if (auto m = y["mode"]) {
      if (m["param"]) d.mode_param = m["param"].as<std::string>();
      if (m["default"]) {
        auto t = port_type(m["default"].as<std::string>());
        if (t && *t != PortType::Variant)
          d.variant_default = *t;
        else
          error("mode.default", "must be gray or color", m);
      }
    }
    parse_ports(y["inputs"], d.inputs, "inputs");
    parse_ports(y["outputs"], d.outputs, "outputs");
    if (y["params"]) {
      for (const auto& p : y["params"])
        if (auto pd = parse_param(p, false)) d.params.push_back(std::move(*pd));
    }
    bool with_common = !y["common"] || y["common"].as<bool>();
    if (with_common)
      for (const auto& c : common)
        if (!d.find_param(c.name)) d.params.push_back(c);
    if (!d.mode_param.empty()) {
      const ParamDef* mp = d.find_param(d.mode_param);
      if (!mp || mp->type != ValueType::Bool)
        error("mode.param", "mode parameter '" + d.mode_param + "' must be a bool parameter", y);
    }
    // Duplicate names.
    for (size_t i = 0; i < d.params.size(); ++i)
      for (size_t j = i + 1; j < d.params.size(); ++j)
        if (d.params[i].name == d.params[j].name)
          error("params", "duplicate parameter '" + d.params[i].name + "'", y);
    // An alias must not shadow a current name (the reader would bind it ambiguously).
    for (const auto& p : d.params)
      for (const auto& a : p.aliases)
        if (d.find_param(a))
          error("params." + p.name + ".aliases", "alias '" + a + "' is also a parameter name", y);
    for (const auto& o : d.outputs)
      for (const auto& a : o.aliases)
        if (d.find_output(a))
          error("outputs." + o.name + ".aliases", "alias '" + a + "' is also an output name", y);
    for (const auto& in : d.inputs)
      for (const auto& a : in.aliases)
        if (d.find_input(a))
          error("inputs." + in.name + ".aliases", "alias '" + a + "' is also an input name", y);
    if (y["versions"]) parse_versions(y["versions"], d);
    return d;
  }

  // `generate: yes | allowed | no` (catalog.h, Generate). YAML reads a plain yes/no as a bool,
  // so the field is compared as written.
  void parse_generate(const YAML::Node& y, NodeDef& d) {
    if (auto g = y["generate"]) {
      const std::string s = g.IsScalar() ? g.Scalar() : "";
      if (s == "yes" || s == "true")
        d.generate = Generate::Yes;
      else if (s == "allowed")
        d.generate = Generate::Allowed;
      else if (s == "no" || s == "false")
        d.generate = Generate::No;
      else
        error("generate", "generate is yes, allowed or no (got '" + s + "')", g);
    }
    if (d.kind == NodeKind::Input && d.generate != Generate::No)
      error("generate", "a graph input is never generated: it needs `generate: no`", y);
  }

  // The `versions:` block of docs/catalog_versions.md; every rule there is checked here.
  void parse_versions(const YAML::Node& list, NodeDef& d) {
    if (!list.IsSequence()) {
      error("versions", "versions must be a list", list);
      return;
    }
    if (d.kind != NodeKind::Library) error("versions", "only library nodes have versions", list);
    for (const auto& y : list) {
      NodeVersion v;
      v.id = y["id"] ? y["id"].as<std::string>() : "";
      const std::string field = "versions." + (v.id.empty() ? std::string("?") : v.id);
      if (v.id.empty()) error("versions", "a version needs an id", y);
      if (d.find_version(v.id)) error(field, "version id '" + v.id + "' is used twice", y);
      v.package = y["package"] ? y["package"].as<std::string>() : "";
      if (v.package.rfind("sbs://", 0) != 0)
        error(field + ".package", "a version's package is an sbs:// path", y);
      v.graph = y["graph"] ? y["graph"].as<std::string>() : d.sbs_graph;
      if (y["source"]) v.source = y["source"].as<std::string>();
      if (v.source.empty()) error(field + ".source", "every version names its source", y);
      if (y["exclusive"]) v.exclusive = y["exclusive"].as<bool>();
      auto names = [&](const char* key, std::map<std::string, std::string>& out, bool outputs) {
        auto m = y[key];
        if (!m) return;
        if (!m.IsMap()) {
          error(field + "." + key, std::string(key) + " must map file names to current names", m);
          return;
        }
        std::set<std::string> targets;
        for (const auto& kv : m) {
          const std::string from = kv.first.as<std::string>();
          const std::string to = kv.second.IsNull() ? "" : kv.second.as<std::string>();
          if (to.empty() && !outputs)
            error(field + "." + key + "." + from, "an input needs a current name", m);
          if (!to.empty() && !(outputs ? d.find_output(to) : d.find_input(to)))
            error(field + "." + key + "." + from,
                  "'" + to + "' is not " + (outputs ? "an output" : "an input") + " of " + d.name,
                  m);
          if (!to.empty() && !targets.insert(to).second)
            error(field + "." + key + "." + from, "'" + to + "' is reached by two names", m);
          out[from] = to;
        }
      };
      names("outputs", v.outputs, true);
      names("inputs", v.inputs, false);
      std::set<std::string> targets;
      if (auto ps = y["params"]) {
        for (const auto& kv : ps) {
          ParamMapping m;
          m.file_name = kv.first.as<std::string>();
          const std::string pf = field + ".params." + m.file_name;
          const YAML::Node& e = kv.second;
          if (e.IsScalar()) {
            m.to = e.as<std::string>();
          } else if (e.IsMap()) {
            if (e["to"]) m.to = e["to"].as<std::string>();
            if (e["scale"]) m.scale = e["scale"].as<double>();
            if (e["offset"]) m.offset = e["offset"].as<double>();
            if (e["splat"]) m.splat = e["splat"].as<bool>();
            if (e["component"]) m.component = e["component"].as<int>();
            if (e["ignored"]) m.ignored = e["ignored"].as<std::string>();
            if (e["enum"]) {
              if (!e["enum"].IsMap()) error(pf + ".enum", "enum maps file values to labels", e);
              for (const auto& ev : e["enum"])
                m.enum_map[ev.first.as<int>()] = ev.second.as<std::string>();
            }
            if (e["type"]) {
              auto t = parse_type_name(e["type"].as<std::string>());
              if (!t)
                error(pf + ".type", "unknown type '" + e["type"].as<std::string>() + "'", e);
              else
                m.type = *t;
            }
          } else {
            error(pf, "a parameter maps to a current name or to a map", e);
            continue;
          }
          const ParamDef* cur = m.to.empty() ? nullptr : d.find_param(m.to);
          if (m.to.empty() && m.ignored.empty())
            error(pf, "a parameter needs `to` or `ignored` (why it has no effect)", e);
          if (!m.to.empty() && !cur) error(pf, "'" + m.to + "' is not a parameter of " + d.name, e);
          if (!m.to.empty() && !targets.insert(m.to).second)
            error(pf, "'" + m.to + "' is reached by two names", e);
          if (m.scale == 0) error(pf + ".scale", "scale must not be 0 (the writer inverts it)", e);
          if (cur && !m.enum_map.empty()) {
            if (!cur->is_enum()) error(pf + ".enum", "'" + m.to + "' is not an enum", e);
            for (const auto& [fv, label] : m.enum_map)
              if (cur->is_enum() && !cur->enum_value(label))
                error(pf + ".enum", "'" + label + "' is not a label of '" + m.to + "'", e);
          }
          if (cur && m.splat && component_count(cur->type) < 2)
            error(pf + ".splat", "splat needs a vector parameter", e);
          if (cur && m.component >= 0) {
            if (component_count(cur->type) != 1)
              error(pf + ".component", "component feeds a one-component parameter", e);
            if (!e["type"] || m.component >= component_count(m.type))
              error(pf + ".type", "component needs the file's vector type", e);
          }
          if (m.kept()) {
            if (!e["type"] && m.to.empty())
              error(pf + ".type", "a kept parameter gives its type", e);
            ParamDef shape;
            shape.type = m.type;
            if (e["default"]) {
              if (auto dv = parse_value(e["default"], m.type, shape, pf + ".default"))
                m.default_value = *dv;
            } else {
              m.default_value = zero_value(m.type);
            }
            if (d.find_param(m.file_name) && m.to != m.file_name)
              error(pf, "a kept parameter must not be named like a current one", e);
          }
          v.params.push_back(std::move(m));
        }
      }
      if (auto ds = y["defaults"]) {
        for (const auto& kv : ds) {
          const std::string name = kv.first.as<std::string>();
          const ParamDef* cur = d.find_param(name);
          if (!cur) {
            error(field + ".defaults." + name, "'" + name + "' is not a parameter of " + d.name,
                  ds);
            continue;
          }
          if (auto dv = parse_value(kv.second, cur->type, *cur, field + ".defaults." + name))
            v.defaults[name] = *dv;
        }
      }
      const bool renames = !v.outputs.empty() || !v.inputs.empty() || !v.params.empty() ||
                           !v.defaults.empty() || v.exclusive;
      if (v.package == d.sbs_package && v.graph == d.sbs_graph && !renames)
        error(field, "a version with the entry's own package and graph must change some name", y);
      d.versions.push_back(std::move(v));
    }
  }
};

}  // namespace

Catalog Catalog::from_yaml(const std::vector<std::pair<std::string, std::string>>& files) {
  Catalog cat;
  Loader L;
  std::vector<std::pair<std::string, YAML::Node>> docs;
  for (const auto& [name, text] : files) {
    L.file = name;
    try {
      for (auto& doc : YAML::LoadAll(text)) docs.emplace_back(name, doc);
    } catch (const YAML::Exception& e) {
      L.error("", "malformed YAML: " + e.msg, YAML::Node());
    }
  }
  // Common parameters first: every node gets them.
  for (auto& [name, doc] : docs) {
    if (!doc.IsMap() || !doc["common_params"]) continue;
    L.file = name;
    L.node.clear();
    for (const auto& p : doc["common_params"])
      if (auto pd = L.parse_param(p, true)) cat.common_.push_back(std::move(*pd));
  }
  for (auto& [name, doc] : docs) {
    L.file = name;
    try {
      std::vector<YAML::Node> entries;
      if (doc.IsSequence())
        for (const auto& e : doc) entries.push_back(e);
      else if (doc.IsMap() && doc["nodes"])
        for (const auto& e : doc["nodes"]) entries.push_back(e);
      else if (doc.IsMap() && doc["name"])
        entries.push_back(doc);
      for (const auto& e : entries) {
        auto def = L.parse_node(e, cat.common_);
        if (!def) continue;
        if (cat.find(def->name)) {
          L.error("name", "node '" + def->name + "' is defined twice", e);
          continue;
        }
        cat.add(std::move(*def));
      }
    } catch (const YAML::Exception& e) {
      L.error("", "bad catalog entry: " + e.msg, YAML::Node());
    }
  }
  if (has_errors(L.diags)) {
    Diagnostic d;
    d.file = "catalog";
    d.message = "invalid catalog:\n" + to_string(L.diags);
    throw UserError(d);
  }
  return cat;
}

const Catalog& Catalog::builtin() {
  static const Catalog cat = [] {
    std::vector<std::pair<std::string, std::string>> files;
    for (const auto& f : embedded_catalog_files()) files.emplace_back(f.name, f.text);
    return from_yaml(files);
  }();
  return cat;
}

// ---------------------------------------------------------------------------------------------
// JSON

namespace {
nlohmann::json value_json(const Value& v) {
  return std::visit(
      [](const auto& x) -> nlohmann::json {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, Gradient>) {
          nlohmann::json a = nlohmann::json::array();
          for (const auto& k : x) a.push_back({k.position, k.color, k.midpoint});
          return a;
        } else if constexpr (std::is_same_v<T, Curve>) {
          nlohmann::json a = nlohmann::json::array();
          for (const auto& k : x) a.push_back({k.position[0], k.position[1]});
          return a;
        } else {
          return x;
        }
      },
      v);
}
}  // namespace

std::string catalog_to_json(const Catalog& c) {
  nlohmann::json out;
  out["common_params"] = nlohmann::json::array();
  auto param_json = [](const ParamDef& p) {
    nlohmann::json j;
    j["name"] = p.name;
    j["type"] = p.is_enum() ? "enum" : std::string(type_name(p.type));
    if (p.is_enum()) {
      j["enum"] = p.enum_labels;
      if (!p.enum_values.empty()) j["enum_values"] = p.enum_values;
      const std::string* l = p.enum_label(std::get<int32_t>(p.default_value));
      j["default"] = l ? *l : "";
    } else {
      j["default"] = value_json(p.default_value);
    }
    if (p.min) j["min"] = *p.min;
    if (p.max) j["max"] = *p.max;
    if (p.hard_min) j["hard_min"] = *p.hard_min;
    if (p.hard_max) j["hard_max"] = *p.hard_max;
    if (!p.doc.empty()) j["doc"] = p.doc;
    if (!p.aliases.empty()) j["aliases"] = p.aliases;
    if (p.gray_type) j["gray_type"] = std::string(type_name(*p.gray_type));
    return j;
  };
  for (const auto& p : c.common_params()) out["common_params"].push_back(param_json(p));
  nlohmann::json nodes = nlohmann::json::array();
  for (const auto& n : c.nodes()) {
    nlohmann::json j;
    j["name"] = n->name;
    j["kind"] = node_kind_name(n->kind);
    j["label"] = n->label;
    j["doc"] = n->doc;
    if (!n->category.empty()) j["category"] = n->category;
    if (!n->sbs_filter.empty()) j["filter"] = n->sbs_filter;
    if (!n->sbs_package.empty()) j["package"] = n->sbs_package;
    if (!n->sbs_graph.empty()) j["graph"] = n->sbs_graph;
    auto ports = [](const std::vector<PortDef>& ps) {
      nlohmann::json a = nlohmann::json::array();
      for (const auto& p : ps) {
        nlohmann::json pj{{"name", p.name}, {"type", port_type_name(p.type)}};
        if (p.primary) pj["primary"] = true;
        if (p.required) pj["required"] = true;
        if (p.value) pj["value"] = true;
        if (!p.doc.empty()) pj["doc"] = p.doc;
        if (!p.aliases.empty()) pj["aliases"] = p.aliases;
        a.push_back(pj);
      }
      return a;
    };
    j["inputs"] = ports(n->inputs);
    j["outputs"] = ports(n->outputs);
    j["params"] = nlohmann::json::array();
    for (const auto& p : n->params)
      if (!p.common) j["params"].push_back(param_json(p));
    if (!n->mode_param.empty()) j["mode_param"] = n->mode_param;
    if (!n->implementation_note.empty()) j["note"] = n->implementation_note;
    if (n->generate != Generate::Yes) j["generate"] = generate_name(n->generate);
    nodes.push_back(j);
  }
  out["nodes"] = nodes;
  return out.dump(2);
}

}  // namespace mm
