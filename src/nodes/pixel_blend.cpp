// Blend: 12 blending modes with an opacity mask, alpha handling and a cropping rectangle.
#include <algorithm>
#include <cmath>

#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/pixel_common.h"

namespace mm {
namespace {

enum BlendMode {
  kCopy,
  kAdd,
  kSubtract,
  kMultiply,
  kAddSub,
  kMax,
  kMin,
  kSwitch,
  kDivide,
  kOverlay,
  kScreen,
  kSoftLight,
  kModeCount
};
enum AlphaMode { kUseSourceAlpha, kIgnoreAlpha, kStraight, kPremultiplied, kAlphaModeCount };

// Mode result for foreground f over background b with weight w in [0, 1].
template <int M>
inline float mix(float f, float b, float w) {
  if constexpr (M == kCopy || M == kSwitch) return b + (f - b) * w;
  if constexpr (M == kAdd) return b + w * f;
  if constexpr (M == kSubtract) return b - w * f;
  if constexpr (M == kMultiply) return b + (f * b - b) * w;
  if constexpr (M == kAddSub) return b + w * (2.f * f - 1.f);
  if constexpr (M == kMax) return b + (std::max(f, b) - b) * w;
  if constexpr (M == kMin) return b + (std::min(f, b) - b) * w;
  // The tiny offset keeps 0 / 0 at 0 (and x / 0 huge but finite).
  if constexpr (M == kDivide) return b + (b / (f + 1e-15f) - b) * w;
  // Both branches are computed and selected so the loops stay branch-free (vectorizable).
  if constexpr (M == kOverlay) {
    float lo = 2.f * f * b, hi = 1.f - 2.f * (1.f - f) * (1.f - b);
    float x = b < 0.5f ? lo : hi;
    return b + (x - b) * w;
  }
  if constexpr (M == kScreen) return b + ((1.f - (1.f - f) * (1.f - b)) - b) * w;
  if constexpr (M == kSoftLight) {
    float up = b + (2.f * f - 1.f) * (std::sqrt(std::max(b, 0.f)) - b);
    float dn = b - (1.f - 2.f * f) * b * (1.f - b);
    float x = f > 0.5f ? up : dn;
    return b + (x - b) * w;
  }
  return b;
}

#if MM_PIXEL_SSE
namespace simd = pixel::simd;

// The same modes on four lanes.
template <int M>
inline __m128 vmix(__m128 f, __m128 b, __m128 w) {
  const __m128 one = _mm_set1_ps(1.f), two = _mm_set1_ps(2.f), half = _mm_set1_ps(0.5f);
  auto lerp_to = [&](__m128 x) { return _mm_add_ps(b, _mm_mul_ps(_mm_sub_ps(x, b), w)); };
  if constexpr (M == kCopy || M == kSwitch) return lerp_to(f);
  if constexpr (M == kAdd) return _mm_add_ps(b, _mm_mul_ps(w, f));
  if constexpr (M == kSubtract) return _mm_sub_ps(b, _mm_mul_ps(w, f));
  if constexpr (M == kMultiply) return lerp_to(_mm_mul_ps(f, b));
  if constexpr (M == kAddSub)
    return _mm_add_ps(b, _mm_mul_ps(w, _mm_sub_ps(_mm_mul_ps(two, f), one)));
  if constexpr (M == kMax) return lerp_to(_mm_max_ps(f, b));
  if constexpr (M == kMin) return lerp_to(_mm_min_ps(f, b));
  if constexpr (M == kDivide) return lerp_to(_mm_div_ps(b, _mm_add_ps(f, _mm_set1_ps(1e-15f))));
  if constexpr (M == kOverlay) {
    __m128 lo = _mm_mul_ps(two, _mm_mul_ps(f, b));
    __m128 hi =
        _mm_sub_ps(one, _mm_mul_ps(two, _mm_mul_ps(_mm_sub_ps(one, f), _mm_sub_ps(one, b))));
    return lerp_to(simd::select(_mm_cmplt_ps(b, half), lo, hi));
  }
  if constexpr (M == kScreen)
    return lerp_to(_mm_sub_ps(one, _mm_mul_ps(_mm_sub_ps(one, f), _mm_sub_ps(one, b))));
  if constexpr (M == kSoftLight) {
    __m128 s = _mm_sqrt_ps(_mm_max_ps(b, _mm_setzero_ps()));
    __m128 up = _mm_add_ps(b, _mm_mul_ps(_mm_sub_ps(_mm_mul_ps(two, f), one), _mm_sub_ps(s, b)));
    __m128 dn = _mm_sub_ps(
        b, _mm_mul_ps(_mm_sub_ps(one, _mm_mul_ps(two, f)), _mm_mul_ps(b, _mm_sub_ps(one, b))));
    return lerp_to(simd::select(_mm_cmpgt_ps(f, half), up, dn));
  }
  return b;
}
#endif

using pixel::clamp01;

// One row segment: fg, bg, mask (one float per pixel), out. `op` is the clamped opacitymult.
using RowFn = void (*)(const float* fg, const float* bg, const float* mask, float* out, int n,
                       float op);

template <int M>
void row_gray(const float* __restrict fg, const float* __restrict bg, const float* __restrict mask,
              float* __restrict out, int n, float op) {
  int x = 0;
#if MM_PIXEL_SSE
  const __m128 vop = _mm_set1_ps(op);
  for (; x + 4 <= n; x += 4) {
    __m128 w = simd::clamp01(_mm_mul_ps(vop, _mm_loadu_ps(mask + x)));
    _mm_storeu_ps(out + x, vmix<M>(_mm_loadu_ps(fg + x), _mm_loadu_ps(bg + x), w));
  }
#endif
  for (; x < n; ++x) {
    float w = clamp01(op * mask[x]);
    out[x] = mix<M>(fg[x], bg[x], w);
  }
}

template <int M, int A>
void row_color(const float* __restrict fg, const float* __restrict bg, const float* __restrict mask,
               float* __restrict out, int n, float op) {
#if MM_PIXEL_SSE
  if constexpr (M == kSwitch || A == kUseSourceAlpha || A == kIgnoreAlpha) {
    const __m128 am = simd::alpha_lane(), one = _mm_set1_ps(1.f);
    for (int x = 0; x < n; ++x) {
      __m128 f = _mm_loadu_ps(fg + 4 * x), b = _mm_loadu_ps(bg + 4 * x);
      __m128 w0 = _mm_set1_ps(clamp01(op * mask[x]));
      __m128 r;
      if constexpr (M == kSwitch) {
        r = vmix<kSwitch>(f, b, w0);
      } else if constexpr (A == kUseSourceAlpha) {
        __m128 w = _mm_mul_ps(w0, simd::broadcast_alpha(f));
        __m128 a = _mm_add_ps(w, _mm_mul_ps(b, _mm_sub_ps(one, w)));
        r = simd::select(am, a, vmix<M>(f, b, w));
      } else {
        r = simd::select(am, b, vmix<M>(f, b, w0));
      }
      _mm_storeu_ps(out + 4 * x, r);
    }
    return;
  }
#endif
  for (int x = 0; x < n; ++x) {
    const float* f = fg + 4 * x;
    const float* b = bg + 4 * x;
    float* o = out + 4 * x;
    float w0 = clamp01(op * mask[x]);
    if constexpr (M == kSwitch) {
      // Switch is a plain cross-fade of all four channels, whatever the alpha mode.
      for (int k = 0; k < 4; ++k) o[k] = b[k] + (f[k] - b[k]) * w0;
    } else if constexpr (A == kUseSourceAlpha) {
      // All four lanes go through the mode (one vector op), then alpha is replaced.
      float w = w0 * f[3];
      float ab = b[3];
      for (int k = 0; k < 4; ++k) o[k] = mix<M>(f[k], b[k], w);
      o[3] = w + ab * (1.f - w);
    } else if constexpr (A == kIgnoreAlpha) {
      float ab = b[3];
      for (int k = 0; k < 4; ++k) o[k] = mix<M>(f[k], b[k], w0);
      o[3] = ab;
    } else if constexpr (A == kStraight) {
      // Separable-mode compositing on straight colors: the mode result replaces the foreground
      // where the background is opaque, then "over" with coverage as = opacity x alpha.
      float as = w0 * f[3], ab = b[3];
      float ao = as + ab * (1.f - as);
      float inv = ao > 0.f ? 1.f / ao : 0.f;
      for (int k = 0; k < 3; ++k) {
        float cs = (1.f - ab) * f[k] + ab * mix<M>(f[k], b[k], 1.f);
        o[k] = (as * cs + ab * b[k] * (1.f - as)) * inv;
      }
      o[3] = ao;
    } else {  // kPremultiplied: the same compositing on premultiplied colors, result premultiplied
      float af = f[3], ab = b[3];
      float as = w0 * af;
      float rf = af > 0.f ? 1.f / af : 0.f, rb = ab > 0.f ? 1.f / ab : 0.f;
      for (int k = 0; k < 3; ++k) {
        float x = mix<M>(f[k] * rf, b[k] * rb, 1.f);
        o[k] = w0 * ((1.f - ab) * f[k] + af * ab * x) + b[k] * (1.f - as);
      }
      o[3] = as + ab * (1.f - as);
    }
  }
}

template <int M>
RowFn color_fn(int a) {
  switch (a) {
    case kUseSourceAlpha:
      return row_color<M, kUseSourceAlpha>;
    case kIgnoreAlpha:
      return row_color<M, kIgnoreAlpha>;
    case kStraight:
      return row_color<M, kStraight>;
    default:
      return row_color<M, kPremultiplied>;
  }
}

template <int M>
RowFn pick(bool color, int a) {
  return color ? color_fn<M>(a) : row_gray<M>;
}

RowFn row_function(int mode, bool color, int a) {
  switch (mode) {
    case kCopy:
      return pick<kCopy>(color, a);
    case kAdd:
      return pick<kAdd>(color, a);
    case kSubtract:
      return pick<kSubtract>(color, a);
    case kMultiply:
      return pick<kMultiply>(color, a);
    case kAddSub:
      return pick<kAddSub>(color, a);
    case kMax:
      return pick<kMax>(color, a);
    case kMin:
      return pick<kMin>(color, a);
    case kSwitch:
      return pick<kSwitch>(color, a);
    case kDivide:
      return pick<kDivide>(color, a);
    case kOverlay:
      return pick<kOverlay>(color, a);
    case kScreen:
      return pick<kScreen>(color, a);
    default:
      return pick<kSoftLight>(color, a);
  }
}

// Pixel span [lo, hi) of a UV interval [a, b) on an axis of n pixels.
void span(float a, float b, int n, int& lo, int& hi) {
  auto px = [n](float u) {
    double v = std::floor(static_cast<double>(u) * n);
    return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(n)));
  };
  lo = px(a);
  hi = std::max(lo, px(b));
}

void blend(NodeContext& c) {
  const int mode = c.i("blendingmode");
  const int amode = c.i("colorblending");
  if (mode < 0 || mode >= kModeCount)
    c.fail("params.blendingmode", "unknown blending mode " + std::to_string(mode) + " (0..11)");
  if (amode < 0 || amode >= kAlphaModeCount)
    c.fail("params.colorblending",
           "unknown alpha blending mode " + std::to_string(amode) + " (0..3)");
  const float op = std::clamp(c.f("opacitymult"), 0.f, 1.f);
  const Float4 rect = c.f4("maskrectangle");
  Image& out = c.new_output_uninit(0);
  const int w = c.width, h = c.height, ch = out.channels();
  const size_t row_floats = static_cast<size_t>(w) * ch;
  const Image* fg = c.input("source");
  const Image* bg = c.input("destination");
  const Image* mk = c.input("opacity");
  const std::vector<float> zeros = pixel::constant_row(fg && bg ? 0 : row_floats, 0.f);
  const std::vector<float> ones = pixel::constant_row(mk ? 0 : static_cast<size_t>(w), 1.f);
  int x0, x1, y0, y1;
  span(rect[0], rect[1], w, x0, x1);
  span(rect[2], rect[3], h, y0, y1);
  const RowFn fn = row_function(mode, ch == 4, amode);
  parallel_rows(c.pool, h, [&](int ya, int yb) {
    for (int y = ya; y < yb; ++y) {
      const float* f = fg ? fg->row(y) : zeros.data();
      const float* b = bg ? bg->row(y) : zeros.data();
      const float* m = mk ? mk->row(y) : ones.data();
      float* o = out.row(y);
      if (y < y0 || y >= y1 || x0 >= x1) {
        std::copy(b, b + row_floats, o);
        continue;
      }
      std::copy(b, b + static_cast<size_t>(x0) * ch, o);
      fn(f + static_cast<size_t>(x0) * ch, b + static_cast<size_t>(x0) * ch, m + x0,
         o + static_cast<size_t>(x0) * ch, x1 - x0, op);
      std::copy(b + static_cast<size_t>(x1) * ch, b + row_floats, o + static_cast<size_t>(x1) * ch);
    }
  });
}

}  // namespace

void register_pixel_blend_nodes(NodeRegistry& r) {
  r.add("blend", blend);
}

}  // namespace mm
