// Per-pixel adjustment nodes: levels, curve, hsl, gradient map, grayscale conversion, channel
// shuffle, uniform color and passthrough. Remaps are tabulated once per execution so the pixel
// loops stay a few arithmetic operations over contiguous floats.
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/pixel_common.h"

namespace mm {
namespace {

using pixel::kLutIntervals;
using pixel::kLutSize;

// Applies `fn(in_row, out_row, n_floats)` to every row; a missing input reads as zeros.
template <typename Fn>
void per_row(NodeContext& c, const Image* in, Image& out, Fn&& fn) {
  const size_t n = static_cast<size_t>(c.width) * out.channels();
  const std::vector<float> zeros = pixel::constant_row(in ? 0 : n, 0.f);
  parallel_rows(c.pool, c.height, [&](int ya, int yb) {
    for (int y = ya; y < yb; ++y) fn(in ? in->row(y) : zeros.data(), out.row(y), n);
  });
}

// ---------------------------------------------------------------------------------------------
// Levels

struct LevelsChannel {
  float a = 1.f, b = 0.f;  // t = a x + b (the input range, inversion folded in)
  float out_lo = 0.f, out_range = 1.f;
  float gamma = 1.f;
  std::vector<float> lut;  // t -> t^gamma over [0, 1]; empty when gamma is 1
};

LevelsChannel levels_channel(float in_lo, float in_mid, float in_hi, float out_lo, float out_hi) {
  LevelsChannel ch;
  const bool invert = in_lo > in_hi;  // x -> 1 - x, range (1 - inLow, 1 - inHigh)
  float lo = invert ? 1.f - in_lo : in_lo;
  float hi = invert ? 1.f - in_hi : in_hi;
  hi = std::max(hi, lo + 1e-4f);
  float scale = 1.f / (hi - lo);
  ch.a = invert ? -scale : scale;
  ch.b = invert ? (1.f - lo) * scale : -lo * scale;
  ch.out_lo = out_lo;
  ch.out_range = out_hi - out_lo;
  float g = std::min(1.f + 8.f * std::fabs(2.f * in_mid - 1.f), 9.f);
  ch.gamma = in_mid < 0.5f ? 1.f / g : g;
  if (ch.gamma != 1.f) {
    ch.lut.resize(kLutSize);
    for (int k = 0; k < kLutSize; ++k)
      ch.lut[k] = static_cast<float>(std::pow(static_cast<double>(k) / kLutIntervals, ch.gamma));
  }
  return ch;
}

// The general case (gamma table, or no intermediary clamp).
inline float levels_apply(const LevelsChannel& ch, bool clamp, float x) {
  float t = ch.a * x + ch.b;
  if (clamp || (t >= 0.f && t <= 1.f)) {
    t = pixel::clamp01(t);
    if (!ch.lut.empty()) t = pixel::lut_read(ch.lut.data(), t);
  } else if (t > 1.f) {
    t = std::pow(t, ch.gamma);  // HDR above the range keeps following the gamma
  }                             // below the range: linear continuation
  return ch.out_lo + ch.out_range * t;
}

void levels(NodeContext& c) {
  const Float4 il = c.f4("levelinlow"), im = c.f4("levelinmid"), ih = c.f4("levelinhigh");
  const Float4 ol = c.f4("leveloutlow"), oh = c.f4("levelouthigh");
  const bool clamp = c.b("clampinterm");
  Image& out = c.new_output_uninit(0);
  const int nc = out.channels();
  std::array<LevelsChannel, 4> chs;
  bool linear = clamp;  // every channel without gamma: a branch-free affine + clamp loop
  for (int k = 0; k < nc; ++k) {
    chs[k] = levels_channel(il[k], im[k], ih[k], ol[k], oh[k]);
    if (!chs[k].lut.empty()) linear = false;
  }
  float A[4], B[4], L[4], R[4];
  const float* tables[4];
  for (int k = 0; k < 4; ++k) {
    const LevelsChannel& ch = chs[nc == 1 ? 0 : k];
    A[k] = ch.a, B[k] = ch.b, L[k] = ch.out_lo, R[k] = ch.out_range;
    tables[k] = ch.lut.empty() ? pixel::identity_table().data() : ch.lut.data();
  }
  auto row = [&](const float* __restrict in, float* __restrict o, size_t n) {
#if MM_PIXEL_SSE
    if (linear) {
      // Gray: four pixels per vector with the same constants; color: one RGBA pixel.
      auto vec = [nc](const float* v) { return nc == 1 ? _mm_set1_ps(v[0]) : _mm_loadu_ps(v); };
      const __m128 va = vec(A), vb = vec(B), vl = vec(L), vr = vec(R);
      size_t i = 0;
      for (; i + 4 <= n; i += 4) {
        __m128 t = pixel::simd::clamp01(_mm_add_ps(_mm_mul_ps(va, _mm_loadu_ps(in + i)), vb));
        _mm_storeu_ps(o + i, _mm_add_ps(vl, _mm_mul_ps(vr, t)));
      }
      for (; i < n; ++i) o[i] = L[0] + R[0] * pixel::clamp01(A[0] * in[i] + B[0]);
      return;
    }
    if (clamp) {
      // Gamma through the tables, four lanes at a time (lanes without gamma: identity table).
      auto vec = [nc](const float* v) { return nc == 1 ? _mm_set1_ps(v[0]) : _mm_loadu_ps(v); };
      const __m128 va = vec(A), vb = vec(B), vl = vec(L), vr = vec(R);
      size_t i = 0;
      for (; i + 4 <= n; i += 4) {
        __m128 t = pixel::simd::clamp01(_mm_add_ps(_mm_mul_ps(va, _mm_loadu_ps(in + i)), vb));
        t = pixel::simd::lut_read4(tables, t);
        _mm_storeu_ps(o + i, _mm_add_ps(vl, _mm_mul_ps(vr, t)));
      }
      for (; i < n; ++i) o[i] = levels_apply(chs[0], clamp, in[i]);
      return;
    }
#endif
    if (linear && nc == 1) {
      for (size_t i = 0; i < n; ++i) o[i] = L[0] + R[0] * pixel::clamp01(A[0] * in[i] + B[0]);
    } else if (linear) {
      for (size_t i = 0; i < n; i += 4)
        for (int k = 0; k < 4; ++k)
          o[i + k] = L[k] + R[k] * pixel::clamp01(A[k] * in[i + k] + B[k]);
    } else if (nc == 1) {
      for (size_t i = 0; i < n; ++i) o[i] = levels_apply(chs[0], clamp, in[i]);
    } else {
      for (size_t i = 0; i < n; i += 4)
        for (int k = 0; k < 4; ++k) o[i + k] = levels_apply(chs[k], clamp, in[i + k]);
    }
  };
  per_row(c, c.input("input1"), out, row);
}

// ---------------------------------------------------------------------------------------------
// Curve

// Tabulates a Bezier curve over x in [0, 1]; returns an empty table for the identity.
std::vector<float> curve_table(const Curve& keys_in) {
  if (keys_in.empty()) return {};
  Curve keys = keys_in;
  std::stable_sort(keys.begin(), keys.end(), [](const CurveKey& a, const CurveKey& b) {
    return a.position[0] < b.position[0];
  });
  // Identity when every point (keys and handles) lies on y = x and the keys span [0, 1].
  bool identity = keys.front().position[0] <= 0.f && keys.back().position[0] >= 1.f;
  for (const auto& k : keys)
    for (const Float2& p : {k.position, k.left, k.right})
      if (std::fabs(p[0] - p[1]) > 1e-7f) identity = false;
  if (identity) return {};

  // Dense (x, y) polyline through the segments, x made non-decreasing.
  std::vector<Float2> pts;
  pts.push_back(keys.front().position);
  for (size_t i = 0; i + 1 < keys.size(); ++i) {
    const CurveKey& a = keys[i];
    const CurveKey& b = keys[i + 1];
    Float2 p0 = a.position, p3 = b.position;
    Float2 p1 = a.right_broken ? p0 : a.right;
    Float2 p2 = b.left_broken ? p3 : b.left;
    // Handles stay within the segment's x range so x(t) is a function of the input.
    p1[0] = std::clamp(p1[0], p0[0], p3[0]);
    p2[0] = std::clamp(p2[0], p0[0], p3[0]);
    int steps = std::max(16, static_cast<int>(std::ceil((p3[0] - p0[0]) * 4.f * kLutIntervals)));
    for (int s = 1; s <= steps; ++s) {
      float t = static_cast<float>(s) / steps, u = 1.f - t;
      float b0 = u * u * u, b1 = 3.f * u * u * t, b2 = 3.f * u * t * t, b3 = t * t * t;
      Float2 q{b0 * p0[0] + b1 * p1[0] + b2 * p2[0] + b3 * p3[0],
               b0 * p0[1] + b1 * p1[1] + b2 * p2[1] + b3 * p3[1]};
      q[0] = std::max(q[0], pts.back()[0]);
      pts.push_back(q);
    }
  }
  std::vector<float> lut(kLutSize);
  size_t j = 0;
  for (int k = 0; k < kLutSize; ++k) {
    float x = static_cast<float>(k) / kLutIntervals;
    if (x <= pts.front()[0]) {
      lut[k] = pts.front()[1];
      continue;
    }
    if (x >= pts.back()[0]) {
      lut[k] = pts.back()[1];
      continue;
    }
    while (j + 1 < pts.size() && pts[j + 1][0] < x) ++j;
    const Float2& a = pts[j];
    const Float2& b = pts[j + 1];
    float dx = b[0] - a[0];
    lut[k] = dx > 0.f ? a[1] + (b[1] - a[1]) * (x - a[0]) / dx : b[1];
  }
  return lut;
}

inline float curve_eval(const std::vector<float>& lut, float v, bool repeat) {
  if (lut.empty()) return v;
  return pixel::lut_read(lut.data(), pixel::address(v, repeat));
}

void curve(NodeContext& c) {
  const bool repeat = c.b("addressingrepeat");
  Image& out = c.new_output_uninit(0);
  const int nc = out.channels();
  const std::vector<float> lum = curve_table(c.curve("curveluminance"));
  // One table per output channel: the channel curve composed with the luminance curve.
  std::array<std::vector<float>, 4> tabs;
  if (nc == 1) {
    tabs[0] = lum;
  } else {
    const char* names[4] = {"curvered", "curvegreen", "curveblue", "curvealpha"};
    for (int k = 0; k < 4; ++k) {
      std::vector<float> own = curve_table(c.curve(names[k]));
      if (k == 3 || lum.empty()) {
        tabs[k] = std::move(own);
      } else if (own.empty()) {
        tabs[k] = lum;
      } else {
        tabs[k].resize(kLutSize);
        for (int i = 0; i < kLutSize; ++i) tabs[k][i] = curve_eval(lum, own[i], repeat);
      }
    }
  }
  // Per vector lane: gray uses one table on four pixels, color one table per channel.
  const float* tables[4];
  bool any_table = false;
  for (int k = 0; k < 4; ++k) {
    const std::vector<float>& t = tabs[nc == 1 ? 0 : k];
    any_table |= !t.empty();
    tables[k] = t.empty() ? pixel::identity_table().data() : t.data();
  }
  const Image* in = c.input("input1");
  // Addressing over the row first (vectorized), then the tables in place.
  per_row(c, in, out, [&](const float* src, float* __restrict o, size_t n) {
    pixel::address_row(src, o, n, repeat);
#if MM_PIXEL_SSE
    if (any_table) {
      size_t i = 0;
      for (; i + 4 <= n; i += 4)
        _mm_storeu_ps(o + i, pixel::simd::lut_read4(tables, _mm_loadu_ps(o + i)));
      for (; i < n; ++i) o[i] = pixel::lut_read(tables[i % 4], o[i]);
    }
    return;
#endif
    if (nc == 1) {
      if (const float* t = tabs[0].empty() ? nullptr : tabs[0].data())
        for (size_t i = 0; i < n; ++i) o[i] = pixel::lut_read(t, o[i]);
      return;
    }
    for (int k = 0; k < 4; ++k)
      if (const float* t = tabs[k].empty() ? nullptr : tabs[k].data())
        for (size_t i = k; i < n; i += 4) o[i] = pixel::lut_read(t, o[i]);
  });
}

// ---------------------------------------------------------------------------------------------
// HSL

// One HSL-adjusted pixel (the scalar reference; also the tail of the vector loop).
inline void hsl_pixel(const float* in, float* o, float dh, float ds, float dl) {
  float r = pixel::clamp01(in[0]), g = pixel::clamp01(in[1]), b = pixel::clamp01(in[2]);
  float mx = std::max(r, std::max(g, b)), mn = std::min(r, std::min(g, b));
  float d = mx - mn;
  float l = 0.5f * (mx + mn);
  float den = 1.f - std::fabs(2.f * l - 1.f);
  float s = d > 0.f && den > 0.f ? d / den : 0.f;
  float inv = d > 0.f ? 1.f / d : 0.f;
  // Hue in sixths of a turn.
  float h6 = mx == r ? (g - b) * inv : (mx == g ? 2.f + (b - r) * inv : 4.f + (r - g) * inv);
  float h = h6 * (1.f / 6.f) + dh;
  h -= std::floor(h);
  s = pixel::clamp01(s + ds);
  l = pixel::clamp01(l + dl);
  // HSL -> RGB: f(n) = l - a * clamp(min(k - 3, 9 - k), -1, 1), k = (n + 12 h) mod 12.
  float a = s * std::min(l, 1.f - l);
  const float offs[3] = {0.f, 8.f, 4.f};
  for (int k = 0; k < 3; ++k) {
    float kk = offs[k] + 12.f * h;
    kk = kk >= 12.f ? kk - 12.f : kk;
    float m = std::min(kk - 3.f, 9.f - kk);
    m = m < -1.f ? -1.f : (m > 1.f ? 1.f : m);
    o[k] = l - a * m;
  }
  o[3] = in[3];
}

#if MM_PIXEL_SSE
inline __m128 floor_ps(__m128 x) {  // |x| < 2^31
  __m128 t = _mm_cvtepi32_ps(_mm_cvttps_epi32(x));
  return _mm_sub_ps(t, _mm_and_ps(_mm_cmpgt_ps(t, x), _mm_set1_ps(1.f)));
}
inline __m128 abs_ps(__m128 x) {
  return _mm_andnot_ps(_mm_set1_ps(-0.f), x);
}
#endif

void hsl_row(const float* __restrict in, float* __restrict o, size_t n, float dh, float ds,
             float dl) {
  size_t i = 0;
#if MM_PIXEL_SSE
  namespace simd = pixel::simd;
  const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.f), half = _mm_set1_ps(0.5f);
  const __m128 vdh = _mm_set1_ps(dh), vds = _mm_set1_ps(ds), vdl = _mm_set1_ps(dl);
  const __m128 twelve = _mm_set1_ps(12.f), three = _mm_set1_ps(3.f), nine = _mm_set1_ps(9.f);
  const __m128 tiny = _mm_set1_ps(1e-20f);
  // Four pixels per step, as channel vectors (transposed), every branch a select.
  for (; i + 16 <= n; i += 16) {
    __m128 r = _mm_loadu_ps(in + i), g = _mm_loadu_ps(in + i + 4), b = _mm_loadu_ps(in + i + 8),
           al = _mm_loadu_ps(in + i + 12);
    _MM_TRANSPOSE4_PS(r, g, b, al);
    r = simd::clamp01(r), g = simd::clamp01(g), b = simd::clamp01(b);
    __m128 mx = _mm_max_ps(r, _mm_max_ps(g, b)), mn = _mm_min_ps(r, _mm_min_ps(g, b));
    __m128 d = _mm_sub_ps(mx, mn);
    __m128 l = _mm_mul_ps(half, _mm_add_ps(mx, mn));
    __m128 den = _mm_sub_ps(one, abs_ps(_mm_sub_ps(_mm_add_ps(l, l), one)));
    __m128 has = _mm_and_ps(_mm_cmpgt_ps(d, zero), _mm_cmpgt_ps(den, zero));
    __m128 s = _mm_and_ps(has, _mm_div_ps(d, _mm_max_ps(den, tiny)));
    __m128 inv = _mm_and_ps(_mm_cmpgt_ps(d, zero), _mm_div_ps(one, _mm_max_ps(d, tiny)));
    __m128 hr = _mm_mul_ps(_mm_sub_ps(g, b), inv);
    __m128 hg = _mm_add_ps(_mm_set1_ps(2.f), _mm_mul_ps(_mm_sub_ps(b, r), inv));
    __m128 hb = _mm_add_ps(_mm_set1_ps(4.f), _mm_mul_ps(_mm_sub_ps(r, g), inv));
    __m128 h6 = simd::select(_mm_cmpeq_ps(mx, r), hr, simd::select(_mm_cmpeq_ps(mx, g), hg, hb));
    __m128 h = _mm_add_ps(_mm_mul_ps(h6, _mm_set1_ps(1.f / 6.f)), vdh);
    h = _mm_sub_ps(h, floor_ps(h));
    s = simd::clamp01(_mm_add_ps(s, vds));
    l = simd::clamp01(_mm_add_ps(l, vdl));
    __m128 a = _mm_mul_ps(s, _mm_min_ps(l, _mm_sub_ps(one, l)));
    __m128 h12 = _mm_mul_ps(twelve, h);
    __m128 ch[3];
    const float offs[3] = {0.f, 8.f, 4.f};
    for (int k = 0; k < 3; ++k) {
      __m128 kk = _mm_add_ps(_mm_set1_ps(offs[k]), h12);
      kk = _mm_sub_ps(kk, _mm_and_ps(_mm_cmpge_ps(kk, twelve), twelve));
      __m128 m = _mm_min_ps(_mm_sub_ps(kk, three), _mm_sub_ps(nine, kk));
      m = _mm_max_ps(_mm_min_ps(m, one), _mm_set1_ps(-1.f));
      ch[k] = _mm_sub_ps(l, _mm_mul_ps(a, m));
    }
    _MM_TRANSPOSE4_PS(ch[0], ch[1], ch[2], al);
    _mm_storeu_ps(o + i, ch[0]);
    _mm_storeu_ps(o + i + 4, ch[1]);
    _mm_storeu_ps(o + i + 8, ch[2]);
    _mm_storeu_ps(o + i + 12, al);
  }
#endif
  for (; i < n; i += 4) hsl_pixel(in + i, o + i, dh, ds, dl);
}

void hsl(NodeContext& c) {
  const float dh = 2.f * c.f("hue") - 1.f;
  const float ds = 2.f * c.f("saturation") - 1.f;
  const float dl = 2.f * c.f("luminosity") - 1.f;
  Image& out = c.new_output_uninit(0);
  // A zero (or whole-turn) hue shift with no other change is the identity on clamped RGB.
  const bool identity = ds == 0.f && dl == 0.f && dh == std::floor(dh);
  auto row = [&](const float* __restrict in, float* __restrict o, size_t n) {
    if (!identity) return hsl_row(in, o, n, dh, ds, dl);
#if MM_PIXEL_SSE
    const __m128 am = pixel::simd::alpha_lane();
    for (size_t i = 0; i < n; i += 4) {
      __m128 v = _mm_loadu_ps(in + i);
      _mm_storeu_ps(o + i, pixel::simd::select(am, v, pixel::simd::clamp01(v)));
    }
#else
    for (size_t i = 0; i < n; ++i) o[i] = (i & 3) == 3 ? in[i] : pixel::clamp01(in[i]);
#endif
  };
  per_row(c, c.input("input1"), out, row);
}

// ---------------------------------------------------------------------------------------------
// Gradient map

void gradient_map(NodeContext& c) {
  Gradient keys = c.gradient("gradientrgba");
  const int interp = c.i("interpmode");
  const bool repeat = c.b("addressingrepeat");
  if (interp < 0 || interp > 2)
    c.fail("params.interpmode", "unknown interpolation " + std::to_string(interp) + " (0..2)");
  Image& out = c.new_output_uninit(0);
  const int nc = out.channels();
  const Image* in = c.input("input1");
  const std::vector<float> zeros = pixel::constant_row(in ? 0 : c.width, 0.f);
  if (keys.empty()) {
    // No keys: the gray value itself (as RGB with opaque alpha in color mode).
    parallel_rows(c.pool, c.height, [&](int ya, int yb) {
      std::vector<float> tmp(c.width);
      for (int y = ya; y < yb; ++y) {
        float* __restrict o = out.row(y);
        const float* src = in ? in->row(y) : zeros.data();
        if (nc == 1) {
          pixel::address_row(src, o, c.width, repeat);
          continue;
        }
        pixel::address_row(src, tmp.data(), c.width, repeat);
        for (int x = 0; x < c.width; ++x) {
          float v = tmp[x];
          o[4 * x] = v, o[4 * x + 1] = v, o[4 * x + 2] = v, o[4 * x + 3] = 1.f;
        }
      }
    });
    return;
  }
  std::stable_sort(keys.begin(), keys.end(), [](const GradientKey& a, const GradientKey& b) {
    return a.position < b.position;
  });
  // Per-key output values: RGBA, or the mean of RGB for grayscale output.
  std::vector<std::array<float, 4>> vals(keys.size());
  for (size_t i = 0; i < keys.size(); ++i) {
    const Float4& col = keys[i].color;
    if (nc == 1)
      vals[i] = {(col[0] + col[1] + col[2]) / 3.f, 0.f, 0.f, 0.f};
    else
      vals[i] = {col[0], col[1], col[2], col[3]};
  }
  std::vector<float> lut(static_cast<size_t>(kLutSize) * nc);
  size_t seg = 0;
  for (int k = 0; k < kLutSize; ++k) {
    float v = static_cast<float>(k) / kLutIntervals;
    float* dst = lut.data() + static_cast<size_t>(k) * nc;
    const std::array<float, 4>* a = &vals.front();
    const std::array<float, 4>* b = a;
    float t = 0.f;
    if (v <= keys.front().position) {
    } else if (v >= keys.back().position) {
      a = b = &vals.back();
    } else {
      while (seg + 1 < keys.size() && keys[seg + 1].position <= v) ++seg;
      a = &vals[seg];
      b = &vals[std::min(seg + 1, keys.size() - 1)];
      float span = keys[seg + 1].position - keys[seg].position;
      t = span > 0.f ? (v - keys[seg].position) / span : 1.f;
      if (interp == 1)
        t = t * t * (3.f - 2.f * t);
      else if (interp == 2)
        t = 0.f;
    }
    for (int ch = 0; ch < nc; ++ch) dst[ch] = (*a)[ch] + ((*b)[ch] - (*a)[ch]) * t;
  }
  parallel_rows(c.pool, c.height, [&](int ya, int yb) {
    std::vector<float> tmp(c.width);
    for (int y = ya; y < yb; ++y) {
      const float* src = in ? in->row(y) : zeros.data();
      float* __restrict o = out.row(y);
      pixel::address_row(src, tmp.data(), c.width, repeat);
      const float* __restrict lt = lut.data();
      if (nc == 1) {
        int x = 0;
#if MM_PIXEL_SSE
        const float* four[4] = {lt, lt, lt, lt};
        for (; x + 4 <= c.width; x += 4)
          _mm_storeu_ps(o + x, pixel::simd::lut_read4(four, _mm_loadu_ps(tmp.data() + x)));
#endif
        for (; x < c.width; ++x) o[x] = pixel::lut_read(lt, tmp[x]);
      } else {
        for (int x = 0; x < c.width; ++x) {
          int i;
          float t;
          pixel::lut_locate(tmp[x], i, t);
          const float* l0 = lt + 4 * static_cast<size_t>(i);
#if MM_PIXEL_SSE
          __m128 a = _mm_loadu_ps(l0), b = _mm_loadu_ps(l0 + 4);
          _mm_storeu_ps(o + 4 * x, _mm_add_ps(a, _mm_mul_ps(_mm_sub_ps(b, a), _mm_set1_ps(t))));
#else
          for (int ch = 0; ch < 4; ++ch) o[4 * x + ch] = l0[ch] + (l0[ch + 4] - l0[ch]) * t;
#endif
        }
      }
    }
  });
}

// ---------------------------------------------------------------------------------------------
// Grayscale conversion

void grayscale_conversion(NodeContext& c) {
  const Float4 wt = c.f4("channelsweights");
  const bool flatten = c.b("alphamult");
  const float matte = c.f("mattelevel");
  Image& out = c.new_output_uninit(0);
  const Image* in = c.input("input1");
  const std::vector<float> zeros = pixel::constant_row(in ? 0 : 4 * size_t(c.width), 0.f);
  parallel_rows(c.pool, c.height, [&](int ya, int yb) {
    for (int y = ya; y < yb; ++y) {
      const float* s = in ? in->row(y) : zeros.data();
      float* o = out.row(y);
      int x = 0;
#if MM_PIXEL_SSE
      // Four pixels at a time: transpose to channel vectors, then the weighted sum.
      const __m128 w0 = _mm_set1_ps(wt[0]), w1 = _mm_set1_ps(wt[1]), w2 = _mm_set1_ps(wt[2]),
                   w3 = _mm_set1_ps(wt[3]), vm = _mm_set1_ps(matte), one = _mm_set1_ps(1.f);
      for (; x + 4 <= c.width; x += 4) {
        __m128 r = _mm_loadu_ps(s + 4 * x), g = _mm_loadu_ps(s + 4 * x + 4),
               b = _mm_loadu_ps(s + 4 * x + 8), a = _mm_loadu_ps(s + 4 * x + 12);
        _MM_TRANSPOSE4_PS(r, g, b, a);
        __m128 v = _mm_add_ps(_mm_add_ps(_mm_mul_ps(w0, r), _mm_mul_ps(w1, g)),
                              _mm_add_ps(_mm_mul_ps(w2, b), _mm_mul_ps(w3, a)));
        if (flatten) v = _mm_add_ps(_mm_mul_ps(a, v), _mm_mul_ps(_mm_sub_ps(one, a), vm));
        _mm_storeu_ps(o + x, v);
      }
#endif
      for (; x < c.width; ++x) {
        const float* p = s + 4 * x;
        float g = wt[0] * p[0] + wt[1] * p[1] + wt[2] * p[2] + wt[3] * p[3];
        o[x] = flatten ? p[3] * g + (1.f - p[3]) * matte : g;
      }
    }
  });
}

// ---------------------------------------------------------------------------------------------
// Channel shuffle

void shuffle(NodeContext& c) {
  const char* names[4] = {"channelred", "channelgreen", "channelblue", "channelalpha"};
  const Image* src[2] = {c.input("input1"), c.input("input2")};
  static const float kZero = 0.f;
  // Per output channel: source row base offset (channel) and stride; unconnected reads 0.
  int which[4], chan[4];
  for (int k = 0; k < 4; ++k) {
    int v = c.i(names[k]);
    if (v < 0 || v > 7)
      c.fail(std::string("params.") + names[k],
             "channel index " + std::to_string(v) + " is outside 0..7");
    which[k] = v / 4;
    chan[k] = v % 4;
  }
  Image& out = c.new_output_uninit(0);
  parallel_rows(c.pool, c.height, [&](int ya, int yb) {
    for (int y = ya; y < yb; ++y) {
      const float* base[4];
      int stride[4];
      for (int k = 0; k < 4; ++k) {
        const Image* img = src[which[k]];
        if (!img) {
          base[k] = &kZero;
          stride[k] = 0;
        } else if (img->channels() == 1) {  // gray: its value in every channel
          base[k] = img->row(y);
          stride[k] = 1;
        } else {
          base[k] = img->row(y) + chan[k];
          stride[k] = 4;
        }
      }
      float* o = out.row(y);
      for (int x = 0; x < c.width; ++x)
        for (int k = 0; k < 4; ++k) o[4 * x + k] = base[k][static_cast<size_t>(x) * stride[k]];
    }
  });
}

// ---------------------------------------------------------------------------------------------
// Uniform color and passthrough

void uniform(NodeContext& c) {
  const Float4 col = c.f4("outputcolor");
  Image& out = c.new_output_uninit(0);
  if (out.channels() == 1) {
    std::fill(out.data(), out.data() + out.size(), col[0]);
    return;
  }
  parallel_rows(c.pool, c.height, [&](int ya, int yb) {
    for (int y = ya; y < yb; ++y) {
      float* o = out.row(y);
      for (int x = 0; x < c.width; ++x)
        for (int k = 0; k < 4; ++k) o[4 * x + k] = col[k];
    }
  });
}

void passthrough(NodeContext& c) {
  ImagePtr in = c.input_ref(0);
  if (!in) {
    c.new_output(0);  // transparent black
    return;
  }
  c.set_output(0, std::move(in));
}

}  // namespace

void register_pixel_adjust_nodes(NodeRegistry& r) {
  r.add("levels", levels);
  r.add("curve", curve);
  r.add("hsl", hsl);
  r.add("gradient", gradient_map);
  r.add("grayscaleconversion", grayscale_conversion);
  r.add("shuffle", shuffle);
  r.add("uniform", uniform);
  r.add("passthrough", passthrough);
}

}  // namespace mm
