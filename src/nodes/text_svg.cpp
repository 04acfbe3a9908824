// Text and SVG: vector content drawn with Cairo over a background colour or image.
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/file_util.h"
#include "engine/engine.h"
#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "io/safe_path.h"
#include "raster/fonts.h"
#include "raster/svg_render.h"

namespace mm {
namespace {

namespace fs = std::filesystem;

bool ends_with_ci(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  for (size_t i = 0; i < suffix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) != suffix[i])
      return false;
  return true;
}

// Output = background (input image, else the colour parameter) with `over` composited on it:
// over is straight-alpha RGBA at the node's size.
void composite(NodeContext& c, const Image& over, const Float4& bg_color) {
  const int ch = c.output_channels[0];
  Image& out = c.new_output_uninit(0);
  const Image* bg = c.inputs[0];
  parallel_rows(c.pool, c.height, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* o = over.row(y);
      float* dst = out.row(y);
      const float* b = bg ? bg->row(y) : nullptr;
      for (int x = 0; x < c.width; ++x) {
        const float a = o[4 * x + 3];
        if (ch == 4) {
          for (int k = 0; k < 4; ++k) {
            const float under = b ? b[4 * x + k] : bg_color[k];
            const float top = k == 3 ? 1.f : o[4 * x + k];
            dst[4 * x + k] = top * a + under * (1 - a);
          }
        } else {
          const float under = b ? b[x] : (bg_color[0] + bg_color[1] + bg_color[2]) / 3;
          const float top = (o[4 * x] + o[4 * x + 1] + o[4 * x + 2]) / 3;
          dst[x] = top * a + under * (1 - a);
        }
      }
    }
  });
}

std::string resolve_file(NodeContext& c, const std::string& field, const std::string& path,
                         const std::string& what) {
  if (c.options.resource_dir.empty())
    c.fail(field, "cannot read " + what + " '" + path +
                      "': no resource folder is set (the graph was evaluated without its file)");
  try {
    return resolve_package_path(c.options.resource_dir, path, c.options.read_policy, what).string();
  } catch (const UserError& e) {
    c.fail(field, "cannot read " + what + " '" + path + "': " + e.diagnostic().message);
  }
}

cairo_font_face_t* text_font(NodeContext& c) {
  const std::string& spec = c.s("fontdata");
  const std::string field = "params.fontdata";
  if (ends_with_ci(spec, ".ttf") || ends_with_ci(spec, ".otf") || ends_with_ci(spec, ".ttc")) {
    std::string file;
    if (!c.options.resource_dir.empty()) {
      std::error_code ec;
      try {
        const fs::path p =
            resolve_package_path(c.options.resource_dir, spec, c.options.read_policy, "font");
        if (fs::is_regular_file(p, ec)) file = p.string();
      } catch (const UserError&) {
      }
    }
    // Not next to the graph: a font of the DejaVu folder by file name (never a path outside).
    if (file.empty() && !default_font_path().empty()) {
      try {
        const fs::path p = resolve_inside(fs::path(default_font_path()).parent_path(),
                                          fs::path(spec).filename().string());
        std::error_code ec;
        if (fs::is_regular_file(p, ec)) file = p.string();
      } catch (const UserError&) {
      }
    }
    if (file.empty()) c.fail(field, "font file '" + spec + "' not found next to the graph");
    try {
      return font_face_for_file(file);
    } catch (const UserError& e) {
      c.fail(field, "font '" + spec + "': " + e.diagnostic().message);
    }
  }
  std::string lower = spec;
  for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  const bool bold = lower.find("bold") != std::string::npos ||
                    lower.find("black") != std::string::npos ||
                    lower.find("heavy") != std::string::npos;
  return ui_font(bold);
}

void text(NodeContext& c) {
  const std::string& str = c.s("text");
  const float size = c.f("fontsize");
  const Float2 pos = c.f2("position");
  const Float4 m = c.f4("matrix22");
  const Float4 front = c.f4("frontcolor");
  const Float4 bg = c.f4("background");
  const int align = c.i("alignment");
  if (!std::isfinite(size) || size < 0) c.fail("params.fontsize", "font size must be >= 0");
  if (align < 0 || align > 2)
    c.fail("params.alignment",
           "unknown alignment " + std::to_string(align) + " (0 left, 1 center, 2 right)");
  for (float v : m)
    if (!std::isfinite(v)) c.fail("params.matrix22", "matrix entries must be finite numbers");
  if (!std::isfinite(pos[0]) || !std::isfinite(pos[1]))
    c.fail("params.position", "position must be finite");
  cairo_font_face_t* face = text_font(c);

  const int w = c.width, h = c.height;
  Image over(w, h, 4);
  if (!str.empty() && size > 0) {
    cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_A8, w, h);
    cairo_t* cr = cairo_create(s);
    cairo_set_font_face(cr, face);
    cairo_set_font_size(cr, size * h);
    cairo_font_extents_t fe;
    cairo_font_extents(cr, &fe);
    std::vector<std::string> lines;
    size_t start = 0;
    for (;;) {
      const size_t nl = str.find('\n', start);
      lines.push_back(str.substr(start, nl == std::string::npos ? nl : nl - start));
      if (nl == std::string::npos) break;
      start = nl + 1;
    }
    // Block vertically centred on the anchor: the middle of ascent..descent of the lines.
    const double line_h = fe.height;
    const double block = (lines.size() - 1) * line_h;
    const double first_baseline = -block / 2 + (fe.ascent - fe.descent) / 2;
    const double ax = (0.5 + pos[0]) * w, ay = (0.5 + pos[1]) * h;
    const bool wrap_x = c.tiling & 1, wrap_y = c.tiling & 2;
    for (int ty = wrap_y ? -1 : 0; ty <= (wrap_y ? 1 : 0); ++ty)
      for (int tx = wrap_x ? -1 : 0; tx <= (wrap_x ? 1 : 0); ++tx) {
        cairo_save(cr);
        cairo_translate(cr, ax + tx * w, ay + ty * h);
        // matrix22 in UV terms; with square pixels it is the same in pixels up to aspect.
        cairo_matrix_t mt;
        cairo_matrix_init(&mt, m[0], m[2], m[1], m[3], 0, 0);
        cairo_transform(cr, &mt);
        for (size_t i = 0; i < lines.size(); ++i) {
          cairo_text_extents_t te;
          cairo_text_extents(cr, lines[i].c_str(), &te);
          const double x = align == 0 ? 0 : align == 1 ? -te.x_advance / 2 : -te.x_advance;
          cairo_move_to(cr, x, first_baseline + i * line_h);
          cairo_text_path(cr, lines[i].c_str());
        }
        cairo_set_source_rgba(cr, 1, 1, 1, 1);
        cairo_fill(cr);
        cairo_restore(cr);
      }
    cairo_destroy(cr);
    cairo_surface_flush(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    const int stride = cairo_image_surface_get_stride(s);
    for (int y = 0; y < h; ++y) {
      float* o = over.row(y);
      const unsigned char* r = data + static_cast<size_t>(y) * stride;
      for (int x = 0; x < w; ++x) {
        o[4 * x + 0] = front[0];
        o[4 * x + 1] = front[1];
        o[4 * x + 2] = front[2];
        o[4 * x + 3] = r[x] / 255.f * std::clamp(front[3], 0.f, 1.f);
      }
    }
    cairo_surface_destroy(s);
  }
  composite(c, over, bg);
}

void svg(NodeContext& c) {
  const std::string& path = c.s("vectorresourcepath");
  const std::string field = "params.vectorresourcepath";
  const Float4 bg = c.f4("background");
  Image over(c.width, c.height, 4);
  if (!path.empty()) {
    if (path.rfind("pkg:", 0) == 0)
      c.fail(field, "the SVG document '" + path +
                        "' is embedded in the package; embedded SVG resources are not read yet "
                        "(link an .svg file instead)");
    const std::string file = resolve_file(c, field, path, "SVG document");
    std::string text;
    try {
      text = read_file(file, 64ull << 20);
    } catch (const UserError& e) {
      c.fail(field, "cannot read SVG document '" + path + "': " + e.diagnostic().message);
    }
    try {
      over = render_svg(text, c.width, c.height);
    } catch (const UserError& e) {
      c.fail(field, "SVG document '" + path + "': " + e.diagnostic().message);
    }
  }
  composite(c, over, bg);
}

}  // namespace

void register_text_svg_nodes(NodeRegistry& r) {
  r.add("text", text);
  r.add("svg", svg);
}

}  // namespace mm
