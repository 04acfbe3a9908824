#include "engine/engine.h"

#include <chrono>
#include <cmath>
#include <new>
#include <set>

#include "core/hash.h"
#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "fn/fn_dynamic.h"
#include "graph/validate.h"

namespace mm {

namespace {

// Runs `f` when the scope ends, however it ends.
template <class F>
struct AtExit {
  F f;
  ~AtExit() { f(); }
};
template <class F>
AtExit(F) -> AtExit<F>;

void hash_value(Hasher& h, const Value& v) {
  h.add_u64(v.index());
  std::visit(
      [&h](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>)
          h.add_u64(x);
        else if constexpr (std::is_same_v<T, int32_t>)
          h.add_i64(x);
        else if constexpr (std::is_same_v<T, float>)
          h.add_float(x);
        else if constexpr (std::is_same_v<T, std::string>)
          h.add_string(x);
        else if constexpr (std::is_same_v<T, Gradient>) {
          h.add_u64(x.size());
          for (const auto& k : x) {
            h.add_float(k.position).add_float(k.midpoint);
            for (float c : k.color) h.add_float(c);
          }
        } else if constexpr (std::is_same_v<T, Curve>) {
          h.add_u64(x.size());
          for (const auto& k : x) {
            for (float c : k.position) h.add_float(c);
            for (float c : k.left) h.add_float(c);
            for (float c : k.right) h.add_float(c);
            h.add_u64(k.left_broken * 1 + k.right_broken * 2 + k.locked * 4);
          }
        } else {
          for (auto c : x) {
            if constexpr (std::is_same_v<typename T::value_type, float>)
              h.add_float(c);
            else
              h.add_i64(c);
          }
        }
      },
      v);
}

void hash_function(Hasher& h, const FunctionGraph& fn) {
  h.add_u64(fn.nodes.size()).add_i64(fn.root);
  for (const FnNode& f : fn.nodes) {
    h.add_string(f.op).add_u64(static_cast<uint64_t>(f.type));
    for (const auto& [slot, src] : f.inputs) h.add_string(slot).add_i64(src);
    for (const auto& [key, v] : f.data) {
      h.add_string(key);
      hash_value(h, v);
    }
  }
}

// The package functions are part of the identity of every node whose functions may call them.
uint64_t hash_package_functions(const std::vector<FunctionDef>* fns) {
  if (!fns || fns->empty()) return 0;
  Hasher h;
  h.add_u64(fns->size());
  for (const FunctionDef& f : *fns) {
    h.add_string(f.identifier).add_u64(static_cast<uint64_t>(f.type)).add_u64(f.inputs.size());
    for (const GraphParam& in : f.inputs) {
      h.add_string(in.id).add_u64(static_cast<uint64_t>(in.type));
      hash_value(h, in.default_value);
    }
    hash_function(h, f.body);
  }
  return h.value();
}

bool uses_functions(const Node& n) {
  if (n.fxmap) return true;
  for (const auto& [name, p] : n.params)
    if (p.function) return true;
  return false;
}

// The FX-map tree of an fxmaps node is part of its identity: its structure, constants and
// functions, and (as the functions may read them) the exposed parameter values.
void hash_fxmap(Hasher& h, const FxMap& fx, const Graph& g, const EvalOptions& opts) {
  h.add_i64(fx.root).add_u64(fx.nodes.size());
  for (const FxNode& n : fx.nodes) {
    h.add_u64(static_cast<uint64_t>(n.kind)).add_u64(n.children.size());
    for (int c : n.children) h.add_i64(c);
    h.add_u64(n.params.size());
    for (const auto& [name, v] : n.params) {
      h.add_string(name);
      hash_value(h, v);
    }
    h.add_u64(n.dynamic.size());
    for (const auto& [name, fn] : n.dynamic) {
      h.add_string(name).add_u64(fn ? 1 : 0);
      if (fn) hash_function(h, *fn);
    }
  }
  for (const GraphParam& gp : g.params) {
    auto it = opts.params.find(gp.id);
    h.add_string(gp.id);
    hash_value(h, it != opts.params.end() ? it->second : gp.default_value);
  }
}

Diagnostic node_diag(const Graph& g, const Node& n, std::string field, std::string msg,
                     Severity sev = Severity::Error) {
  Diagnostic d;
  d.severity = sev;
  d.graph = g.name;
  d.node = n.id;
  d.field = std::move(field);
  d.message = std::move(msg);
  return d;
}

// Value of a graph-level base parameter, or `fallback`.
template <typename T>
T base_param(const Graph& g, const char* name, T fallback) {
  auto it = g.base_params.find(name);
  if (it == g.base_params.end()) return fallback;
  if (const T* p = std::get_if<T>(&it->second.value)) return *p;
  return fallback;
}

// Resamples / converts an input to what the node expects.
ImagePtr conform(const ImagePtr& img, int w, int h, int channels) {
  if (img->width() == w && img->height() == h && img->channels() == channels) return img;
  Image tmp = (img->width() == w && img->height() == h) ? *img : resize_bilinear(*img, w, h);
  if (tmp.channels() != channels) tmp = convert_channels(tmp, channels);
  return std::make_shared<Image>(std::move(tmp));
}

bool needs_clamp(const Image& img) {
  const float* p = img.data();
  for (size_t i = 0, n = img.size(); i < n; ++i)
    if (!(p[i] >= 0.f && p[i] <= 1.f)) return true;
  return false;
}

ImagePtr clamped(const ImagePtr& img, ThreadPool& pool) {
  if (!needs_clamp(*img)) return img;
  auto out = std::make_shared<Image>(*img);
  float* p = out->data();
  pool.parallel_for(
      static_cast<int64_t>(out->size()),
      [p](int64_t a, int64_t b) {
        for (int64_t i = a; i < b; ++i) {
          float v = p[i];
          p[i] = v >= 0.f ? (v <= 1.f ? v : 1.f) : 0.f;  // NaN -> 0
        }
      },
      1 << 16);
  return out;
}

// Resolves every parameter of `node` (constants, defaults, function graphs) into `out`, one per
// def.params. Function failures are appended to `diags`; returns false if any failed.
bool resolve_params(const Graph& g, const Node& node, const NodeDef& def, PortType mode,
                    const DynamicContext& dctx, std::vector<Value>& out, Diagnostics& diags) {
  out.resize(def.params.size());
  for (size_t k = 0; k < def.params.size(); ++k) {
    const ParamDef& pd = def.params[k];
    auto it = node.params.find(pd.name);
    if (it == node.params.end()) {
      out[k] = pd.default_value;
      continue;
    }
    if (!it->second.function) {
      out[k] = it->second.value;
      continue;
    }
    try {
      // A mode-typed ("any") parameter of a gray node takes its gray type, widened to the
      // stored type (the node reads component 0).
      const bool gray_any = pd.gray_type && mode == PortType::Gray;
      Value v =
          resolve_dynamic_param(*it->second.function, gray_any ? *pd.gray_type : pd.type, dctx);
      if (gray_any)
        if (auto cv = convert_value(v, pd.type)) v = *cv;
      out[k] = std::move(v);
    } catch (const UserError& e) {
      Diagnostic d = e.diagnostic();
      d.graph = g.name;
      d.node = node.id;
      if (d.field.empty()) d.field = "params." + pd.name;
      diags.push_back(d);
      return false;
    }
  }
  return true;
}

// The value a value connection carries: the first pixel of the source output (a value node's
// 1x1 image holds its components), as the declared type of the value input.
Value value_of_output(const Image& img, ValueType type) {
  Float4 v{0, 0, 0, 1};
  if (img.width() > 0 && img.height() > 0) {
    const float* px = img.data();
    for (int c = 0; c < 4; ++c) v[c] = px[img.channels() == 1 ? 0 : c];
    if (img.channels() == 1) v[3] = 1.f;
  }
  // A bool value (a value processor's or a value input's) is held as (b, b, b, 1).
  if (type == ValueType::Bool) return Value(v[0] != 0.f);
  if (auto cv = convert_value(v, type)) return *cv;
  return v;
}

}  // namespace

ImagePtr EvalResult::image(const Graph& g, std::string_view id) const {
  int i = g.index_of(id);
  if (i < 0 || i >= static_cast<int>(nodes.size()) || nodes[i].outputs.empty()) return nullptr;
  return nodes[i].outputs.front();
}

Engine::Engine(const Catalog& catalog) : catalog_(catalog) {}

void Engine::clear_cache() {
  cache_.clear();
  lru_.clear();
  cache_used_ = 0;
}

uint64_t Engine::cache_bytes() const {
  return cache_used_;
}

const Engine::CacheEntry* Engine::cache_get(uint64_t key) {
  auto it = cache_.find(key);
  if (it == cache_.end()) return nullptr;
  lru_.splice(lru_.begin(), lru_, it->second.lru);
  return &it->second;
}

void Engine::cache_put(uint64_t key, const std::vector<ImagePtr>& outputs) {
  if (cache_.count(key)) return;
  uint64_t bytes = 0;
  for (const auto& o : outputs)
    if (o) bytes += o->bytes();
  if (bytes > cache_budget_) return;
  while (cache_used_ + bytes > cache_budget_ && !lru_.empty()) {
    uint64_t victim = lru_.back();
    lru_.pop_back();
    auto it = cache_.find(victim);
    cache_used_ -= it->second.bytes;
    cache_.erase(it);
  }
  lru_.push_front(key);
  cache_.emplace(key, CacheEntry{outputs, bytes, lru_.begin()});
  cache_used_ += bytes;
}

// One evaluation of a graph, in the order of its steps: check the graph, find the nodes the
// targets need, read the graph's own settings, plan every node (inputs, parameters, size, seed,
// format, tiling, cache key), check the memory the plan needs, then execute in topological
// order (or reuse the cache).
struct Engine::Run {
  // What planning decided for one node.
  struct Plan {
    const NodeDef* def = nullptr;
    std::vector<Value> params;
    std::vector<int> input_src;  // node index per def input, -1 if none
    std::vector<int> input_out;  // output index of the source
    std::vector<int> out_channels;
    // Value connections: "#name" slot, source node index, source output index.
    struct ValueSrc {
      std::string slot;
      int src = -1, out = 0;
    };
    std::vector<ValueSrc> value_src;
    int tiling = 3, format = 0;
    uint32_t seed = 0;
    uint64_t bytes = 0;  // estimated size of the outputs
    bool ok = false;
  };

  Engine& engine;
  const Graph& g;
  const EvalOptions& opts;
  const int n;
  ThreadPool& pool;
  EvalResult res;
  GraphTypes types;
  std::set<std::string> invalid;  // nodes validation rejected
  std::optional<std::vector<int>> order;
  std::map<std::string_view, int> index;
  std::vector<char> needed;
  Int2 parent{9, 9};
  int parent_format = 0, parent_tiling = 3;
  std::vector<Plan> plans;
  std::vector<int> uses;   // consumers of each node still to run
  std::vector<char> kept;  // outputs the caller asked for
  std::vector<char> done;

  Run(Engine& e, const Graph& graph, const EvalOptions& o)
      : engine(e),
        g(graph),
        opts(o),
        n(static_cast<int>(graph.nodes.size())),
        pool(o.pool ? *o.pool : ThreadPool::global()) {
    res.nodes.resize(n);
  }

  EvalResult evaluate() {
    if (!validate_graph()) return std::move(res);
    mark_needed();
    if (!read_graph_settings()) return std::move(res);
    warn_unknown_exposed_params();
    plans.resize(n);
    const DynamicContext dctx{g, &opts.params, opts.functions, parent, opts.seed};
    const uint64_t functions_hash = hash_package_functions(opts.functions);
    for (int i : *order)
      if (needed[i]) plan_node(i, dctx, functions_hash);
    if (!check_memory()) return std::move(res);
    done.assign(n, 0);
    for (int i : *order)
      if (needed[i]) execute_node(i, dctx);
    return std::move(res);
  }

  Diagnostic graph_diag(const std::string& field, const std::string& message) const {
    Diagnostic d;
    d.graph = g.name;
    d.field = field;
    d.message = message;
    return d;
  }

  // Validation (every problem reported; the nodes with errors are not planned) and the order.
  bool validate_graph() {
    ValidateOptions vopts;
    vopts.require_outputs = false;
    for (auto& d : validate(g, engine.catalog_, &types, vopts)) {
      if (d.severity == Severity::Error) invalid.insert(d.node);
      res.diagnostics.push_back(std::move(d));
    }
    order = topological_order(g);
    if (!order) {
      res.failed = n;
      return false;
    }
    for (int i = 0; i < n; ++i) index.emplace(g.nodes[i].id, i);
    return true;
  }

  // Which nodes the targets need (every node without targets).
  void mark_needed() {
    needed.assign(n, opts.targets.empty() ? 1 : 0);
    if (opts.targets.empty()) return;
    std::vector<int> stack;
    for (const auto& t : opts.targets) {
      auto it = index.find(t);
      if (it == index.end()) {
        Diagnostic d;
        d.graph = g.name;
        d.node = t;
        d.message = "requested node does not exist";
        res.diagnostics.push_back(d);
        continue;
      }
      stack.push_back(it->second);
    }
    while (!stack.empty()) {
      int i = stack.back();
      stack.pop_back();
      if (needed[i]) continue;
      needed[i] = 1;
      for (const auto& [slot, c] : g.nodes[i].inputs) {
        auto it = index.find(c.node);
        if (it != index.end()) stack.push_back(it->second);
      }
    }
  }

  // The parent size (the evaluation's, else the graph's absolute size), format and tiling.
  bool read_graph_settings() {
    parent = opts.size_log2.value_or(Int2{9, 9});
    if (!opts.size_log2) {
      auto it = g.base_params.find("outputsize");
      if (it != g.base_params.end() && std::holds_alternative<Int2>(it->second.value) &&
          it->second.inherit.value_or(Inherit::Absolute) == Inherit::Absolute)
        parent = std::get<Int2>(it->second.value);
    }
    for (int a = 0; a < 2; ++a)
      if (parent[a] < 0 || parent[a] > kMaxSizeLog2) {
        res.diagnostics.push_back(
            graph_diag("outputsize",
                       "graph size 2^" + std::to_string(parent[a]) + " is outside 1..8192 pixels"));
        res.failed = n;
        return false;
      }
    parent_format = base_param<int32_t>(g, "format", 0);
    parent_tiling = base_param<int32_t>(g, "tiling", 3);
    return true;
  }

  void warn_unknown_exposed_params() {
    for (const auto& [id, v] : opts.params)
      if (!g.find_param(id)) {
        Diagnostic d = graph_diag("params." + id, "graph has no exposed parameter '" + id + "'");
        d.severity = Severity::Warning;
        res.diagnostics.push_back(d);
      }
  }

  // ---- planning --------------------------------------------------------------------------

  void plan_node(int i, const DynamicContext& dctx, uint64_t functions_hash) {
    const Node& node = g.nodes[i];
    Plan& p = plans[i];
    p.def = node_def(node, engine.catalog_);
    if (!p.def || invalid.count(node.id)) return;
    if (!plan_inputs(i)) {
      res.diagnostics.push_back(
          node_diag(g, node, "inputs", "not executed: an input node failed", Severity::Note));
      return;
    }
    if (!plan_params(i, dctx)) return;
    if (!plan_size(i)) return;
    plan_inherited(i);
    res.nodes[i].hash = node_key(i, functions_hash);
    const NodeDef& def = *p.def;
    const NodeResult& r = res.nodes[i];
    // A value output is a 1x1 image of its components, whatever the node's size.
    for (size_t k = 0; k < p.out_channels.size(); ++k)
      p.bytes += k < def.outputs.size() && def.outputs[k].value
                     ? 4 * sizeof(float)
                     : uint64_t(r.width) * r.height * p.out_channels[k] * sizeof(float);
    p.ok = true;
  }

  // The source of each image input and of each value connection; false if one failed.
  bool plan_inputs(int i) {
    const Node& node = g.nodes[i];
    Plan& p = plans[i];
    const NodeDef& def = *p.def;
    p.input_src.assign(def.inputs.size(), -1);
    p.input_out.assign(def.inputs.size(), 0);
    for (size_t k = 0; k < def.inputs.size(); ++k) {
      auto it = node.inputs.find(def.inputs[k].name);
      if (it == node.inputs.end()) continue;
      int src = index.at(it->second.node);
      if (!plans[src].ok) return false;
      p.input_src[k] = src;
      p.input_out[k] =
          it->second.output.empty()
              ? 0
              : node_def(g.nodes[src], engine.catalog_)->output_index(it->second.output);
    }
    for (const auto& [slot, conn] : node.inputs) {
      if (!is_value_slot(slot)) continue;
      auto it = index.find(conn.node);
      if (it == index.end()) continue;  // reported by validate
      int src = it->second;
      if (!plans[src].ok) return false;
      int out = conn.output.empty()
                    ? 0
                    : node_def(g.nodes[src], engine.catalog_)->output_index(conn.output);
      p.value_src.push_back({slot, src, std::max(out, 0)});
    }
    return true;
  }

  // Parameters. Value inputs are not known before their sources run: here they read as zeros of
  // their declared types (for type checking; the cache key hashes their sources instead) and
  // the functions are resolved again with the real values at execution.
  bool plan_params(int i, const DynamicContext& dctx) {
    const Node& node = g.nodes[i];
    Plan& p = plans[i];
    std::map<std::string, Value> zero_values;
    for (const auto& vs : p.value_src) {
      auto t = node.value_inputs.find(vs.slot);
      zero_values[vs.slot] =
          zero_value(t == node.value_inputs.end() ? ValueType::Float4 : t->second);
    }
    std::vector<std::string> undefined;
    DynamicContext ndctx = dctx;
    ndctx.node_values = &zero_values;
    ndctx.warnings = &undefined;
    const bool ok =
        resolve_params(g, node, *p.def, types.mode[i], ndctx, p.params, res.diagnostics);
    std::sort(undefined.begin(), undefined.end());
    undefined.erase(std::unique(undefined.begin(), undefined.end()), undefined.end());
    for (const auto& u : undefined)
      res.diagnostics.push_back(node_diag(g, node, "params",
                                          "variable '" + u +
                                              "' is defined nowhere (no exposed parameter, value "
                                              "input, function input or earlier set of that "
                                              "name); it reads as 0",
                                          Severity::Warning));
    return ok;
  }

  Inherit inherit_of(const Node& node, const NodeDef& def, const char* name) const {
    const ParamDef* pd = def.find_param(name);
    auto it = node.params.find(name);
    if (it != node.params.end() && it->second.inherit) return *it->second.inherit;
    return pd ? pd->default_inherit : Inherit::Absolute;
  }

  static int param_index(const NodeDef& def, const char* name) {
    for (size_t k = 0; k < def.params.size(); ++k)
      if (def.params[k].name == name) return static_cast<int>(k);
    return -1;
  }

  // The output size: `outputsize` absolute, relative to the parent or to the primary input
  // (size inheritance); without it, the primary input's.
  bool plan_size(int i) {
    const Node& node = g.nodes[i];
    Plan& p = plans[i];
    const NodeDef& def = *p.def;
    NodeResult& r = res.nodes[i];
    int primary_src = -1;
    for (size_t k = 0; k < def.inputs.size(); ++k)
      if (p.input_src[k] >= 0 && (def.inputs[k].primary || primary_src < 0)) {
        if (def.inputs[k].primary || primary_src < 0) primary_src = p.input_src[k];
        if (def.inputs[k].primary) break;
      }
    Int2 size = parent;
    if (int k = param_index(def, "outputsize"); k >= 0) {
      Int2 v = std::get<Int2>(p.params[k]);
      Inherit inh = inherit_of(node, def, "outputsize");
      Int2 base = parent;
      if (inh == Inherit::RelativeToInput && primary_src >= 0)
        base = {res.nodes[primary_src].width_log2, res.nodes[primary_src].height_log2};
      size = inh == Inherit::Absolute ? v : Int2{base[0] + v[0], base[1] + v[1]};
    } else if (primary_src >= 0) {
      size = {res.nodes[primary_src].width_log2, res.nodes[primary_src].height_log2};
    }
    for (int a = 0; a < 2; ++a) {
      if (size[a] > kMaxSizeLog2) {
        res.diagnostics.push_back(node_diag(g, node, "params.outputsize",
                                            "output size 2^" + std::to_string(size[a]) + " = " +
                                                std::to_string(1ll << std::min(size[a], 40)) +
                                                " pixels is over the limit of 8192 (2^13)"));
        return false;
      }
      size[a] = std::max(size[a], 0);
    }
    r.width_log2 = size[0];
    r.height_log2 = size[1];
    r.width = 1 << size[0];
    r.height = 1 << size[1];
    return true;
  }

  // Seed, format and tiling (inherited from the graph unless absolute), output channels.
  void plan_inherited(int i) {
    const Node& node = g.nodes[i];
    Plan& p = plans[i];
    const NodeDef& def = *p.def;
    auto inherited_int = [&](const char* name, int parent_value) {
      int k = param_index(def, name);
      if (k < 0) return parent_value;
      int v = std::get<int32_t>(p.params[k]);
      Inherit inh = inherit_of(node, def, name);
      if (inh == Inherit::Absolute) return v;
      if (std::string_view(name) == "randomseed") return parent_value + v;
      return parent_value;  // format/tiling relative to parent: take the parent's value
    };
    p.seed = static_cast<uint32_t>(inherited_int("randomseed", static_cast<int>(opts.seed)));
    p.format = inherited_int("format", parent_format);
    p.tiling = inherited_int("tiling", parent_tiling);
    p.out_channels.clear();
    for (PortType t : types.outputs[i]) p.out_channels.push_back(t == PortType::Gray ? 1 : 4);
  }

  // The cache key: type, resolved parameters, inputs' keys and channels, size, seed, tiling,
  // format, colour mode, bound images and values of input nodes.
  uint64_t node_key(int i, uint64_t functions_hash) const {
    const Node& node = g.nodes[i];
    const Plan& p = plans[i];
    const NodeDef& def = *p.def;
    const NodeResult& r = res.nodes[i];
    Hasher h;
    h.add_string(def.name);
    if (node.custom_def) h.add_string(def.sbs_package);
    for (const auto& v : p.params) hash_value(h, v);
    if (node.fxmap) hash_fxmap(h, *node.fxmap, g, opts);
    if (uses_functions(node)) h.add_u64(functions_hash);
    for (size_t k = 0; k < def.inputs.size(); ++k) {
      int src = p.input_src[k];
      h.add_u64(src < 0 ? 0 : res.nodes[src].hash ^ mix64(p.input_out[k] + 1));
      h.add_u64(src < 0 ? 0 : plans[src].out_channels[p.input_out[k]]);
    }
    for (const auto& vs : p.value_src) {
      h.add_string(vs.slot);
      h.add_u64(res.nodes[vs.src].hash ^ mix64(vs.out + 1));
    }
    h.add_i64(r.width_log2).add_i64(r.height_log2).add_u64(p.seed).add_i64(p.tiling);
    h.add_i64(p.format);
    h.add_u64(types.mode[i] == PortType::Color);
    if (def.kind == NodeKind::Input) {
      // Bound images are part of the key by identity of their content pointer and size.
      auto id = param_value(node, def, "identifier");
      if (id && std::holds_alternative<std::string>(*id)) {
        auto it = opts.inputs.find(std::get<std::string>(*id));
        h.add_u64(it == opts.inputs.end() ? 0 : reinterpret_cast<uintptr_t>(it->second.get()));
        // A value input outputs its exposed parameter's bound value.
        auto pv = opts.params.find(std::get<std::string>(*id));
        const GraphParam* gp = g.find_param(std::get<std::string>(*id));
        if (pv != opts.params.end())
          hash_value(h, pv->second);
        else if (gp)
          hash_value(h, gp->default_value);
      }
    }
    return h.value();
  }

  // ---- memory ----------------------------------------------------------------------------

  template <class F>
  void for_each_source(int i, F&& f) const {
    for (int src : plans[i].input_src)
      if (src >= 0) f(src);
    for (const auto& vs : plans[i].value_src) f(vs.src);
  }

  // Consumers of each output still to run (value connections included), and the nodes whose
  // outputs the caller asked for: without intermediates, an output is released when its last
  // consumer has run, unless it is a target; outputs nothing consumes stay. Refuses a plan
  // whose images exceed the budget.
  bool check_memory() {
    uses.assign(n, 0);
    kept.assign(n, 0);
    for (int i : *order)
      if (needed[i] && plans[i].ok) for_each_source(i, [&](int src) { ++uses[src]; });
    for (const auto& t : opts.targets)
      if (auto it = index.find(t); it != index.end()) kept[it->second] = 1;
    uint64_t estimated = 0;
    if (opts.keep_intermediates) {
      for (int i : *order)
        if (needed[i] && plans[i].ok) estimated += plans[i].bytes;
    } else {
      // The peak of the live outputs over the execution order: a node's inputs are live while
      // it runs, next to its own outputs.
      std::vector<int> left = uses;
      uint64_t live = 0;
      for (int i : *order) {
        if (!needed[i] || !plans[i].ok) continue;
        live += plans[i].bytes;
        estimated = std::max(estimated, live);
        for_each_source(i, [&](int src) {
          if (--left[src] == 0 && !kept[src]) live -= plans[src].bytes;
        });
      }
    }
    if (estimated <= opts.memory_budget) return true;
    res.diagnostics.push_back(graph_diag(
        "", "graph needs about " + std::to_string(estimated >> 20) + " MiB of images" +
                (opts.keep_intermediates ? "" : " at once") + ", over the memory budget of " +
                std::to_string(opts.memory_budget >> 20) +
                " MiB (use a smaller size or raise the budget)"));
    res.failed = n;
    return false;
  }

  // ---- execution -------------------------------------------------------------------------

  void execute_node(int i, const DynamicContext& dctx) {
    const Node& node = g.nodes[i];
    Plan& p = plans[i];
    NodeResult& r = res.nodes[i];
    if (!p.ok) {
      ++res.failed;
      return;
    }
    // However this node ends (run, reused, failed), its inputs have one consumer less.
    AtExit release_inputs{[&] {
      if (opts.keep_intermediates) return;
      for_each_source(i, [&](int src) {
        if (--uses[src] == 0 && !kept[src]) res.nodes[src].outputs.clear();
      });
    }};
    bool inputs_ready = true;
    for_each_source(i, [&](int src) { inputs_ready = inputs_ready && done[src]; });
    if (!inputs_ready) {
      res.diagnostics.push_back(
          node_diag(g, node, "inputs", "not executed: an input node failed", Severity::Note));
      ++res.failed;
      return;
    }
    if (const CacheEntry* e = engine.cache_get(r.hash)) {
      r.outputs = e->outputs;
      r.ok = true;
      done[i] = 1;
      ++res.reused;
      return;
    }
    NodeFn fn = find_node_impl(p.def->name);
    if (!fn) {
      res.diagnostics.push_back(node_diag(g, node, "type", no_implementation(node)));
      ++res.failed;
      return;
    }
    std::map<std::string, Value> values;  // connected value inputs, also for the node itself
    if (!resolve_value_inputs(i, dctx, values)) {
      ++res.failed;
      return;
    }
    if (!run_node(i, fn, values)) {
      ++res.failed;
      return;
    }
    done[i] = 1;
    ++res.executed;
    // Without intermediates only what the result keeps is cached: the cache would hold the rest.
    if (opts.keep_intermediates || kept[i] || uses[i] == 0) engine.cache_put(r.hash, r.outputs);
  }

  static std::string no_implementation(const Node& node) {
    if (!node.custom_def) return "node type '" + node.type + "' has no implementation";
    if (node.custom_def->unavailable.empty())
      return "node type '" + node.type + "' is not in the catalog and cannot be executed";
    return "node type '" + node.type + "' cannot be executed: " + node.custom_def->unavailable;
  }

  // The connected values are known now: the node's functions are resolved again with them.
  bool resolve_value_inputs(int i, const DynamicContext& dctx,
                            std::map<std::string, Value>& values) {
    const Node& node = g.nodes[i];
    Plan& p = plans[i];
    if (p.value_src.empty()) return true;
    for (const auto& vs : p.value_src) {
      const auto& outs = res.nodes[vs.src].outputs;
      auto t = node.value_inputs.find(vs.slot);
      ValueType vt = t == node.value_inputs.end() ? ValueType::Float4 : t->second;
      values[vs.slot] = vs.out < static_cast<int>(outs.size()) && outs[vs.out]
                            ? value_of_output(*outs[vs.out], vt)
                            : zero_value(vt);
    }
    DynamicContext ndctx = dctx;
    ndctx.node_values = &values;
    std::vector<std::string> ignored;  // already reported at planning
    ndctx.warnings = &ignored;
    return resolve_params(g, node, *p.def, types.mode[i], ndctx, p.params, res.diagnostics);
  }

  // Runs the implementation on conformed inputs; its results are clamped in 8/16-bit formats.
  bool run_node(int i, NodeFn fn, const std::map<std::string, Value>& values) {
    using clock = std::chrono::steady_clock;
    const Node& node = g.nodes[i];
    Plan& p = plans[i];
    const NodeDef& def = *p.def;
    NodeResult& r = res.nodes[i];
    NodeContext ctx{node,
                    def,
                    opts,
                    p.params,
                    {},
                    p.out_channels,
                    r.width,
                    r.height,
                    r.width_log2,
                    r.height_log2,
                    p.seed,
                    p.tiling,
                    types.mode[i] == PortType::Color,
                    pool,
                    {},
                    &res.diagnostics};
    ctx.graph = &g;
    ctx.node_values = &values;
    for (size_t k = 0; k < def.inputs.size(); ++k) {
      int src = p.input_src[k];
      if (src < 0) {
        ctx.inputs.push_back(nullptr);
        ctx.input_refs.push_back(nullptr);
        continue;
      }
      const ImagePtr& img = res.nodes[src].outputs.at(p.input_out[k]);
      PortType pt = def.inputs[k].type == PortType::Variant ? types.mode[i] : def.inputs[k].type;
      const int channels = pt == PortType::Any ? img->channels() : (pt == PortType::Gray ? 1 : 4);
      ctx.input_refs.push_back(conform(img, r.width, r.height, channels));
      ctx.inputs.push_back(ctx.input_refs.back().get());
    }
    ctx.outputs.resize(def.outputs.size());
    auto t0 = clock::now();
    try {
      fn(ctx);
      for (size_t k = 0; k < ctx.outputs.size(); ++k) {
        if (!ctx.outputs[k])
          internal_fail(
              ("node '" + def.name + "' produced no image for output " + std::to_string(k)).c_str(),
              __FILE__, __LINE__);
        // A value output carries a value, not an image: no 8/16-bit range.
        if (p.format <= 1 && !def.outputs[k].value) ctx.outputs[k] = clamped(ctx.outputs[k], pool);
      }
    } catch (const UserError& e) {
      Diagnostic d = e.diagnostic();
      d.graph = g.name;
      if (d.node.empty()) d.node = node.id;
      res.diagnostics.push_back(d);
      return false;
    } catch (const std::bad_alloc&) {
      res.diagnostics.push_back(node_diag(g, node, "", "out of memory while executing"));
      return false;
    } catch (const std::exception& e) {
      res.diagnostics.push_back(node_diag(g, node, "", std::string("internal error: ") + e.what()));
      return false;
    }
    r.seconds = std::chrono::duration<double>(clock::now() - t0).count();
    r.outputs = std::move(ctx.outputs);
    r.ok = true;
    r.executed = true;
    return true;
  }
};

EvalResult Engine::evaluate(const Graph& g, const EvalOptions& opts) {
  return Run(*this, g, opts).evaluate();
}

}  // namespace mm
