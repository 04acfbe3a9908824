#include "raster/svg_render.h"

#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <pugixml.hpp>

#include "core/diagnostic.h"

namespace mm {
namespace {

struct Fill {
  bool none = false;
  double r = 0, g = 0, b = 0;  // default fill: black
  double opacity = 1;          // fill-opacity * opacity of the element and its groups
  bool evenodd = false;
};

// Number scanner for path data and lists ("10-5.5e2,3" style).
struct Scanner {
  const char* p;
  void skip() {
    while (*p && (std::isspace(static_cast<unsigned char>(*p)) || *p == ',')) ++p;
  }
  bool number(double& v) {
    skip();
    char* end = nullptr;
    v = std::strtod(p, &end);
    if (end == p) return false;
    p = end;
    return true;
  }
  bool flag(double& v) {  // arc flags may be written without separators ("a1 1 0 011 1")
    skip();
    if (*p == '0' || *p == '1') {
      v = *p - '0';
      ++p;
      return true;
    }
    return false;
  }
};

bool parse_color(std::string s, Fill& f) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.erase(0, 1);
  if (s.empty()) return false;
  if (s == "none" || s == "transparent") {
    f.none = true;
    return true;
  }
  f.none = false;
  auto hex = [](char c) {
    return std::isdigit(static_cast<unsigned char>(c)) ? c - '0' : (std::tolower(c) - 'a' + 10);
  };
  if (s[0] == '#' && s.size() == 4) {
    f.r = hex(s[1]) * 17 / 255.0;
    f.g = hex(s[2]) * 17 / 255.0;
    f.b = hex(s[3]) * 17 / 255.0;
    return true;
  }
  if (s[0] == '#' && s.size() == 7) {
    f.r = (hex(s[1]) * 16 + hex(s[2])) / 255.0;
    f.g = (hex(s[3]) * 16 + hex(s[4])) / 255.0;
    f.b = (hex(s[5]) * 16 + hex(s[6])) / 255.0;
    return true;
  }
  if (s.rfind("rgb(", 0) == 0) {
    Scanner sc{s.c_str() + 4};
    double c[3] = {0, 0, 0};
    for (double& v : c) {
      if (!sc.number(v)) return false;
      if (*sc.p == '%') {
        v *= 2.55;
        ++sc.p;
      }
    }
    f.r = c[0] / 255.0;
    f.g = c[1] / 255.0;
    f.b = c[2] / 255.0;
    return true;
  }
  static const struct {
    const char* name;
    double r, g, b;
  } names[] = {{"black", 0, 0, 0},
               {"white", 1, 1, 1},
               {"red", 1, 0, 0},
               {"lime", 0, 1, 0},
               {"green", 0, 128 / 255., 0},
               {"blue", 0, 0, 1},
               {"yellow", 1, 1, 0},
               {"cyan", 0, 1, 1},
               {"magenta", 1, 0, 1},
               {"gray", 128 / 255., 128 / 255., 128 / 255.},
               {"grey", 128 / 255., 128 / 255., 128 / 255.}};
  for (const auto& n : names)
    if (s == n.name) {
      f.r = n.r;
      f.g = n.g;
      f.b = n.b;
      return true;
    }
  return false;
}

void apply_transform(cairo_t* cr, const char* t) {
  while (*t) {
    while (*t && (std::isspace(static_cast<unsigned char>(*t)) || *t == ',')) ++t;
    const char* name = t;
    while (*t && std::isalpha(static_cast<unsigned char>(*t))) ++t;
    const std::string op(name, t);
    while (*t && *t != '(') ++t;
    if (!*t) return;
    Scanner sc{t + 1};
    double a[6];
    int n = 0;
    while (n < 6 && sc.number(a[n])) ++n;
    while (*sc.p && *sc.p != ')') ++sc.p;
    t = *sc.p ? sc.p + 1 : sc.p;
    if (op == "matrix" && n == 6) {
      cairo_matrix_t m;
      cairo_matrix_init(&m, a[0], a[1], a[2], a[3], a[4], a[5]);
      cairo_transform(cr, &m);
    } else if (op == "translate" && n >= 1) {
      cairo_translate(cr, a[0], n > 1 ? a[1] : 0);
    } else if (op == "scale" && n >= 1) {
      cairo_scale(cr, a[0], n > 1 ? a[1] : a[0]);
    } else if (op == "rotate" && n >= 1) {
      const double rad = a[0] * M_PI / 180;
      if (n >= 3) {
        cairo_translate(cr, a[1], a[2]);
        cairo_rotate(cr, rad);
        cairo_translate(cr, -a[1], -a[2]);
      } else {
        cairo_rotate(cr, rad);
      }
    } else if ((op == "skewX" || op == "skewY") && n >= 1) {
      cairo_matrix_t m;
      const double k = std::tan(a[0] * M_PI / 180);
      cairo_matrix_init(&m, 1, op == "skewY" ? k : 0, op == "skewX" ? k : 0, 1, 0, 0);
      cairo_transform(cr, &m);
    }
  }
}

// SVG elliptical arc (endpoint form) as Cairo arcs (SVG 1.1 implementation notes, F.6.5).
void arc_to(cairo_t* cr, double x1, double y1, double rx, double ry, double phi_deg, bool large,
            bool sweep, double x2, double y2) {
  if (rx == 0 || ry == 0) {
    cairo_line_to(cr, x2, y2);
    return;
  }
  rx = std::abs(rx);
  ry = std::abs(ry);
  const double phi = phi_deg * M_PI / 180, c = std::cos(phi), s = std::sin(phi);
  const double dx = (x1 - x2) / 2, dy = (y1 - y2) / 2;
  const double xp = c * dx + s * dy, yp = -s * dx + c * dy;
  const double lambda = xp * xp / (rx * rx) + yp * yp / (ry * ry);
  if (lambda > 1) {
    rx *= std::sqrt(lambda);
    ry *= std::sqrt(lambda);
  }
  const double num = rx * rx * ry * ry - rx * rx * yp * yp - ry * ry * xp * xp;
  const double den = rx * rx * yp * yp + ry * ry * xp * xp;
  double k = den > 0 ? std::sqrt(std::max(0.0, num / den)) : 0;
  if (large == sweep) k = -k;
  const double cxp = k * rx * yp / ry, cyp = -k * ry * xp / rx;
  const double cx = c * cxp - s * cyp + (x1 + x2) / 2, cy = s * cxp + c * cyp + (y1 + y2) / 2;
  const double t1 = std::atan2((yp - cyp) / ry, (xp - cxp) / rx);
  double dt = std::atan2((-yp - cyp) / ry, (-xp - cxp) / rx) - t1;
  if (sweep && dt < 0) dt += 2 * M_PI;
  if (!sweep && dt > 0) dt -= 2 * M_PI;
  cairo_save(cr);
  cairo_translate(cr, cx, cy);
  cairo_rotate(cr, phi);
  cairo_scale(cr, rx, ry);
  if (dt > 0)
    cairo_arc(cr, 0, 0, 1, t1, t1 + dt);
  else
    cairo_arc_negative(cr, 0, 0, 1, t1, t1 + dt);
  cairo_restore(cr);
}

void path_data(cairo_t* cr, const char* d) {
  Scanner sc{d};
  char cmd = 0;
  double cx = 0, cy = 0, sx = 0, sy = 0;  // current point, subpath start
  double qx = 0, qy = 0;                  // last control point (for S and T)
  char last = 0;
  for (;;) {
    sc.skip();
    if (!*sc.p) break;
    if (std::isalpha(static_cast<unsigned char>(*sc.p))) {
      cmd = *sc.p++;
    } else if (!cmd) {
      break;
    }
    const bool rel = std::islower(static_cast<unsigned char>(cmd));
    const double ox = rel ? cx : 0, oy = rel ? cy : 0;
    double a[7];
    auto nums = [&](int n) {
      for (int i = 0; i < n; ++i)
        if (!sc.number(a[i])) return false;
      return true;
    };
    switch (std::toupper(cmd)) {
      case 'Z':
        cairo_close_path(cr);
        cx = sx;
        cy = sy;
        cmd = 0;
        break;
      case 'M':
        if (!nums(2)) return;
        cx = ox + a[0];
        cy = oy + a[1];
        sx = cx;
        sy = cy;
        cairo_move_to(cr, cx, cy);
        cmd = rel ? 'l' : 'L';  // further pairs are line-tos
        break;
      case 'L':
        if (!nums(2)) return;
        cx = ox + a[0];
        cy = oy + a[1];
        cairo_line_to(cr, cx, cy);
        break;
      case 'H':
        if (!nums(1)) return;
        cx = ox + a[0];
        cairo_line_to(cr, cx, cy);
        break;
      case 'V':
        if (!nums(1)) return;
        cy = oy + a[0];
        cairo_line_to(cr, cx, cy);
        break;
      case 'C':
        if (!nums(6)) return;
        cairo_curve_to(cr, ox + a[0], oy + a[1], ox + a[2], oy + a[3], ox + a[4], oy + a[5]);
        qx = ox + a[2];
        qy = oy + a[3];
        cx = ox + a[4];
        cy = oy + a[5];
        break;
      case 'S': {
        if (!nums(4)) return;
        const bool prev = last == 'C' || last == 'S';
        const double x1 = prev ? 2 * cx - qx : cx, y1 = prev ? 2 * cy - qy : cy;
        cairo_curve_to(cr, x1, y1, ox + a[0], oy + a[1], ox + a[2], oy + a[3]);
        qx = ox + a[0];
        qy = oy + a[1];
        cx = ox + a[2];
        cy = oy + a[3];
        break;
      }
      case 'Q':
      case 'T': {
        double px, py;
        if (std::toupper(cmd) == 'Q') {
          if (!nums(4)) return;
          px = ox + a[0];
          py = oy + a[1];
          a[0] = a[2];
          a[1] = a[3];
        } else {
          if (!nums(2)) return;
          const bool prev = last == 'Q' || last == 'T';
          px = prev ? 2 * cx - qx : cx;
          py = prev ? 2 * cy - qy : cy;
        }
        const double ex = ox + a[0], ey = oy + a[1];
        // Quadratic as cubic.
        cairo_curve_to(cr, cx + 2.0 / 3 * (px - cx), cy + 2.0 / 3 * (py - cy),
                       ex + 2.0 / 3 * (px - ex), ey + 2.0 / 3 * (py - ey), ex, ey);
        qx = px;
        qy = py;
        cx = ex;
        cy = ey;
        break;
      }
      case 'A': {
        double large, sweep;
        if (!sc.number(a[0]) || !sc.number(a[1]) || !sc.number(a[2]) || !sc.flag(large) ||
            !sc.flag(sweep) || !sc.number(a[3]) || !sc.number(a[4]))
          return;
        const double ex = ox + a[3], ey = oy + a[4];
        arc_to(cr, cx, cy, a[0], a[1], a[2], large != 0, sweep != 0, ex, ey);
        cx = ex;
        cy = ey;
        break;
      }
      default:
        return;  // unknown command: stop, as SVG renderers do at the first error
    }
    last = static_cast<char>(std::toupper(cmd ? cmd : 'Z'));
  }
}

double num_attr(const pugi::xml_node& n, const char* name, double fallback = 0) {
  const pugi::xml_attribute a = n.attribute(name);
  if (!a) return fallback;
  return std::strtod(a.value(), nullptr);
}

// Fill properties from attributes and a style="a:b;c:d" declaration (style wins).
Fill fill_of(const pugi::xml_node& n, Fill f) {
  auto set = [&](const std::string& k, const std::string& v) {
    if (k == "fill") parse_color(v, f);
    if (k == "fill-opacity") f.opacity *= std::clamp(std::strtod(v.c_str(), nullptr), 0.0, 1.0);
    if (k == "opacity") f.opacity *= std::clamp(std::strtod(v.c_str(), nullptr), 0.0, 1.0);
    if (k == "fill-rule") f.evenodd = v.find("evenodd") != std::string::npos;
  };
  for (const char* k : {"fill", "fill-opacity", "opacity", "fill-rule"})
    if (const auto a = n.attribute(k)) set(k, a.value());
  const std::string style = n.attribute("style").value();
  size_t i = 0;
  while (i < style.size()) {
    size_t semi = style.find(';', i);
    if (semi == std::string::npos) semi = style.size();
    const std::string decl = style.substr(i, semi - i);
    const size_t colon = decl.find(':');
    if (colon != std::string::npos) {
      std::string k = decl.substr(0, colon);
      k.erase(0, k.find_first_not_of(" \t\n"));
      k.erase(k.find_last_not_of(" \t\n") + 1);
      set(k, decl.substr(colon + 1));
    }
    i = semi + 1;
  }
  return f;
}

void draw_element(cairo_t* cr, const pugi::xml_node& n, const Fill& parent) {
  const std::string tag = n.name();
  if (tag == "defs" || tag == "clipPath" || tag == "mask" || tag == "symbol" || tag == "title" ||
      tag == "desc" || tag == "metadata" || tag == "style" || tag == "text")
    return;
  const Fill f = fill_of(n, parent);
  cairo_save(cr);
  if (const auto t = n.attribute("transform")) apply_transform(cr, t.value());
  cairo_new_path(cr);
  bool shape = true;
  if (tag == "path") {
    path_data(cr, n.attribute("d").value());
  } else if (tag == "rect") {
    const double w = num_attr(n, "width"), h = num_attr(n, "height");
    if (w > 0 && h > 0) cairo_rectangle(cr, num_attr(n, "x"), num_attr(n, "y"), w, h);
  } else if (tag == "circle" || tag == "ellipse") {
    const double rx = tag == "circle" ? num_attr(n, "r") : num_attr(n, "rx");
    const double ry = tag == "circle" ? rx : num_attr(n, "ry");
    if (rx > 0 && ry > 0) {
      cairo_save(cr);
      cairo_translate(cr, num_attr(n, "cx"), num_attr(n, "cy"));
      cairo_scale(cr, rx, ry);
      cairo_arc(cr, 0, 0, 1, 0, 2 * M_PI);
      cairo_close_path(cr);
      cairo_restore(cr);
    }
  } else if (tag == "polygon" || tag == "polyline") {
    Scanner sc{n.attribute("points").value()};
    double x, y;
    bool first = true;
    while (sc.number(x) && sc.number(y)) {
      if (first)
        cairo_move_to(cr, x, y);
      else
        cairo_line_to(cr, x, y);
      first = false;
    }
    cairo_close_path(cr);  // a filled polyline is closed implicitly
  } else {
    shape = false;
    for (const auto& child : n.children()) draw_element(cr, child, f);
  }
  if (shape && !f.none && f.opacity > 0) {
    cairo_set_fill_rule(cr, f.evenodd ? CAIRO_FILL_RULE_EVEN_ODD : CAIRO_FILL_RULE_WINDING);
    cairo_set_source_rgba(cr, f.r, f.g, f.b, f.opacity);
    cairo_fill(cr);
  }
  cairo_new_path(cr);
  cairo_restore(cr);
}

}  // namespace

Image render_svg(const std::string& svg, int width, int height) {
  pugi::xml_document doc;
  const pugi::xml_parse_result ok = doc.load_buffer(svg.data(), svg.size());
  const pugi::xml_node root = doc.child("svg");
  if (!ok || !root) {
    Diagnostic d;
    d.field = "svg";
    d.message = ok ? "the document has no <svg> root element"
                   : std::string("not an SVG document: ") + ok.description();
    throw UserError(d);
  }
  // User space: the viewBox, else width x height, else the output size.
  double vx = 0, vy = 0, vw = num_attr(root, "width", width), vh = num_attr(root, "height", height);
  if (const auto vb = root.attribute("viewBox")) {
    Scanner sc{vb.value()};
    double a[4];
    if (sc.number(a[0]) && sc.number(a[1]) && sc.number(a[2]) && sc.number(a[3]) && a[2] > 0 &&
        a[3] > 0) {
      vx = a[0];
      vy = a[1];
      vw = a[2];
      vh = a[3];
    }
  }
  if (!(vw > 0) || !(vh > 0)) {
    vw = width;
    vh = height;
  }
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
  cairo_t* cr = cairo_create(s);
  const double scale = std::min(width / vw, height / vh);
  cairo_translate(cr, (width - vw * scale) / 2, (height - vh * scale) / 2);
  cairo_scale(cr, scale, scale);
  cairo_translate(cr, -vx, -vy);
  Fill base;
  for (const auto& child : root.children()) draw_element(cr, child, fill_of(root, base));
  cairo_destroy(cr);
  cairo_surface_flush(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  Image out(width, height, 4);
  for (int y = 0; y < height; ++y) {
    const uint32_t* row = reinterpret_cast<const uint32_t*>(data + static_cast<size_t>(y) * stride);
    float* o = out.row(y);
    for (int x = 0; x < width; ++x) {
      const uint32_t v = row[x];
      const float a = ((v >> 24) & 0xFF) / 255.f;
      if (a <= 0) continue;
      // Cairo stores premultiplied colour: un-premultiply to straight alpha.
      o[4 * x + 0] = ((v >> 16) & 0xFF) / 255.f / a;
      o[4 * x + 1] = ((v >> 8) & 0xFF) / 255.f / a;
      o[4 * x + 2] = (v & 0xFF) / 255.f / a;
      o[4 * x + 3] = a;
    }
  }
  cairo_surface_destroy(s);
  return out;
}

}  // namespace mm
