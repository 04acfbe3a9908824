#include "viz/layout.h"

#include <algorithm>
#include <numeric>

#include "core/diagnostic.h"

namespace mm {
namespace {

// A slot in a layer: a node box, or a point where a long edge passes through the layer.
struct Item {
  int node = -1;  // node index, or -1 for a dummy
  int edge = -1;  // for a dummy: the edge it belongs to
  double height = 0;
  double y = 0;  // top (node) or centre (dummy)
};

// A segment of an edge between items of adjacent layers `layer` and `layer + 1`.
struct Segment {
  int layer = 0;
  int upper = 0, lower = 0;                   // item indices in their layers
  double upper_frac = 0.5, lower_frac = 0.5;  // port position inside the item, 0..1
  int upper_port = -1, lower_port = -1;       // -1 for dummies
};

double preview_area(const VizStyle& s) {
  return s.preview_size > 0 ? s.preview_size + 2 * s.preview_pad : s.preview_pad;
}

double port_offset(const VizStyle& s, int k) {
  return s.title_height + preview_area(s) + (k + 0.5) * s.port_row;
}

int count_crossings(const std::vector<Segment>& segs, const std::vector<std::vector<int>>& pos,
                    int layer) {
  std::vector<std::pair<double, double>> v;
  for (const auto& s : segs)
    if (s.layer == layer)
      v.push_back({pos[layer][s.upper] + s.upper_frac, pos[layer + 1][s.lower] + s.lower_frac});
  std::sort(v.begin(), v.end());
  int c = 0;
  for (size_t i = 0; i < v.size(); ++i)
    for (size_t j = i + 1; j < v.size(); ++j)
      if (v[j].second < v[i].second && v[j].first > v[i].first) ++c;
  return c;
}

// Least-squares positions under order and spacing constraints (pool adjacent violators):
// minimises sum (y_i - want_i)^2 subject to y_{i+1} >= y_i + min_step_i.
std::vector<double> place_ordered(const std::vector<double>& want,
                                  const std::vector<double>& min_step) {
  const size_t n = want.size();
  std::vector<double> offset(n, 0);
  for (size_t i = 1; i < n; ++i) offset[i] = offset[i - 1] + min_step[i - 1];
  struct Block {
    double sum;
    int count;
  };
  std::vector<Block> blocks;
  for (size_t i = 0; i < n; ++i) {
    blocks.push_back({want[i] - offset[i], 1});
    while (blocks.size() > 1) {
      Block& b = blocks.back();
      Block& a = blocks[blocks.size() - 2];
      if (a.sum / a.count <= b.sum / b.count) break;
      a.sum += b.sum;
      a.count += b.count;
      blocks.pop_back();
    }
  }
  std::vector<double> y(n);
  size_t i = 0;
  for (const auto& b : blocks)
    for (int k = 0; k < b.count; ++k, ++i) y[i] = b.sum / b.count + offset[i];
  return y;
}

// ---- Layers ----

// Predecessors and successors of every node, in edge order.
struct Adjacency {
  std::vector<std::vector<int>> preds, succs;
};

Adjacency adjacency(const VizGraph& g) {
  const size_t n = g.nodes.size();
  Adjacency a{std::vector<std::vector<int>>(n), std::vector<std::vector<int>>(n)};
  for (const auto& e : g.edges) {
    a.preds[e.to].push_back(e.from);
    a.succs[e.from].push_back(e.to);
  }
  return a;
}

// Topological order (Kahn, smallest index first so the result is deterministic). A cycle is an
// InternalError: graphs are validated before they are drawn.
std::vector<int> topological_order(const Adjacency& adj) {
  const int n = static_cast<int>(adj.preds.size());
  std::vector<int> indeg(n, 0), topo;
  for (int v = 0; v < n; ++v) indeg[v] = static_cast<int>(adj.preds[v].size());
  std::vector<int> ready;
  for (int v = n - 1; v >= 0; --v)
    if (indeg[v] == 0) ready.push_back(v);
  while (!ready.empty()) {
    int v = ready.back();
    ready.pop_back();
    topo.push_back(v);
    std::vector<int> now;
    for (int s : adj.succs[v])
      if (--indeg[s] == 0) now.push_back(s);
    std::sort(now.rbegin(), now.rend());
    for (int s : now) ready.push_back(s);
    std::sort(ready.rbegin(), ready.rend());
  }
  if (static_cast<int>(topo.size()) != n)
    throw InternalError("graph picture: the graph has a cycle");
  return topo;
}

// A first column of many graph inputs or a last column of many outputs would make the picture
// tall and its scale small: such a column is split in two, every second node (in topological
// order) one layer further out. Returns the new last layer.
int split_crowded_columns(const VizGraph& g, const std::vector<int>& topo, int max_layer,
                          std::vector<int>& layer) {
  // Taller than about twice the picture's width (a box is ~1.3 times as tall as its layer step
  // is wide): worth a second column.
  const int limit = std::max(6, 2 * (max_layer + 1));
  std::vector<int> ins, outs;
  for (int v : topo) {
    if (g.nodes[v].is_output && layer[v] == max_layer) outs.push_back(v);
    if (g.nodes[v].is_input && layer[v] == 0) ins.push_back(v);
  }
  if (max_layer > 0 && static_cast<int>(outs.size()) > limit) {
    for (size_t k = 1; k < outs.size(); k += 2) layer[outs[k]] = max_layer + 1;
    ++max_layer;
  }
  if (max_layer > 0 && static_cast<int>(ins.size()) > limit) {
    for (int& l : layer) ++l;
    for (size_t k = 1; k < ins.size(); k += 2) layer[ins[k]] = 0;
    ++max_layer;
  }
  return max_layer;
}

// The layer of every node, and how many layers there are.
struct Layers {
  std::vector<int> of;
  int count = 0;
};

// Longest-path layering; sources (other than graph inputs) sit just left of their first
// consumer so they do not stretch edges across the picture; outputs go to the last layer (graph
// inputs to the first), both columns split in two when they hold many nodes.
Layers assign_layers(const VizGraph& g, const Adjacency& adj, const std::vector<int>& topo) {
  const int n = static_cast<int>(g.nodes.size());
  std::vector<int> layer(n, 0);
  for (int v : topo)
    for (int p : adj.preds[v]) layer[v] = std::max(layer[v], layer[p] + 1);
  const int max_layer = *std::max_element(layer.begin(), layer.end());
  for (int v = 0; v < n; ++v)
    if (g.nodes[v].is_output) layer[v] = max_layer;
  for (auto it = topo.rbegin(); it != topo.rend(); ++it) {
    int v = *it;
    if (!adj.preds[v].empty() || adj.succs[v].empty() || g.nodes[v].is_input) continue;
    int m = INT32_MAX;
    for (int s : adj.succs[v]) m = std::min(m, layer[s]);
    layer[v] = std::max(0, m - 1);
  }
  const int last = split_crowded_columns(g, topo, max_layer, layer);
  return {std::move(layer), last + 1};
}

// The graph cut into layers: the items of each layer (boxes, and a dummy wherever an edge
// passes through a layer), each edge as segments between items of adjacent layers.
struct Layering {
  int layers = 0;
  std::vector<std::vector<Item>> items;                   // per layer, in initial order
  std::vector<Segment> segs;                              // edge by edge
  std::vector<std::vector<std::pair<int, int>>> dummies;  // per edge: its (layer, item)s
  // Per layer: the segments reaching its items from the left (up) and leaving to the right
  // (down), as indices into segs.
  std::vector<std::vector<int>> up, down;
};

// Items in their initial order (nodes by topological order, dummies after), and the segments of
// every edge through the dummies of the layers it crosses.
Layering build_layering(const VizGraph& g, const VizStyle& style, const std::vector<int>& topo,
                        const Layers& layers) {
  const std::vector<int>& layer = layers.of;
  Layering L;
  L.layers = layers.count;
  L.items.resize(L.layers);
  std::vector<int> item_of(g.nodes.size());
  for (int v : topo) {
    item_of[v] = static_cast<int>(L.items[layer[v]].size());
    L.items[layer[v]].push_back({v, -1, viz_box_height(g.nodes[v], style), 0});
  }
  L.dummies.resize(g.edges.size());
  for (size_t ei = 0; ei < g.edges.size(); ++ei) {
    const auto& e = g.edges[ei];
    const int lu = layer[e.from], lv = layer[e.to];
    MM_INTERNAL_ASSERT(lv > lu);
    const double uf = (e.from_port + 0.5) / g.nodes[e.from].outputs.size();
    const double vf = (e.to_port + 0.5) / g.nodes[e.to].inputs.size();
    int prev = item_of[e.from];
    double prev_frac = uf;
    int prev_port = e.from_port;
    for (int l = lu + 1; l < lv; ++l) {
      int idx = static_cast<int>(L.items[l].size());
      L.items[l].push_back({-1, static_cast<int>(ei), 0, 0});
      L.dummies[ei].push_back({l, idx});
      L.segs.push_back({l - 1, prev, idx, prev_frac, 0.5, prev_port, -1});
      prev = idx;
      prev_frac = 0.5;
      prev_port = -1;
    }
    L.segs.push_back({lv - 1, prev, item_of[e.to], prev_frac, vf, prev_port, e.to_port});
  }
  L.up.resize(L.layers);
  L.down.resize(L.layers);
  for (size_t k = 0; k < L.segs.size(); ++k) {
    L.down[L.segs[k].layer].push_back(static_cast<int>(k));
    L.up[L.segs[k].layer + 1].push_back(static_cast<int>(k));
  }
  return L;
}

// ---- Order inside the layers ----

// ranks[l][item] = rank of the item in layer l.
using Ranks = std::vector<std::vector<int>>;

int total_crossings(const Layering& L, const Ranks& pos) {
  int c = 0;
  for (int l = 0; l + 1 < L.layers; ++l) c += count_crossings(L.segs, pos, l);
  return c;
}

// Reorders layer l by the mean rank of its neighbours in layer l - 1 (from above) or l + 1;
// items without neighbours there keep their place, ties keep the current order.
void reorder_layer(const Layering& L, int l, bool from_above, Ranks& pos) {
  const size_t m = L.items[l].size();
  std::vector<double> sum(m, 0), cnt(m, 0);
  for (int si : from_above ? L.up[l] : L.down[l]) {
    const Segment& s = L.segs[si];
    if (from_above) {
      sum[s.lower] += pos[l - 1][s.upper] + s.upper_frac;
      cnt[s.lower] += 1;
    } else {
      sum[s.upper] += pos[l + 1][s.lower] + s.lower_frac;
      cnt[s.upper] += 1;
    }
  }
  std::vector<int> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> key(m);
  for (size_t i = 0; i < m; ++i) key[i] = cnt[i] > 0 ? sum[i] / cnt[i] : pos[l][i] + 0.5;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    if (key[a] != key[b]) return key[a] < key[b];
    return pos[l][a] < pos[l][b];
  });
  for (size_t r = 0; r < m; ++r) pos[l][order[r]] = static_cast<int>(r);
}

// Barycentric ordering: sweeps alternately left to right and right to left, keeping the ranks
// with the fewest crossings (at most 24 sweeps, fewer when no crossing is left). Returns the
// ranks; `crossings` receives their count.
Ranks order_layers(const Layering& L, int& crossings) {
  Ranks pos(L.layers);
  for (int l = 0; l < L.layers; ++l) {
    pos[l].resize(L.items[l].size());
    std::iota(pos[l].begin(), pos[l].end(), 0);
  }
  Ranks best = pos;
  int best_c = total_crossings(L, pos);
  for (int iter = 0; iter < 24 && best_c > 0; ++iter) {
    if (iter % 2 == 0)
      for (int l = 1; l < L.layers; ++l) reorder_layer(L, l, true, pos);
    else
      for (int l = L.layers - 2; l >= 0; --l) reorder_layer(L, l, false, pos);
    int c = total_crossings(L, pos);
    if (c < best_c) {
      best_c = c;
      best = pos;
    }
  }
  crossings = best_c;
  return best;
}

// ---- Vertical positions ----

// Where a segment ends on an item: the port's y on a box, the centre of a dummy.
double anchor(const Item& it, int port, const VizStyle& style) {
  return it.node < 0 ? it.y : it.y + port_offset(style, port);
}

// Least distance between the y of consecutive items a, b (a box's y is its top, a dummy's its
// centre): what a reaches below its y, a gap, what b reaches above its y.
double min_step(const Item& a, const Item& b, const VizStyle& style) {
  const double below_a = a.node >= 0 ? a.height : style.dummy_gap / 2;
  const double above_b = b.node >= 0 ? 0 : style.dummy_gap / 2;
  const double gap = (a.node >= 0 && b.node >= 0) ? style.node_gap : style.dummy_gap / 2;
  return below_a + gap + above_b;
}

// The items of each layer by rank (order[l][rank] = item), stacked top-down as a start.
Ranks stack_layers(Layering& L, const Ranks& pos, const VizStyle& style) {
  Ranks order(L.layers);
  for (int l = 0; l < L.layers; ++l) {
    order[l].resize(L.items[l].size());
    for (size_t i = 0; i < L.items[l].size(); ++i) order[l][pos[l][i]] = static_cast<int>(i);
    double y = 0;
    for (int i : order[l]) {
      Item& it = L.items[l][i];
      it.y = it.node >= 0 ? y : y + style.dummy_gap / 2;
      y += (it.node >= 0 ? it.height + style.node_gap : style.dummy_gap);
    }
  }
  return order;
}

// Layer l moved toward its neighbours: each item wants the mean y that puts its segment ends
// level with the other ends, and gets the closest positions that keep the ranks and the gaps.
void pull_layer(Layering& L, const Ranks& order, int l, const VizStyle& style) {
  const size_t m = L.items[l].size();
  std::vector<double> sum(m, 0), cnt(m, 0);
  for (int si : L.up[l]) {  // neighbours on the left
    const Segment& s = L.segs[si];
    double a = anchor(L.items[l - 1][s.upper], s.upper_port, style);
    double self = L.items[l][s.lower].node >= 0 ? port_offset(style, s.lower_port) : 0;
    sum[s.lower] += a - self;
    cnt[s.lower] += 1;
  }
  for (int si : L.down[l]) {  // neighbours on the right
    const Segment& s = L.segs[si];
    double a = anchor(L.items[l + 1][s.lower], s.lower_port, style);
    double self = L.items[l][s.upper].node >= 0 ? port_offset(style, s.upper_port) : 0;
    sum[s.upper] += a - self;
    cnt[s.upper] += 1;
  }
  std::vector<double> want, steps;
  for (size_t r = 0; r < m; ++r) {
    const Item& it = L.items[l][order[l][r]];
    const int i = order[l][r];
    want.push_back(cnt[i] > 0 ? sum[i] / cnt[i] : it.y);
    if (r + 1 < m) steps.push_back(min_step(it, L.items[l][order[l][r + 1]], style));
  }
  std::vector<double> y = place_ordered(want, steps);
  for (size_t r = 0; r < m; ++r) L.items[l][order[l][r]].y = y[r];
}

// Vertical positions: the stacked start, then 16 sweeps pulling each layer toward its
// neighbours, alternately left to right and right to left.
void place_vertically(Layering& L, const Ranks& pos, const VizStyle& style) {
  const Ranks order = stack_layers(L, pos, style);
  for (int iter = 0; iter < 16; ++iter) {
    const bool downward = iter % 2 == 0;
    for (int k = 0; k < L.layers; ++k) pull_layer(L, order, downward ? k : L.layers - 1 - k, style);
  }
}

// ---- The result ----

// Left edge of layer l.
double layer_x(const VizStyle& style, int l) {
  return style.margin + l * (style.box_width + style.layer_gap);
}

// Moves every item down by the shift that puts the top of the picture at the margin; returns
// the bottom of the picture after the shift.
double shift_to_margin(const VizStyle& style, Layering& L) {
  double min_top = 1e300, max_bottom = -1e300;
  for (int l = 0; l < L.layers; ++l)
    for (const auto& it : L.items[l]) {
      const double top = it.node >= 0 ? it.y : it.y - style.dummy_gap / 2;
      const double bottom = it.node >= 0 ? it.y + it.height : it.y + style.dummy_gap / 2;
      min_top = std::min(min_top, top);
      max_bottom = std::max(max_bottom, bottom);
    }
  const double dy = style.margin - min_top;
  for (int l = 0; l < L.layers; ++l)
    for (auto& it : L.items[l]) it.y += dy;
  return max_bottom + dy;
}

// The boxes with their port anchors, at their items' places.
void emit_boxes(const VizGraph& g, const VizStyle& style, const Layering& L, VizLayout& out) {
  for (int l = 0; l < L.layers; ++l)
    for (const auto& it : L.items[l]) {
      if (it.node < 0) continue;
      VizBox& b = out.boxes[it.node];
      const VizNode& nd = g.nodes[it.node];
      b.x = layer_x(style, l);
      b.y = it.y;
      b.w = style.box_width;
      b.h = it.height;
      b.layer = l;
      for (size_t k = 0; k < nd.inputs.size(); ++k)
        b.in_ports.push_back({b.x, b.y + port_offset(style, static_cast<int>(k))});
      for (size_t k = 0; k < nd.outputs.size(); ++k)
        b.out_ports.push_back({b.x + b.w, b.y + port_offset(style, static_cast<int>(k))});
    }
}

// Each edge's route: from its output port, across the layers it passes through at its dummies'
// heights, to its input port.
void emit_routes(const VizGraph& g, const VizStyle& style, const Layering& L, VizLayout& out) {
  for (size_t ei = 0; ei < g.edges.size(); ++ei) {
    const auto& e = g.edges[ei];
    auto& pts = out.edges[ei].points;
    pts.push_back(out.boxes[e.from].out_ports[e.from_port]);
    for (auto [l, i] : L.dummies[ei]) {
      const double y = L.items[l][i].y;
      pts.push_back({layer_x(style, l), y});
      pts.push_back({layer_x(style, l) + style.box_width, y});
    }
    pts.push_back(out.boxes[e.to].in_ports[e.to_port]);
  }
}

// Edges must reference existing nodes and ports.
void check_edges(const VizGraph& g) {
  const int n = static_cast<int>(g.nodes.size());
  for (const auto& e : g.edges) {
    MM_INTERNAL_ASSERT(e.from >= 0 && e.from < n && e.to >= 0 && e.to < n);
    MM_INTERNAL_ASSERT(e.from_port >= 0 &&
                       e.from_port < static_cast<int>(g.nodes[e.from].outputs.size()));
    MM_INTERNAL_ASSERT(e.to_port >= 0 && e.to_port < static_cast<int>(g.nodes[e.to].inputs.size()));
  }
}

}  // namespace

double viz_box_height(const VizNode& n, const VizStyle& s) {
  const size_t rows = std::max(n.inputs.size(), n.outputs.size());
  return s.title_height + preview_area(s) + rows * s.port_row + s.bottom_pad;
}

VizLayout layout_graph(const VizGraph& g, const VizStyle& style) {
  check_edges(g);
  VizLayout out;
  out.boxes.resize(g.nodes.size());
  out.edges.resize(g.edges.size());
  if (g.nodes.empty()) {
    out.width = out.height = 2 * style.margin;
    return out;
  }
  const Adjacency adj = adjacency(g);
  const std::vector<int> topo = topological_order(adj);
  Layering L = build_layering(g, style, topo, assign_layers(g, adj, topo));
  out.layers = L.layers;
  const Ranks pos = order_layers(L, out.crossings);
  place_vertically(L, pos, style);
  const double bottom = shift_to_margin(style, L);
  emit_boxes(g, style, L, out);
  emit_routes(g, style, L, out);
  out.width = layer_x(style, L.layers - 1) + style.box_width + style.margin;
  out.height = bottom + style.margin;
  return out;
}

}  // namespace mm
