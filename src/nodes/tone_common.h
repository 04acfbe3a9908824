#pragma once
// Helpers shared by the tone-and-channel library nodes (lib_tone*.cpp): per-pixel maps over one
// input, the separable and non-separable blend scaffolding of the legacy blend-mode graphs
// (Foreground / Background / Mask, Opacity, Alpha_Blending), luminance and sRGB transfer
// functions. An unconnected image input reads as transparent black, an unconnected mask as 1.
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/image.h"
#include "core/thread_pool.h"
#include "engine/node_context.h"

namespace mm::tone {

inline float clamp01(float v) {
  float r = v > 0.f ? v : 0.f;
  return r < 1.f ? r : 1.f;
}

// Rec. 709 luma weights: the luminance used by the colour tools here.
inline float luma(float r, float g, float b) {
  return 0.2126f * r + 0.7152f * g + 0.0722f * b;
}

// Exact sRGB transfer functions (IEC 61966-2-1), applied to values clamped at 0.
inline float srgb_to_linear(float v) {
  v = v > 0.f ? v : 0.f;
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}
inline float linear_to_srgb(float v) {
  v = v > 0.f ? v : 0.f;
  return v <= 0.0031308f ? v * 12.92f : 1.055f * std::pow(v, 1.f / 2.4f) - 0.055f;
}

// A row of n floats of value v standing in for an unconnected input.
inline std::vector<float> const_row(bool needed, size_t n, float v) {
  return std::vector<float>(needed ? n : 0, v);
}

// out[out_index] (gray) = fn(in) for every pixel of gray input in_index.
template <class Fn>
void map_gray(NodeContext& c, int in_index, int out_index, Fn&& fn) {
  const Image* in = c.inputs[in_index];
  Image& out = c.new_output_uninit(out_index);
  const size_t n = static_cast<size_t>(c.width);
  const std::vector<float> zeros = const_row(!in, n, 0.f);
  parallel_rows(c.pool, c.height, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* s = in ? in->row(y) : zeros.data();
      float* d = out.row(y);
      for (size_t x = 0; x < n; ++x) d[x] = fn(s[x]);
    }
  });
}

// out[out_index] (color) from fn(const float* in_rgba, float* out_rgba) per pixel.
template <class Fn>
void map_color(NodeContext& c, int in_index, int out_index, Fn&& fn) {
  const Image* in = c.inputs[in_index];
  Image& out = c.new_output_uninit(out_index);
  const size_t n = static_cast<size_t>(c.width);
  const std::vector<float> zeros = const_row(!in, 4 * n, 0.f);
  parallel_rows(c.pool, c.height, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* s = in ? in->row(y) : zeros.data();
      float* d = out.row(y);
      for (size_t x = 0; x < n; ++x) fn(s + 4 * x, d + 4 * x);
    }
  });
}

// Legacy blend-mode graphs: a color Foreground over a color Background, weight
// w = Opacity x Mask (x foreground alpha when Alpha_Blending is on); the mode result
// fn(f_rgba, b_rgba, m_rgb) replaces the background RGB by w, and the alpha is composited
// "over" (w + ab (1 - w)) with alpha blending, the background's otherwise.
template <class Fn>
void blend_color(NodeContext& c, int fg_index, int bg_index, int mask_index, float opacity,
                 bool alpha_blending, Fn&& fn) {
  const Image* fg = c.inputs[fg_index];
  const Image* bg = c.inputs[bg_index];
  const Image* mk = c.inputs[mask_index];
  Image& out = c.new_output_uninit(0);
  const size_t n = static_cast<size_t>(c.width);
  const std::vector<float> zeros = const_row(!fg || !bg, 4 * n, 0.f);
  const std::vector<float> ones = const_row(!mk, n, 1.f);
  const float op = clamp01(opacity);
  parallel_rows(c.pool, c.height, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* f = fg ? fg->row(y) : zeros.data();
      const float* b = bg ? bg->row(y) : zeros.data();
      const float* m = mk ? mk->row(y) : ones.data();
      float* o = out.row(y);
      for (size_t x = 0; x < n; ++x) {
        const float* fp = f + 4 * x;
        const float* bp = b + 4 * x;
        float* op4 = o + 4 * x;
        float w = clamp01(op * m[x]);
        if (alpha_blending) w *= clamp01(fp[3]);
        float r[3];
        fn(fp, bp, r);
        for (int k = 0; k < 3; ++k) op4[k] = bp[k] + (r[k] - bp[k]) * w;
        op4[3] = alpha_blending ? w + bp[3] * (1.f - w) : bp[3];
      }
    }
  });
}

}  // namespace mm::tone
