// Reader of .sbs packages (sbs_reader.h): the document, the package, its graphs and their nodes.
// The values inside them are read by sbs_read_values.cpp, the older forms of library graphs
// bound by sbs_read_forms.cpp.
#include "sbs/sbs_reader.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include "core/file_util.h"
#include "sbs/sbs_read_forms.h"
#include "sbs/sbs_read_nodes.h"
#include "sbs/sbs_read_values.h"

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

using namespace sbs_read;

// A name made an id: lower-case letters and digits, anything else one '_', never a leading digit.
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

// The nodes of a graph being read, for the connections: by uid, their elements (in the order
// of Graph::nodes), and the output names by (node index, compOutput uid); output uids are only
// unique per node (an instance reuses the uids of its graph's outputs).
struct NodeIndex {
  std::map<std::string, int> by_uid;
  std::vector<pugi::xml_node> elements;
  std::map<std::pair<int, std::string>, std::string> out_refs;
};

// Readable, deterministic node ids: <type>_<k> in file order.
class NodeIds {
 public:
  std::string next(const Node& node) {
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
      id = prefix_id + "_" + std::to_string(++counters_[prefix_id]);
    } while (used_.count(id));
    used_.insert(id);
    return id;
  }

 private:
  std::map<std::string, int> counters_;
  std::set<std::string> used_;
};

// The package and its graphs, in file order; the nodes are read by sbs_read_nodes.cpp.
class Reader {
 public:
  Reader(const std::string& file, const SbsReadOptions& opt) : cx_(file, opt) {}

  Package read(const std::string& xml) {
    pugi::xml_document doc;
    parse(xml, doc);
    auto pkg_el = doc.child("package");
    if (!pkg_el) cx_.fail({}, {}, "not a Substance package: no <package> root element");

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
      cx_.skipped("package/" + std::string(n));
    }
    read_content(pkg_el.child("content"), "", pkg);
    return pkg;
  }

 private:
  ReadContext cx_;
  Dependencies deps_;

  // ---- The document ----

  // Parses the XML, refusing what is too large, malformed, declares a DOCTYPE or nests too
  // deep.
  void parse(const std::string& xml, pugi::xml_document& doc) const {
    const uint64_t max_bytes = cx_.options().max_bytes;
    if (xml.size() > max_bytes)
      cx_.fail({}, {},
               "file is " + std::to_string(xml.size()) + " bytes, over the limit of " +
                   std::to_string(max_bytes));
    // parse_doctype keeps a DOCTYPE as a node so that it can be refused; pugixml never expands
    // entities other than the predefined and numeric ones.
    auto res = doc.load_buffer(xml.data(), xml.size(), pugi::parse_default | pugi::parse_doctype,
                               pugi::encoding_utf8);
    if (!res) {
      size_t off = std::min<size_t>(static_cast<size_t>(res.offset), xml.size());
      int line = 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + off, '\n'));
      cx_.fail(
          {}, {},
          std::string("malformed XML at line ") + std::to_string(line) + ": " + res.description());
    }
    for (auto c : doc.children())
      if (c.type() == pugi::node_doctype)
        cx_.fail({}, {}, "DOCTYPE declarations are not allowed in .sbs files");
    check_depth(doc);
  }

  // Refuses elements nested deeper than SbsReadOptions::max_depth.
  void check_depth(const pugi::xml_document& doc) const {
    // Iterative walk: the depth limit protects later recursive consumers of the tree.
    const int max_depth = cx_.options().max_depth;
    std::vector<std::pair<pugi::xml_node, int>> st{{doc.document_element(), 1}};
    while (!st.empty()) {
      auto [n, d] = st.back();
      st.pop_back();
      if (d > max_depth)
        cx_.fail({}, {}, "XML nesting deeper than " + std::to_string(max_depth) + " levels");
      for (auto c = n.first_child(); c; c = c.next_sibling())
        if (c.type() == pugi::node_element) st.emplace_back(c, d + 1);
    }
  }

  // ---- The package ----

  // Graphs, functions and resources, in <group> folders whose identifiers prefix their names.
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
        cx_.skipped("content/" + std::string(n));
      }
    }
  }

  // A <resource> (bitmap, SVG, font), transcribed as a reference: it is never opened here.
  Resource read_resource(pugi::xml_node r, const std::string& prefix) {
    Resource res;
    res.identifier = prefix + child_v(r, "identifier");
    res.kind = child_v(r, "type");
    res.path = child_v(r, "filepath");
    res.embedded = static_cast<bool>(r.child("source").child("binembedded"));
    return res;
  }

  // A <function> of the package: its inputs, value type and body.
  FunctionDef read_function_def(pugi::xml_node f, const std::string& prefix) {
    FunctionDef fd;
    fd.identifier = prefix + child_v(f, "identifier");
    cx_.set_graph(fd.identifier);
    std::string field = "function";
    for (auto pi : f.child("paraminputs").children("paraminput")) {
      long tn = parse_type_number(cx_, pi.child("type"), {}, "paraminput");
      auto t = sbs_value_type(tn);
      if (!t)
        cx_.fail({}, "paraminput " + child_v(pi, "identifier"),
                 "unsupported type " + std::to_string(tn));
      fd.inputs.push_back(read_graph_param(cx_, pi, *t));
    }
    if (auto t = f.child("type")) {
      long tn = parse_type_number(cx_, t, {}, "type");
      auto vt = sbs_value_type(tn);
      if (!vt) cx_.fail({}, "type", "unsupported function type " + std::to_string(tn));
      fd.type = *vt;
    }
    auto dyn = f.child("paramValue").child("dynamicValue");
    if (dyn) fd.body = read_function_graph(cx_, dyn, {}, field);
    cx_.set_graph({});
    return fd;
  }

  // ---- Graphs ----

  // A <graph>: its interface, base parameters and nodes, then the connections (once every node
  // and output uid is known) and the GUI comments of nodes.
  Graph read_graph(pugi::xml_node ge, const std::string& prefix) {
    Graph g;
    g.name = prefix + child_v(ge, "identifier");
    cx_.set_graph(g.name);
    g.doc = child_v(ge.child("attributes"), "description");
    GraphInterface iface = read_interface(ge, g);
    for (auto p : ge.child("baseParameters").children("parameter")) {
      auto [name, param] = read_parameter(cx_, p, nullptr, {});
      g.base_params[name] = std::move(param);
    }
    NodeIndex index;
    NodeIds ids;
    for (auto cn : ge.child("compNodes").children("compNode"))
      read_comp_node(cn, iface, ids, g, index);
    note_unbridged(iface);
    for (size_t i = 0; i < index.elements.size(); ++i) connect(index.elements[i], index, i, g);
    read_comments(ge, index, g);
    for (auto c : ge.children()) {
      std::string_view n = c.name();
      static const std::set<std::string_view> kept = {
          "identifier",     "uid",        "attributes", "paraminputs", "graphOutputs", "compNodes",
          "baseParameters", "GUIObjects", "root"};
      if (!kept.count(n)) cx_.skipped("graph/" + std::string(n));
    }
    cx_.set_graph({});
    return g;
  }

  // Exposed parameters (into g.params) and outputs; image inputs become input nodes when their
  // bridge is read.
  GraphInterface read_interface(pugi::xml_node ge, Graph& g) {
    GraphInterface iface;
    for (auto pi : ge.child("paraminputs").children("paraminput")) {
      long tn =
          parse_type_number(cx_, pi.child("type"), {}, "paraminput " + child_v(pi, "identifier"));
      if (tn == 1 || tn == 2) {
        iface.image_inputs[child_v(pi, "uid")] = pi;
        continue;
      }
      auto t = sbs_value_type(tn);
      if (!t)
        cx_.fail({}, "paraminput " + child_v(pi, "identifier"),
                 "unsupported type " + std::to_string(tn));
      g.params.push_back(read_graph_param(cx_, pi, *t));
      iface.value_inputs[child_v(pi, "uid")] = pi;
    }
    for (auto go : ge.child("graphOutputs").children("graphoutput"))
      iface.outputs[child_v(go, "uid")] = go;
    return iface;
  }

  // A <compNode> into g.nodes: read, its default parameters dropped, named, placed, its outputs
  // registered.
  void read_comp_node(pugi::xml_node cn, GraphInterface& iface, NodeIds& ids, Graph& g,
                      NodeIndex& index) {
    std::string uid = child_v(cn, "uid");
    std::string where = "compNode uid " + uid;
    if (!index.by_uid.emplace(uid, static_cast<int>(g.nodes.size())).second)
      cx_.fail(where, "uid", "duplicate node uid");
    index.elements.push_back(cn);
    Node node = read_node(cx_, deps_, cn, where, iface);
    drop_default_params(node);
    node.id = ids.next(node);
    if (auto gp = cn.child("GUILayout").child("gpos")) {
      auto parts = split_ws(vtext(gp));
      if (parts.size() >= 2) {
        auto x = parse_float(parts[0]), y = parse_float(parts[1]);
        if (x && y) node.gui_pos = Float2{*x, *y};
      }
    }
    register_outputs(cn, node, static_cast<int>(g.nodes.size()), index);
    g.nodes.push_back(std::move(node));
  }

  // The output names of node `k_node` by compOutput uid, for the connections.
  void register_outputs(pugi::xml_node cn, const Node& node, int k_node, NodeIndex& index) const {
    int k = 0;
    for (auto co : cn.child("compOutputs").children("compOutput")) {
      std::string ouid = child_v(co, "uid");
      index.out_refs[{k_node, ouid}] = current_output_name(cx_.catalog(), node, cn, ouid, k);
      ++k;
    }
  }

  // Inputs and outputs of the interface that no bridge node uses are not kept.
  void note_unbridged(const GraphInterface& iface) const {
    for (auto& [uid, pi] : iface.image_inputs)
      if (!iface.bridged_inputs.count(uid))
        cx_.note({}, "image input '" + child_v(pi, "identifier") + "' has no input node; not kept");
    for (auto& [uid, go] : iface.outputs)
      if (!iface.bridged_outputs.count(uid))
        cx_.note({},
                 "graph output '" + child_v(go, "identifier") + "' has no output node; not kept");
  }

  // The connections of node i (element cn) into its inputs, slots under their current names.
  void connect(pugi::xml_node cn, const NodeIndex& index, size_t i, Graph& g) const {
    Node& node = g.nodes[i];
    for (auto conns : {cn.child("connections"), cn.child("connexions")})
      for (auto c : conns.children()) {
        std::string slot = current_input_slot(cx_.catalog(), node, child_v(c, "identifier"));
        std::string ref = child_v(c, "connRef");
        auto it = index.by_uid.find(ref);
        if (it == index.by_uid.end())
          cx_.fail(node.id, slot, "connection to missing node uid " + ref);
        Connection conn;
        conn.node = g.nodes[it->second].id;
        if (has_v(c.child("connRefOutput"))) {
          std::string ouid = child_v(c, "connRefOutput");
          auto ot = index.out_refs.find({it->second, ouid});
          if (ot == index.out_refs.end())
            cx_.fail(node.id, slot,
                     "connection to missing output uid " + ouid + " of node " + conn.node);
          conn.output = ot->second;
        }
        if (!node.inputs.emplace(slot, conn).second)
          cx_.fail(node.id, slot, "input slot connected twice");
      }
  }

  // GUI comments attached to nodes become node comments; other GUI objects are not kept.
  void read_comments(pugi::xml_node ge, const NodeIndex& index, Graph& g) {
    for (auto go : ge.child("GUIObjects").children("GUIObject")) {
      std::string dep = child_v(go, "GUIDependency");
      if (child_v(go, "type") == "COMMENT" && starts_with(dep, "NODE?")) {
        auto it = index.by_uid.find(dep.substr(5));
        if (it != index.by_uid.end() && g.nodes[it->second].comment.empty()) {
          g.nodes[it->second].comment = child_v(go, "GUIName");
          continue;
        }
      }
      cx_.skipped("GUIObject " + child_v(go, "type"));
    }
  }

  // A parameter equal to its default with the default inheritance carries no meaning: the IR
  // leaves it out (its canonical form, which CompactSBS writes and reads back exactly). Custom
  // nodes keep their own parameters: the file's interface is made of them and its defaults are
  // placeholders, not the library graph's; their common parameters have the catalog's defaults.
  void drop_default_params(Node& node) const {
    const NodeDef* def = node_def(node, cx_.catalog());
    if (!def) return;
    for (auto it = node.params.begin(); it != node.params.end();) {
      if (node.custom_def && !cx_.is_common(it->first)) {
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
