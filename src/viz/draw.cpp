#include "viz/draw.h"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "core/diagnostic.h"
#include "io/image_io.h"
#include "raster/fonts.h"
#include "render/preview.h"

namespace mm {
namespace {

struct Rgb {
  double r, g, b;
};

constexpr Rgb kBackground{0.13, 0.13, 0.14};
constexpr Rgb kBoxFill{0.22, 0.22, 0.24};
constexpr Rgb kFrame{0.42, 0.42, 0.45};
constexpr Rgb kFailed{0.90, 0.25, 0.22};
constexpr Rgb kTitleText{0.97, 0.97, 0.97};
constexpr Rgb kSubText{0.74, 0.76, 0.80};
constexpr Rgb kGrayWire{0.72, 0.72, 0.72};
constexpr Rgb kColorWire{0.96, 0.66, 0.26};

Rgb title_color(const VizNode& n) {
  if (n.is_input) return {0.20, 0.42, 0.26};
  if (n.is_output) return {0.22, 0.33, 0.55};
  if (n.inputs.empty()) return {0.36, 0.30, 0.50};  // generators
  return {0.30, 0.32, 0.36};
}

void set(cairo_t* cr, Rgb c, double a = 1) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, a);
}

void rounded_rect(cairo_t* cr, double x, double y, double w, double h, double r) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, x + w - r, y + r, r, -M_PI / 2, 0);
  cairo_arc(cr, x + w - r, y + h - r, r, 0, M_PI / 2);
  cairo_arc(cr, x + r, y + h - r, r, M_PI / 2, M_PI);
  cairo_arc(cr, x + r, y + r, r, M_PI, 3 * M_PI / 2);
  cairo_close_path(cr);
}

// Drops trailing UTF-8 characters until `s` (plus an ellipsis) fits `max_w`.
std::string fit_text(cairo_t* cr, std::string s, double max_w) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  if (e.x_advance <= max_w) return s;
  const std::string dots = "\xE2\x80\xA6";
  while (!s.empty()) {
    do s.pop_back();
    while (!s.empty() && (static_cast<unsigned char>(s.back()) & 0xC0) == 0x80);
    if (!s.empty() && (static_cast<unsigned char>(s.back()) & 0xC0) == 0xC0) s.pop_back();
    std::string t = s + dots;
    cairo_text_extents(cr, t.c_str(), &e);
    if (e.x_advance <= max_w) return t;
  }
  return dots;
}

enum class Align { Left, Center, Right };

void text(cairo_t* cr, const std::string& s, double x, double baseline, double max_w, Align a) {
  std::string t = fit_text(cr, s, max_w);
  cairo_text_extents_t e;
  cairo_text_extents(cr, t.c_str(), &e);
  double tx = x;
  if (a == Align::Center) tx = x + (max_w - e.x_advance) / 2;
  if (a == Align::Right) tx = x + max_w - e.x_advance;
  cairo_move_to(cr, tx, baseline);
  cairo_show_text(cr, t.c_str());
}

// An RGBA float image as an opaque Cairo surface (values clamped to [0, 1]).
cairo_surface_t* image_surface(const Image& img) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, img.width(), img.height());
  cairo_surface_flush(s);
  unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  auto q = [](float v) {  // v * 255 rounded (v clamped to [0, 1], so + 0.5 truncates right)
    v = std::clamp(v, 0.f, 1.f);
    return static_cast<uint32_t>(v * 255.f + 0.5f);
  };
  for (int y = 0; y < img.height(); ++y) {
    uint32_t* row = reinterpret_cast<uint32_t*>(data + static_cast<size_t>(y) * stride);
    for (int x = 0; x < img.width(); ++x) {
      const float* p = img.at(x, y);
      const float r = rgba_channel(img, p, 0), g = rgba_channel(img, p, 1),
                  b = rgba_channel(img, p, 2);
      row[x] = 0xFF000000u | (q(r) << 16) | (q(g) << 8) | q(b);
    }
  }
  cairo_surface_mark_dirty(s);
  return s;
}

void draw_edge(cairo_t* cr, const VizRoute& r, bool color) {
  if (r.points.size() < 2) return;
  cairo_move_to(cr, r.points[0].x, r.points[0].y);
  for (size_t i = 1; i < r.points.size(); ++i) {
    const Point2 a = r.points[i - 1], b = r.points[i];
    // Horizontal tangents at both ends, as in node editors.
    const double dx = std::max(std::abs(b.x - a.x) * 0.5, 20.0);
    if (i % 2 == 0 && i + 1 < r.points.size())  // through a layer it crosses: straight
      cairo_line_to(cr, b.x, b.y);
    else
      cairo_curve_to(cr, a.x + dx, a.y, b.x - dx, b.y, b.x, b.y);
  }
  set(cr, kBackground);
  cairo_set_line_width(cr, 4.5);
  cairo_stroke_preserve(cr);  // a dark halo keeps crossing edges apart
  set(cr, color ? kColorWire : kGrayWire);
  cairo_set_line_width(cr, 2.0);
  cairo_stroke(cr);
}

void draw_node(cairo_t* cr, const VizNode& n, const VizBox& b, const VizStyle& st) {
  const double r = 6;
  rounded_rect(cr, b.x, b.y, b.w, b.h, r);
  set(cr, kBoxFill);
  cairo_fill(cr);
  // Title bar.
  cairo_save(cr);
  rounded_rect(cr, b.x, b.y, b.w, b.h, r);
  cairo_clip(cr);
  cairo_rectangle(cr, b.x, b.y, b.w, st.title_height);
  set(cr, title_color(n));
  cairo_fill(cr);
  cairo_restore(cr);
  rounded_rect(cr, b.x + 0.5, b.y + 0.5, b.w - 1, b.h - 1, r);
  set(cr, n.failed ? kFailed : kFrame);
  cairo_set_line_width(cr, n.failed ? 2.5 : 1.0);
  cairo_stroke(cr);

  const double pad = 7;
  cairo_set_font_face(cr, ui_font(true));
  cairo_set_font_size(cr, 13);
  set(cr, kTitleText);
  text(cr, n.title, b.x + pad, b.y + 16, b.w - 2 * pad, Align::Left);
  cairo_set_font_face(cr, ui_font(false));
  cairo_set_font_size(cr, 11);
  set(cr, kSubText);
  text(cr, n.subtitle, b.x + pad, b.y + 30, b.w - 2 * pad, Align::Left);

  // Preview.
  double y = b.y + st.title_height;
  if (st.preview_size > 0) {
    const double px = b.x + (b.w - st.preview_size) / 2, py = y + st.preview_pad;
    if (n.preview && !n.preview->empty()) {
      // A picture scaled down to its token budget shows the preview at fewer device pixels
      // than it has: area-average it to that size first, so Cairo only resamples near 1:1
      // (its filtered downscaling of every preview dominated drawing a large graph). SVG
      // keeps the full previews, which a viewer may zoom into.
      double dw = st.preview_size, dh = st.preview_size;
      cairo_user_to_device_distance(cr, &dw, &dh);
      const int side = std::max(1, static_cast<int>(std::ceil(std::max(dw, dh))));
      const bool raster = cairo_surface_get_type(cairo_get_target(cr)) == CAIRO_SURFACE_TYPE_IMAGE;
      const bool shrink = raster && (side < n.preview->width() || side < n.preview->height());
      const Image small = shrink ? box_resize(*n.preview, side, side) : Image();
      const Image& shown = shrink ? small : *n.preview;
      cairo_surface_t* s = image_surface(shown);
      cairo_save(cr);
      cairo_rectangle(cr, px, py, st.preview_size, st.preview_size);
      cairo_clip(cr);
      cairo_translate(cr, px, py);
      cairo_scale(cr, st.preview_size / shown.width(), st.preview_size / shown.height());
      cairo_set_source_surface(cr, s, 0, 0);
      cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_GOOD);
      cairo_paint(cr);
      cairo_restore(cr);
      cairo_surface_destroy(s);
    } else {
      cairo_rectangle(cr, px, py, st.preview_size, st.preview_size);
      set(cr, {0.17, 0.17, 0.18});
      cairo_fill(cr);
      cairo_set_font_size(cr, 11);
      set(cr, n.failed ? kFailed : kSubText);
      text(cr, n.failed ? "failed" : "no preview", px, py + st.preview_size / 2 + 4,
           st.preview_size, Align::Center);
    }
    y += st.preview_size + 2 * st.preview_pad;
  } else {
    y += st.preview_pad;
  }

  // Ports: dots on the edges, names inside the box.
  cairo_set_font_face(cr, ui_font(false));
  cairo_set_font_size(cr, 11);
  const bool both = !n.inputs.empty() && !n.outputs.empty();
  const double name_w = both ? b.w / 2 - pad - 2 : b.w - 2 * pad;
  for (size_t k = 0; k < n.inputs.size(); ++k) {
    const Point2 p = b.in_ports[k];
    set(cr, kSubText);
    text(cr, n.inputs[k].name, b.x + pad, p.y + 4, name_w, Align::Left);
  }
  for (size_t k = 0; k < n.outputs.size(); ++k) {
    const Point2 p = b.out_ports[k];
    set(cr, kSubText);
    text(cr, n.outputs[k].name, b.x + b.w - pad - name_w, p.y + 4, name_w, Align::Right);
  }
  auto dot = [&](Point2 p, bool color) {
    cairo_arc(cr, p.x, p.y, 4.5, 0, 2 * M_PI);
    set(cr, color ? kColorWire : kGrayWire);
    cairo_fill_preserve(cr);
    set(cr, kBackground);
    cairo_set_line_width(cr, 1.2);
    cairo_stroke(cr);
  };
  for (size_t k = 0; k < n.inputs.size(); ++k) dot(b.in_ports[k], n.inputs[k].color);
  for (size_t k = 0; k < n.outputs.size(); ++k) dot(b.out_ports[k], n.outputs[k].color);
}

void draw_all(cairo_t* cr, const VizGraph& g, const VizLayout& l, const VizStyle& st,
              double scale) {
  set(cr, kBackground);
  cairo_paint(cr);
  cairo_scale(cr, scale, scale);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (size_t i = 0; i < g.edges.size() && i < l.edges.size(); ++i) {
    const VizEdge& e = g.edges[i];
    draw_edge(cr, l.edges[i], g.nodes[e.from].outputs[e.from_port].color);
  }
  for (size_t i = 0; i < g.nodes.size(); ++i) draw_node(cr, g.nodes[i], l.boxes[i], st);
}

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

std::string xml_escape(const std::string& s) {
  std::string o;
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
      default:
        o += c;
    }
  }
  return o;
}

// Cairo writes text as glyph outlines; one transparent rectangle per node with a <title>
// keeps the names in the SVG as text (searchable, shown as tooltips by browsers).
void add_svg_titles(std::string& svg, const VizGraph& g, const VizLayout& l, double scale) {
  const size_t end = svg.rfind("</svg>");
  if (end == std::string::npos) return;
  std::string t = "<g id=\"node-titles\">\n";
  char buf[160];
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const VizBox& b = l.boxes[i];
    std::snprintf(buf, sizeof buf,
                  "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" "
                  "fill=\"none\" pointer-events=\"all\">",
                  b.x * scale, b.y * scale, b.w * scale, b.h * scale);
    t += buf;
    t += "<title>" + xml_escape(g.nodes[i].title) + " (" + xml_escape(g.nodes[i].subtitle) +
         ")</title></rect>\n";
  }
  t += "</g>\n";
  svg.insert(end, t);
}

void check_layout(const VizGraph& g, const VizLayout& l) {
  MM_INTERNAL_ASSERT(l.boxes.size() == g.nodes.size() && l.edges.size() == g.edges.size());
}

}  // namespace

VizPicture picture_size(const VizLayout& layout, int max_tokens) {
  if (max_tokens < 1) {
    Diagnostic d;
    d.field = "--max-tokens";
    d.message = "the token budget must be at least 1, got " + std::to_string(max_tokens);
    throw UserError(d);
  }
  VizPicture p;
  const double w = std::max(1.0, std::ceil(layout.width));
  const double h = std::max(1.0, std::ceil(layout.height));
  const double budget = static_cast<double>(max_tokens) * kVisionTokenPixels;
  p.scale = std::min(1.0, std::sqrt(budget / (w * h)));
  p.width = std::max(1, static_cast<int>(std::floor(w * p.scale)));
  p.height = std::max(1, static_cast<int>(std::floor(h * p.scale)));
  // Rounding to whole pixels may not exceed the budget; shrink the longer side if it does.
  while (static_cast<double>(p.width) * p.height > budget) {
    if (p.width >= p.height)
      --p.width;
    else
      --p.height;
  }
  return p;
}

VizPicture draw_graph(const VizGraph& g, const VizLayout& layout, const VizStyle& style,
                      const VizDrawOptions& options) {
  check_layout(g, layout);
  VizPicture p = picture_size(layout, options.max_tokens);
  cairo_surface_t* surface = nullptr;
  if (options.format == VizFormat::Svg)
    surface = cairo_svg_surface_create_for_stream(append_bytes, &p.bytes, p.width, p.height);
  else
    surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, p.width, p.height);
  cairo_t* cr = cairo_create(surface);
  draw_all(cr, g, layout, style, p.scale);
  cairo_destroy(cr);
  if (options.format == VizFormat::Png && options.fast_png) {
    cairo_surface_flush(surface);
    if (cairo_surface_status(surface) == CAIRO_STATUS_SUCCESS)
      p.bytes = encode_png_xrgb32(cairo_image_surface_get_data(surface), p.width, p.height,
                                  cairo_image_surface_get_stride(surface));
  } else if (options.format == VizFormat::Png) {
    cairo_surface_flush(surface);
    cairo_surface_write_to_png_stream(surface, append_bytes, &p.bytes);
  } else {
    cairo_surface_finish(surface);
  }
  const cairo_status_t st = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (options.format == VizFormat::Svg) add_svg_titles(p.bytes, g, layout, p.scale);
  if (st != CAIRO_STATUS_SUCCESS)
    throw InternalError(std::string("graph picture: cairo failed: ") + cairo_status_to_string(st));
  return p;
}

Image draw_graph_image(const VizGraph& g, const VizLayout& layout, const VizStyle& style,
                       int max_tokens) {
  check_layout(g, layout);
  const VizPicture p = picture_size(layout, max_tokens);
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, p.width, p.height);
  cairo_t* cr = cairo_create(surface);
  draw_all(cr, g, layout, style, p.scale);
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  Image img = Image::uninitialized(p.width, p.height, 4);
  for (int y = 0; y < p.height; ++y) {
    const uint32_t* row = reinterpret_cast<const uint32_t*>(data + static_cast<size_t>(y) * stride);
    float* o = img.row(y);
    for (int x = 0; x < p.width; ++x) {
      const uint32_t v = row[x];
      o[4 * x + 0] = ((v >> 16) & 0xFF) / 255.f;
      o[4 * x + 1] = ((v >> 8) & 0xFF) / 255.f;
      o[4 * x + 2] = (v & 0xFF) / 255.f;
      o[4 * x + 3] = 1.f;
    }
  }
  cairo_surface_destroy(surface);
  return img;
}

}  // namespace mm
