#include "sbs/sbs_writer.h"

#include "catalog/catalog_versions.h"
#include "sbs/sbs_versions.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "core/hash.h"
#include "graph/validate.h"
#include "sbs/sbs_reader.h"

namespace mm {
namespace {

std::string num(float f) {
  if (std::isnan(f)) return "nan";
  if (std::isinf(f)) return f > 0 ? "inf" : "-inf";
  return format_float(f);
}

std::string value_text(const Value& v) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>) {
          return x ? "1" : "0";
        } else if constexpr (std::is_same_v<T, int32_t>) {
          return std::to_string(x);
        } else if constexpr (std::is_same_v<T, float>) {
          return num(x);
        } else if constexpr (std::is_same_v<T, std::string>) {
          return x;
        } else if constexpr (std::is_same_v<T, Int2> || std::is_same_v<T, Int3> ||
                             std::is_same_v<T, Int4>) {
          std::string s;
          for (size_t i = 0; i < x.size(); ++i) s += (i ? " " : "") + std::to_string(x[i]);
          return s;
        } else if constexpr (std::is_same_v<T, Float2> || std::is_same_v<T, Float3> ||
                             std::is_same_v<T, Float4>) {
          std::string s;
          for (size_t i = 0; i < x.size(); ++i) s += (i ? " " : "") + num(x[i]);
          return s;
        } else {
          return {};
        }
      },
      v);
}

const char* value_tag(ValueType t, bool int1) {
  switch (t) {
    case ValueType::Bool:
      return "constantValueBool";
    case ValueType::Int:
      return int1 ? "constantValueInt1" : "constantValueInt32";
    case ValueType::Int2:
      return "constantValueInt2";
    case ValueType::Int3:
      return "constantValueInt3";
    case ValueType::Int4:
      return "constantValueInt4";
    case ValueType::Float:
      return "constantValueFloat1";
    case ValueType::Float2:
      return "constantValueFloat2";
    case ValueType::Float3:
      return "constantValueFloat3";
    case ValueType::Float4:
      return "constantValueFloat4";
    case ValueType::String:
      return "constantValueString";
    default:
      return nullptr;
  }
}

pugi::xml_node add_v(pugi::xml_node parent, const char* name, const std::string& v) {
  auto e = parent.append_child(name);
  e.append_attribute("v").set_value(v.c_str());
  return e;
}

class Writer {
 public:
  explicit Writer(const SbsWriteOptions& o)
      : opt_(o), cat_(o.catalog ? *o.catalog : Catalog::builtin()) {
    for (const auto& p : cat_.common_params()) common_names_.insert(p.name);
  }

  std::string write(const Package& pkg) {
    pugi::xml_document doc;
    auto root = doc.append_child("package");
    add_v(root, "identifier", pkg.identifier);
    add_v(root, "formatVersion", kSbsWriterFormatVersion);
    add_v(root, "updaterVersion", kSbsWriterFormatVersion);
    Hasher h;
    h.add_string(pkg.identifier);
    for (const auto& g : pkg.graphs) h.add_string(g.name);
    uint64_t a = h.value(), b = Hasher(a).add_u64(pkg.graphs.size()).value();
    char uuid[64];
    std::snprintf(uuid, sizeof uuid, "{%08x-%04x-%04x-%04x-%012llx}",
                  static_cast<unsigned>(a >> 32), static_cast<unsigned>((a >> 16) & 0xffff),
                  static_cast<unsigned>(a & 0xffff), static_cast<unsigned>(b >> 48),
                  static_cast<unsigned long long>(b & 0xffffffffffffull));
    add_v(root, "fileUID", uuid);
    add_v(root, "versionUID", "0");

    // Dependencies: those of the IR (uids kept), then the ones library nodes need.
    for (const auto& d : pkg.dependencies)
      if (!d.uid.empty()) reserved_.insert(d.uid);
    for (const auto& d : pkg.dependencies) {
      std::string uid = d.uid.empty() ? fresh() : d.uid;
      deps_.emplace_back(d.path, uid);
    }
    for (const auto& g : pkg.graphs)
      for (const auto& n : g.nodes)
        if (const NodeDef* def = node_def(n, cat_); def && def->kind == NodeKind::Library) {
          const VersionedNode vn = in_version(g, n, *def);
          dep_uid(vn.version ? vn.version->package : def->sbs_package);
        }

    pugi::xml_node content;
    {
      // Content is written first into a scratch node so that dependencies found while
      // writing come before it in the file.
      pugi::xml_document scratch;
      auto c = scratch.append_child("content");
      for (const auto& g : pkg.graphs) write_graph(group_content(c, g.name), g);
      for (const auto& f : pkg.functions) write_function(group_content(c, f.identifier), f);
      for (const auto& r : pkg.resources) write_resource(group_content(c, r.identifier), r);
      auto deps = root.append_child("dependencies");
      for (const auto& [path, uid] : deps_) {
        auto d = deps.append_child("dependency");
        add_v(d, "filename", path);
        add_v(d, "uid", uid);
        add_v(d, "type", "package");
        add_v(d, "fileUID", "0");
        add_v(d, "versionUID", "0");
      }
      root.append_copy(c);
    }
    std::ostringstream os;
    os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    doc.save(os, "  ", pugi::format_default | pugi::format_no_declaration, pugi::encoding_utf8);
    return os.str();
  }

 private:
  const SbsWriteOptions& opt_;
  const Catalog& cat_;
  std::set<std::string> common_names_;
  std::set<std::string> reserved_;
  std::set<std::string> noted_versions_;  // graph/node of the notes already given
  uint32_t next_uid_ = 1500000000u;
  std::vector<std::pair<std::string, std::string>> deps_;  // path, uid
  std::string graph_;

  [[noreturn]] void fail(const std::string& node, const std::string& field,
                         const std::string& msg) const {
    Diagnostic d;
    d.graph = graph_;
    d.node = node;
    d.field = field;
    d.message = msg;
    throw UserError(d);
  }

  std::string fresh() {
    for (;;) {
      std::string s = std::to_string(++next_uid_);
      if (!reserved_.count(s)) return s;
    }
  }

  std::string dep_uid(const std::string& path) {
    for (const auto& [p, u] : deps_)
      if (p == path) return u;
    std::string u = fresh();
    deps_.emplace_back(path, u);
    return u;
  }

  // The <content> of the group folder an item named "A/B/item" goes into; creates groups.
  pugi::xml_node group_content(pugi::xml_node content, const std::string& name) {
    size_t start = 0;
    for (;;) {
      size_t slash = name.find('/', start);
      if (slash == std::string::npos) return content;
      std::string gid = name.substr(start, slash - start);
      pugi::xml_node found;
      for (auto g : content.children("group"))
        if (std::string(g.child("identifier").attribute("v").value()) == gid) found = g;
      if (!found) {
        found = content.append_child("group");
        add_v(found, "identifier", gid);
        add_v(found, "uid", fresh());
        found.append_child("content");
      }
      content = found.child("content");
      start = slash + 1;
    }
  }

  static std::string leaf(const std::string& name) {
    auto s = name.rfind('/');
    return s == std::string::npos ? name : name.substr(s + 1);
  }

  void write_constant(pugi::xml_node parent, const Value& v, bool int1, const std::string& node,
                      const std::string& field) {
    const char* tag = value_tag(type_of(v), int1);
    if (!tag)
      fail(node, field, "a " + std::string(type_name(type_of(v))) + " cannot be written here");
    add_v(parent, tag, value_text(v));
  }

  void write_function_graph(pugi::xml_node dyn, const FunctionGraph& fg, const std::string& node,
                            const std::string& field) {
    std::vector<std::string> uids;
    for (size_t i = 0; i < fg.nodes.size(); ++i) uids.push_back(fresh());
    if (fg.root >= 0) {
      if (fg.root >= static_cast<int>(fg.nodes.size()))
        fail(node, field, "function root out of range");
      add_v(dyn, "rootnode", uids[fg.root]);
    }
    auto pns = dyn.append_child("paramNodes");
    for (size_t i = 0; i < fg.nodes.size(); ++i) {
      const FnNode& fn = fg.nodes[i];
      auto pn = pns.append_child("paramNode");
      add_v(pn, "uid", uids[i]);
      add_v(pn, "function", fn.op);
      int type = sbs_type_number(fn.type);
      if (auto it = fn.data.find(kFnRawTypeKey);
          it != fn.data.end() && std::holds_alternative<int32_t>(it->second))
        type = std::get<int32_t>(it->second);
      add_v(pn, "type", std::to_string(type));
      bool any_data = false;
      for (const auto& [k, v] : fn.data) any_data |= k != kFnRawTypeKey;
      if (any_data) {
        auto fds = pn.append_child("funcDatas");
        for (const auto& [k, v] : fn.data) {
          if (k == kFnRawTypeKey) continue;
          auto fd = fds.append_child("funcData");
          add_v(fd, "name", k);
          write_constant(fd.append_child("constantValue"), v, true, node, field);
        }
      }
      if (!fn.inputs.empty()) {
        auto cs = pn.append_child("connections");
        for (const auto& [slot, src] : fn.inputs) {
          if (src < 0 || src >= static_cast<int>(fg.nodes.size()))
            fail(node, field, "function operand '" + slot + "' out of range");
          auto c = cs.append_child("connection");
          add_v(c, "identifier", slot);
          add_v(c, "connRef", uids[src]);
        }
      }
    }
  }

  // A node in the older form it was read in: the form and its parameters in the file's names
  // and units. No form (the current one) when the node has none, or when its values can no
  // longer be written in it (then a note says so).
  struct VersionedNode {
    const NodeVersion* version = nullptr;
    std::map<std::string, Param> params;
  };
  VersionedNode in_version(const Graph& g, const Node& n, const NodeDef& def) {
    VersionedNode out;
    if (n.version.empty() || n.custom_def) return out;
    const NodeVersion* v = def.find_version(n.version);
    auto current_form = [&](const std::string& why) {
      if (opt_.notes && noted_versions_.insert(g.name + "/" + n.id).second) {
        Diagnostic d;
        d.severity = Severity::Note;
        d.graph = g.name;
        d.node = n.id;
        d.field = "version";
        d.message = why + "; written in the current form of " + def.name;
        opt_.notes->push_back(std::move(d));
      }
      return VersionedNode{};
    };
    if (!v) return current_form("catalog type " + def.name + " has no form '" + n.version + "'");
    for (const auto& [name, p] : n.params) {
      const ParamMapping* m = v->to_current(name);
      if (m && m->component >= 0) continue;  // written with its carrier, below
      if (!m) {
        if (v->from_file(name) || def.find_param(name) || !v->exclusive) {
          // Kept file parameters (written below with their lane), and names the form shares.
          if (const ParamMapping* k = v->from_file(name); k && k->component >= 0) continue;
          out.params[name] = p;
          continue;
        }
        return current_form("parameter '" + name + "' has no name in form " + v->id);
      }
      const ParamDef* cur = def.find_param(name);
      MM_INTERNAL_ASSERT(cur);
      if (auto it = v->defaults.find(name);
          it != v->defaults.end() && !p.function && !p.inherit && p.value == it->second)
        continue;  // the form's own default: unset in its files
      Param fp = p;
      if (p.function) {
        auto file_fn = function_to_file(*m, *cur, *p.function);
        if (!file_fn)
          return current_form("parameter '" + name + "' is a function of its own; form " + v->id +
                              " stores it in other units");
        fp.function = std::move(file_fn);
      } else {
        auto fv = value_to_file(*m, *cur, p.value);
        if (!fv)
          return current_form("the value of parameter '" + name + "' has no equivalent in form " +
                              v->id);
        fp.value = *fv;
      }
      out.params[m->file_name] = std::move(fp);
    }
    // A vector of the file one lane of which is a current parameter: the kept vector with that
    // lane set to the parameter's value.
    for (const ParamMapping& m : v->params) {
      if (m.component < 0) continue;
      auto carrier = n.params.find(m.file_name);
      auto target = n.params.find(m.to);
      if (carrier == n.params.end() && target == n.params.end()) continue;
      const ParamDef* cur = def.find_param(m.to);
      MM_INTERNAL_ASSERT(cur);
      if (target != n.params.end() && (target->second.function || target->second.inherit))
        return current_form("parameter '" + m.to + "' is one lane of '" + m.file_name +
                            "' in form " + v->id + " and cannot be a function there");
      const Value& value = target == n.params.end() ? cur->default_value : target->second.value;
      const Value& kept = carrier == n.params.end() ? m.default_value : carrier->second.value;
      auto fv = value_to_file(m, *cur, value, &kept);
      if (!fv)
        return current_form("the value of parameter '" + m.to + "' has no equivalent in form " +
                            v->id);
      Param fp;
      fp.value = *fv;
      out.params[m.file_name] = std::move(fp);
    }
    // Unset parameters the form gives another default: written with the current default.
    for (const auto& [name, value] : v->defaults) {
      if (n.params.count(name)) continue;
      const ParamDef* cur = def.find_param(name);
      const ParamMapping* m = v->to_current(name);
      MM_INTERNAL_ASSERT(cur);
      Param fp;
      fp.value = cur->default_value;
      if (m) {
        auto fv = value_to_file(*m, *cur, cur->default_value, &m->default_value);
        if (!fv)
          return current_form("the default of '" + name + "' has no equivalent in form " + v->id);
        fp.value = *fv;
      }
      out.params[m ? m->file_name : name] = std::move(fp);
    }
    out.version = v;
    return out;
  }

  void write_parameter(pugi::xml_node params, const std::string& name, const Param& p,
                       const std::string& node) {
    auto e = params.append_child("parameter");
    add_v(e, "name", name);
    // Common parameters always say how they inherit (unset: the catalog's default).
    Inherit inh = Inherit::Absolute;
    if (p.inherit) {
      inh = *p.inherit;
    } else {
      for (const auto& c : cat_.common_params())
        if (c.name == name) inh = c.default_inherit;
    }
    add_v(e, "relativeTo", std::to_string(static_cast<int>(inh)));
    auto pv = e.append_child("paramValue");
    if (p.function)
      write_function_graph(pv.append_child("dynamicValue"), *p.function, node, name);
    else
      write_constant(pv, p.value, false, node, name);
  }

  void write_params_array(pugi::xml_node arrays, const std::string& name, const Value& v) {
    auto a = arrays.append_child("paramsArray");
    add_v(a, "name", name);
    add_v(a, "uid", fresh());
    auto cells = a.append_child("paramsArrayCells");
    auto cell_param = [&](pugi::xml_node ps, const char* n, const Value& val) {
      auto p = ps.append_child("parameter");
      add_v(p, "name", n);
      add_v(p, "relativeTo", "0");
      write_constant(p.append_child("paramValue"), val, false, {}, name);
    };
    if (auto g = std::get_if<Gradient>(&v)) {
      for (const auto& k : *g) {
        auto c = cells.append_child("paramsArrayCell");
        add_v(c, "uid", fresh());
        auto ps = c.append_child("parameters");
        cell_param(ps, "position", k.position);
        cell_param(ps, "midpoint", k.midpoint);
        cell_param(ps, "value", k.color);
      }
    } else if (auto cv = std::get_if<Curve>(&v)) {
      for (const auto& k : *cv) {
        auto c = cells.append_child("paramsArrayCell");
        add_v(c, "uid", fresh());
        auto ps = c.append_child("parameters");
        cell_param(ps, "position", k.position);
        cell_param(ps, "left", k.left);
        cell_param(ps, "right", k.right);
        cell_param(ps, "isLeftBroken", k.left_broken);
        cell_param(ps, "isRightBroken", k.right_broken);
        cell_param(ps, "isLocked", k.locked);
      }
    }
  }

  void write_fxmap(pugi::xml_node impl, const FxMap& fx, const std::string& node) {
    auto pg = impl.append_child("paramsGraphs").append_child("paramsGraph");
    add_v(pg, "name", "");
    add_v(pg, "uid", fresh());
    std::vector<std::string> uids, duids;
    for (size_t i = 0; i < fx.nodes.size(); ++i) {
      uids.push_back(fresh());
      duids.push_back(fresh());
    }
    if (fx.root >= 0) {
      if (fx.root >= static_cast<int>(fx.nodes.size()))
        fail(node, "fxmap", "FX-map root out of range");
      add_v(pg, "rootnode", uids[fx.root]);
    }
    auto type_of_kind = [](FxNodeKind k) {
      return k == FxNodeKind::Quadrant ? "paramset"
             : k == FxNodeKind::Switch ? "markov2"
                                       : "addnode";
    };
    auto datas = pg.append_child("paramsGraphDatas");
    for (size_t i = 0; i < fx.nodes.size(); ++i) {
      const FxNode& f = fx.nodes[i];
      auto d = datas.append_child("paramsGraphData");
      add_v(d, "uid", duids[i]);
      add_v(d, "type", type_of_kind(f.kind));
      auto ps = d.append_child("parameters");
      for (const auto& [name, v] : f.params) {
        Param p;
        p.value = v;
        write_parameter(ps, name, p, node);
      }
      for (const auto& [name, fn] : f.dynamic) {
        Param p;
        p.function = fn;
        write_parameter(ps, name, p, node);
      }
    }
    auto nodes = pg.append_child("paramsGraphNodes");
    for (size_t i = 0; i < fx.nodes.size(); ++i) {
      const FxNode& f = fx.nodes[i];
      auto n = nodes.append_child("paramsGraphNode");
      add_v(n, "uid", uids[i]);
      add_v(n, "type", type_of_kind(f.kind));
      bool any = std::any_of(f.children.begin(), f.children.end(), [](int c) { return c >= 0; });
      if (any) {
        auto cs = n.append_child("connections");
        for (size_t k = 0; k < f.children.size(); ++k) {
          int c = f.children[k];
          if (c < 0) continue;
          if (c >= static_cast<int>(fx.nodes.size()))
            fail(node, "fxmap", "FX-map child out of range");
          auto e = cs.append_child("connection");
          add_v(e, "identifier", "output" + std::to_string(k));
          add_v(e, "connRef", uids[c]);
        }
      }
      add_v(n, "data", duids[i]);
    }
  }

  void write_graph_param(pugi::xml_node pis, const GraphParam& gp, const std::string& uid) {
    auto pi = pis.append_child("paraminput");
    add_v(pi, "identifier", gp.id);
    add_v(pi, "uid", uid);
    if (!gp.label.empty() || !gp.doc.empty()) {
      auto at = pi.append_child("attributes");
      if (!gp.label.empty()) add_v(at, "label", gp.label);
      if (!gp.doc.empty()) add_v(at, "description", gp.doc);
    }
    int tn = sbs_type_number(gp.type);
    if (!tn)
      fail({}, "parameter " + gp.id,
           "type " + std::string(type_name(gp.type)) + " cannot be exposed");
    add_v(pi, "type", std::to_string(tn));
    Value dv = gp.default_value;
    if (auto cv = convert_value(dv, gp.type)) dv = *cv;
    write_constant(pi.append_child("defaultValue"), dv, true, {}, "parameter " + gp.id);
    auto w = pi.append_child("defaultWidget");
    add_v(w, "name", gp.widget);
    auto opts = w.append_child("options");
    auto opt = [&](const char* n, const std::string& v) {
      auto o = opts.append_child("option");
      add_v(o, "name", n);
      add_v(o, "value", v);
    };
    auto dnum = [](double d) { return num(static_cast<float>(d)); };
    if (!gp.widget.empty()) opt("clamp", gp.clamp ? "1" : "0");
    if (gp.max) opt("max", dnum(*gp.max));
    if (gp.min) opt("min", dnum(*gp.min));
    if (!gp.enum_items.empty()) {
      std::string s =
          std::to_string(component_count(type_of(dv)) ? static_cast<int>(component(dv, 0)) : 0);
      for (const auto& [v, label] : gp.enum_items) s += ";" + std::to_string(v) + ";" + label;
      opt("parameters", s);
    }
    if (gp.step) opt("step", dnum(*gp.step));
    if (!gp.group.empty()) add_v(pi, "group", gp.group);
  }

  static const std::string* str_param(const Node& n, const char* name) {
    auto it = n.params.find(name);
    if (it == n.params.end()) return nullptr;
    return std::get_if<std::string>(&it->second.value);
  }

  void layout(const Graph& g, std::vector<Float2>& pos) {
    pos.assign(g.nodes.size(), Float2{0, 0});
    std::vector<int> layer(g.nodes.size(), 0), rank_in_layer;
    auto order = topological_order(g);
    std::vector<int> ord;
    if (order) {
      ord = *order;
    } else {
      for (size_t i = 0; i < g.nodes.size(); ++i) ord.push_back(static_cast<int>(i));
    }
    for (int i : ord)
      for (const auto& [slot, c] : g.nodes[i].inputs) {
        int s = g.index_of(c.node);
        if (s >= 0) layer[i] = std::max(layer[i], layer[s] + 1);
      }
    std::map<int, int> count;
    for (size_t i = 0; i < g.nodes.size(); ++i) {
      bool keep = g.nodes[i].gui_pos && !opt_.relayout;
      pos[i] = keep ? *g.nodes[i].gui_pos
                    : Float2{static_cast<float>(layer[i] * 160),
                             static_cast<float>(count[layer[i]]++ * 160)};
    }
  }

  void write_graph(pugi::xml_node content, const Graph& g) {
    graph_ = g.name;
    auto ge = content.append_child("graph");
    add_v(ge, "identifier", leaf(g.name));
    add_v(ge, "uid", fresh());
    if (!g.doc.empty()) add_v(ge.append_child("attributes"), "description", g.doc);

    const GraphTypes types = infer_types(g, cat_);
    std::vector<const NodeDef*> defs;
    for (const auto& n : g.nodes) {
      const NodeDef* d = node_def(n, cat_);
      if (!d)
        fail(n.id, "type",
             "node type '" + n.type + "' is not in the catalog and has no definition");
      defs.push_back(d);
    }
    std::vector<std::string> node_uid;
    std::vector<std::vector<std::string>> out_uid(g.nodes.size());
    for (size_t i = 0; i < g.nodes.size(); ++i) {
      node_uid.push_back(fresh());
      if (defs[i]->kind != NodeKind::Output)
        for (size_t k = 0; k < defs[i]->outputs.size(); ++k) out_uid[i].push_back(fresh());
    }

    auto pis = ge.append_child("paraminputs");
    std::map<std::string, std::string> param_uid;
    for (const auto& gp : g.params) {
      param_uid[gp.id] = fresh();
      write_graph_param(pis, gp, param_uid[gp.id]);
    }
    auto gos = ge.append_child("graphOutputs");
    auto cns = ge.append_child("compNodes");
    std::vector<Float2> pos;
    layout(g, pos);
    std::vector<std::string> graph_output_uids;

    for (size_t i = 0; i < g.nodes.size(); ++i) {
      const Node& n = g.nodes[i];
      const NodeDef& def = *defs[i];
      auto cn = cns.append_child("compNode");
      add_v(cn, "uid", node_uid[i]);
      add_v(cn.append_child("GUILayout"), "gpos", num(pos[i][0]) + " " + num(pos[i][1]) + " 0");
      if (!out_uid[i].empty()) {
        auto cos = cn.append_child("compOutputs");
        for (size_t k = 0; k < out_uid[i].size(); ++k) {
          auto co = cos.append_child("compOutput");
          add_v(co, "uid", out_uid[i][k]);
          PortType t = def.outputs[k].type;
          if (i < types.outputs.size() && k < types.outputs[i].size()) t = types.outputs[i][k];
          add_v(co, "comptype", t == PortType::Gray ? "2" : "1");
        }
      }
      // A node read in an older form of its library graph is written in that form.
      const VersionedNode vn =
          def.kind == NodeKind::Library ? in_version(g, n, def) : VersionedNode{};
      if (!n.inputs.empty()) {
        auto cs = cn.append_child("connections");
        for (const auto& [slot, c] : n.inputs) {
          int s = g.index_of(c.node);
          if (s < 0) fail(n.id, slot, "connection to missing node '" + c.node + "'");
          int k = c.output.empty() ? 0 : defs[s]->output_index(c.output);
          if (k < 0 || k >= static_cast<int>(out_uid[s].size()))
            fail(n.id, slot,
                 "connection to missing output '" + c.output + "' of node '" + c.node + "'");
          auto e = cs.append_child("connection");
          add_v(e, "identifier",
                vn.version && !is_value_slot(slot) ? vn.version->input_to_file(slot) : slot);
          add_v(e, "connRef", node_uid[s]);
          add_v(e, "connRefOutput", out_uid[s][k]);
        }
      }
      auto impl = cn.append_child("compImplementation");
      if (def.kind == NodeKind::Output) {
        std::string ouid = fresh();
        graph_output_uids.push_back(ouid);
        auto go = gos.append_child("graphoutput");
        const std::string* id = str_param(n, "identifier");
        add_v(go, "identifier", id && !id->empty() ? *id : n.id);
        add_v(go, "uid", ouid);
        if (auto l = str_param(n, "label")) add_v(go.append_child("attributes"), "label", *l);
        if (auto u = str_param(n, "usage")) {
          auto us = go.append_child("usages").append_child("usage");
          add_v(us, "components", "RGBA");
          add_v(us, "name", *u);
        }
        if (auto gr = str_param(n, "group")) add_v(go, "group", *gr);
        add_v(impl.append_child("compOutputBridge"), "output", ouid);
        continue;
      }
      if (def.kind == NodeKind::Input) {
        auto br = impl.append_child("compInputBridge");
        const std::string* id = str_param(n, "identifier");
        std::string ident = id && !id->empty() ? *id : n.id;
        std::set<std::string> own;
        if (n.type == kValueInputType) {
          auto it = param_uid.find(ident);
          if (it == param_uid.end())
            fail(n.id, "identifier",
                 "value input node refers to missing graph parameter '" + ident + "'");
          add_v(br, "entry", it->second);
          own = {"identifier"};
        } else {
          bool color = !out_uid[i].empty() && n.type != "input_grayscale";
          std::string puid = fresh();
          auto pi = pis.append_child("paraminput");
          add_v(pi, "identifier", ident);
          add_v(pi, "uid", puid);
          if (auto l = str_param(n, "label")) add_v(pi.append_child("attributes"), "label", *l);
          add_v(pi, "isConnectable", "1");
          add_v(pi, "type", color ? "1" : "2");
          if (auto it = n.params.find("default"); it != n.params.end())
            write_constant(pi.append_child("defaultValue"), it->second.value, true, n.id,
                           "default");
          auto w = pi.append_child("defaultWidget");
          add_v(w, "name", "");
          w.append_child("options");
          add_v(br, "entry", puid);
          own = {"identifier", "label", "default"};
        }
        auto ps = br.append_child("parameters");
        for (const auto& [name, p] : n.params)
          if (!own.count(name)) write_parameter(ps, name, p, n.id);
        continue;
      }
      pugi::xml_node body;
      if (def.kind == NodeKind::Atomic) {
        body = impl.append_child("compFilter");
        add_v(body, "filter", def.sbs_filter.empty() ? def.name : def.sbs_filter);
      } else {
        body = impl.append_child("compInstance");
        if (def.sbs_package.empty() || def.sbs_graph.empty())
          fail(n.id, "type", "library type '" + def.name + "' has no package or graph identity");
        add_v(body, "path",
              "pkg:///" + (vn.version ? vn.version->graph : def.sbs_graph) +
                  "?dependency=" + dep_uid(vn.version ? vn.version->package : def.sbs_package));
      }
      auto ps = body.append_child("parameters");
      pugi::xml_node arrays;
      for (const auto& [name, p] : vn.version ? vn.params : n.params) {
        ValueType t = type_of(p.value);
        if (!p.function && (t == ValueType::Gradient || t == ValueType::Curve)) {
          if (!arrays) arrays = body.append_child("paramsArrays");
          write_params_array(arrays, name, p.value);
        } else {
          write_parameter(ps, name, p, n.id);
        }
      }
      if (n.fxmap) write_fxmap(body, *n.fxmap, n.id);
      if (def.kind == NodeKind::Library) {
        auto obs = body.append_child("outputBridgings");
        for (size_t k = 0; k < out_uid[i].size(); ++k) {
          auto ob = obs.append_child("outputBridging");
          add_v(ob, "uid", out_uid[i][k]);
          add_v(ob, "identifier",
                vn.version ? vn.version->output_to_file(def.outputs[k].name) : def.outputs[k].name);
        }
      }
      if (!n.value_inputs.empty()) {
        // Declared value inputs ("#name"), fed by the value connections above.
        auto ivs = cn.append_child("inputValues");
        for (const auto& [name, t] : n.value_inputs) {
          auto iv = ivs.append_child("compInputValue");
          add_v(iv, "identifier", name);
          add_v(iv, "type", std::to_string(sbs_type_number(t)));
        }
      }
    }
    auto bps = ge.append_child("baseParameters");
    for (const auto& [name, p] : g.base_params) write_parameter(bps, name, p, {});
    // Node comments as Designer comment frames attached to their node.
    pugi::xml_node guis;
    for (size_t i = 0; i < g.nodes.size(); ++i) {
      if (g.nodes[i].comment.empty()) continue;
      if (!guis) guis = ge.append_child("GUIObjects");
      auto go = guis.append_child("GUIObject");
      add_v(go, "type", "COMMENT");
      add_v(go, "GUIName", g.nodes[i].comment);
      auto gl = go.append_child("GUILayout");
      add_v(gl, "gpos", num(pos[i][0]) + " " + num(pos[i][1] - 96) + " 0");
      add_v(gl, "size", "160 64");
      add_v(go, "GUIDependency", "NODE?" + node_uid[i]);
      add_v(go, "uid", fresh());
      add_v(go, "frameColor", "0 0 0 0.25");
      add_v(go, "isTitleVisible", "0");
      add_v(go, "isFrameVisible", "0");
    }
    auto ros = ge.append_child("root").append_child("rootOutputs");
    for (const auto& u : graph_output_uids) {
      auto ro = ros.append_child("rootOutput");
      add_v(ro, "output", u);
      add_v(ro, "format", "0");
      add_v(ro, "usertag", "");
    }
    graph_.clear();
  }

  void write_function(pugi::xml_node content, const FunctionDef& f) {
    graph_ = f.identifier;
    auto fe = content.append_child("function");
    add_v(fe, "identifier", leaf(f.identifier));
    add_v(fe, "uid", fresh());
    auto pis = fe.append_child("paraminputs");
    for (const auto& in : f.inputs) write_graph_param(pis, in, fresh());
    add_v(fe, "type", std::to_string(sbs_type_number(f.type)));
    write_function_graph(fe.append_child("paramValue").append_child("dynamicValue"), f.body, {},
                         "function");
    graph_.clear();
  }

  void write_resource(pugi::xml_node content, const Resource& r) {
    auto re = content.append_child("resource");
    add_v(re, "identifier", leaf(r.identifier));
    add_v(re, "uid", fresh());
    add_v(re, "type", r.kind);
    std::string ext;
    if (auto dot = r.path.rfind('.'); dot != std::string::npos) ext = r.path.substr(dot + 1);
    add_v(re, "format", ext);
    add_v(re, "filepath", r.path);
    // The IR keeps no embedded bytes: an embedded resource is marked as such, without data.
    if (r.embedded) re.append_child("source").append_child("binembedded");
  }
};

}  // namespace

std::string write_sbs(const Package& package, const SbsWriteOptions& options) {
  Writer w(options);
  return w.write(package);
}

std::string write_sbs(const Graph& graph, const SbsWriteOptions& options) {
  Package p;
  p.identifier = graph.name;
  p.graphs.push_back(graph);
  return write_sbs(p, options);
}

}  // namespace mm
