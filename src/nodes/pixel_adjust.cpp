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
  bool invert = false;
  float lo = 0.f, scale = 1.f;  // t = (x - lo) * scale
  float out_lo = 0.f, out_range = 1.f;
  bool clamp = true;
  float gamma = 1.f;
  std::vector<float> lut;  // t -> t^gamma over [0, 1]; empty when gamma is 1
};

LevelsChannel levels_channel(float in_lo, float in_mid, float in_hi, float out_lo, float out_hi,
                             bool clamp) {
  LevelsChannel ch;
  ch.invert = in_lo > in_hi;
  float lo = ch.invert ? 1.f - in_lo : in_lo;
  float hi = ch.invert ? 1.f - in_hi : in_hi;
  hi = std::max(hi, lo + 1e-4f);
  ch.lo = lo;
  ch.scale = 1.f / (hi - lo);
  ch.out_lo = out_lo;
  ch.out_range = out_hi - out_lo;
  ch.clamp = clamp;
  float g = std::min(1.f + 8.f * std::fabs(2.f * in_mid - 1.f), 9.f);
  ch.gamma = in_mid < 0.5f ? 1.f / g : g;
  if (ch.gamma != 1.f) {
    ch.lut.resize(kLutSize);
    for (int k = 0; k < kLutSize; ++k)
      ch.lut[k] = static_cast<float>(std::pow(static_cast<double>(k) / kLutIntervals, ch.gamma));
  }
  return ch;
}

inline float levels_apply(const LevelsChannel& ch, float x) {
  if (ch.invert) x = 1.f - x;
  float t = (x - ch.lo) * ch.scale;
  if (ch.clamp || (t >= 0.f && t <= 1.f)) {
    t = t > 0.f ? (t < 1.f ? t : 1.f) : 0.f;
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
  for (int k = 0; k < nc; ++k) chs[k] = levels_channel(il[k], im[k], ih[k], ol[k], oh[k], clamp);
  per_row(c, c.input("input1"), out, [&](const float* in, float* o, size_t n) {
    if (nc == 1) {
      for (size_t i = 0; i < n; ++i) o[i] = levels_apply(chs[0], in[i]);
    } else {
      for (size_t i = 0; i < n; i += 4)
        for (int k = 0; k < 4; ++k) o[i + k] = levels_apply(chs[k], in[i + k]);
    }
  });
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
  const Image* in = c.input("input1");
  per_row(c, in, out, [&](const float* src, float* o, size_t n) {
    if (nc == 1) {
      const auto& t = tabs[0];
      if (t.empty()) {
        for (size_t i = 0; i < n; ++i) o[i] = pixel::address(src[i], repeat);
      } else {
        for (size_t i = 0; i < n; ++i)
          o[i] = pixel::lut_read(t.data(), pixel::address(src[i], repeat));
      }
      return;
    }
    for (size_t i = 0; i < n; i += 4)
      for (int k = 0; k < 4; ++k) {
        float v = pixel::address(src[i + k], repeat);
        o[i + k] = tabs[k].empty() ? v : pixel::lut_read(tabs[k].data(), v);
      }
  });
}

// ---------------------------------------------------------------------------------------------
// HSL

void hsl(NodeContext& c) {
  const float dh = 2.f * c.f("hue") - 1.f;
  const float ds = 2.f * c.f("saturation") - 1.f;
  const float dl = 2.f * c.f("luminosity") - 1.f;
  Image& out = c.new_output_uninit(0);
  per_row(c, c.input("input1"), out, [&](const float* in, float* o, size_t n) {
    for (size_t i = 0; i < n; i += 4) {
      float r = std::clamp(in[i], 0.f, 1.f), g = std::clamp(in[i + 1], 0.f, 1.f),
            b = std::clamp(in[i + 2], 0.f, 1.f);
      float mx = std::max(r, std::max(g, b)), mn = std::min(r, std::min(g, b));
      float d = mx - mn;
      float l = 0.5f * (mx + mn);
      float den = 1.f - std::fabs(2.f * l - 1.f);
      float s = (d > 0.f && den > 0.f) ? d / den : 0.f;
      // Hue in sixths of a turn, then in turns.
      float h6 = 0.f;
      if (d > 0.f) {
        float inv = 1.f / d;
        h6 = mx == r ? (g - b) * inv : (mx == g ? 2.f + (b - r) * inv : 4.f + (r - g) * inv);
      }
      float h = h6 * (1.f / 6.f) + dh;
      h -= std::floor(h);
      s = std::clamp(s + ds, 0.f, 1.f);
      l = std::clamp(l + dl, 0.f, 1.f);
      // HSL -> RGB: f(n) = l - a * clamp(min(k - 3, 9 - k), -1, 1), k = (n + 12 h) mod 12.
      float a = s * std::min(l, 1.f - l);
      float h12 = 12.f * h;
      for (int k = 0; k < 3; ++k) {
        float kk = static_cast<float>((k == 0) ? 0 : (k == 1 ? 8 : 4)) + h12;
        kk -= 12.f * std::floor(kk * (1.f / 12.f));
        float m = std::clamp(std::min(kk - 3.f, 9.f - kk), -1.f, 1.f);
        o[i + k] = l - a * m;
      }
      o[i + 3] = in[i + 3];
    }
  });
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
  if (keys.empty()) {
    // No keys: the gray value itself (as RGB with opaque alpha in color mode).
    parallel_rows(c.pool, c.height, [&](int ya, int yb) {
      for (int y = ya; y < yb; ++y) {
        float* o = out.row(y);
        for (int x = 0; x < c.width; ++x) {
          float v = in ? pixel::address(in->row(y)[x], repeat) : 0.f;
          if (nc == 1) {
            o[x] = v;
          } else {
            o[4 * x] = o[4 * x + 1] = o[4 * x + 2] = v;
            o[4 * x + 3] = 1.f;
          }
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
  const std::vector<float> zeros = pixel::constant_row(in ? 0 : c.width, 0.f);
  parallel_rows(c.pool, c.height, [&](int ya, int yb) {
    for (int y = ya; y < yb; ++y) {
      const float* src = in ? in->row(y) : zeros.data();
      float* o = out.row(y);
      if (nc == 1) {
        for (int x = 0; x < c.width; ++x)
          o[x] = pixel::lut_read(lut.data(), pixel::address(src[x], repeat));
      } else {
        for (int x = 0; x < c.width; ++x) {
          int i;
          float t;
          pixel::lut_locate(pixel::address(src[x], repeat), i, t);
          const float* l0 = lut.data() + 4 * static_cast<size_t>(i);
          for (int ch = 0; ch < 4; ++ch) o[4 * x + ch] = l0[ch] + (l0[ch + 4] - l0[ch]) * t;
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
      for (int x = 0; x < c.width; ++x) {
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

MM_REGISTER_NODE("levels", levels);
MM_REGISTER_NODE("curve", curve);
MM_REGISTER_NODE("hsl", hsl);
MM_REGISTER_NODE("gradient", gradient_map);
MM_REGISTER_NODE("grayscaleconversion", grayscale_conversion);
MM_REGISTER_NODE("shuffle", shuffle);
MM_REGISTER_NODE("uniform", uniform);
MM_REGISTER_NODE("passthrough", passthrough);

}  // namespace mm
