// Color Match: moves a source colour range to a target colour in a luma / chroma space (a hue
// rotation, a chroma scale and a luma offset), optionally limited by a mask that selects the
// colours near the source (or given as an input).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/spatial_common.h"
#include "nodes/tone_common.h"

namespace mm {
namespace {

using tone::clamp01;

constexpr float kPi = 3.14159265358979f;

// Rec. 709 luma with two colour-difference axes (B - Y, R - Y); hue in radians.
struct Ych {
  float y, c, h;
};
inline Ych to_ych(const float* p) {
  const float y = tone::luma(p[0], p[1], p[2]);
  const float a = p[2] - y, b = p[0] - y;
  return {y, std::sqrt(a * a + b * b), std::atan2(b, a)};
}
inline void from_ych(float y, float c, float h, float* out) {
  const float a = c * std::cos(h), b = c * std::sin(h);
  const float r = y + b, bl = y + a;
  const float g = (y - 0.2126f * r - 0.0722f * bl) / 0.7152f;
  out[0] = clamp01(r);
  out[1] = clamp01(g);
  out[2] = clamp01(bl);
}
// Signed hue difference wrapped into (-pi, pi].
inline float hue_delta(float a, float b) {
  float d = a - b;
  d -= 2.f * kPi * std::floor((d + kPi) / (2.f * kPi));
  return d;
}

void color_match(NodeContext& c) {
  const int src_mode = c.i("source_color_mode"), tgt_mode = c.i("target_color_mode");
  const int mask_mode = c.i("mask_mode");
  if (src_mode < 0 || src_mode > 2)
    c.fail("params.source_color_mode", "unknown mode " + std::to_string(src_mode) + " (0..2)");
  if (tgt_mode < 0 || tgt_mode > 1)
    c.fail("params.target_color_mode", "unknown mode " + std::to_string(tgt_mode) + " (0..1)");
  if (mask_mode < 0 || mask_mode > 1)
    c.fail("params.mask_mode", "unknown mode " + std::to_string(mask_mode) + " (0..1)");
  const Image* in = c.input("input");
  const Image* src_in = src_mode == 2 ? c.input("input_src_color") : nullptr;
  const Image* tgt_in = tgt_mode == 1 ? c.input("input_target_color") : nullptr;
  const Image* mask_in = mask_mode == 1 ? c.input("mask_input") : nullptr;
  const bool use_mask = c.b("use_mask");
  const bool variation = c.b("custom_color_variation");
  const float var_hue = variation ? c.f("variation_hue") / 360.f * 2.f * kPi : 0.f;  // degrees
  const float var_chroma = variation ? c.f("variation_chroma") : 1.f;
  const float var_luma = variation ? c.f("variation_luma") : 1.f;
  const float hue_range = std::max(c.f("mask_hue_range"), 1e-3f) / 360.f * 2.f * kPi;
  const float chroma_range = std::max(c.f("mask_chroma_range"), 1e-4f);
  const float luma_range = std::max(c.f("mask_luma_range"), 1e-4f);
  const float smooth = clamp01(c.f("mask_smoothness"));
  const float blur = std::max(c.f("mask_blur"), 0.f);

  const int w = c.width, h = c.height;
  const size_t n = static_cast<size_t>(w);
  const std::vector<float> zeros = tone::const_row(!in, 4 * n, 0.f);
  Float4 avg{0.f, 0.f, 0.f, 0.f};
  if (src_mode == 0 && in) {
    // Average colour, summed per row then in row order (thread-count independent).
    std::vector<double> rows(static_cast<size_t>(h) * 3, 0.0);
    parallel_rows(c.pool, h, [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y) {
        const float* s = in->row(y);
        double acc[3] = {0, 0, 0};
        for (size_t x = 0; x < n; ++x)
          for (int k = 0; k < 3; ++k) acc[k] += s[4 * x + k];
        for (int k = 0; k < 3; ++k) rows[static_cast<size_t>(y) * 3 + k] = acc[k];
      }
    });
    double t[3] = {0, 0, 0};
    for (int y = 0; y < h; ++y)
      for (int k = 0; k < 3; ++k) t[k] += rows[static_cast<size_t>(y) * 3 + k];
    for (int k = 0; k < 3; ++k) avg[k] = static_cast<float>(t[k] / (static_cast<double>(w) * h));
  }
  const Float3 src_param = c.f3("src_color"), tgt_param = c.f3("target_color");
  const float src_const[3] = {src_mode == 0 ? avg[0] : src_param[0],
                              src_mode == 0 ? avg[1] : src_param[1],
                              src_mode == 0 ? avg[2] : src_param[2]};

  Image& out = c.new_output_uninit(0);
  Image& mask = c.new_output_uninit(1);
  Image matched = Image::uninitialized(w, h, 4);
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* s = in ? in->row(y) : zeros.data();
      float* m = matched.row(y);
      float* mk = mask.row(y);
      for (int x = 0; x < w; ++x) {
        const float* p = s + 4 * x;
        const float* sc = src_in ? src_in->at(x, y) : src_const;
        const float* tc = tgt_in ? tgt_in->at(x, y) : tgt_param.data();
        const Ych P = to_ych(p), S = to_ych(sc), T = to_ych(tc);
        const float dh = hue_delta(T.h, S.h) + var_hue;
        const float k = std::min(T.c / std::max(S.c, 1e-4f), 8.f);
        const float kc = 1.f + (k - 1.f) * var_chroma;
        const float dl = (T.y - S.y) * var_luma;
        from_ych(P.y + dl, P.c * std::max(kc, 0.f), P.h + dh, m + 4 * x);
        m[4 * x + 3] = p[3];
        // Selection of the colours near the source: closeness in hue (weighted by how
        // saturated the pixel is, as hue means little near gray), chroma and luma.
        const float sat = clamp01(P.c / 0.05f);
        const float eh = std::abs(hue_delta(P.h, S.h)) / hue_range * sat;
        const float ec = std::abs(P.c - S.c) / chroma_range;
        const float el = std::abs(P.y - S.y) / luma_range;
        const float sel = clamp01(1.f - eh) * clamp01(1.f - ec) * clamp01(1.f - el);
        // Smoothness turns the linear falloff into a smoothstep.
        mk[x] = sel + (sel * sel * (3.f - 2.f * sel) - sel) * smooth;
      }
    }
  });
  if (!use_mask) {
    std::fill(mask.data(), mask.data() + mask.size(), 1.f);
  } else if (mask_mode == 1) {
    if (mask_in)
      std::copy(mask_in->data(), mask_in->data() + mask_in->size(), mask.data());
    else
      std::fill(mask.data(), mask.data() + mask.size(), 1.f);
  } else if (blur > 0.f) {
    const double r = blur * spatial::pixel_scale(c);
    if (r >= 0.5) {
      Image tmp = Image::uninitialized(w, h, 1);
      spatial::box_rows(mask, tmp, r, c.pool);
      spatial::box_columns_inplace(tmp, r, c.pool);
      std::copy(tmp.data(), tmp.data() + tmp.size(), mask.data());
    }
  }
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* s = in ? in->row(y) : zeros.data();
      const float* m = matched.row(y);
      const float* mk = mask.row(y);
      float* o = out.row(y);
      for (size_t x = 0; x < n; ++x) {
        const float wgt = clamp01(mk[x]);
        for (int k = 0; k < 3; ++k)
          o[4 * x + k] = s[4 * x + k] + (m[4 * x + k] - s[4 * x + k]) * wgt;
        o[4 * x + 3] = s[4 * x + 3];
      }
    }
  });
}

}  // namespace

void register_tone_color_match_nodes(NodeRegistry& r) {
  r.add("color_match", color_match);
}

}  // namespace mm
