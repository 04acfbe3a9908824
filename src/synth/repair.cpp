#include "synth/repair.h"

#include <map>
#include <optional>
#include <set>

namespace mm {

const char* repair_kind_name(RepairKind k) {
  switch (k) {
    case RepairKind::DropParam:
      return "drop_param";
    case RepairKind::GrayConversion:
      return "gray_conversion";
    case RepairKind::GradientMap:
      return "gradient_map";
  }
  return "drop_param";
}

bool RepairResult::repaired_by_deletion() const {
  for (const auto& r : records)
    if (r.kind == RepairKind::DropParam) return true;
  return false;
}

bool RepairResult::repaired_by_conversion() const {
  for (const auto& r : records)
    if (r.kind != RepairKind::DropParam) return true;
  return false;
}

namespace {

// Resolved type of the output `c` points at in `graph`; nullopt when it cannot be known (the
// checks reject a dangling reference or a missing output later).
std::optional<PortType> source_type(const Graph& graph, const GraphTypes& types,
                                    const Connection& c, const Catalog& catalog) {
  int si = graph.index_of(c.node);
  if (si < 0 || si >= static_cast<int>(types.outputs.size())) return std::nullopt;
  const NodeDef* sdef = node_def(graph.nodes[si], catalog);
  if (!sdef) return std::nullopt;
  int oi = c.output.empty() ? 0 : sdef->output_index(c.output);
  const auto& outs = types.outputs[si];
  if (oi < 0 || oi >= static_cast<int>(outs.size())) return std::nullopt;
  if (outs[oi] != PortType::Gray && outs[oi] != PortType::Color) return std::nullopt;
  return outs[oi];
}

}  // namespace

std::vector<RepairRecord> refused_param_records(const std::vector<Diagnostic>& refused) {
  std::vector<RepairRecord> out;
  for (const Diagnostic& d : refused)
    out.push_back({RepairKind::DropParam, d.field, d.message, {}});
  return out;
}

RepairResult repair_node(const Graph& graph, const GraphTypes& types, Node node,
                         const Catalog& catalog) {
  RepairResult res;
  const NodeDef* def = node_def(node, catalog);
  if (!def) {
    res.node = std::move(node);
    return res;
  }

  // 1. Parameters the type lacks, or whose value does not fit the definition: back to default.
  for (auto it = node.params.begin(); it != node.params.end();) {
    const ParamDef* pd = def->find_param(it->first);
    std::string why;
    if (!pd) {
      why = "node type '" + node.type + "' has no parameter '" + it->first + "'";
    } else {
      Diagnostics local;
      check_param_value(*pd, it->second.value, local);
      for (const auto& d : local)
        if (d.severity == Severity::Error) {
          why = d.message;
          break;
        }
    }
    if (why.empty()) {
      ++it;
      continue;
    }
    res.records.push_back({RepairKind::DropParam, "params." + it->first, why, {}});
    it = node.params.erase(it);
  }

  // 2. The node's mode: its mode parameter, else the first connected variant input that has a
  //    known type (validate() resolves it the same way), else the type's default.
  PortType mode = def->variant_default;
  bool decided = false;
  if (!def->mode_param.empty()) {
    const Value* v = param_value(node, *def, def->mode_param);
    if (v && std::holds_alternative<bool>(*v)) {
      mode = std::get<bool>(*v) ? PortType::Color : PortType::Gray;
      decided = true;
    }
  }
  if (!decided)
    for (const auto& port : def->inputs) {
      if (port.type != PortType::Variant) continue;
      auto it = node.inputs.find(port.name);
      if (it == node.inputs.end()) continue;
      if (auto t = source_type(graph, types, it->second, catalog)) {
        mode = *t;
        break;
      }
    }

  // 3. Conversions where a connected input's type differs from what the port takes.
  std::set<std::string> taken;
  for (const auto& n : graph.nodes) taken.insert(n.id);
  taken.insert(node.id);
  std::map<std::pair<std::string, std::string>, std::string> made;  // (source, kind) -> id
  for (const auto& port : def->inputs) {
    if (port.type == PortType::Any) continue;
    auto it = node.inputs.find(port.name);
    if (it == node.inputs.end()) continue;
    auto t = source_type(graph, types, it->second, catalog);
    if (!t) continue;
    PortType want = port.type == PortType::Variant ? mode : port.type;
    if (*t == want) continue;
    const bool to_gray = want == PortType::Gray;
    const std::string key_src = it->second.node + "\n" + it->second.output;
    const std::string kind = to_gray ? "gray" : "color";
    auto mk = made.find({key_src, kind});
    std::string id;
    if (mk != made.end()) {
      id = mk->second;
    } else {
      std::string base = node.id + "_" + port.name + "_" + kind;
      id = base;
      for (int k = 2; taken.count(id); ++k) id = base + std::to_string(k);
      taken.insert(id);
      Node conv;
      conv.id = id;
      conv.type = to_gray ? "grayscaleconversion" : "gradient";
      conv.inputs["input1"] = it->second;
      // A Gradient Map without keys copies its gray input to every colour channel; an
      // explicit colorswitch keeps the node colour even if the catalog default changes.
      if (!to_gray) conv.params["colorswitch"].value = true;
      res.inserted.push_back(std::move(conv));
      made[{key_src, kind}] = id;
    }
    res.records.push_back({to_gray ? RepairKind::GrayConversion : RepairKind::GradientMap,
                           "inputs." + port.name,
                           "'" + it->second.node + "' gives " + std::string(port_type_name(*t)) +
                               " but the input takes " + std::string(port_type_name(want)),
                           id});
    it->second = Connection{id, {}};
  }
  res.node = std::move(node);
  return res;
}

}  // namespace mm
