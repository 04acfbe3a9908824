#include "dataset/prep.h"

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "catalog/catalog_versions.h"
#include "compact/compact.h"
#include "core/diagnostic.h"
#include "core/file_util.h"
#include "dataset/package_set.h"
#include "fn/fn_dynamic.h"
#include "fn/fn_ops.h"
#include "fn/fn_typecheck.h"
#include "graph/validate.h"
#include "sbs/sbs_reader.h"
#include "sbs/sbs_versions.h"

namespace mm {
namespace fs = std::filesystem;

namespace {

// Thrown inside prep_graph for a graph that must be dropped.
struct Reject {
  std::string category;
  std::string reason;
};

[[noreturn]] void reject(std::string category, std::string reason) {
  throw Reject{std::move(category), std::move(reason)};
}

std::string str_param(const Node& n, const char* name) {
  auto it = n.params.find(name);
  if (it == n.params.end()) return {};
  if (auto s = std::get_if<std::string>(&it->second.value)) return *s;
  return {};
}

// Keeps the nodes that feed `roots` (transitively), in their original order.
void prune(Graph& g, const std::vector<std::string>& roots) {
  std::set<std::string> keep;
  std::vector<std::string> stack = roots;
  while (!stack.empty()) {
    std::string id = stack.back();
    stack.pop_back();
    if (!keep.insert(id).second) continue;
    if (const Node* n = g.find(id))
      for (const auto& [slot, c] : n->inputs) stack.push_back(c.node);
  }
  std::erase_if(g.nodes, [&](const Node& n) { return !keep.count(n.id); });
}

// A local sub-graph instance: a custom library node whose package is this one or a file path.
bool is_local_instance(const Node& n) {
  if (!n.custom_def || n.custom_def->kind != NodeKind::Library) return false;
  const std::string& p = n.custom_def->sbs_package;
  return p == "?himself" || p.find("://") == std::string::npos;
}

bool uses_function_instances(const FunctionGraph& fn) {
  return std::any_of(fn.nodes.begin(), fn.nodes.end(),
                     [](const FnNode& n) { return n.op == "instance"; });
}

template <class F>
void for_each_function(const Node& n, F&& f) {
  for (const auto& [name, p] : n.params)
    if (p.function) f(*p.function);
  if (n.fxmap)
    for (const auto& fx : n.fxmap->nodes)
      for (const auto& [name, fn] : fx.dynamic)
        if (fn) f(*fn);
}

// Name read by a `get_*` node, or null.
const std::string* get_name(const FnNode& n) {
  if (n.op.rfind("get_", 0) != 0 || !n.inputs.empty()) return nullptr;
  auto it = n.data.find(n.op);
  if (it == n.data.end()) return nullptr;
  return std::get_if<std::string>(&it->second);
}

// What an exposed sub-graph parameter is bound to.
struct Binding {
  Value value;
  std::shared_ptr<const FunctionGraph> function;  // set: the instance's dynamic value
};

// Drops nodes the root does not reach (left behind by substitutions), keeping their order.
void compact_function(FunctionGraph& fn) {
  if (fn.root < 0 || fn.root >= int(fn.nodes.size())) return;
  std::vector<bool> reach(fn.nodes.size(), false);
  std::vector<int> stack{fn.root};
  while (!stack.empty()) {
    int i = stack.back();
    stack.pop_back();
    if (i < 0 || i >= int(fn.nodes.size()) || reach[i]) continue;
    reach[i] = true;
    for (const auto& [slot, src] : fn.nodes[i].inputs) stack.push_back(src);
  }
  std::vector<int> remap(fn.nodes.size(), -1);
  FunctionGraph out;
  for (size_t i = 0; i < fn.nodes.size(); ++i)
    if (reach[i]) {
      remap[i] = int(out.nodes.size());
      out.nodes.push_back(fn.nodes[i]);
    }
  for (auto& n : out.nodes)
    for (auto& [slot, src] : n.inputs) src = src >= 0 && src < int(remap.size()) ? remap[src] : -1;
  out.root = remap[fn.root];
  fn = std::move(out);
}

// Binds the sub-graph parameter reads of `fn`: constants become constant nodes, dynamic
// instance values are spliced in. Throws Reject when a read cannot be bound exactly.
// Gives a string value a parameter of the parent graph and returns its identifier: function
// graphs have no string constant, so a bound string is read from there.
using StringParamFn = std::function<std::string(const std::string& name, const std::string& v)>;

// The result type of an instance's dynamic value. Function graphs are strictly typed (no
// implicit conversion, reference functions_fxmap.md 1.2), but an `instance` node declares the
// "any" mask 118772 rather than a type: its real type is the callee's result (1.1).
ValueType dynamic_value_type(const FunctionGraph& f, const std::vector<FunctionDef>* functions,
                             const std::string& where, const std::string& name) {
  if (f.root < 0 || f.root >= int(f.nodes.size()))
    reject("cannot bind", where + ": the dynamic value of parameter '" + name + "' has no root");
  if (f.nodes[f.root].op != "instance") return f.nodes[f.root].type;
  try {
    return typecheck_function(f, functions).types.at(f.root);
  } catch (const UserError& e) {
    reject("cannot bind", where + ": the dynamic value of parameter '" + name +
                              "' does not type-check: " + e.diagnostic().message);
  }
}

// The instance's value inputs ("#name") that spliced dynamic values read, as named on the node
// that receives them: a name its own value inputs already use gets a new one.
struct ValueInputNames {
  std::map<std::string, std::string> rename;  // instance's name -> node's, where they differ
  std::map<std::string, std::string> read;    // node's name -> instance's, filled by binding
};

// `functions`: the package functions the instance's dynamic values may call. `value_inputs`:
// how the spliced dynamic values' reads of the instance's value inputs are named (null: such
// a read is rejected).
FunctionGraph bind_function(const FunctionGraph& fn, const std::map<std::string, Binding>& b,
                            const std::string& where, const StringParamFn& string_param = {},
                            const std::vector<FunctionDef>* functions = nullptr,
                            ValueInputNames* value_inputs = nullptr) {
  std::set<std::string> set_names;
  for (const FnNode& n : fn.nodes)
    if (n.op == "set")
      if (auto it = n.data.find("set"); it != n.data.end())
        if (auto* s = std::get_if<std::string>(&it->second)) set_names.insert(*s);
  FunctionGraph r = specialize_function(fn, [&](std::string_view name) -> std::optional<Value> {
    auto it = b.find(std::string(name));
    if (it == b.end() || it->second.function) return std::nullopt;
    return it->second.value;
  });
  bool spliced = false;
  // Only the original nodes: spliced ones read the parent's parameters (maybe of the same name).
  const size_t original = r.nodes.size();
  for (size_t k = 0; k < original; ++k) {
    const std::string* name = get_name(r.nodes[k]);
    if (!name || set_names.count(*name)) continue;
    auto it = b.find(*name);
    if (it == b.end()) continue;
    if (!it->second.function && string_param && r.nodes[k].op == "get_string")
      if (auto* sv = std::get_if<std::string>(&it->second.value)) {
        r.nodes[k].data[r.nodes[k].op] = string_param(*name, *sv);
        continue;
      }
    if (!it->second.function)
      reject("cannot bind", where + ": the value of parameter '" + *name +
                                "' does not convert to the type read (" +
                                std::string(type_name(r.nodes[k].type)) + ")");
    const FunctionGraph& f = *it->second.function;
    const ValueType vt = dynamic_value_type(f, functions, where, *name);
    if (vt != r.nodes[k].type)
      reject("cannot bind", where + ": the dynamic value of parameter '" + *name + "' is " +
                                std::string(type_name(vt)) + ", the read is " +
                                std::string(type_name(r.nodes[k].type)) +
                                " (function graphs do not convert)");
    for (const FnNode& n : f.nodes) {
      const std::string* inner = get_name(n);
      if (!inner || inner->empty()) continue;
      if ((*inner)[0] == '$')
        reject("cannot bind", where + ": the dynamic value of parameter '" + *name +
                                  "' reads built-in " + *inner + " of the instance node");
      if ((*inner)[0] == '#' && !value_inputs)
        reject("cannot bind", where + ": the dynamic value of parameter '" + *name +
                                  "' reads value input " + *inner + " of the instance node");
    }
    int offset = int(r.nodes.size());
    for (FnNode n : f.nodes) {
      for (auto& [slot, src] : n.inputs) src += offset;
      // A value input of the instance node: the node receiving the value gets that input.
      if (const std::string* inner = get_name(n); inner && !inner->empty() && (*inner)[0] == '#') {
        const std::string from = *inner;
        auto rn = value_inputs->rename.find(from);
        const std::string to = rn == value_inputs->rename.end() ? from : rn->second;
        n.data[n.op] = to;
        value_inputs->read[to] = from;
      }
      r.nodes.push_back(std::move(n));
    }
    int new_src = f.root + offset;
    for (size_t j = 0; j < r.nodes.size(); ++j)
      for (auto& [slot, src] : r.nodes[j].inputs)
        if (src == int(k)) src = new_src;
    if (r.root == int(k)) r.root = new_src;
    spliced = true;
  }
  if (spliced) compact_function(r);
  return r;
}

// Gives the inlined nodes `out` of instance `inst` (of `sub`) what they inherited from the
// instance, expressed against the parent graph (Designer's inheritance, reference
// atomic_nodes.md 1.1; the engine resolves the same rules):
// - outputsize: a node relative to the parent (or relative to an input it does not have) took
//   the instance's size; it becomes the instance's size plus its offset: absolute when the
//   instance is absolute, relative to the parent with the offsets added when it is relative.
//   Absolute nodes and nodes relative to a connected input are unchanged.
// - randomseed: offsets add the same way; an absolute instance seed makes them absolute.
// - format, tiling, pixelratio: a relative value is the parent's; an absolute instance value
//   becomes the absolute value of every node that did not set its own.
// The instance's parameter is its own, else the sub-graph's base parameter (the default of its
// instances). What cannot be said against the parent is rejected.
void inherit_instance_base_params(const Node& inst, const Graph& sub, const Catalog& cat,
                                  const std::string& where, std::vector<Node>& out) {
  const NodeDef* inst_def = node_def(inst, cat);
  bool inst_has_input = false;
  for (const auto& [slot, c] : inst.inputs)
    if (!is_value_slot(slot)) inst_has_input = true;
  for (const ParamDef& c : cat.common_params()) {
    // Round-trip only, no effect on the image (see catalog/common.yaml).
    if (c.name == "quality" || c.name == "pixelsize") continue;
    const Param* p = nullptr;
    if (auto it = inst.params.find(c.name); it != inst.params.end())
      p = &it->second;
    else if (auto jt = sub.base_params.find(c.name); jt != sub.base_params.end())
      p = &jt->second;
    if (!p) continue;
    auto cannot = [&](const std::string& why) {
      reject("cannot bind", where + ": base parameter '" + c.name + "' " + why);
    };
    if (p->function) cannot("is a function; the inlined nodes cannot inherit it");
    const ParamDef* ipd = inst_def ? inst_def->find_param(c.name) : nullptr;
    Inherit inh = p->inherit ? *p->inherit : ipd ? ipd->default_inherit : c.default_inherit;
    const bool is_size = c.name == "outputsize", is_seed = c.name == "randomseed";
    if (is_size && inh == Inherit::RelativeToInput) {
      if (inst_has_input) {
        // The instance's size is its input's, which inlined nodes without that input cannot
        // refer to. At offset 0 they take the parent's size instead, equal unless the input's
        // size differs from the parent's (an approximation kept from before).
        if (auto* v = std::get_if<Int2>(&p->value); v && *v == Int2{0, 0}) continue;
        cannot(
            "is relative to the instance's input with an offset; the inlined nodes cannot "
            "inherit it");
      }
      inh = Inherit::RelativeToParent;  // no input: relative to the parent, as the engine does
    }
    // An identity: nothing to change.
    if (inh != Inherit::Absolute) {
      if (!is_size && !is_seed) continue;
      if (is_size && std::get_if<Int2>(&p->value) && std::get<Int2>(p->value) == Int2{0, 0})
        continue;
      if (is_seed && std::get_if<int32_t>(&p->value) && std::get<int32_t>(p->value) == 0) continue;
    }
    if (is_size ? !std::holds_alternative<Int2>(p->value)
                : !std::holds_alternative<int32_t>(p->value))
      cannot("has a value of the wrong type");
    for (Node& m : out) {
      const NodeDef* d = node_def(m, cat);
      const ParamDef* pd = d ? d->find_param(c.name) : nullptr;
      if (!pd)
        reject("cannot bind", where + ": node " + m.id + " has no base parameter '" + c.name +
                                  "' to inherit the instance's");
      auto it = m.params.find(c.name);
      Param q;
      if (it != m.params.end())
        q = it->second;
      else
        q.value = pd->default_value;
      if (q.function)
        reject("cannot bind", where + ": node " + m.id + ": base parameter '" + c.name +
                                  "' is a function; it cannot inherit the instance's");
      Inherit mi = q.inherit ? *q.inherit : pd->default_inherit;
      bool connected = false;
      for (const PortDef& in : d->inputs)
        if (m.inputs.count(in.name)) connected = true;
      if (mi == Inherit::Absolute) continue;
      if (is_size && mi == Inherit::RelativeToInput && connected) continue;
      if (is_size) {
        auto* b = std::get_if<Int2>(&q.value);
        if (!b) reject("cannot bind", where + ": node " + m.id + ": outputsize is not an int2");
        Int2 a = std::get<Int2>(p->value);
        q.value = Int2{a[0] + (*b)[0], a[1] + (*b)[1]};
      } else if (is_seed) {
        auto* b = std::get_if<int32_t>(&q.value);
        if (!b) reject("cannot bind", where + ": node " + m.id + ": randomseed is not an int");
        q.value = std::get<int32_t>(p->value) + *b;
      } else {
        q.value = p->value;
      }
      q.inherit = inh == Inherit::Absolute ? Inherit::Absolute : Inherit::RelativeToParent;
      m.params[c.name] = std::move(q);
    }
  }
}

// A node kept with a file's interface because its package is a local copy of one of
// Substance's library graphs (`tile_generator_color LEGACY.sbs`) that cannot be found: the
// catalog's implementation of that graph, in the first of its forms the node's interface fits
// (current forms first, then the versions). The node becomes that catalog type, its parameters
// converted, and references to its outputs in `g` renamed. False (nothing changed) when no
// form fits.
bool bind_to_library(Graph& g, size_t index, const Catalog& cat, std::string& form) {
  Node& n = g.nodes[index];
  const NodeDef& file = *n.custom_def;
  struct Form {
    const NodeDef* def;
    const NodeVersion* version;
  };
  std::vector<Form> forms;
  for (const auto& d : cat.nodes())
    if (d->kind == NodeKind::Library && d->sbs_graph == file.sbs_graph)
      forms.push_back({d.get(), nullptr});
  for (const auto& d : cat.nodes())
    for (const auto& v : d->versions)
      if (v.graph == file.sbs_graph) forms.push_back({d.get(), &v});
  std::set<std::string> common;
  for (const auto& c : cat.common_params()) common.insert(c.name);
  for (const Form& f : forms) {
    const NodeDef& def = *f.def;
    const NodeVersion* v = f.version;
    Node m = n;
    m.custom_def.reset();
    m.type = def.name;
    m.version = v ? v->id : "";
    m.params.clear();
    m.inputs.clear();
    bool ok = true;
    for (const auto& [name, p] : n.params) {
      if (common.count(name)) {
        m.params[name] = p;
        continue;
      }
      const ParamMapping* pm = v ? v->from_file(name) : nullptr;
      if (pm) {
        if (pm->kept()) m.params[name] = p;
        if (pm->to.empty()) continue;
        const ParamDef* cur = def.find_param(pm->to);
        Param q = p;
        if (p.function) {
          q.function = function_from_file(*pm, *cur, *p.function);
          q.value = cur->default_value;
          if (!q.function) ok = false;
        } else if (auto cv = value_from_file(*pm, *cur, p.value)) {
          q.value = *cv;
        } else {
          ok = false;
        }
        m.params[pm->to] = std::move(q);
        continue;
      }
      const ParamDef* cur = v && v->exclusive ? nullptr : def.find_param_or_alias(name);
      if (!cur) {
        ok = false;
        break;
      }
      Param q = p;
      if (p.function) q.value = cur->default_value;
      if (!p.function && type_of(q.value) != cur->type) {
        auto cv = convert_value(q.value, cur->type);
        if (!cv)
          ok = false;
        else
          q.value = *cv;
      }
      m.params[cur->name] = std::move(q);
    }
    for (const auto& [slot, c] : n.inputs) {
      if (is_value_slot(slot)) {
        m.inputs[slot] = c;
        continue;
      }
      auto cur = v ? v->input_from_file(slot, def)
                   : (def.find_input_or_alias(slot)
                          ? std::optional<std::string>(def.find_input_or_alias(slot)->name)
                          : std::nullopt);
      if (!cur)
        ok = false;
      else
        m.inputs[*cur] = c;
    }
    std::map<std::string, std::string> out_names;  // file output -> current
    for (const PortDef& o : file.outputs) {
      auto cur = v ? v->output_from_file(o.name, def)
                   : (def.find_output_or_alias(o.name)
                          ? std::optional<std::string>(def.find_output_or_alias(o.name)->name)
                          : std::nullopt);
      if (!cur && def.outputs.size() == 1 && file.outputs.size() == 1) cur = def.outputs[0].name;
      if (!cur || cur->empty()) {
        ok = false;
        break;
      }
      out_names[o.name] = def.outputs.size() == 1 ? "" : *cur;
    }
    if (!ok) continue;
    for (Node& other : g.nodes)
      for (auto& [slot, c] : other.inputs)
        if (c.node == n.id)
          if (auto it = out_names.find(c.output); it != out_names.end()) c.output = it->second;
    form = def.name + (v ? " (form " + v->id + ")" : "");
    n = std::move(m);
    return true;
  }
  return false;
}

class Prep {
 public:
  Prep(const PrepLoader& loader, const PrepGraphOptions& opts, const PrepPackage& root)
      : loader_(loader),
        opts_(opts),
        cat_(opts.catalog ? *opts.catalog : Catalog::builtin()),
        root_(root) {}

  bool needs_functions = false;
  std::vector<PrepLeftInstance> left;
  std::vector<PrepLibraryCopy> library_copies;

  // Inlines every local instance of `g` (a graph of `ctx`), recursively.
  void inline_all(const PrepPackage& ctx, Graph& g, int depth, std::vector<std::string>& stack) {
    for (size_t i = 0; i < g.nodes.size();) {
      if (!is_local_instance(g.nodes[i]) ||
          (g.nodes[i].custom_def && !g.nodes[i].custom_def->unavailable.empty())) {
        ++i;
        continue;
      }
      if (depth == 0 && opts_.keep_uninlinable) {
        // One instance that cannot be inlined must not take the rest of the graph with it:
        // splice edits references across the graph, so a failure restores the graph as it was.
        Graph before = g;
        try {
          i = inline_one(ctx, g, i, depth, stack);
        } catch (const Reject& e) {
          g = std::move(before);
          Node& n = g.nodes[i];
          auto def = std::make_shared<NodeDef>(*n.custom_def);
          const std::string self = "node " + n.id + ": ";
          def->unavailable = e.reason.rfind(self, 0) == 0 ? e.reason.substr(self.size()) : e.reason;
          n.custom_def = std::move(def);
          left.push_back({n.id, e.category, e.reason});
          stack.resize(1);
          ++i;
        }
        continue;
      }
      i = inline_one(ctx, g, i, depth, stack);
    }
  }

  // Inlines instance g.nodes[i]; returns the index after the nodes that replace it.
  size_t inline_one(const PrepPackage& ctx, Graph& g, size_t i, int depth,
                    std::vector<std::string>& stack) {
    {
      Node inst = g.nodes[i];
      const NodeDef& d = *inst.custom_def;
      const PrepPackage* sub_ctx = &ctx;
      if (d.sbs_package != "?himself") {
        // A compiled .sbsar has no graph to inline, unless the loader finds its source .sbs
        // (through the package search path).
        const bool sbsar = d.sbs_package.ends_with(".sbsar");
        std::string err;
        sub_ctx = loader_ ? loader_(ctx, d.sbs_package, err) : nullptr;
        if (!sub_ctx && opts_.keep_uninlinable) {
          // A local copy of a library graph that is not there: the library has it.
          std::string form;
          if (bind_to_library(g, i, cat_, form)) {
            library_copies.push_back({g.nodes[i].id, d.sbs_package, form});
            return i + 1;
          }
        }
        if (!sub_ctx && sbsar)
          reject("dependency not inlinable",
                 "node " + inst.id + ": " +
                     (err.empty() ? "dependency '" + d.sbs_package +
                                        "' is a compiled .sbsar (no graph to inline)"
                                  : err));
        if (!sub_ctx)
          reject("dependency not found",
                 "node " + inst.id + ": " +
                     (err.empty() ? "dependency '" + d.sbs_package + "' cannot be found" : err));
      }
      const Graph* sub = sub_ctx->package->find_graph(d.sbs_graph);
      if (!sub)
        reject("dependency not found", "node " + inst.id + ": graph '" + d.sbs_graph +
                                           "' is not in '" + d.sbs_package + "'");
      std::string key = sub_ctx->key + "/" + sub->name;
      if (std::find(stack.begin(), stack.end(), key) != stack.end())
        reject("recursive sub-graph", "node " + inst.id + ": graph '" + sub->name +
                                          "' instances itself (directly or indirectly)");
      if (depth >= opts_.max_inline_depth)
        reject("sub-graphs too deep", "node " + inst.id + ": sub-graphs nested deeper than " +
                                          std::to_string(opts_.max_inline_depth));
      Graph copy = *sub;
      stack.push_back(key);
      inline_all(*sub_ctx, copy, depth + 1, stack);
      stack.pop_back();
      if (sub_ctx->package != root_.package && !opts_.foreign_functions)
        for (const Node& n : copy.nodes)
          for_each_function(n, [&](const FunctionGraph& f) {
            if (uses_function_instances(f))
              reject("cannot bind", "node " + inst.id + ": graph '" + sub->name +
                                        "' calls functions of another package");
          });
      std::vector<Node> spliced = splice(g, inst, copy, &ctx.package->functions);
      g.nodes.erase(g.nodes.begin() + i);
      g.nodes.insert(g.nodes.begin() + i, spliced.begin(), spliced.end());
      i += spliced.size();
      // Bound early so a recursive explosion stops long before memory does.
      if (int(g.nodes.size()) > 8 * opts_.max_nodes)
        reject("too many nodes", "more than " + std::to_string(8 * opts_.max_nodes) +
                                     " nodes while inlining sub-graphs");
    }
    return i;
  }

 private:
  const PrepLoader& loader_;
  const PrepGraphOptions& opts_;
  const Catalog& cat_;
  const PrepPackage& root_;

  // The nodes replacing instance `inst` of `sub` in `g`; rewires g's references to `inst`.
  // `parent_functions`: the functions of g's package (what inst's dynamic values may call).
  std::vector<Node> splice(Graph& g, const Node& inst, const Graph& sub,
                           const std::vector<FunctionDef>* parent_functions) {
    std::string where = "node " + inst.id + " (graph '" + sub.name + "')";

    // Exposed parameters: the instance's value, else the sub-graph's default.
    std::map<std::string, Binding> bind;
    for (const GraphParam& p : sub.params) {
      Binding b;
      b.value = p.default_value;
      if (auto it = inst.params.find(p.id); it != inst.params.end()) {
        b.value = it->second.value;
        b.function = it->second.function;
      }
      bind[p.id] = std::move(b);
    }

    // Bound strings become parameters of the parent graph (one per instance and name).
    std::map<std::string, std::string> string_ids;
    StringParamFn string_param = [&](const std::string& name, const std::string& v) {
      if (auto it = string_ids.find(name); it != string_ids.end()) return it->second;
      std::string id = inst.id + "__" + name;
      for (int k = 2; g.find_param(id); ++k) id = inst.id + "__" + name + "_" + std::to_string(k);
      GraphParam gp;
      gp.id = id;
      gp.type = ValueType::String;
      gp.default_value = v;
      gp.doc = "Value of parameter '" + name + "' of inlined sub-graph instance " + inst.id;
      g.params.push_back(std::move(gp));
      return string_ids[name] = id;
    };

    // Names for the instance's value inputs on node m: their own, unless m has a value input
    // of that name (then "#<instance>__<name>").
    auto value_input_names = [&](const Node& m) {
      ValueInputNames names;
      std::set<std::string> of_inst;
      for (const auto& [v, t] : inst.value_inputs) of_inst.insert(v);
      for (const auto& [v, c] : inst.inputs)
        if (is_value_slot(v)) of_inst.insert(v);
      auto taken = [&](const std::string& v) {
        return m.inputs.count(v) || m.value_inputs.count(v) || of_inst.count(v);
      };
      for (const std::string& v : of_inst) {
        if (!m.inputs.count(v) && !m.value_inputs.count(v)) continue;
        std::string to = "#" + inst.id + "__" + v.substr(1);
        for (int k = 2; taken(to); ++k)
          to = "#" + inst.id + "__" + v.substr(1) + "_" + std::to_string(k);
        names.rename[v] = to;
      }
      return names;
    };
    // The instance's value inputs that spliced dynamic values read move to node m, which now
    // computes those values (an unconnected one stays declared and unconnected).
    auto take_value_inputs = [&](Node& m, const std::string& sub_id,
                                 const std::map<std::string, std::string>& reads) {
      for (const auto& [to, from] : reads) {
        // value_input_names made the names unique on m.
        MM_INTERNAL_ASSERT(!m.inputs.count(to) && !m.value_inputs.count(to));
        if (auto it = inst.inputs.find(from); it != inst.inputs.end()) m.inputs[to] = it->second;
        if (auto it = inst.value_inputs.find(from); it != inst.value_inputs.end())
          m.value_inputs[to] = it->second;
        else if (!m.inputs.count(to))
          reject("cannot bind", where + ", node " + sub_id + ": the instance has no value input " +
                                    from + " that its dynamic values read");
      }
    };

    std::set<std::string> used;
    for (const Node& n : g.nodes) used.insert(n.id);
    std::map<std::string, std::string> new_id;
    std::map<std::string, Connection> input_src;  // sub input node id -> parent source
    std::map<std::string, const Node*> outputs;   // identifier -> sub output node
    std::vector<Node> out;
    for (const Node& n : sub.nodes) {
      if (n.type == "output") {
        outputs[str_param(n, "identifier")] = &n;
        continue;
      }
      if (n.custom_def && n.custom_def->name == kValueInputType)
        reject("cannot bind", where + ": value input node " + n.id +
                                  " (a connectable parameter) cannot be inlined");
      if (n.type == "input_color" || n.type == "input_grayscale" || n.type == kValueInputType) {
        auto it = inst.inputs.find(str_param(n, "identifier"));
        if (it != inst.inputs.end()) {
          input_src[n.id] = it->second;
          continue;
        }
      }
      std::string id = inst.id + "__" + n.id;
      for (int k = 2; used.count(id); ++k) id = inst.id + "__" + n.id + "_" + std::to_string(k);
      used.insert(id);
      new_id[n.id] = id;
    }
    auto map_conn = [&](const Connection& c) -> Connection {
      if (auto it = input_src.find(c.node); it != input_src.end()) return it->second;
      auto it = new_id.find(c.node);
      if (it == new_id.end())
        reject("cannot bind", where + ": connection to node " + c.node + " that cannot be mapped");
      return {it->second, c.output};
    };

    for (const Node& n : sub.nodes) {
      auto idit = new_id.find(n.id);
      if (idit == new_id.end()) continue;
      Node m = n;
      m.id = idit->second;
      m.gui_pos.reset();
      if (n.type == kValueInputType) {
        // An unconnected value input outputs the parameter's bound value: a value processor
        // computing that value (the instance's dynamic value, or the constant) does the same.
        const std::string pid = str_param(n, "identifier");
        const GraphParam* gp = sub.find_param(pid);
        auto b = bind.find(pid);
        if (!gp || b == bind.end())
          reject("cannot bind", where + ": value input node " + n.id + " refers to '" + pid +
                                    "', which is not a parameter of the sub-graph");
        Node vp;
        vp.id = m.id;
        vp.type = "valueprocessor";
        Param fp;
        fp.value = std::string();
        if (b->second.function) {
          fp.function = b->second.function;
          std::map<std::string, std::string> reads;  // a new node: no name to avoid
          for (const FnNode& fnode : fp.function->nodes)
            if (const std::string* v = get_name(fnode); v && !v->empty() && (*v)[0] == '#')
              reads[*v] = *v;
          take_value_inputs(vp, n.id, reads);
        } else {
          auto cv = convert_value(b->second.value, gp->type);
          const std::string_view op = const_opcode(gp->type);
          if (!cv || op.empty())
            reject("cannot bind",
                   where + ": value of parameter '" + pid + "' is not a bool, int or float value");
          FunctionGraph f;
          FnNode c;
          c.op = std::string(op);
          c.type = gp->type;
          c.data[c.op] = *cv;
          f.nodes.push_back(std::move(c));
          f.root = 0;
          fp.function = std::make_shared<const FunctionGraph>(std::move(f));
        }
        vp.params["function"] = std::move(fp);
        out.push_back(std::move(vp));
        continue;
      }
      if (n.type == "input_color" || n.type == "input_grayscale") {
        // An unbound input outputs its default: a uniform color does the same.
        bool color = n.type == "input_color";
        Node u;
        u.id = m.id;
        u.type = "uniform";
        u.params["colorswitch"].value = color;
        Float4 c{0, 0, 0, 1};
        if (auto it = n.params.find("default"); it != n.params.end()) {
          if (auto* f4 = std::get_if<Float4>(&it->second.value)) c = *f4;
          if (auto* f = std::get_if<float>(&it->second.value)) c = Float4{*f, *f, *f, 1};
        }
        u.params["outputcolor"].value = c;
        out.push_back(std::move(u));
        continue;
      }
      for (auto& [slot, c] : m.inputs) c = map_conn(c);
      ValueInputNames value_reads = value_input_names(m);
      for (auto& [name, p] : m.params)
        if (p.function)
          p.function = std::make_shared<const FunctionGraph>(
              bind_function(*p.function, bind, where + ", node " + n.id + ", " + name, string_param,
                            parent_functions, &value_reads));
      if (m.fxmap) {
        auto fx = std::make_shared<FxMap>(*m.fxmap);
        for (auto& fxn : fx->nodes)
          for (auto& [name, fn] : fxn.dynamic)
            if (fn)
              fn = std::make_shared<const FunctionGraph>(
                  bind_function(*fn, bind, where + ", node " + n.id + ", fx-map " + name,
                                string_param, parent_functions, &value_reads));
        m.fxmap = fx;
      }
      take_value_inputs(m, n.id, value_reads.read);
      out.push_back(std::move(m));
    }

    // Sources of the sub-graph's outputs, for the parent's references to the instance.
    std::map<std::string, std::string> open_outputs;  // output name -> its black stand-in
    auto output_source = [&](const std::string& name) -> Connection {
      const Node* o = nullptr;
      if (auto it = outputs.find(name); it != outputs.end()) o = it->second;
      if (!o && name.empty() && inst.custom_def->outputs.size() == 1) {
        if (auto it = outputs.find(inst.custom_def->outputs[0].name); it != outputs.end())
          o = it->second;
        else if (outputs.size() == 1)
          o = outputs.begin()->second;
      }
      if (!o)
        reject("cannot bind", where + ": output '" + name + "' is not an output of the sub-graph");
      auto it = o->inputs.find("inputNodeOutput");
      if (it == o->inputs.end()) {
        // An open output renders black, as in Designer: a uniform black node stands for it.
        if (auto have = open_outputs.find(name); have != open_outputs.end())
          return {have->second, ""};
        std::string id = inst.id + "__open_" + prep_sanitize(name.empty() ? "output" : name);
        for (int k = 2; used.count(id); ++k)
          id = inst.id + "__open_" + prep_sanitize(name) + "_" + std::to_string(k);
        used.insert(id);
        bool color = true;
        if (const PortDef* od = inst.custom_def->find_output(name.empty() ? o->id : name))
          color = od->type != PortType::Gray;
        Node u;
        u.id = id;
        u.type = "uniform";
        u.params["colorswitch"].value = color;
        u.params["outputcolor"].value = Float4{0, 0, 0, 1};
        out.push_back(std::move(u));
        open_outputs[name] = id;
        return {id, ""};
      }
      return map_conn(it->second);
    };
    for (Node& n : g.nodes)
      for (auto& [slot, c] : n.inputs)
        if (c.node == inst.id) c = output_source(c.output);
    inherit_instance_base_params(inst, sub, cat_, where, out);
    return out;
  }
};

// A package of Substance's standard node library: `sbs://<name>.sbs` at the library root. Other
// sbs:// paths (sbs://materials/pbr/concrete_044.sbs) are Substance's bundled materials, graphs
// that ship with Designer's resources but are not library nodes.
bool is_standard_library_package(const std::string& p) {
  constexpr std::string_view scheme = "sbs://";
  if (p.rfind(scheme, 0) != 0) return false;
  std::string_view rest = std::string_view(p).substr(scheme.size());
  return rest.size() > 4 && rest.ends_with(".sbs") && rest.find('/') == std::string_view::npos;
}

// Only standard-library nodes stay as references (DESIGN: preprocessing). Local instances are
// inlined before this runs, so a remaining library node of the file's own interface (not in the
// catalog) whose package is not a standard-library package refers to a graph prep cannot see:
// the graph is dropped. A standard-library node the catalog lacks is kept (it is a missing node
// type of ours, counted by the corpus coverage, not a property of the graph).
void check_references(const Graph& g) {
  for (const Node& n : g.nodes) {
    if (!n.custom_def || n.custom_def->kind != NodeKind::Library) continue;
    const std::string& p = n.custom_def->sbs_package;
    if (is_standard_library_package(p)) continue;
    std::string what = p.rfind("sbs://", 0) == 0
                           ? "is outside Substance's node library (a bundled material, not a "
                             "standard-library node)"
                           : "is neither a standard-library package nor a local file";
    reject("dependency not inlinable", "node " + n.id + ": dependency '" + p + "' " + what +
                                           "; its graph '" + n.custom_def->sbs_graph +
                                           "' is not available to inline");
  }
}

void check_content(const Graph& g) {
  for (const Node& n : g.nodes) {
    std::string filter = n.custom_def ? n.custom_def->sbs_filter : std::string();
    if (n.type == "bitmap" || filter == "bitmap")
      reject("bitmap or SVG node", "bitmap node " + n.id);
    if (filter == "svg") reject("bitmap or SVG node", "SVG node " + n.id);
    if (filter == "text") reject("bitmap or SVG node", "text node " + n.id + " (font resource)");
    for (const auto& [name, p] : n.params)
      if (auto* s = std::get_if<std::string>(&p.value); s && s->rfind("pkg://", 0) == 0)
        reject("bitmap or SVG node", "node " + n.id + " uses package resource " + *s);
  }
}

}  // namespace

std::string prep_sanitize(std::string_view s) {
  std::string out;
  for (char ch : s) {
    unsigned char c = static_cast<unsigned char>(ch);
    if (std::isalnum(c))
      out += static_cast<char>(std::tolower(c));
    else if (!out.empty() && out.back() != '_')
      out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out.empty() ? "graph" : out;
}

PrepGraphResult prep_graph(const PrepPackage& pkg, const Graph& g, const PrepLoader& loader,
                           const PrepGraphOptions& opts) {
  const Catalog& cat = opts.catalog ? *opts.catalog : Catalog::builtin();
  PrepGraphResult r;
  r.nodes_before = int(g.nodes.size());
  try {
    Graph w = g;
    // 1. PBR outputs only (the first of each usage), usages canonical.
    std::set<std::string> seen;
    std::vector<std::string> roots;
    std::erase_if(w.nodes, [&](Node& n) {
      if (n.type != "output") return false;
      // An unconnected output produces nothing worth learning.
      if (!n.inputs.count("inputNodeOutput")) return true;
      std::string u = canonical_usage(str_param(n, "usage"));
      if (!is_pbr_usage(u) || !seen.insert(u).second) return true;
      n.params["usage"].value = u;
      roots.push_back(n.id);
      return false;
    });
    if (roots.empty()) reject("no PBR output", "no output with a PBR usage");
    // 2. Prune, 3. inline local sub-graphs, then prune what the sub-graphs left unused.
    prune(w, roots);
    Prep prep(loader, opts, pkg);
    std::vector<std::string> stack{pkg.key + "/" + g.name};
    prep.inline_all(pkg, w, 0, stack);
    prune(w, roots);
    // 5. Rejections.
    check_references(w);
    check_content(w);
    if (int(w.nodes.size()) > opts.max_nodes)
      reject("too many nodes", std::to_string(w.nodes.size()) + " nodes after inlining (limit " +
                                   std::to_string(opts.max_nodes) + ")");
    Diagnostics d = validate(w, cat);
    for (const Diagnostic& e : d)
      if (e.severity == Severity::Error) {
        std::string where = e.node.empty() ? "" : "node " + e.node + ": ";
        if (!e.field.empty()) where += e.field + ": ";
        reject("validation error", where + e.message);
      }
    for (const Node& n : w.nodes)
      for_each_function(n, [&](const FunctionGraph& f) {
        if (uses_function_instances(f)) r.needs_functions = true;
      });
    for (const Node& n : w.nodes)
      if (n.type == "output") r.outputs.push_back(str_param(n, "usage"));
    r.nodes_after = int(w.nodes.size());
    r.graph = std::move(w);
    r.kept = true;
  } catch (const Reject& e) {
    r.kept = false;
    r.category = e.category;
    r.reason = e.reason;
    r.outputs.clear();
  } catch (const UserError& e) {
    r.kept = false;
    r.category = "invalid graph";
    r.reason = e.what();
  }
  return r;
}

PrepGraphResult inline_sub_graphs(const PrepPackage& pkg, const Graph& g, const PrepLoader& loader,
                                  const PrepGraphOptions& opts) {
  PrepGraphResult r;
  r.nodes_before = int(g.nodes.size());
  try {
    Graph w = g;
    Prep prep(loader, opts, pkg);
    std::vector<std::string> stack{pkg.key + "/" + g.name};
    prep.inline_all(pkg, w, 0, stack);
    r.nodes_after = int(w.nodes.size());
    r.graph = std::move(w);
    r.left = std::move(prep.left);
    r.library_copies = std::move(prep.library_copies);
    r.kept = true;
  } catch (const Reject& e) {
    r.category = e.category;
    r.reason = e.reason;
  } catch (const UserError& e) {
    r.category = "invalid graph";
    r.reason = e.what();
  }
  return r;
}

int PrepReport::kept() const {
  return int(std::count_if(entries.begin(), entries.end(), [](auto& e) { return e.kept; }));
}
int PrepReport::dropped() const {
  return int(entries.size()) - kept();
}

PrepReport run_prep(const PrepOptions& opts) {
  PrepReport report;
  PackageSet set(opts.inputs, opts.package_paths, opts.graph.catalog);
  std::error_code ec;
  fs::create_directories(opts.out_dir, ec);
  if (ec || !fs::is_directory(opts.out_dir))
    throw UserError("", "", "cannot create output folder '" + opts.out_dir.string() + "'");
  const SbsReadOptions& ro = set.read_options();
  PrepLoader loader = set.loader();

  std::set<std::string> names;
  for (const CorpusFile& cf : set.files()) {
    const fs::path& file = cf.path;
    ++report.files;
    std::string err;
    const PrepPackage* pp = set.load(file, err);
    if (!pp) {
      PrepEntry e;
      e.file = file.string();
      e.category = "unreadable file";
      e.reason = err;
      report.entries.push_back(std::move(e));
      continue;
    }
    for (const Graph& g : pp->package->graphs) {
      PrepGraphResult r = prep_graph(*pp, g, loader, opts.graph);
      PrepEntry e;
      e.file = file.string();
      e.graph = g.name;
      e.kept = r.kept;
      e.category = r.category;
      e.reason = r.reason;
      e.nodes_before = r.nodes_before;
      e.nodes_after = r.nodes_after;
      e.outputs = r.outputs;
      if (r.kept) {
        std::string stem = prep_sanitize(file.stem().string()) + "__" + prep_sanitize(g.name);
        std::string name = stem + ".yaml";
        for (int k = 2; names.count(name); ++k) name = stem + "_" + std::to_string(k) + ".yaml";
        names.insert(name);
        e.output_file = name;
        std::string text;
        if (r.needs_functions) {
          Package out;
          out.identifier = pp->package->identifier;
          out.dependencies = pp->package->dependencies;
          out.functions = pp->package->functions;
          out.graphs = {r.graph};
          text = write_compact_package(out, ro.catalog ? *ro.catalog : Catalog::builtin());
        } else {
          text = write_compact_graph(r.graph, ro.catalog ? *ro.catalog : Catalog::builtin());
        }
        write_file_atomic(opts.out_dir / name, text);
      }
      report.entries.push_back(std::move(e));
    }
  }
  write_file_atomic(opts.out_dir / "report.json", prep_report_json(report));
  write_file_atomic(opts.out_dir / "report.md", prep_report_markdown(report));
  return report;
}

std::string prep_report_json(const PrepReport& r) {
  nlohmann::ordered_json j;
  j["files"] = r.files;
  j["graphs"] = r.entries.size();
  j["kept"] = r.kept();
  j["dropped"] = r.dropped();
  auto& list = j["entries"] = nlohmann::ordered_json::array();
  for (const PrepEntry& e : r.entries) {
    nlohmann::ordered_json x;
    x["file"] = e.file;
    x["graph"] = e.graph;
    x["kept"] = e.kept;
    if (!e.kept) {
      x["category"] = e.category;
      x["reason"] = e.reason;
    }
    x["nodes_before"] = e.nodes_before;
    x["nodes_after"] = e.nodes_after;
    x["outputs"] = e.outputs;
    if (e.kept) x["output_file"] = e.output_file;
    list.push_back(std::move(x));
  }
  return j.dump(2) + "\n";
}

std::string prep_report_markdown(const PrepReport& r) {
  auto cell = [](std::string s) {
    std::string out;
    for (char c : s) {
      if (c == '|')
        out += "\\|";
      else if (c == '\n')
        out += ' ';
      else
        out += c;
    }
    return out;
  };
  std::string md = "# Dataset preprocessing report\n\n";
  md += "Files: " + std::to_string(r.files) + ", graphs: " + std::to_string(r.entries.size()) +
        ", kept: " + std::to_string(r.kept()) + ", dropped: " + std::to_string(r.dropped()) +
        "\n\n";
  md +=
      "Library instances: standard-library nodes (`sbs://<name>.sbs`) stay as references; "
      "sub-graphs of the same package or of a local .sbs file are inlined. Any other "
      "dependency is dropped with its graph: a compiled .sbsar or a package outside the node "
      "library (Substance's bundled materials, `sbs://materials/...`) is `dependency not "
      "inlinable`, a local file that is absent is `dependency not found`. With "
      "`--package-path DIR`, a dependency on a compiled `X.sbsar` or on a missing `X.sbs` "
      "resolves to the one `X.sbs` found under DIR (exact file name; two matches are an "
      "error) and is inlined like any local file.\n\n";
  std::map<std::string, int> by_reason;
  for (const auto& e : r.entries)
    if (!e.kept) ++by_reason[e.category];
  if (!by_reason.empty()) {
    md += "| Reason | Graphs |\n|---|---:|\n";
    for (const auto& [k, v] : by_reason) md += "| " + cell(k) + " | " + std::to_string(v) + " |\n";
    md += "\n";
  }
  md += "| File | Graph | Result | Nodes before | Nodes after | Outputs / reason |\n";
  md += "|---|---|---|---:|---:|---|\n";
  for (const auto& e : r.entries) {
    std::string outs;
    for (const auto& o : e.outputs) outs += (outs.empty() ? "" : ", ") + o;
    md += "| " + cell(e.file) + " | " + cell(e.graph) + " | " + (e.kept ? "kept" : "dropped") +
          " | " + std::to_string(e.nodes_before) + " | " +
          (e.kept ? std::to_string(e.nodes_after) : std::string("")) + " | " +
          cell(e.kept ? outs : e.category + ": " + e.reason) + " |\n";
  }
  return md;
}

}  // namespace mm
