// Binding nodes of a .sbs file to the catalog's entries and their older forms
// (sbs_read_forms.h).
#include "sbs/sbs_read_forms.h"

#include <cstdint>

#include "catalog/catalog_versions.h"
#include "sbs/sbs_versions.h"

namespace mm::sbs_read {

bool fits(const NodeDef& def, const NodeVersion* v, pugi::xml_node cn,
          const std::vector<std::string>& out_names, pugi::xml_node impl,
          std::vector<std::string>* unknown) {
  bool ok = true;
  auto miss = [&](const std::string& what) {
    ok = false;
    if (unknown) unknown->push_back(what);
  };
  auto param_known = [&](const std::string& name, pugi::xml_node p) {
    if (v) {
      if (const ParamMapping* m = v->from_file(name)) {
        if (!m->to.empty() && !m->identity() && p &&
            is_dynamic_value(value_child(p.child("paramValue"))) && (m->component >= 0 || m->splat))
          return false;  // a function of a vector lane or a splat: no function form
        if (!m->enum_map.empty() && p && !is_dynamic_value(value_child(p.child("paramValue")))) {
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
      bool known =
          v ? v->input_from_file(slot, def).has_value() : def.find_input_or_alias(slot) != nullptr;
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

FormBinding bind_library_form(const Catalog& cat, const std::string& graph_path,
                              const std::string& dep_path, pugi::xml_node cn,
                              const std::vector<std::string>& out_names, pugi::xml_node impl) {
  struct Form {
    const NodeDef* def;
    const NodeVersion* version;
  };
  std::vector<Form> forms;
  for (const auto& n : cat.nodes()) {
    if (n->kind != NodeKind::Library) continue;
    if (n->sbs_graph == graph_path && n->sbs_package == dep_path)
      forms.push_back({n.get(), nullptr});
  }
  for (const auto& n : cat.nodes())
    for (const auto& v : n->versions)
      if (v.graph == graph_path && v.package == dep_path) forms.push_back({n.get(), &v});
  for (const auto& n : cat.nodes())
    if (n->kind == NodeKind::Library && n->sbs_graph == graph_path && n->sbs_package != dep_path)
      forms.push_back({n.get(), nullptr});

  FormBinding b;
  // The closest miss, for the note when none fits: the form with the fewest unknown names.
  size_t best_missing = SIZE_MAX;
  std::string best_name, best_list;
  for (const Form& f : forms) {
    std::vector<std::string> unknown;
    if (fits(*f.def, f.version, cn, out_names, impl, &unknown)) {
      b.def = f.def;
      b.version = f.version;
      return b;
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
  if (!forms.empty())
    b.no_form = "its interface fits no form of catalog type " + best_name + " (" + best_list +
                " differ); the other forms known are listed by `multimat catalog --versions`";
  return b;
}

namespace {

// A parameter the file writes in an older form, moved into the current parameter `pd` by its
// mapping `m`: first kept under the file's name when the mapping says so (no effect here, or
// the other lanes of a split vector), then its value converted, or its function wrapped to
// compute the current units (the writer unwraps it). False when the parameter has no current
// counterpart.
bool to_current_form(const ReadContext& cx, const ParamMapping& m, const NodeDef& def,
                     const ParamDef* pd, const std::string& name, const std::string& where,
                     Param& param, Node& node) {
  if (m.kept()) {
    Param kept = param;
    if (!kept.function && type_of(kept.value) != m.type)
      if (auto cv = convert_value(kept.value, m.type)) kept.value = *cv;
    node.params[name] = kept;
  }
  if (m.to.empty()) return false;
  if (!param.function) {
    auto cv = value_from_file(m, *pd, param.value);
    if (!cv) cx.fail(where, name, "value has no equivalent in catalog type " + def.name);
    param.value = *cv;
  } else {
    auto wrapped = function_from_file(m, *pd, *param.function);
    if (!wrapped) cx.fail(where, name, "function has no equivalent in catalog type " + def.name);
    param.function = std::move(wrapped);
    param.value = pd->default_value;
  }
  return true;
}

// One <parameter> under its current name: through the form's mapping when the node is in an
// older form, through the catalog's former names (aliases) otherwise. A parameter set twice
// keeps the last value.
void read_node_param(const ReadContext& cx, pugi::xml_node p, const NodeDef* def,
                     const NodeVersion* version, const std::string& where, Node& node) {
  std::string name = child_v(p, "name");
  const ParamMapping* m = version ? version->from_file(name) : nullptr;
  const ParamDef* pd = nullptr;
  if (def && m && !m->to.empty())
    pd = def->find_param(m->to);
  else if (def && !m)
    pd = def->find_param_or_alias(name);
  auto [pname, param] = read_parameter(cx, p, m ? nullptr : pd, where);
  if (m) {
    if (!to_current_form(cx, *m, *def, pd, name, where, param, node)) return;
    pname = m->to;
  } else if (pd) {
    pname = pd->name;  // a former name maps to the current one
  }
  if (node.params.count(pname))
    cx.note(where, "parameter '" + pname + "' set twice; the last value is kept");
  node.params[pname] = std::move(param);
}

}  // namespace

void read_node_params(const ReadContext& cx, pugi::xml_node impl, const NodeDef* def,
                      const NodeVersion* version, const std::string& where, Node& node) {
  for (auto p : impl.child("parameters").children("parameter"))
    read_node_param(cx, p, def, version, where, node);
  for (auto a : impl.child("paramsArrays").children("paramsArray")) {
    std::string name = child_v(a, "name");
    const ParamMapping* m = version ? version->from_file(name) : nullptr;
    if (m && !m->to.empty())
      name = m->to;
    else if (const ParamDef* pd = def && !m ? def->find_param_or_alias(name) : nullptr)
      name = pd->name;
    Param param;
    param.value = read_params_array(cx, a, where);
    if (!node.params.emplace(name, std::move(param)).second)
      cx.fail(where, name, "parameter set twice");
  }
  // The form's own defaults, where the file leaves a parameter unset.
  if (version)
    for (const auto& [name, value] : version->defaults)
      if (!node.params.count(name)) node.params[name].value = value;
}

namespace {

// Output name given by the instance's outputBridgings for compOutput `ouid` ("" if none).
std::string bridge_name(pugi::xml_node cn, const std::string& ouid) {
  for (auto impl : cn.child("compImplementation").children())
    for (auto ob : impl.child("outputBridgings").children("outputBridging"))
      if (child_v(ob, "uid") == ouid) return child_v(ob, "identifier");
  return {};
}

}  // namespace

std::string current_output_name(const Catalog& cat, const Node& node, pugi::xml_node cn,
                                const std::string& ouid, int k) {
  const NodeDef* def = node_def(node, cat);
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
    if (oname.empty() && k < static_cast<int>(def->outputs.size())) oname = def->outputs[k].name;
  }
  return oname;
}

std::string current_input_slot(const Catalog& cat, const Node& node, std::string slot) {
  if (!node.custom_def)
    if (const NodeDef* nd = node_def(node, cat)) {
      const NodeVersion* nv = node.version.empty() ? nullptr : nd->find_version(node.version);
      if (is_value_slot(slot)) {
      } else if (nv) {
        if (auto cur = nv->input_from_file(slot, *nd)) slot = *cur;
      } else if (const PortDef* in = nd->find_input_or_alias(slot)) {
        slot = in->name;
      }
    }
  return slot;
}

}  // namespace mm::sbs_read
