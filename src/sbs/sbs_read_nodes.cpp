// Reading the nodes of a .sbs graph (sbs_read_nodes.h).
#include "sbs/sbs_read_nodes.h"

#include <memory>
#include <vector>

#include "sbs/sbs_read_forms.h"

namespace mm::sbs_read {
namespace {

// The implementation of a compNode: the first element inside <compImplementation>.
pugi::xml_node implementation_of(pugi::xml_node cn) {
  for (auto c : cn.child("compImplementation").children())
    if (c.type() == pugi::node_element) return c;
  return {};
}

// What a compFilter or compInstance is an implementation of: its catalog entry if any, and the
// names a custom definition takes from the file.
struct Implementation {
  const NodeDef* def = nullptr;
  std::string custom_name, filter, dep_path, graph_path;
  NodeKind custom_kind = NodeKind::Atomic;
};

// The outputs of a node as the file gives them: names (from the bridgings of instances) and
// port types.
struct FileOutputs {
  std::vector<std::string> names;
  std::vector<PortType> types;
};

// An output node: the graph output's identifier, usage, label and group.
Node read_output_bridge(const ReadContext& cx, pugi::xml_node impl, const std::string& where,
                        GraphInterface& iface) {
  Node node;
  std::string ouid = child_v(impl, "output");
  auto it = iface.outputs.find(ouid);
  if (it == iface.outputs.end())
    cx.fail(where, "output", "output bridge to missing graph output uid " + ouid);
  iface.bridged_outputs.insert(ouid);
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

// An input node of a connectable value parameter (the parameter itself is a GraphParam): a
// node of kind Input with a custom definition named after the value type.
Node read_value_input_node(const ReadContext& cx, pugi::xml_node cn, pugi::xml_node impl,
                           pugi::xml_node pi, const std::string& where) {
  Node node;
  if (const NodeDef* def = cx.catalog().find(kValueInputType)) {
    // The catalog's node: its value type is the graph parameter's, its only own parameter
    // the identifier; the bridge carries the common parameters.
    node.type = def->name;
    node.params["identifier"].value = child_v(pi, "identifier");
    for (auto p : impl.child("parameters").children("parameter")) {
      auto [name, param] = read_parameter(cx, p, def->find_param(child_v(p, "name")), where);
      if (!def->find_param(name))
        cx.fail(where, "parameters", "value input node has no parameter '" + name + "'");
      node.params[name] = std::move(param);
    }
    return node;
  }
  auto cd = std::make_shared<NodeDef>();
  cd->kind = NodeKind::Input;
  auto vt = sbs_value_type(parse_type_number(cx, pi.child("type"), where, "type"));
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
  for (const auto& c : cx.catalog().common_params()) cd->params.push_back(c);
  node.params["identifier"].value = child_v(pi, "identifier");
  for (auto p : impl.child("parameters").children("parameter")) {
    auto [name, param] = read_parameter(cx, p, cd->find_param(child_v(p, "name")), where);
    node.params[name] = std::move(param);
  }
  node.type = cd->name;
  node.custom_def = cd;
  return node;
}

// An input node: of an image input (gray or colour, with its identifier, label and default),
// or of a connectable value parameter.
Node read_input_bridge(const ReadContext& cx, pugi::xml_node cn, pugi::xml_node impl,
                       const std::string& where, GraphInterface& iface) {
  std::string iuid = child_v(impl, "entry");
  if (iuid.empty()) iuid = child_v(impl, "input");
  auto it = iface.image_inputs.find(iuid);
  if (it == iface.image_inputs.end()) {
    auto vt = iface.value_inputs.find(iuid);
    if (vt == iface.value_inputs.end())
      cx.fail(where, "entry", "input bridge to missing input uid " + iuid);
    return read_value_input_node(cx, cn, impl, vt->second, where);
  }
  iface.bridged_inputs.insert(iuid);
  Node node;
  auto pi = it->second;
  bool color = vtext(pi.child("type")) == "1";
  node.type = color ? "input_color" : "input_grayscale";
  const NodeDef* def = cx.catalog().find(node.type);
  MM_INTERNAL_ASSERT(def);
  node.params["identifier"].value = child_v(pi, "identifier");
  std::string label = child_v(pi.child("attributes"), "label");
  if (!label.empty()) node.params["label"].value = label;
  auto dv = value_child(pi.child("defaultValue"));
  if (dv && !is_dynamic_value(dv)) {
    Value v = read_constant(cx, dv, where, "default");
    if (auto cv = convert_value(v, color ? ValueType::Float4 : ValueType::Float)) v = *cv;
    node.params["default"].value = v;
  }
  std::shared_ptr<NodeDef> extended;
  for (auto p : impl.child("parameters").children("parameter")) {
    auto [name, param] = read_parameter(cx, p, def->find_param(child_v(p, "name")), where);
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
      size_t n_common = cx.catalog().common_params().size();
      auto at = extended->params.size() >= n_common ? extended->params.end() - n_common
                                                    : extended->params.end();
      extended->params.insert(at, pd);
    }
    node.params[name] = std::move(param);
  }
  if (extended) {
    cx.note(where, "input node has parameters the catalog lacks; kept with the file's interface");
    node.custom_def = extended;
  }
  return node;
}

// Output names as the file gives them (bridgings for instances, where every output needs
// one), and their port types.
FileOutputs read_outputs(const ReadContext& cx, pugi::xml_node cn, pugi::xml_node impl,
                         const std::string& kind, const std::string& where) {
  FileOutputs outs;
  std::map<std::string, std::string> bridging;
  for (auto ob : impl.child("outputBridgings").children("outputBridging"))
    bridging[child_v(ob, "uid")] = child_v(ob, "identifier");
  for (auto co : cn.child("compOutputs").children("compOutput")) {
    std::string ouid = child_v(co, "uid");
    auto b = bridging.find(ouid);
    if (kind == "compInstance" && b == bridging.end())
      cx.fail(where, "outputBridgings", "output uid " + ouid + " has no output bridging");
    outs.names.push_back(b == bridging.end() ? std::string() : b->second);
    outs.types.push_back(vtext(co.child("comptype")) == "2" ? PortType::Gray : PortType::Color);
  }
  return outs;
}

// A compFilter's filter id, or a compInstance's pkg:// path (graph and dependency), with the
// catalog entry of that filter or library graph (its current form) if any.
Implementation read_implementation(const ReadContext& cx, const Dependencies& deps,
                                   pugi::xml_node impl, const std::string& kind,
                                   const std::string& where) {
  Implementation im;
  if (kind == "compFilter") {
    im.filter = child_v(impl, "filter");
    if (im.filter.empty()) cx.fail(where, "filter", "compFilter without a filter id");
    im.def = cx.catalog().find_atomic(im.filter);
    im.custom_name = im.filter;
  } else if (kind == "compInstance") {
    std::string path = child_v(impl, "path");
    std::string rest;
    if (starts_with(path, "pkg:///"))
      rest = path.substr(7);
    else if (starts_with(path, "pkg://"))
      rest = path.substr(6);
    else
      cx.fail(where, "path", "instance path '" + path + "' is not a pkg:// path");
    auto q = rest.find('?');
    im.graph_path = rest.substr(0, q);
    std::string dep_uid;
    if (q != std::string::npos) {
      std::string query = rest.substr(q + 1);
      if (!starts_with(query, "dependency="))
        cx.fail(where, "path", "instance path '" + path + "' has no dependency");
      dep_uid = query.substr(11);
    }
    auto d = deps.find(dep_uid);
    if (d == deps.end())
      cx.fail(where, "path",
              "instance of '" + im.graph_path + "' refers to missing dependency uid " + dep_uid);
    im.dep_path = d->second;
    if (im.graph_path.empty())
      cx.fail(where, "path", "instance path '" + path + "' names no graph");
    im.custom_kind = NodeKind::Library;
    if (starts_with(im.dep_path, "sbs://")) im.def = cx.catalog().find_library(im.graph_path);
    im.custom_name = im.dep_path + "/" + im.graph_path;
  } else {
    cx.fail(where, "compImplementation", "unknown implementation <" + kind + ">");
  }
  return im;
}

// The catalog entry and form the node is read into: an instance of a library graph binds to
// the first of its forms that fits (sbs_read_forms.h); any other node to its catalog entry
// when the file's interface fits it. A node that fits nothing is noted.
FormBinding bind_form(const ReadContext& cx, pugi::xml_node cn, pugi::xml_node impl,
                      const std::string& kind, const Implementation& im, const FileOutputs& outs,
                      const std::string& where) {
  FormBinding form;
  if (kind == "compInstance" && starts_with(im.dep_path, "sbs://")) {
    form = bind_library_form(cx.catalog(), im.graph_path, im.dep_path, cn, outs.names, impl);
  } else if (im.def && !fits(*im.def, nullptr, cn, outs.names, impl)) {
    cx.note(where, "'" + im.custom_name + "' does not match catalog type '" + im.def->name +
                       "' (slots, outputs or parameters differ); kept with the file's interface");
  } else {
    form.def = im.def;
  }
  if (!form.no_form.empty()) cx.note(where, "'" + im.custom_name + "': " + form.no_form);
  return form;
}

// Declared value inputs ("#name"); value connections of those slots feed the functions.
void read_value_inputs(const ReadContext& cx, pugi::xml_node cn, const std::string& where,
                       Node& node) {
  for (auto iv : cn.child("inputValues").children("compInputValue")) {
    std::string name = child_v(iv, "identifier");
    if (!is_value_slot(name))
      cx.fail(where, "inputValues", "value input '" + name + "' does not start with '#'");
    long tn = parse_type_number(cx, iv.child("type"), where, "inputValues " + name);
    auto vt = sbs_value_type(tn);
    if (!vt)
      cx.fail(where, "inputValues " + name, "unsupported value input type " + std::to_string(tn));
    node.value_inputs[name] = *vt;
  }
}

// A node the catalog has no fitting entry for: a custom definition made of the file's
// interface (its connected slots, its outputs, the parameters it sets, the common ones).
void keep_file_interface(const ReadContext& cx, pugi::xml_node cn, const Implementation& im,
                         const FileOutputs& outs, const std::string& no_form,
                         const std::string& where, Node& node) {
  auto cd = std::make_shared<NodeDef>();
  cd->unavailable = no_form;
  cd->name = im.custom_name;
  cd->kind = im.custom_kind;
  cd->sbs_filter = im.filter;
  cd->sbs_package = im.dep_path;
  cd->sbs_graph = im.graph_path;
  cd->label = im.custom_kind == NodeKind::Atomic ? im.filter : im.graph_path;
  cd->category = "custom";
  cd->doc = "Not in the catalog; interface as found in " + cx.file();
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
    pd.type = im.custom_kind == NodeKind::Library ? PortType::Any : PortType::Variant;
    cd->inputs.push_back(pd);
  }
  for (size_t i = 0; i < outs.names.size(); ++i) {
    PortDef pd;
    pd.name = outs.names[i].empty()
                  ? (outs.names.size() == 1 ? "output" : "output" + std::to_string(i))
                  : outs.names[i];
    pd.type = outs.types[i];
    cd->outputs.push_back(pd);
  }
  for (const auto& [name, param] : node.params) {
    if (cx.is_common(name)) continue;
    ParamDef pd;
    pd.name = name;
    pd.type = type_of(param.value);
    pd.default_value = zero_value(pd.type);
    pd.doc = "As found in the file";
    cd->params.push_back(pd);
  }
  for (const auto& c : cx.catalog().common_params()) cd->params.push_back(c);
  node.type = cd->name;
  node.custom_def = cd;
  if (no_form.empty())
    cx.note(where,
            "type '" + im.custom_name + "' is not in the catalog; kept with the file's interface");
}

// An atomic filter or an instance of a graph: its outputs, what it implements, the catalog
// entry and form it binds to, its parameters (in the current form), FX-map and value inputs;
// a node the catalog has no fitting entry for keeps the file's interface.
Node read_compute_node(const ReadContext& cx, const Dependencies& deps, pugi::xml_node cn,
                       pugi::xml_node impl, const std::string& kind, const std::string& where) {
  Node node;
  const FileOutputs outs = read_outputs(cx, cn, impl, kind, where);
  const Implementation im = read_implementation(cx, deps, impl, kind, where);
  const FormBinding form = bind_form(cx, cn, impl, kind, im, outs, where);
  read_node_params(cx, impl, form.def, form.version, where, node);
  if (auto pg = impl.child("paramsGraphs").child("paramsGraph"))
    node.fxmap = read_fxmap(cx, pg, where);
  read_value_inputs(cx, cn, where, node);
  if (form.def) {
    node.type = form.def->name;
    if (form.version) node.version = form.version->id;
    return node;
  }
  keep_file_interface(cx, cn, im, outs, form.no_form, where, node);
  return node;
}

}  // namespace

Node read_node(const ReadContext& cx, const Dependencies& deps, pugi::xml_node cn,
               const std::string& where, GraphInterface& iface) {
  pugi::xml_node impl = implementation_of(cn);
  if (!impl) cx.fail(where, "compImplementation", "node without an implementation");
  std::string kind = impl.name();
  if (kind == "compOutputBridge") return read_output_bridge(cx, impl, where, iface);
  if (kind == "compInputBridge") return read_input_bridge(cx, cn, impl, where, iface);
  return read_compute_node(cx, deps, cn, impl, kind, where);
}

}  // namespace mm::sbs_read
