// Shape Stroke (colour and gray): a stroke band around a shape, inside or outside it. Substance's
// graph is not public: the node implements what its parameters promise (see the catalog note).
#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/filter_common.h"

namespace mm {
namespace {

using libf::clamp01;
using libf::finite_param;

// ---------------------------------------------------------------------------------------------
// Shape Stroke

// Stroke band around the shape (coverage >= 0.5): outside it for width > 0, inside for width < 0,
// |width| x 0.1 x the smaller image side pixels thick, anti-aliased over one pixel at its outer
// limit. The shape is composited with the stroke (outer: under it, inner: over its pixels).
void shape_stroke(NodeContext& c, bool gray) {
  Image zero;
  const Image& in = libf::input_or_black(c, 0, zero, gray ? 1 : 4);
  const float width = finite_param(c, "width");
  const float opacity = clamp01(finite_param(c, "opacity"));
  const Float3 col = c.f3("outline_color");
  const Float3 mask_col = gray ? c.f3("mask_color") : Float3{1.f, 1.f, 1.f};
  const bool premult_in = !gray && c.b("input_is_premult");
  const bool premult_out = c.b("pre_multiply_output");
  const int w = c.width, h = c.height;
  // Coverage: the gray value, or the colour input's alpha.
  Image cov = libf::gray_of(in, 3);
  const bool inner = width < 0.f;
  const float wpx = std::abs(width) * 0.1f * static_cast<float>(std::min(w, h));
  // Distance to the other side of the edge: outer strokes measure from the shape, inner ones
  // from the background.
  const Image dist = inner ? libf::distance_field(
                                 cov, [](float v) { return v < 0.5f; }, c.pool)
                           : libf::distance_field(
                                 cov, [](float v) { return v >= 0.5f; }, c.pool);
  const float* d = dist.data();
  Image stroke = Image::uninitialized(w, h, 1);
  Image& out = c.new_output_uninit(0);
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < w; ++x) {
        const size_t i = static_cast<size_t>(y) * w + x;
        const float a = clamp01(cov.data()[i]);
        const bool in_shape = cov.data()[i] >= 0.5f;
        // d is 0 on the reference side; pixels there carry no stroke.
        float e = 0.f;
        if (wpx > 0.f && in_shape == inner) e = clamp01(wpx + 0.5f - d[i]) * opacity;
        stroke.data()[i] = e;
        float rgb[3];
        for (int k = 0; k < 3; ++k) {
          if (gray)
            rgb[k] = mask_col[k];
          else {
            const float v = in.data()[4 * i + k];
            rgb[k] = premult_in ? (a > 1e-6f ? v / a : 0.f) : v;
          }
        }
        float* o = out.data() + 4 * i;
        float alpha;
        if (inner) {
          alpha = a;
          for (int k = 0; k < 3; ++k) o[k] = rgb[k] + (col[k] - rgb[k]) * e;
        } else {
          alpha = a + e * (1.f - a);
          for (int k = 0; k < 3; ++k)
            o[k] = alpha > 1e-6f ? (rgb[k] * a + col[k] * e * (1.f - a)) / alpha : 0.f;
        }
        if (premult_out)
          for (int k = 0; k < 3; ++k) o[k] *= alpha;
        o[3] = alpha;
      }
  });
  c.set_output(1, std::make_shared<Image>(std::move(stroke)));
}
void shape_stroke_color(NodeContext& c) {
  shape_stroke(c, false);
}
void shape_stroke_grayscale(NodeContext& c) {
  shape_stroke(c, true);
}

}  // namespace

void register_filter_shape_stroke_nodes(NodeRegistry& r) {
  r.add("shape_stroke", shape_stroke_color);
  r.add("shape_stroke_grayscale", shape_stroke_grayscale);
}

}  // namespace mm
