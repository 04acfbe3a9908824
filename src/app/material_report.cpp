#include "app/material_report.h"

#include <map>

#include "compact/compact.h"
#include "engine/engine.h"
#include "graph/graph.h"
#include "io/image_io.h"
#include "render/pbr.h"
#include "viz/graph_picture.h"

namespace mm {
namespace {

struct MapSlot {
  const char* usage;  // canonical usage
  const char* label;
  const char* file;
};
constexpr MapSlot kMaps[] = {{"baseColor", "Base color", "basecolor.png"},
                             {"normal", "Normal", "normal.png"},
                             {"roughness", "Roughness", "roughness.png"},
                             {"metallic", "Metallic", "metallic.png"},
                             {"height", "Height", "height.png"}};

const char* kStyle =
    R"(body{font-family:"DejaVu Sans",sans-serif;background:#1e1e20;color:#e8e8ea;margin:24px}
h1{font-size:22px;margin:0 0 4px}h2{font-size:16px;margin:24px 0 8px;color:#c8c8d0}
.meta{color:#a0a0a8;font-size:13px}.row{display:flex;flex-wrap:wrap;gap:16px}
figure{margin:0;text-align:center}figcaption{font-size:13px;color:#b8b8c0;margin-top:4px}
img{background:#111;border:1px solid #444}.maps img{width:192px;height:192px;image-rendering:auto}
.missing{width:192px;height:192px;display:flex;align-items:center;justify-content:center;border:1px dashed #555;color:#888;font-size:13px}
.side{display:flex;gap:16px;align-items:flex-start}.side>div{flex:1;min-width:0}
.side img{max-width:100%;height:auto}pre{background:#141416;border:1px solid #333;padding:12px;font-size:12px;overflow:auto;max-height:80vh;white-space:pre}
)";

}  // namespace

std::string html_escape(const std::string& s) {
  std::string o;
  o.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      case '\'':
        o += "&#39;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

std::vector<ReportFile> build_report(const Graph& g, const Catalog& catalog,
                                     const EvalResult& result, const ReportOptions& options,
                                     ThreadPool* pool) {
  std::vector<ReportFile> files;
  // The five maps, by usage (the first output of each usage).
  std::map<std::string, ImagePtr> by_usage;
  for (const Node* out : g.outputs()) {
    const NodeDef* def = node_def(*out, catalog);
    if (!def) continue;
    const Value* u = param_value(*out, *def, "usage");
    if (!u || !std::holds_alternative<std::string>(*u)) continue;
    const std::string usage = canonical_usage(std::get<std::string>(*u));
    const ImagePtr img = result.image(g, out->id);
    if (img && !by_usage.count(usage)) by_usage[usage] = img;
  }
  std::string maps_html;
  for (const auto& m : kMaps) {
    auto it = by_usage.find(m.usage);
    maps_html += "<figure>";
    if (it != by_usage.end()) {
      files.push_back({m.file, encode_png(*it->second)});
      maps_html += "<a href=\"" + std::string(m.file) + "\"><img src=\"" + m.file + "\" alt=\"" +
                   m.label + "\"></a>";
    } else {
      maps_html += "<div class=\"missing\">not output</div>";
    }
    maps_html += "<figcaption>" + std::string(m.label) + "</figcaption></figure>\n";
  }

  // Renders (plane and sphere), with defaults for the maps the graph lacks.
  const MaterialMaps maps = maps_from_outputs(g, result);
  RenderOptions ro;
  ro.size = options.render_size;
  ro.pool = pool;
  ro.scene = Scene::Plane;
  files.push_back({"render_plane.png", encode_png(render_material(maps, ro))});
  ro.scene = Scene::Sphere;
  files.push_back({"render_sphere.png", encode_png(render_material(maps, ro))});

  GraphPictureOptions po;
  po.max_tokens = options.max_tokens;
  const VizPicture pic = graph_picture(g, catalog, &result, po, pool);
  files.push_back({"graph.png", pic.bytes});
  const std::string compact = write_compact_graph(g, catalog);
  files.push_back({"graph.yaml", compact});

  int failed = 0;
  for (const auto& n : result.nodes) failed += !n.ok;
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>";
  h += html_escape(g.name) + " - multimat</title>\n<style>\n" + kStyle +
       "</style>\n</head>\n<body>\n";
  h += "<h1>" + html_escape(g.name) + "</h1>\n<p class=\"meta\">";
  if (!options.source_name.empty()) h += html_escape(options.source_name) + " &middot; ";
  h +=
      std::to_string(g.nodes.size()) + " nodes, " + std::to_string(g.outputs().size()) + " outputs";
  if (failed > 0) h += ", " + std::to_string(failed) + " nodes without an image";
  h += "</p>\n";
  if (!g.doc.empty()) h += "<p>" + html_escape(g.doc) + "</p>\n";
  h += "<h2>Render</h2>\n<div class=\"row\">\n";
  h += "<figure><img src=\"render_plane.png\" alt=\"plane render\" width=\"" +
       std::to_string(options.render_size) + "\"><figcaption>Plane</figcaption></figure>\n";
  h += "<figure><img src=\"render_sphere.png\" alt=\"sphere render\" width=\"" +
       std::to_string(options.render_size) + "\"><figcaption>Sphere</figcaption></figure>\n";
  h += "</div>\n<h2>Maps</h2>\n<div class=\"row maps\">\n" + maps_html + "</div>\n";
  h += "<h2>Graph</h2>\n<div class=\"side\">\n<div><a href=\"graph.png\"><img src=\"graph.png\" "
       "alt=\"graph picture\" width=\"" +
       std::to_string(pic.width) + "\" height=\"" + std::to_string(pic.height) +
       "\"></a></div>\n<div><p class=\"meta\">CompactSBS (<a href=\"graph.yaml\">graph.yaml</a>)"
       "</p>\n<pre>" +
       html_escape(compact) + "</pre></div>\n</div>\n";
  h += "<p class=\"meta\">Made by multimat " MM_VERSION ".</p>\n</body>\n</html>\n";
  files.push_back({"index.html", h});
  return files;
}

}  // namespace mm
