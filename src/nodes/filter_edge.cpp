// Library filters on masks and shapes: Edge Detect, Glow, Shadows, Bevel, Emboss with Gloss,
// Shape Glow and Shape Drop Shadow. Distances come from the wrapping exact Euclidean distance
// transform, soft halos from Blur HQ; everything wraps around the borders.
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

double px(const NodeContext& c) {
  return spatial::pixel_scale(c);
}

// Gray coverage of input 0: the gray value, or the alpha of a colour input.
Image coverage(const Image& in) {
  return in.channels() == 1 ? in : libf::gray_of(in, 3);
}

// Closing/opening helpers on a coverage image: grow(m, r)(p) = clamp(r + 1 - d(p, m >= 0.5)).
Image grow(const Image& m, double r, ThreadPool& pool) {
  const Image dist = libf::distance_field(
      m, [](float v) { return v >= 0.5f; }, pool);
  const float* d = dist.data();
  Image out = Image::uninitialized(m.width(), m.height(), 1);
  for (size_t i = 0; i < dist.size(); ++i)
    out.data()[i] = clamp01(static_cast<float>(r) + 1.f - d[i]);
  return out;
}
Image shrink(const Image& m, double r, ThreadPool& pool) {
  const Image dist = libf::distance_field(
      m, [](float v) { return v < 0.5f; }, pool);
  const float* d = dist.data();
  Image out = Image::uninitialized(m.width(), m.height(), 1);
  for (size_t i = 0; i < dist.size(); ++i) out.data()[i] = clamp01(d[i] - static_cast<float>(r));
  return out;
}

// Local contrast of a gray image: max - min over the (2r + 1)² square around each pixel,
// separable (a row pass then a column pass of running extremes), wrapping.
Image local_contrast(const Image& in, int r, ThreadPool& pool) {
  const int w = in.width(), h = in.height();
  Image hi = Image::uninitialized(w, h, 1), lo = Image::uninitialized(w, h, 1);
  parallel_rows(pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* s = in.row(y);
      float* a = hi.row(y);
      float* b = lo.row(y);
      for (int x = 0; x < w; ++x) {
        float mx = s[x], mn = s[x];
        for (int k = 1; k <= r; ++k) {
          const float l = s[wrap_index(x - k, w)], rr = s[wrap_index(x + k, w)];
          mx = std::max(mx, std::max(l, rr));
          mn = std::min(mn, std::min(l, rr));
        }
        a[x] = mx;
        b[x] = mn;
      }
    }
  });
  Image out = Image::uninitialized(w, h, 1);
  parallel_rows(pool, h, [&](int y0, int y1) {
    std::vector<float> mn(static_cast<size_t>(w));
    for (int y = y0; y < y1; ++y) {
      float* mx = out.row(y);
      std::copy(hi.row(y), hi.row(y) + w, mx);
      std::copy(lo.row(y), lo.row(y) + w, mn.begin());
      for (int k = -r; k <= r; ++k) {
        if (k == 0) continue;
        const float* a = hi.row(wrap_index(y + k, h));
        const float* b = lo.row(wrap_index(y + k, h));
        for (int x = 0; x < w; ++x) {
          mx[x] = std::max(mx[x], a[x]);
          mn[x] = std::min(mn[x], b[x]);
        }
      }
      for (int x = 0; x < w; ++x) mx[x] -= mn[x];
    }
  });
  return out;
}

// Edge Detect: an edge is a strong contrast step. The local contrast (max - min over a square
// of half-width one pixel of a 256 px image, at least one pixel) is ramped from
// 0.15 + 0.7 x tolerance to 0.1 above, so a hard step (contrast near 1) gives a full-white
// line centred on it while a soft gradient (less than about 0.075 per pixel at 256 px) gives
// none; then grown by edge_width - 1 and rounded by a closing of ceil(edge_roundness) (pixels
// at 256 px); optionally inverted.
void edge_detect(NodeContext& c) {
  Image zero;
  const Image& in = libf::input_or_black(c, 0, zero, 1);
  const float width = finite_param(c, "edge_width");
  const float round = finite_param(c, "edge_roundness");
  const float tol = finite_param(c, "tolerance");
  if (width < 0.f) c.fail("params.edge_width", "edge_width must be >= 0");
  if (round < 0.f) c.fail("params.edge_roundness", "edge_roundness must be >= 0");
  const int r = std::max(1, static_cast<int>(std::lround(px(c))));
  Image m = local_contrast(in, r, c.pool);
  const float lo = 0.15f + 0.7f * clamp01(tol), hi = lo + 0.1f;
  for (size_t i = 0; i < m.size(); ++i) m.data()[i] = clamp01((m.data()[i] - lo) / (hi - lo));
  const double grow_px = std::max(0.0, (width - 1.0) * px(c));
  if (grow_px > 0.0) m = grow(m, grow_px, c.pool);
  const double rr = std::ceil(round) * px(c);
  if (rr > 0.0) m = shrink(grow(m, rr, c.pool), rr, c.pool);
  if (c.b("invert"))
    for (size_t i = 0; i < m.size(); ++i) m.data()[i] = 1.f - m.data()[i];
  c.set_output(0, std::make_shared<Image>(std::move(m)));
}

// Glow: the input's coverage (gray, or luma of colour) blurred by Glow_Size, scaled by
// 2 x Glow_Amount, cut where the input exceeds Clear_Amount (the glow stays outside the shape)
// and screened over the input in Glow_Color.
void glow(NodeContext& c) {
  Image zero;
  const Image& in = libf::input_or_black(c, 0, zero, c.output_channels[0]);
  const float amount = finite_param(c, "Glow_Amount");
  const float clear = finite_param(c, "Clear_Amount");
  const float size = finite_param(c, "Glow_Size");
  const Float4 col = c.f4("Glow_Color");
  if (size < 0.f) c.fail("params.Glow_Size", "Glow_Size must be >= 0");
  const Image m = libf::gray_of(in, -1);
  const Image halo = libf::blur_hq(m, 0.66 * size * px(c), false, c.pool);
  Image& out = c.new_output_uninit(0);
  const int ch = in.channels();
  const float gray_col = libf::luma(col.data());
  for (size_t i = 0; i < m.size(); ++i) {
    const float cut = clamp01((clear - m.data()[i]) * 8.f + 0.5f);
    const float g = clamp01(2.f * amount * halo.data()[i]) * cut;
    const float* s = in.data() + i * ch;
    float* o = out.data() + i * ch;
    if (ch == 1) {
      o[0] = 1.f - (1.f - s[0]) * (1.f - g * gray_col);
    } else {
      for (int k = 0; k < 3; ++k) o[k] = 1.f - (1.f - s[k]) * (1.f - g * col[k]);
      o[3] = std::max(s[3], g * col[3]);
    }
  }
}

// Shadows: the shape cast away from the light at light_angle (turns) over shadow_distance (UV):
// the max of Samples copies shifted along the cast, fading with edge_softness towards the far
// end and softened by a blur of edge_softness x distance / 8; the shape itself is removed.
void shadows(NodeContext& c) {
  Image zero;
  const Image& in = libf::input_or_black(c, 0, zero, 1);
  const float dist = finite_param(c, "shadow_distance");
  const float angle = finite_param(c, "light_angle");
  const float soft = clamp01(finite_param(c, "edge_softness"));
  const int samples = libf::int_param(c, "Samples", 1, 64);
  const int w = c.width, h = c.height;
  const float len = dist * static_cast<float>(std::min(w, h));
  const float ux = -std::cos(2.f * libf::kPi * angle) * len,
              uy = std::sin(2.f * libf::kPi * angle) * len;
  Image s = Image::uninitialized(w, h, 1);
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < w; ++x) {
        float v = 0.f;
        for (int k = 1; k <= samples; ++k) {
          const float t = static_cast<float>(k) / static_cast<float>(samples);
          v = std::max(v, libf::tap_wrap1(in, x - t * ux, y - t * uy) * (1.f - soft * t));
        }
        *s.at(x, y) = v;
      }
  });
  s = libf::blur_hq(s, soft * len / 8.f, false, c.pool);
  for (size_t i = 0; i < s.size(); ++i) s.data()[i] = clamp01(s.data()[i] - in.data()[i]);
  c.set_output(0, std::make_shared<Image>(std::move(s)));
}

// Bevel: a rounded profile over |distance| x 0.1 x size pixels from the mask's edge, inwards
// (distance > 0) or outwards (< 0); Smoothing blurs it (only on the slopes with
// non_uniform_blur), and the normal is the atomic Normal of the height at normal_intensity.
void bevel(NodeContext& c) {
  Image zero;
  const Image& in = libf::input_or_black(c, 0, zero, 1);
  const float distance = finite_param(c, "distance");
  const float smoothing = finite_param(c, "smoothing");
  const float ni = finite_param(c, "normal_intensity");
  if (smoothing < 0.f) c.fail("params.smoothing", "smoothing must be >= 0");
  const int w = c.width, h = c.height;
  const float wpx = std::max(std::abs(distance) * 0.1f * static_cast<float>(std::min(w, h)), 1e-3f);
  const bool inward = distance >= 0.f;
  const Image dist = inward ? libf::distance_field(
                                  in, [](float v) { return v < 0.5f; }, c.pool)
                            : libf::distance_field(
                                  in, [](float v) { return v >= 0.5f; }, c.pool);
  const float* d = dist.data();
  Image height = Image::uninitialized(w, h, 1);
  for (size_t i = 0; i < dist.size(); ++i) {
    const bool inside = in.data()[i] >= 0.5f;
    // Distances are to the nearest pixel centre across the edge: the edge lies half a pixel off.
    float t;
    if (inward)
      t = inside ? clamp01((d[i] - 0.5f) / wpx) : 0.f;
    else
      t = inside ? 1.f : clamp01(1.f - (d[i] - 0.5f) / wpx);
    height.data()[i] = std::sqrt(t * (2.f - t));  // quarter-circle profile
  }
  if (smoothing > 0.f) {
    const Image bl = libf::blur_hq(height, smoothing * px(c) * 0.66 * 4.0, false, c.pool);
    const bool nonuni = c.b("non_uniform_blur");
    for (size_t i = 0; i < height.size(); ++i) {
      const float v = height.data()[i];
      const float k = nonuni ? clamp01(4.f * v * (1.f - v) + 0.25f) : 1.f;
      height.data()[i] = v + (bl.data()[i] - v) * k;
    }
  }
  Image& normal = c.new_output_uninit(1);
  const float sx = ni * static_cast<float>(w) / 256.f, sy = ni * static_cast<float>(h) / 256.f;
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* r = height.row(y);
      const float* u = height.row(wrap_index(y - 1, h));
      float* o = normal.row(y);
      for (int x = 0; x < w; ++x) {
        const float gx = sx * (r[x == 0 ? w - 1 : x - 1] - r[x]), gy = sy * (u[x] - r[x]);
        const float inv = 1.f / std::sqrt(gx * gx + gy * gy + 1.f);
        o[4 * x] = 0.5f * gx * inv + 0.5f;
        o[4 * x + 1] = 0.5f * gy * inv + 0.5f;
        o[4 * x + 2] = 0.5f * inv + 0.5f;
        o[4 * x + 3] = 1.f;
      }
    }
  });
  c.set_output(0, std::make_shared<Image>(std::move(height)));
}

// Emboss with Gloss: the atomic Emboss lighting (light at LightAngle, slopes x Intensity at 256
// px) plus a glossy highlight Gloss x 2 x lit^2 in HighlightColor on the lit slopes.
void emboss_with_gloss(NodeContext& c) {
  Image zero;
  const Image& src = libf::input_or_black(c, 0, zero, 4);
  const Image* hm = c.inputs[1];
  const float intensity = finite_param(c, "Intensity");
  const float angle = finite_param(c, "LightAngle") * 2.f * libf::kPi;
  const float gloss = finite_param(c, "Gloss");
  const Float4 hl = c.f4("HighlightColor"), sh = c.f4("ShadowColor");
  const int w = c.width, h = c.height;
  const float ax = std::cos(angle) * intensity * static_cast<float>(w) / 256.f;
  const float ay = std::sin(angle) * intensity * static_cast<float>(h) / 256.f;
  Image& out = c.new_output_uninit(0);
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* b = src.row(y);
      float* o = out.row(y);
      for (int x = 0; x < w; ++x) {
        float lit = 0.f;
        if (hm) {
          const float hc = *hm->at(x, y);
          // The atomic Emboss's orientation: lit where the height rises along the light's
          // direction of travel.
          lit = ax * (hc - *hm->at(x == 0 ? w - 1 : x - 1, y)) +
                ay * (hc - *hm->at(x, wrap_index(y - 1, h)));
        }
        const float pos = std::max(lit, 0.f), neg = std::max(-lit, 0.f);
        const float spec = gloss * 2.f * std::min(pos, 1.f) * std::min(pos, 1.f);
        for (int k = 0; k < 3; ++k)
          o[4 * x + k] = b[4 * x + k] + pos * hl[k] + neg * (sh[k] - 1.f) + spec * hl[k];
        o[4 * x + 3] = b[4 * x + 3];
      }
    }
  });
}

// Straight colour and coverage of a shape input: colour inputs carry their alpha (divided out
// when premultiplied); gray inputs are a mask painted in mask_color.
struct Shape {
  Image rgb;       // 4 channels, straight colour (alpha unused)
  Image coverage;  // 1 channel
};
Shape read_shape(const NodeContext& c, const Image& in, bool gray) {
  Shape s;
  s.coverage = coverage(in);
  s.rgb = Image::uninitialized(c.width, c.height, 4);
  const Float3 mc = gray ? c.f3("mask_color") : Float3{1.f, 1.f, 1.f};
  const bool premult = c.b("input_is_premult");
  for (size_t i = 0; i < s.coverage.size(); ++i) {
    float* o = s.rgb.data() + 4 * i;
    const float a = s.coverage.data()[i];
    for (int k = 0; k < 3; ++k) {
      if (gray)
        o[k] = mc[k];
      else
        o[k] = premult ? (a > 1e-6f ? in.data()[4 * i + k] / a : 0.f) : in.data()[4 * i + k];
    }
    o[3] = 1.f;
  }
  return s;
}

// The shape over an effect layer of colour `col` and coverage `e` (outer effects), or the
// effect over the shape's own pixels (inner: `inner`). Output 0 colour, output 1 the effect's
// coverage as the mask.
void composite(NodeContext& c, const Shape& s, const Image& e, const Float3& col, bool inner) {
  const bool premult_out = c.b("pre_multiply_output");
  Image& out = c.new_output_uninit(0);
  for (size_t i = 0; i < e.size(); ++i) {
    const float a = s.coverage.data()[i], g = e.data()[i];
    const float* rgb = s.rgb.data() + 4 * i;
    float* o = out.data() + 4 * i;
    float alpha;
    if (inner) {
      alpha = a;
      for (int k = 0; k < 3; ++k) o[k] = rgb[k] + (col[k] - rgb[k]) * g;
    } else {
      alpha = a + g * (1.f - a);
      for (int k = 0; k < 3; ++k)
        o[k] = alpha > 1e-6f ? (rgb[k] * a + col[k] * g * (1.f - a)) / alpha : 0.f;
    }
    if (premult_out)
      for (int k = 0; k < 3; ++k) o[k] *= alpha;
    o[3] = alpha;
  }
  c.set_output(1, std::make_shared<Image>(e));
}

// Shape Glow: outer (width > 0) or inner (width < 0) glow over |width| x 0.1 x size pixels:
// soft mode blurs the coverage (Blur HQ), precise mode uses the exact distance to the shape;
// Spread makes the glow solid near the edge; Opacity scales it.
void shape_glow(NodeContext& c, bool gray) {
  Image zero;
  const Image& in = libf::input_or_black(c, 0, zero, gray ? 1 : 4);
  const float width = finite_param(c, "width");
  const float spread = clamp01(finite_param(c, "spread"));
  const float opacity = clamp01(finite_param(c, "opacity"));
  const bool precise = c.i("mode") == 1;
  const Shape s = read_shape(c, in, gray);
  const int w = c.width, h = c.height;
  const float wpx = std::abs(width) * 0.1f * static_cast<float>(std::min(w, h));
  const bool inner = width < 0.f;
  Image e = Image::uninitialized(w, h, 1);
  const float k = 1.f / std::max(1.f - spread, 1e-3f);
  if (precise) {
    const Image dist = inner ? libf::distance_field(
                                   s.coverage, [](float v) { return v < 0.5f; }, c.pool)
                             : libf::distance_field(
                                   s.coverage, [](float v) { return v >= 0.5f; }, c.pool);
    const float* d = dist.data();
    for (size_t i = 0; i < dist.size(); ++i) {
      const bool in_shape = s.coverage.data()[i] >= 0.5f;
      const float t =
          (inner != in_shape) ? 0.f : clamp01(1.f - (d[i] - 0.5f) / std::max(wpx, 1e-3f));
      e.data()[i] = clamp01(t * k) * opacity;
    }
  } else {
    Image src = s.coverage;
    if (inner)
      for (size_t i = 0; i < src.size(); ++i) src.data()[i] = 1.f - src.data()[i];
    const Image b = libf::blur_hq(src, 0.5 * wpx, false, c.pool);
    for (size_t i = 0; i < e.size(); ++i) {
      const float a = s.coverage.data()[i];
      const float keep = inner ? a : 1.f;  // inner glow lives on the shape only
      e.data()[i] = clamp01(2.f * b.data()[i] * k) * keep * opacity;
    }
  }
  composite(c, s, e, c.f3("glow_color"), inner);
}
void shape_glow_color(NodeContext& c) {
  shape_glow(c, false);
}
void shape_glow_grayscale(NodeContext& c) {
  shape_glow(c, true);
}

// Shape Drop Shadow: the coverage moved by `distance` (UV) towards `angle` (turns, y down),
// blurred by size x 0.1 x image size (Blur HQ), made solid by spread, scaled by opacity and put
// under the shape in the shadow colour.
void shape_drop_shadow(NodeContext& c, bool gray) {
  Image zero;
  const Image& in = libf::input_or_black(c, 0, zero, gray ? 1 : 4);
  const float angle = finite_param(c, "angle");
  const float size = finite_param(c, "size");
  const float dist = finite_param(c, "distance");
  const float spread = clamp01(finite_param(c, "spread"));
  const float opacity = clamp01(finite_param(c, "opacity"));
  if (size < 0.f) c.fail("params.size", "size must be >= 0");
  const Shape s = read_shape(c, in, gray);
  const int w = c.width, h = c.height;
  const float res = static_cast<float>(std::min(w, h));
  const float ox = std::cos(2.f * libf::kPi * angle) * dist * res,
              oy = std::sin(2.f * libf::kPi * angle) * dist * res;
  Image moved = Image::uninitialized(w, h, 1);
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < w; ++x) *moved.at(x, y) = libf::tap_wrap1(s.coverage, x - ox, y - oy);
  });
  Image e = libf::blur_hq(moved, 0.1 * size * res, false, c.pool);
  const float k = 1.f / std::max(1.f - spread, 1e-3f);
  for (size_t i = 0; i < e.size(); ++i) e.data()[i] = clamp01(e.data()[i] * k) * opacity;
  composite(c, s, e, gray ? c.f3("shadow_color") : c.f3("glow_color"), false);
}
void shape_drop_shadow_color(NodeContext& c) {
  shape_drop_shadow(c, false);
}
void shape_drop_shadow_grayscale(NodeContext& c) {
  shape_drop_shadow(c, true);
}

}  // namespace

void register_filter_edge_nodes(NodeRegistry& r) {
  r.add("edge_detect", edge_detect);
  r.add("glow", glow);
  r.add("glow_grayscale", glow);
  r.add("shadows", shadows);
  r.add("bevel", bevel);
  r.add("emboss_with_gloss", emboss_with_gloss);
  r.add("shape_glow_color", shape_glow_color);
  r.add("shape_glow_grayscale", shape_glow_grayscale);
  r.add("shape_drop_shadow_color", shape_drop_shadow_color);
  r.add("shape_drop_shadow_grayscale", shape_drop_shadow_grayscale);
}

}  // namespace mm
