#include "viz/contact_sheet.h"

#include <cairo.h>

#include <cmath>
#include <map>

#include "engine/engine.h"
#include "graph/graph.h"
#include "raster/fonts.h"
#include "render/preview.h"

namespace mm {
namespace {

constexpr double kTwoPi = 6.283185307179586;

// Second test image for secondary inputs (blend sources, masks): different waves and a
// diagonal band, also seamless.
Image secondary_input(int size, bool color) {
  Image img(size, size, color ? 4 : 1);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double u = (x + 0.5) / size, v = (y + 0.5) / size;
      const double band = std::fmod(u + v + 1.0, 0.5) < 0.25 ? 1.0 : 0.0;
      const double g = 0.25 + 0.5 * band * (0.75 + 0.25 * std::cos(kTwoPi * 3 * v));
      float* p = img.at(x, y);
      if (!color) {
        p[0] = static_cast<float>(g);
        continue;
      }
      p[0] = static_cast<float>(0.2 + 0.6 * band);
      p[1] = static_cast<float>(0.5 + 0.4 * std::sin(kTwoPi * 2 * u));
      p[2] = static_cast<float>(0.8 - 0.6 * band);
      p[3] = 1.f;
    }
  return img;
}

void fill_rgb(cairo_t* cr, double r, double g, double b) {
  cairo_set_source_rgb(cr, r, g, b);
}

std::string fit(cairo_t* cr, std::string s, double w) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  if (e.x_advance <= w) return s;
  while (!s.empty()) {
    s.pop_back();
    while (!s.empty() && (static_cast<unsigned char>(s.back()) & 0xC0) == 0x80) s.pop_back();
    if (!s.empty() && (static_cast<unsigned char>(s.back()) & 0xC0) == 0xC0) s.pop_back();
    const std::string t = s + "\xE2\x80\xA6";
    cairo_text_extents(cr, t.c_str(), &e);
    if (e.x_advance <= w) return t;
  }
  return s;
}

void centered(cairo_t* cr, const std::string& s, double x, double baseline, double w) {
  const std::string t = fit(cr, s, w);
  cairo_text_extents_t e;
  cairo_text_extents(cr, t.c_str(), &e);
  cairo_move_to(cr, x + (w - e.x_advance) / 2, baseline);
  cairo_show_text(cr, t.c_str());
}

cairo_status_t append(void* closure, const unsigned char* data, unsigned int n) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), n);
  return CAIRO_STATUS_SUCCESS;
}

std::string sheet_png(const std::vector<const ContactEntry*>& entries) {
  const int cols = 6, cell_w = 148, cell_h = kContactThumb + 44, pad = 10;
  const int rows = static_cast<int>((entries.size() + cols - 1) / cols);
  const int w = cols * cell_w + pad, h = rows * cell_h + pad;
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  cairo_t* cr = cairo_create(s);
  fill_rgb(cr, 0.13, 0.13, 0.14);
  cairo_paint(cr);
  for (size_t i = 0; i < entries.size(); ++i) {
    const ContactEntry& e = *entries[i];
    const double x = pad + (i % cols) * cell_w, y = pad + (i / cols) * cell_h;
    const double tx = x + (cell_w - pad - kContactThumb) / 2.0;
    if (!e.thumbnail.empty()) {
      cairo_surface_t* t =
          cairo_image_surface_create(CAIRO_FORMAT_RGB24, e.thumbnail.width(), e.thumbnail.height());
      cairo_surface_flush(t);
      unsigned char* d = cairo_image_surface_get_data(t);
      const int stride = cairo_image_surface_get_stride(t);
      for (int yy = 0; yy < e.thumbnail.height(); ++yy)
        for (int xx = 0; xx < e.thumbnail.width(); ++xx) {
          const float* p = e.thumbnail.at(xx, yy);
          auto q = [](float v) {
            return static_cast<uint32_t>(std::lround(std::clamp(v, 0.f, 1.f) * 255.f));
          };
          reinterpret_cast<uint32_t*>(d + yy * stride)[xx] =
              0xFF000000u | (q(p[0]) << 16) | (q(p[1]) << 8) | q(p[2]);
        }
      cairo_surface_mark_dirty(t);
      cairo_set_source_surface(cr, t, tx, y);
      cairo_paint(cr);
      cairo_surface_destroy(t);
    } else {
      cairo_rectangle(cr, tx, y, kContactThumb, kContactThumb);
      fill_rgb(cr, 0.2, 0.12, 0.12);
      cairo_fill(cr);
      cairo_set_font_face(cr, ui_font(false));
      cairo_set_font_size(cr, 11);
      fill_rgb(cr, 0.95, 0.5, 0.45);
      centered(cr, "failed", tx, y + kContactThumb / 2.0 + 4, kContactThumb);
    }
    cairo_set_font_face(cr, ui_font(true));
    cairo_set_font_size(cr, 11);
    fill_rgb(cr, 0.96, 0.96, 0.96);
    centered(cr, e.name, x, y + kContactThumb + 16, cell_w - pad);
    cairo_set_font_face(cr, ui_font(false));
    cairo_set_font_size(cr, 10.5);
    fill_rgb(cr, 0.72, 0.74, 0.78);
    centered(cr, e.label, x, y + kContactThumb + 31, cell_w - pad);
  }
  cairo_destroy(cr);
  std::string bytes;
  cairo_surface_write_to_png_stream(s, append, &bytes);
  cairo_surface_destroy(s);
  return bytes;
}

}  // namespace

Image contact_test_input(int size, bool color) {
  Image img(size, size, color ? 4 : 1);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double u = (x + 0.5) / size, v = (y + 0.5) / size;
      // Whole periods only, so the image tiles.
      const double wave =
          std::sin(kTwoPi * (u + 0.15 * std::sin(kTwoPi * v))) * std::cos(kTwoPi * 2 * v);
      const bool square = std::fmod(u * 4, 1.0) < 0.5 && std::fmod(v * 4, 1.0) < 0.5 &&
                          ((static_cast<int>(u * 4) + static_cast<int>(v * 4)) % 2 == 0);
      const double g = std::clamp(0.45 + 0.3 * wave + (square ? 0.25 : 0.0), 0.0, 1.0);
      float* p = img.at(x, y);
      if (!color) {
        p[0] = static_cast<float>(g);
        continue;
      }
      p[0] = static_cast<float>(g);
      p[1] = static_cast<float>(0.5 + 0.35 * std::sin(kTwoPi * (u + v)));
      p[2] = static_cast<float>(0.5 + 0.35 * std::cos(kTwoPi * 2 * u) * (square ? 0.3 : 1.0));
      p[3] = 1.f;
    }
  return img;
}

std::vector<ContactEntry> render_contact_entries(const Catalog& catalog, int size,
                                                 ThreadPool* pool) {
  int lg = 0;
  while ((1 << lg) < size) ++lg;
  const auto primary_c = std::make_shared<const Image>(contact_test_input(1 << lg, true));
  const auto primary_g = std::make_shared<const Image>(contact_test_input(1 << lg, false));
  const auto second_c = std::make_shared<const Image>(secondary_input(1 << lg, true));
  const auto second_g = std::make_shared<const Image>(secondary_input(1 << lg, false));
  std::vector<ContactEntry> out;
  Engine engine(catalog);
  for (const auto& def : catalog.nodes()) {
    if (def->kind != NodeKind::Atomic && def->kind != NodeKind::Library) continue;
    ContactEntry e{def->name, def->label, def->category.empty() ? "other" : def->category, {}, {}};
    Graph g;
    g.name = "contact_" + def->name;
    Node n;
    n.id = "node";
    n.type = def->name;
    EvalOptions eo;
    eo.size_log2 = Int2{lg, lg};
    eo.pool = pool;
    eo.targets = {"node"};
    for (size_t k = 0; k < def->inputs.size(); ++k) {
      const PortDef& p = def->inputs[k];
      // Variant ports follow the node's colour mode parameter at its default.
      bool mode_gray = false;
      if (const ParamDef* m = def->find_param(def->mode_param);
          m && std::holds_alternative<bool>(m->default_value))
        mode_gray = !std::get<bool>(m->default_value);
      const bool gray = p.type == PortType::Gray || (p.type == PortType::Variant && mode_gray);
      const bool first = p.primary || (k == 0 && !def->primary_input());
      const std::string ident = "in" + std::to_string(k);
      Node in;
      in.id = ident;
      in.type = gray ? "input_grayscale" : "input_color";
      in.params["identifier"].value = ident;
      g.nodes.push_back(in);
      n.inputs[p.name] = {ident, ""};
      eo.inputs[ident] = first ? (gray ? primary_g : primary_c) : (gray ? second_g : second_c);
    }
    g.nodes.push_back(n);
    try {
      const EvalResult r = engine.evaluate(g, eo);
      const ImagePtr img = r.image(g, "node");
      if (img && !img->empty()) {
        e.thumbnail = make_preview(*img, kContactThumb, pool);
      } else {
        for (const auto& d : r.diagnostics)
          if (d.severity == Severity::Error) {
            e.error = d.message;
            break;
          }
        if (e.error.empty()) e.error = "no image";
      }
    } catch (const UserError& err) {
      e.error = err.diagnostic().message;
    }
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<ContactSheetFile> build_contact_sheet(const std::vector<ContactEntry>& entries) {
  std::map<std::string, std::vector<const ContactEntry*>> by_cat;
  for (const auto& e : entries) by_cat[e.category].push_back(&e);
  std::vector<ContactSheetFile> files;
  std::string md =
      "# Node contact sheet\n\n"
      "Every atomic and library node of the catalog at its default parameters, 128 x 128 px, "
      "by category.\nFilters read a standard seamless test input (waves and squares on the "
      "primary input, a\ndiagonal band on the others). Regenerate with "
      "`scripts/make_contact_sheet.sh`.\n\n";
  int failed = 0;
  for (const auto& e : entries) failed += e.thumbnail.empty();
  md +=
      std::to_string(entries.size()) + " nodes in " + std::to_string(by_cat.size()) + " categories";
  md += failed ? ", " + std::to_string(failed) + " without an image (listed below).\n\n" : ".\n\n";
  for (const auto& [cat, list] : by_cat) md += "- [" + cat + "](#" + cat + ")\n";
  md += "\n";
  for (const auto& [cat, list] : by_cat) {
    const std::string png = "images/contact_sheet_" + cat + ".png";
    files.push_back({png, sheet_png(list)});
    md += "## " + cat + "\n\n![" + cat + " nodes](" + png + ")\n\n";
    std::string names;
    for (const ContactEntry* e : list) names += (names.empty() ? "" : ", ") + ("`" + e->name + "`");
    md += names + "\n\n";
  }
  if (failed) {
    md += "## Without an image\n\n| node | reason |\n|---|---|\n";
    for (const auto& e : entries)
      if (e.thumbnail.empty()) {
        std::string reason = e.error;
        for (char& c : reason)
          if (c == '|' || c == '\n') c = ' ';
        md += "| `" + e.name + "` | " + reason + " |\n";
      }
    md += "\n";
  }
  files.push_back({"contact_sheet.md", md});
  return files;
}

}  // namespace mm
