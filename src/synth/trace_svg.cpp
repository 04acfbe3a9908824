#include "synth/trace_svg.h"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/diagnostic.h"
#include "raster/fonts.h"

namespace mm {

namespace {

enum class Kind { Root, Accepted, Rejected, EndRejected, End };

struct TNode {
  Kind kind = Kind::Accepted;
  std::string label;
  std::vector<int> children;  // indices into the node table
  double x = 0;
  int depth = 0;
  bool on_path = false;
};

// "- {id: a, type: perlin_noise, ...}" -> "perlin_noise" (the last node of the text: the
// generated one follows its inserted conversions).
std::string type_of_text(const std::string& text) {
  std::string type;
  size_t pos = 0;
  while ((pos = text.find("type: ", pos)) != std::string::npos) {
    pos += 6;
    size_t end = text.find_first_of(",}\n", pos);
    type = text.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
  }
  return type.empty() ? "node" : type;
}

std::string error_kind(const std::string& error) {
  size_t c = error.find(':');
  return c == std::string::npos ? "error" : error.substr(0, c);
}

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

std::string trace_svg(const std::vector<LogEntry>& entries, TraceStats* stats) {
  bool started = false;
  for (const auto& e : entries) started = started || e.event == "start";
  if (!started) throw UserError("", "log", "not a search log: it has no start entry");

  // Tree nodes: 0 is the root (the empty graph); states map to their tree node.
  std::vector<TNode> nodes(1);
  nodes[0].kind = Kind::Root;
  nodes[0].label = "start";
  std::map<int, int> of_state{{0, 0}};
  struct Back {
    int from, to, dropped;
  };
  std::vector<Back> backs;
  int final_state = -1, end_node = -1;
  TraceStats st;
  auto tree_node = [&](int state) {
    auto it = of_state.find(state);
    return it == of_state.end() ? 0 : it->second;
  };
  auto add_child = [&](int parent, Kind k, std::string label) {
    nodes.push_back({k, std::move(label), {}, 0, nodes[parent].depth + 1, false});
    int id = static_cast<int>(nodes.size()) - 1;
    nodes[parent].children.push_back(id);
    return id;
  };
  for (const auto& e : entries) {
    if (e.event == "restart") {
      // The baseline starts a new whole graph: a new root-level branch from the start.
      of_state.clear();
      of_state[0] = 0;
      continue;
    }
    if (e.event == "backtrack") {
      backs.push_back({tree_node(e.parent), tree_node(e.state), e.dropped});
      ++st.backtracks;
      continue;
    }
    if (e.event == "summary") {
      final_state = e.state;
      continue;
    }
    if (e.event == "seed") {
      // A starting graph of the search: one box for all its nodes.
      of_state[e.state] =
          add_child(0, Kind::Accepted, "seed (" + std::to_string(e.nodes) + " nodes)");
      ++st.states;
      continue;
    }
    if (e.event != "attempt") continue;
    int parent = tree_node(e.parent);
    if (e.outcome == "accepted" || e.outcome == "unchecked") {
      of_state[e.state] = add_child(parent, Kind::Accepted, type_of_text(e.node_text));
      ++st.states;
    } else if (e.outcome == "end") {
      int n = add_child(parent, Kind::End, "END");
      if (final_state < 0 || e.parent == final_state) end_node = n;
    } else {
      add_child(parent, e.outcome == "end_rejected" ? Kind::EndRejected : Kind::Rejected,
                e.outcome == "end_rejected" ? "END" : error_kind(e.error));
      ++st.rejected;
    }
  }
  // The final path: from the final state (or the accepted END) up to the root.
  std::vector<int> parent_of(nodes.size(), -1);
  for (size_t i = 0; i < nodes.size(); ++i)
    for (int c : nodes[i].children) parent_of[c] = static_cast<int>(i);
  int cur = end_node >= 0 ? end_node : (final_state >= 0 ? tree_node(final_state) : -1);
  for (; cur >= 0; cur = parent_of[cur]) nodes[cur].on_path = true;

  // Layout: leaves left to right in depth-first order, parents centred over their children.
  double next_x = 0;
  int max_depth = 0;
  {  // post-order with an explicit stack: logs can be deep
    std::vector<std::pair<int, size_t>> s{{0, 0}};
    while (!s.empty()) {
      auto& [n, k] = s.back();
      if (k < nodes[n].children.size()) {
        int c = nodes[n].children[k++];
        s.push_back({c, 0});
        continue;
      }
      TNode& t = nodes[n];
      max_depth = std::max(max_depth, t.depth);
      if (t.children.empty()) {
        t.x = next_x++;
      } else {
        t.x = 0.5 * (nodes[t.children.front()].x + nodes[t.children.back()].x);
      }
      s.pop_back();
    }
  }
  const double dx = 46, dy = 58, margin = 40;
  const int width = static_cast<int>(std::max(1.0, next_x) * dx + 2 * margin);
  const int height = static_cast<int>((max_depth + 1) * dy + 2 * margin + 24);
  st.width = width;
  st.height = height;
  auto px = [&](const TNode& t) { return margin + t.x * dx + dx / 2; };
  auto py = [&](const TNode& t) { return margin + 24 + t.depth * dy; };

  std::string svg;
  cairo_surface_t* surface = cairo_svg_surface_create_for_stream(append, &svg, width, height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);

  // Edges.
  for (const TNode& t : nodes)
    for (int c : t.children) {
      const TNode& ch = nodes[c];
      bool bad = ch.kind == Kind::Rejected || ch.kind == Kind::EndRejected;
      if (bad)
        cairo_set_source_rgb(cr, 0.85, 0.55, 0.55);
      else
        cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
      cairo_set_line_width(cr, ch.on_path ? 3.0 : 1.0);
      cairo_move_to(cr, px(t), py(t));
      cairo_line_to(cr, px(ch), py(ch));
      cairo_stroke(cr);
    }
  // Backtracks: dashed arcs bulging to the right from the state left to its ancestor.
  const double dash[] = {5, 4};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_set_line_width(cr, 1.5);
  cairo_set_source_rgb(cr, 0.2, 0.4, 0.85);
  for (const Back& b : backs) {
    const TNode& f = nodes[b.from];
    const TNode& t = nodes[b.to];
    double x0 = px(f), y0 = py(f), x1 = px(t), y1 = py(t);
    double bulge = 18 + 6 * std::min(b.dropped, 8);
    cairo_move_to(cr, x0 + 8, y0);
    cairo_curve_to(cr, x0 + bulge, y0, x1 + bulge, y1, x1 + 8, y1);
    cairo_stroke(cr);
  }
  cairo_set_dash(cr, nullptr, 0, 0);

  // Nodes and labels.
  cairo_set_font_face(cr, ui_font(false));
  cairo_set_font_size(cr, 9);
  for (const TNode& t : nodes) {
    double x = px(t), y = py(t);
    switch (t.kind) {
      case Kind::Root:
        cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
        cairo_arc(cr, x, y, 7, 0, 2 * M_PI);
        cairo_fill(cr);
        break;
      case Kind::Accepted:
        cairo_set_source_rgb(cr, 0.22, 0.62, 0.3);
        cairo_arc(cr, x, y, t.on_path ? 7 : 6, 0, 2 * M_PI);
        cairo_fill(cr);
        break;
      case Kind::End:
        cairo_set_source_rgb(cr, 0.1, 0.5, 0.2);
        cairo_rectangle(cr, x - 7, y - 7, 14, 14);
        cairo_fill(cr);
        break;
      case Kind::EndRejected:
        cairo_set_source_rgb(cr, 0.9, 0.6, 0.1);
        cairo_arc(cr, x, y, 6, 0, 2 * M_PI);
        cairo_fill(cr);
        break;
      case Kind::Rejected:
        cairo_set_source_rgb(cr, 0.8, 0.15, 0.15);
        cairo_set_line_width(cr, 2.2);
        cairo_move_to(cr, x - 5, y - 5);
        cairo_line_to(cr, x + 5, y + 5);
        cairo_move_to(cr, x + 5, y - 5);
        cairo_line_to(cr, x - 5, y + 5);
        cairo_stroke(cr);
        break;
    }
    std::string label = t.label.size() > 14 ? t.label.substr(0, 13) + "." : t.label;
    cairo_text_extents_t ext;
    cairo_text_extents(cr, label.c_str(), &ext);
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    cairo_move_to(cr, x - ext.width / 2 - ext.x_bearing, y + 19);
    cairo_show_text(cr, label.c_str());
  }
  // Legend.
  cairo_set_font_size(cr, 11);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  std::string legend = std::to_string(st.states) + " accepted, " + std::to_string(st.rejected) +
                       " rejected, " + std::to_string(st.backtracks) + " backtracks (dashed)";
  cairo_move_to(cr, margin / 2, 18);
  cairo_show_text(cr, legend.c_str());

  cairo_destroy(cr);
  cairo_surface_finish(surface);
  cairo_status_t status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS)
    throw UserError("", "svg",
                    std::string("cannot draw the trace: ") + cairo_status_to_string(status));
  if (stats) *stats = st;
  return svg;
}

}  // namespace mm
