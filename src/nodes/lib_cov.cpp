// Library nodes found in real graphs: Shape Stroke (colour and gray), Min Max, the newer
// Quantize Grayscale (quantize_2.sbs: steps, offset, slope) and the newer Auto Levels (Quality).
// Substance's exact graphs are not public: each implements what its parameters promise (see the
// catalog notes).
#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/lib_filter_common.h"

namespace mm {
namespace {

using libf::clamp01;
using libf::finite_param;

// Global minimum and maximum of a gray image, reduced per row so the result does not depend on
// the thread count.
void image_min_max(const Image& in, ThreadPool& pool, float& mn, float& mx) {
  const int h = in.height(), w = in.width(), ch = in.channels();
  std::vector<float> lo(static_cast<size_t>(h)), hi(static_cast<size_t>(h));
  parallel_rows(pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* s = in.row(y);
      float a = s[0], b = s[0];
      for (int x = 1; x < w; ++x) {
        a = std::min(a, s[x * ch]);
        b = std::max(b, s[x * ch]);
      }
      lo[y] = a;
      hi[y] = b;
    }
  });
  mn = *std::min_element(lo.begin(), lo.end());
  mx = *std::max_element(hi.begin(), hi.end());
}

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

// ---------------------------------------------------------------------------------------------
// Min Max: uniform images of the input's smallest and largest value.
void min_max(NodeContext& c) {
  Image& lo = c.new_output_uninit(0);
  Image& hi = c.new_output_uninit(1);
  float mn = 0.f, mx = 0.f;
  if (c.inputs[0]) image_min_max(*c.inputs[0], c.pool, mn, mx);
  std::fill(lo.data(), lo.data() + lo.size(), mn);
  std::fill(hi.data(), hi.data() + hi.size(), mx);
}

// ---------------------------------------------------------------------------------------------
// Quantize Grayscale (quantize_2.sbs): `steps` levels spanning [0, 1]; offset shifts the input
// range by a fraction of a step; slope ramps the last `slope` part of every step towards the
// next level (linear, smoothstep or the curve input read along its middle row).
void quantize_grayscale_2(NodeContext& c) {
  const int steps = libf::int_param(c, "steps", 2, 4096);
  const float offset = finite_param(c, "offset");
  const float slope = clamp01(finite_param(c, "slope"));
  const int curve = libf::int_param(c, "slope_curve", 0, 2);
  const Image* in = c.inputs[0];
  const Image* cin = c.inputs[1];
  const int w = c.width, h = c.height;
  Image& out = c.new_output_uninit(0);
  const float n = static_cast<float>(steps);
  const float cy = 0.5f * static_cast<float>((cin ? cin->height() : 1) - 1);
  auto shape = [&](float t) {
    if (curve == 1) return t * t * (3.f - 2.f * t);
    if (curve == 2) {
      if (!cin) return t;
      return clamp01(libf::tap_wrap1(*cin, t * static_cast<float>(cin->width() - 1), cy));
    }
    return t;
  };
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* o = out.row(y);
      const float* s = in ? in->row(y) : nullptr;
      for (int x = 0; x < w; ++x) {
        const float v = s ? s[x] : 0.f;
        // Step index and position inside the step, in steps.
        const float u = std::clamp((clamp01(v) + offset / n) * n, 0.f, n);
        float k = std::floor(u);
        float f = u - k;
        if (k >= n) {  // v = 1 belongs to the top level
          k = n - 1.f;
          f = 1.f;
        }
        float t = 0.f;
        if (slope > 0.f && f > 1.f - slope && k < n - 1.f)
          t = shape(clamp01((f - (1.f - slope)) / slope));
        o[x] = clamp01((k + t) / (n - 1.f));
      }
    }
  });
}

// ---------------------------------------------------------------------------------------------
// Auto Levels with Quality: high measures the range exactly; low measures it on the image
// reduced 4 x 4 (averaging, as a coarse mip would), so thin extremes count less.
void auto_levels_2(NodeContext& c) {
  const Image* in = c.inputs[0];
  const int quality = libf::int_param(c, "Quality", 0, 1);
  Image& out = c.new_output_uninit(0);
  if (!in) {
    std::fill(out.data(), out.data() + out.size(), 0.f);
    return;
  }
  float mn = 0.f, mx = 0.f;
  if (quality == 0) {
    Image r = libf::downsample2(libf::downsample2(*in, c.pool), c.pool);
    image_min_max(r, c.pool, mn, mx);
  } else {
    image_min_max(*in, c.pool, mn, mx);
  }
  const size_t total = out.size();
  if (mx - mn <= 1e-6f) {
    // Flat: the same rule as auto_levels (below mid-gray white, otherwise black).
    const float v = mn < 0.5f ? 1.f : 0.f;
    std::fill(out.data(), out.data() + total, v);
    return;
  }
  const float inv = 1.f / (mx - mn);
  const float* s = in->data();
  float* o = out.data();
  for (size_t i = 0; i < total; ++i) o[i] = clamp01((s[i] - mn) * inv);
}

}  // namespace

MM_REGISTER_NODE("shape_stroke", shape_stroke_color);
MM_REGISTER_NODE("shape_stroke_grayscale", shape_stroke_grayscale);
MM_REGISTER_NODE("min_max", min_max);
MM_REGISTER_NODE("quantize_grayscale_2", quantize_grayscale_2);
MM_REGISTER_NODE("auto_levels_2", auto_levels_2);

}  // namespace mm
