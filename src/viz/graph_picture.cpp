#include "viz/graph_picture.h"

#include <map>

#include "engine/engine.h"
#include "graph/graph.h"
#include "render/preview.h"

namespace mm {
namespace {

bool port_is_color(PortType t, const NodeDef* def) {
  if (t == PortType::Color) return true;
  if (t == PortType::Gray) return false;
  return !def || def->variant_default == PortType::Color;
}

std::string string_param(const Node& n, const NodeDef& def, std::string_view name) {
  const Value* v = param_value(n, def, name);
  return v && std::holds_alternative<std::string>(*v) ? std::get<std::string>(*v) : std::string();
}

}  // namespace

VizGraph viz_graph(const Graph& g, const Catalog& catalog, const EvalResult* result,
                   int preview_size, ThreadPool* pool) {
  VizGraph vg;
  std::map<std::string, int, std::less<>> index;
  // Output names of nodes without a definition, in the order first used.
  std::vector<std::vector<std::string>> unknown_outputs(g.nodes.size());
  for (const Node& n : g.nodes)
    for (const auto& [slot, c] : n.inputs) {
      const Node* src = g.find(c.node);
      if (!src || node_def(*src, catalog)) continue;
      auto& outs = unknown_outputs[g.index_of(c.node)];
      const std::string name = c.output.empty() ? "output" : c.output;
      if (std::find(outs.begin(), outs.end(), name) == outs.end()) outs.push_back(name);
    }

  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const Node& n = g.nodes[i];
    const NodeDef* def = node_def(n, catalog);
    const NodeResult* nr = result && i < result->nodes.size() ? &result->nodes[i] : nullptr;
    VizNode v;
    v.id = n.id;
    v.title = def && !def->label.empty() ? def->label : n.type;
    v.subtitle = n.id;
    v.is_input = def && def->kind == NodeKind::Input;
    v.is_output = def && def->kind == NodeKind::Output;
    if (v.is_output) {
      std::string usage = string_param(n, *def, "usage");
      if (usage.empty()) usage = string_param(n, *def, "identifier");
      v.title = "Output: " + (usage.empty() ? n.id : usage);
    }
    if (v.is_input) {
      const std::string ident = string_param(n, *def, "identifier");
      if (!ident.empty()) v.subtitle = n.id + " (" + ident + ")";
    }
    if (def) {
      for (const auto& p : def->inputs) v.inputs.push_back({p.name, port_is_color(p.type, def)});
      if (!v.is_output)
        for (size_t k = 0; k < def->outputs.size(); ++k) {
          bool color = port_is_color(def->outputs[k].type, def);
          if (nr && k < nr->outputs.size() && nr->outputs[k]) color = nr->outputs[k]->is_color();
          v.outputs.push_back({def->outputs[k].name, color});
        }
    } else {
      for (const auto& [slot, c] : n.inputs) v.inputs.push_back({slot, true});
      for (const auto& o : unknown_outputs[i]) v.outputs.push_back({o, true});
      if (v.outputs.empty() && !n.inputs.empty()) v.outputs.push_back({"output", true});
    }
    if (result) {
      v.failed = !nr || !nr->ok;
      if (preview_size > 0 && nr && !nr->outputs.empty() && nr->outputs[0] &&
          !nr->outputs[0]->empty())
        v.preview = std::make_shared<Image>(make_preview(*nr->outputs[0], preview_size, pool));
    }
    index[n.id] = static_cast<int>(i);
    vg.nodes.push_back(std::move(v));
  }

  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const Node& n = g.nodes[i];
    for (const auto& [slot, c] : n.inputs) {
      auto src = index.find(c.node);
      if (src == index.end()) continue;  // dangling: validation reports it
      VizNode& to = vg.nodes[i];
      int to_port = -1;
      for (size_t k = 0; k < to.inputs.size(); ++k)
        if (to.inputs[k].name == slot) to_port = static_cast<int>(k);
      if (to_port < 0) continue;  // not an input of the type: validation reports it
      const VizNode& from = vg.nodes[src->second];
      int from_port = -1;
      const std::string out_name = c.output;
      for (size_t k = 0; k < from.outputs.size(); ++k)
        if (out_name.empty() ? k == 0 : from.outputs[k].name == out_name)
          from_port = static_cast<int>(k);
      if (out_name.empty() && from.outputs.empty()) from_port = -1;
      if (from_port < 0 && !out_name.empty())
        for (size_t k = 0; k < from.outputs.size(); ++k)
          if (from.outputs[k].name == "output") from_port = static_cast<int>(k);
      if (from_port < 0) continue;
      // The wire shows what flows: the input takes the type of the image connected to it.
      to.inputs[to_port].color = from.outputs[from_port].color;
      vg.edges.push_back({src->second, from_port, static_cast<int>(i), to_port});
    }
  }
  return vg;
}

VizPicture graph_picture(const Graph& g, const Catalog& catalog, const EvalResult* result,
                         const GraphPictureOptions& options, ThreadPool* pool) {
  VizStyle style;
  const int preview = options.previews && result ? kPreviewSize : 0;
  if (!options.previews) style.preview_size = 0;
  const VizGraph vg = viz_graph(g, catalog, result, preview, pool);
  const VizLayout layout = layout_graph(vg, style);
  VizDrawOptions d;
  d.max_tokens = options.max_tokens;
  d.format = options.format;
  d.fast_png = options.fast_png;
  return draw_graph(vg, layout, style, d);
}

}  // namespace mm
