#include "graph/graph.h"

#include <algorithm>
#include <cctype>

namespace mm {

bool Param::operator==(const Param& o) const {
  if (!(value == o.value) || inherit != o.inherit) return false;
  if (static_cast<bool>(function) != static_cast<bool>(o.function)) return false;
  return !function || *function == *o.function;
}

bool Node::operator==(const Node& o) const {
  if (id != o.id || type != o.type || inputs != o.inputs || params != o.params ||
      comment != o.comment || value_inputs != o.value_inputs || version != o.version)
    return false;
  // Custom interfaces compare by what matters for the IR: ports and parameter ids/types.
  if (static_cast<bool>(custom_def) != static_cast<bool>(o.custom_def)) return false;
  if (custom_def) {
    const auto &a = *custom_def, &b = *o.custom_def;
    if (a.name != b.name || a.sbs_package != b.sbs_package || a.sbs_graph != b.sbs_graph ||
        a.inputs.size() != b.inputs.size() || a.outputs.size() != b.outputs.size() ||
        a.params.size() != b.params.size())
      return false;
    for (size_t i = 0; i < a.inputs.size(); ++i)
      if (a.inputs[i].name != b.inputs[i].name || a.inputs[i].type != b.inputs[i].type)
        return false;
    for (size_t i = 0; i < a.outputs.size(); ++i)
      if (a.outputs[i].name != b.outputs[i].name || a.outputs[i].type != b.outputs[i].type)
        return false;
    for (size_t i = 0; i < a.params.size(); ++i)
      if (a.params[i].name != b.params[i].name || a.params[i].type != b.params[i].type)
        return false;
  }
  if (static_cast<bool>(fxmap) != static_cast<bool>(o.fxmap)) return false;
  if (fxmap && !(*fxmap == *o.fxmap)) return false;
  return true;
}

const Graph* Package::find_graph(std::string_view n) const {
  for (const auto& g : graphs)
    if (g.name == n) return &g;
  return nullptr;
}

bool Graph::operator==(const Graph& o) const {
  return name == o.name && doc == o.doc && params == o.params && nodes == o.nodes &&
         base_params == o.base_params;
}

const Node* Graph::find(std::string_view id) const {
  for (const auto& n : nodes)
    if (n.id == id) return &n;
  return nullptr;
}

Node* Graph::find(std::string_view id) {
  for (auto& n : nodes)
    if (n.id == id) return &n;
  return nullptr;
}

int Graph::index_of(std::string_view id) const {
  for (size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].id == id) return static_cast<int>(i);
  return -1;
}

const GraphParam* Graph::find_param(std::string_view id) const {
  for (const auto& p : params)
    if (p.id == id) return &p;
  return nullptr;
}

std::vector<const Node*> Graph::outputs() const {
  std::vector<const Node*> out;
  for (const auto& n : nodes)
    if (n.type == "output") out.push_back(&n);
  return out;
}

const NodeDef* node_def(const Node& n, const Catalog& catalog) {
  if (n.custom_def) return n.custom_def.get();
  return catalog.find(n.type);
}

const Value* param_value(const Node& n, const NodeDef& def, std::string_view name) {
  auto it = n.params.find(std::string(name));
  if (it != n.params.end()) return &it->second.value;
  const ParamDef* p = def.find_param(name);
  return p ? &p->default_value : nullptr;
}

std::optional<std::vector<int>> topological_order(const Graph& g, std::vector<std::string>* cycle) {
  const int n = static_cast<int>(g.nodes.size());
  std::map<std::string_view, int> index;
  for (int i = 0; i < n; ++i) index.emplace(g.nodes[i].id, i);
  std::vector<int> state(n, 0), order, stack;
  order.reserve(n);
  bool found_cycle = false;
  // Iterative DFS: graphs from files can be deep, so no recursion.
  for (int root = 0; root < n && !found_cycle; ++root) {
    if (state[root]) continue;
    std::vector<std::pair<int, std::vector<int>>> st;
    auto deps = [&](int i) {
      std::vector<int> d;
      for (const auto& [slot, c] : g.nodes[i].inputs) {
        auto it = index.find(c.node);
        if (it != index.end()) d.push_back(it->second);
      }
      std::reverse(d.begin(), d.end());
      return d;
    };
    st.emplace_back(root, deps(root));
    state[root] = 1;
    while (!st.empty() && !found_cycle) {
      auto& [i, pending] = st.back();
      if (pending.empty()) {
        state[i] = 2;
        order.push_back(i);
        st.pop_back();
        continue;
      }
      int j = pending.back();
      pending.pop_back();
      if (state[j] == 1) {
        found_cycle = true;
        if (cycle) {
          cycle->clear();
          bool on = false;
          for (auto& [k, p] : st) {
            if (k == j) on = true;
            if (on) cycle->push_back(g.nodes[k].id);
          }
        }
      } else if (state[j] == 0) {
        state[j] = 1;
        st.emplace_back(j, deps(j));
      }
    }
  }
  if (found_cycle) return std::nullopt;
  return order;
}

namespace {
std::string lower(std::string_view s) {
  std::string r(s);
  for (auto& c : r) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return r;
}
}  // namespace

std::string canonical_usage(std::string_view usage) {
  std::string l = lower(usage);
  if (l == "basecolor" || l == "diffuse" || l == "albedo" || l == "color" || l == "base_color")
    return "baseColor";
  if (l == "normal" || l == "normalmap") return "normal";
  if (l == "roughness") return "roughness";
  if (l == "metallic" || l == "metalness" || l == "metal") return "metallic";
  if (l == "height" || l == "displacement" || l == "bump") return "height";
  if (l == "ambientocclusion" || l == "ao") return "ambientOcclusion";
  return std::string(usage);
}

bool is_pbr_usage(std::string_view usage) {
  auto u = canonical_usage(usage);
  return u == "baseColor" || u == "normal" || u == "roughness" || u == "metallic" || u == "height";
}

std::string output_file_stem(const Node& out) {
  auto get = [&](const char* k) -> std::string {
    auto it = out.params.find(k);
    if (it == out.params.end()) return {};
    if (auto s = std::get_if<std::string>(&it->second.value)) return *s;
    return {};
  };
  std::string usage = get("usage");
  if (!usage.empty() && is_pbr_usage(usage)) return lower(canonical_usage(usage));
  std::string id = get("identifier");
  if (!id.empty()) return id;
  if (!usage.empty()) return usage;
  return out.id;
}

namespace {
// Lower-case words of a name: split at non-alphanumerics and at lower-to-upper case changes.
std::vector<std::string> name_words(std::string_view name) {
  std::vector<std::string> words;
  std::string cur;
  auto flush = [&] {
    if (!cur.empty()) words.push_back(cur);
    cur.clear();
  };
  for (size_t i = 0; i < name.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(name[i]);
    if (!std::isalnum(c)) {
      flush();
      continue;
    }
    if (std::isupper(c) && i > 0 && std::islower(static_cast<unsigned char>(name[i - 1]))) flush();
    cur += static_cast<char>(std::tolower(c));
  }
  flush();
  return words;
}
}  // namespace

UsageGuess guess_usage(std::string_view name) {
  struct Row {
    const char* word;
    const char* usage;
    bool inverted;
  };
  // Whole names first ("basecolor" as one word), then single words, then word pairs.
  static const Row table[] = {
      {"basecolor", "baseColor", false},
      {"diffuse", "baseColor", false},
      {"albedo", "baseColor", false},
      {"color", "baseColor", false},
      {"colour", "baseColor", false},
      {"normal", "normal", false},
      {"normals", "normal", false},
      {"roughness", "roughness", false},
      {"rough", "roughness", false},
      {"glossiness", "roughness", true},
      {"gloss", "roughness", true},
      {"metallic", "metallic", false},
      {"metalness", "metallic", false},
      {"metal", "metallic", false},
      {"height", "height", false},
      {"displacement", "height", false},
      {"ambientocclusion", "ambientOcclusion", false},
      {"ao", "ambientOcclusion", false},
      {"occlusion", "ambientOcclusion", false},
      {"opacity", "opacity", false},
      {"alpha", "opacity", false},
      {"emissive", "emissive", false},
      {"emission", "emissive", false},
  };
  const std::vector<std::string> words = name_words(name);
  std::vector<std::string> candidates;
  std::string joined;
  for (const auto& w : words) joined += w;
  candidates.push_back(joined);
  for (size_t i = 0; i + 1 < words.size(); ++i) candidates.push_back(words[i] + words[i + 1]);
  candidates.insert(candidates.end(), words.begin(), words.end());
  for (const auto& c : candidates)
    for (const Row& r : table)
      if (c == r.word) return {r.usage, r.inverted};
  return {};
}

}  // namespace mm
