#include "fn/fn_canonical.h"

#include <algorithm>
#include <set>

#include "core/diagnostic.h"
#include "fn/fn_ops.h"

namespace mm {

namespace {

constexpr int kMaxInlineHeight = 48;  // deeper inline chains get a binding

[[noreturn]] void fail(std::string msg) {
  throw UserError("", "", std::move(msg));
}

// Finishing order of a depth-first walk over all nodes; rejects cycles.
std::vector<int> post_order(const FunctionGraph& g, const std::vector<std::vector<int>>& kids) {
  const int n = static_cast<int>(g.nodes.size());
  std::vector<int> order;
  order.reserve(n);
  std::vector<uint8_t> state(n, 0);  // 0 new, 1 on stack, 2 done
  std::vector<std::pair<int, size_t>> stack;
  for (int s = 0; s < n; ++s) {
    if (state[s]) continue;
    stack.push_back({s, 0});
    state[s] = 1;
    while (!stack.empty()) {
      auto& [node, k] = stack.back();
      if (k < kids[node].size()) {
        int c = kids[node][k++];
        if (state[c] == 1)
          fail("function graph has a cycle through node " + std::to_string(c) + " (" +
               g.nodes[c].op + ")");
        if (state[c] == 0) {
          state[c] = 1;
          stack.push_back({c, 0});
        }
      } else {
        state[node] = 2;
        order.push_back(node);
        stack.pop_back();
      }
    }
  }
  return order;
}

// Appends the canonical order of the inline expression rooted at `i`: operands (those without a
// binding) in text order, then `i`. Iterative: inline chains can be long.
void emit_inline(const std::vector<std::vector<int>>& kids, const std::vector<bool>& bound, int i,
                 std::vector<int>& out) {
  std::vector<std::pair<int, size_t>> stack{{i, 0}};
  while (!stack.empty()) {
    auto& [node, k] = stack.back();
    if (k < kids[node].size()) {
      int c = kids[node][k++];
      if (!bound[c]) stack.push_back({c, 0});
    } else {
      out.push_back(node);
      stack.pop_back();
    }
  }
}

std::vector<std::vector<int>> text_children(const FunctionGraph& g) {
  std::vector<std::vector<int>> kids(g.nodes.size());
  for (size_t i = 0; i < g.nodes.size(); ++i)
    for (const auto& [slot, src] : fn_inputs_in_text_order(g.nodes[i])) kids[i].push_back(src);
  return kids;
}

std::vector<int> canonical_order(const FunctionGraph& g, const FnTextLayout& layout) {
  auto kids = text_children(g);
  std::vector<int> out;
  out.reserve(g.nodes.size());
  // Parsing adds each binding's expression in binding order, then the result expression.
  for (int i : layout.order)
    if (layout.bound[i]) emit_inline(kids, layout.bound, i, out);
  if (g.root >= 0 && !layout.bound[g.root]) emit_inline(kids, layout.bound, g.root, out);
  if (out.size() != g.nodes.size())
    throw InternalError("canonical function order covers " + std::to_string(out.size()) + " of " +
                        std::to_string(g.nodes.size()) + " nodes");
  return out;
}

}  // namespace

size_t fn_positional_count(const FnNode& n) {
  const FnOpInfo* info = find_fn_op(n.op);
  if (!info || n.op == "instance") return 0;
  size_t k = 0;
  while (k < info->slots.size() && n.inputs.count(std::string(info->slots[k]))) ++k;
  return k;
}

std::vector<std::pair<std::string, int>> fn_inputs_in_text_order(const FnNode& n) {
  std::vector<std::pair<std::string, int>> r;
  size_t k = fn_positional_count(n);
  const FnOpInfo* info = find_fn_op(n.op);
  std::set<std::string> done;
  for (size_t i = 0; i < k; ++i) {
    std::string s(info->slots[i]);
    r.push_back({s, n.inputs.at(s)});
    done.insert(s);
  }
  for (const auto& [slot, src] : n.inputs)
    if (!done.count(slot)) r.push_back({slot, src});
  return r;
}

FnTextLayout fn_text_layout(const FunctionGraph& g) {
  const int n = static_cast<int>(g.nodes.size());
  if (g.root < -1 || g.root >= n)
    fail("function root " + std::to_string(g.root) + " is not a node index");
  std::vector<int> refs(n, 0);
  for (int i = 0; i < n; ++i)
    for (const auto& [slot, src] : g.nodes[i].inputs) {
      if (src < 0 || src >= n)
        fail("node " + std::to_string(i) + " (" + g.nodes[i].op + "): input '" + slot +
             "' refers to missing node " + std::to_string(src));
      ++refs[src];
    }
  if (g.root >= 0) ++refs[g.root];
  FnTextLayout layout;
  layout.order = post_order(g, text_children(g));
  layout.bound.assign(n, false);
  std::vector<int> height(n, 0);
  for (int i : layout.order) {
    int h = 1;
    for (const auto& [slot, src] : g.nodes[i].inputs)
      if (!layout.bound[src]) h = std::max(h, height[src] + 1);
    layout.bound[i] = refs[i] != 1 || h > kMaxInlineHeight;
    height[i] = layout.bound[i] ? 0 : h;
  }
  // The result expression is written last in any case; it needs no name.
  if (g.root >= 0 && refs[g.root] == 1) layout.bound[g.root] = false;
  return layout;
}

void canonicalize_function(FunctionGraph& g) {
  std::vector<int> order = canonical_order(g, fn_text_layout(g));
  const int n = static_cast<int>(order.size());
  std::vector<int> new_index(n);
  for (int k = 0; k < n; ++k) new_index[order[k]] = k;
  std::vector<FnNode> nodes;
  nodes.reserve(n);
  for (int k = 0; k < n; ++k) {
    FnNode f = std::move(g.nodes[order[k]]);
    for (auto& [slot, src] : f.inputs) src = new_index[src];
    nodes.push_back(std::move(f));
  }
  g.nodes = std::move(nodes);
  if (g.root >= 0) g.root = new_index[g.root];
}

bool is_canonical_function(const FunctionGraph& g) {
  std::vector<int> order = canonical_order(g, fn_text_layout(g));
  for (size_t k = 0; k < order.size(); ++k)
    if (order[k] != static_cast<int>(k)) return false;
  return true;
}

}  // namespace mm
