// Tone library nodes: per-pixel adjustments of gray and color images (invert, histogram tools,
// auto levels, clamp, pow, quantize, contrast/luminosity, channel mixer, colour keying and
// replacement, grayscale conversion, colour-space and alpha conversions). Colour variants work
// on RGB and keep alpha unless a parameter says otherwise.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/tone_common.h"

namespace mm {
namespace {

using tone::clamp01;

// ---------------------------------------------------------------------------------------------
// Invert

void invert_grayscale(NodeContext& c) {
  if (!c.b("invert")) {
    tone::map_gray(c, 0, 0, [](float v) { return v; });
    return;
  }
  tone::map_gray(c, 0, 0, [](float v) { return 1.f - v; });
}

void invert_color(NodeContext& c) {
  const bool on = c.b("invert");
  tone::map_color(c, 0, 0, [on](const float* s, float* d) {
    for (int k = 0; k < 3; ++k) d[k] = on ? 1.f - s[k] : s[k];
    d[3] = s[3];
  });
}

// ---------------------------------------------------------------------------------------------
// Histogram tools (gray)

// Output range squeezed around `position`: range 1 keeps the image, range 0 gives flat position.
void histogram_range(NodeContext& c) {
  const float range = clamp01(c.f("range")), pos = clamp01(c.f("position"));
  const float lo = 1.f - std::min(range * 0.5f + 1.f - pos, 2.f * (1.f - pos));
  const float hi = std::min(range * 0.5f + pos, 2.f * pos);
  tone::map_gray(c, 0, 0, [lo, hi](float v) { return lo + (hi - lo) * clamp01(v); });
}

// Levels window [lo, hi] derived from Position and Contrast; a zero-width window is a step.
void histogram_scan(NodeContext& c) {
  const float pos = clamp01(c.f("Position")), contrast = clamp01(c.f("Contrast"));
  const float p = c.b("Invert_Position") ? pos : 1.f - pos;
  const float a = std::max(2.f * p - 1.f, 0.f), b = std::min(2.f * p, 1.f);
  const float t = clamp01(contrast * 0.5f);
  const float lo = a + (b - a) * t, hi = b + (a - b) * t;
  if (hi - lo <= 1e-6f) {
    tone::map_gray(c, 0, 0, [lo](float v) { return v >= lo ? 1.f : 0.f; });
    return;
  }
  const float inv = 1.f / (hi - lo);
  tone::map_gray(c, 0, 0, [lo, inv](float v) { return clamp01((v - lo) * inv); });
}

// Cyclic offset of the values: v - position, wrapped into [0, 1] (position 0 is the identity).
void histogram_shift(NodeContext& c) {
  const float pos = clamp01(c.f("position"));
  tone::map_gray(c, 0, 0, [pos](float v) {
    v = clamp01(v);
    return v >= pos ? v - pos : v - pos + 1.f;
  });
}

// A band of values around `position`: 1 inside, fading to 0 at `range` from it; contrast moves
// the fade towards the band's edge.
void histogram_select(NodeContext& c) {
  const float pos = clamp01(c.f("position")), range = clamp01(c.f("range"));
  const float contrast = clamp01(c.f("constrast"));
  if (range <= 0.f) {
    tone::map_gray(c, 0, 0,
                   [pos](float v) { return std::abs(clamp01(v) - pos) <= 1e-6f ? 1.f : 0.f; });
    return;
  }
  const float fade = std::max(range * (1.f - contrast), 1e-4f);
  const float inner = range - fade;
  tone::map_gray(c, 0, 0, [=](float v) {
    const float d = std::abs(clamp01(v) - pos);
    return clamp01(1.f - (d - inner) / fade);
  });
}

// (v - min) / (max - min) over the whole image.
void auto_levels(NodeContext& c) {
  const Image* in = c.inputs[0];
  if (!in) {
    c.new_output(0);
    return;
  }
  const int h = c.height, w = c.width;
  std::vector<float> lo(static_cast<size_t>(h)), hi(static_cast<size_t>(h));
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* s = in->row(y);
      float a = s[0], b = s[0];
      for (int x = 1; x < w; ++x) {
        a = std::min(a, s[x]);
        b = std::max(b, s[x]);
      }
      lo[y] = a;
      hi[y] = b;
    }
  });
  const float mn = *std::min_element(lo.begin(), lo.end());
  const float mx = *std::max_element(hi.begin(), hi.end());
  if (mx - mn <= 1e-6f) {
    // Nothing to stretch: a flat image below mid-gray becomes white, otherwise black (the
    // behaviour of the graph's division guard as reproduced by diffmat).
    const float v = mn < 0.5f ? 1.f : 0.f;
    tone::map_gray(c, 0, 0, [v](float) { return v; });
    return;
  }
  const float inv = 1.f / (mx - mn);
  tone::map_gray(c, 0, 0, [mn, inv](float v) { return (v - mn) * inv; });
}

// ---------------------------------------------------------------------------------------------
// Clamp, pow, quantize, contrast/luminosity

void clamp_grayscale(NodeContext& c) {
  const float lo = c.f("min"), hi = c.f("max");
  tone::map_gray(c, 0, 0, [lo, hi](float v) { return std::min(std::max(v, lo), hi); });
}

void clamp_color(NodeContext& c) {
  const float lo = c.f("min"), hi = c.f("max");
  const bool alpha = c.b("apply_to_alpha");
  tone::map_color(c, 0, 0, [=](const float* s, float* d) {
    for (int k = 0; k < 3; ++k) d[k] = std::min(std::max(s[k], lo), hi);
    d[3] = alpha ? std::min(std::max(s[3], lo), hi) : s[3];
  });
}

// The graph is a Levels gamma: exact for exponents in [1/9, 9], saturating outside.
float pow_exponent(const NodeContext& c) {
  const float e = c.f("exponent");
  if (!(e >= 0.f))
    c.fail("params.exponent", "exponent must be 0 or more, got " + std::to_string(e));
  return std::clamp(e, 1.f / 9.f, 9.f);
}

void pow_grayscale(NodeContext& c) {
  const float e = pow_exponent(c);
  tone::map_gray(c, 0, 0, [e](float v) { return std::pow(clamp01(v), e); });
}

void pow_color(NodeContext& c) {
  const float e = pow_exponent(c);
  tone::map_color(c, 0, 0, [e](const float* s, float* d) {
    for (int k = 0; k < 3; ++k) d[k] = std::pow(clamp01(s[k]), e);
    d[3] = s[3];
  });
}

int levels_param(const NodeContext& c, const char* name) {
  const int n = c.i(name);
  if (n < 2 || n > 256)
    c.fail(std::string("params.") + name,
           std::string(name) + " must be between 2 and 256 levels, got " + std::to_string(n));
  return n;
}

// N evenly spaced levels from 0 to 1, each value rounded to the nearest.
inline float quantize_value(float v, float steps) {
  return std::floor(clamp01(v) * steps + 0.5f) / steps;
}

void quantize_grayscale(NodeContext& c) {
  const float steps = static_cast<float>(levels_param(c, "Quantize") - 1);
  tone::map_gray(c, 0, 0, [steps](float v) { return quantize_value(v, steps); });
}

void quantize_color(NodeContext& c) {
  const std::array<float, 4> steps = {static_cast<float>(levels_param(c, "Quantize_R") - 1),
                                      static_cast<float>(levels_param(c, "Quantize_G") - 1),
                                      static_cast<float>(levels_param(c, "Quantize_B") - 1),
                                      static_cast<float>(levels_param(c, "Quantize_A") - 1)};
  tone::map_color(c, 0, 0, [steps](const float* s, float* d) {
    for (int k = 0; k < 4; ++k) d[k] = quantize_value(s[k], steps[k]);
  });
}

// Slope around mid-gray: Contrast -1 flattens to 0.5, +1 is a hard threshold; Luminosity adds.
struct ContrastLum {
  float k, add;
  float operator()(float v) const { return clamp01((v - 0.5f) * k + 0.5f + add); }
};
ContrastLum contrast_lum(const NodeContext& c) {
  const float ct = std::clamp(c.f("Contrast"), -1.f, 1.f);
  const float k = ct >= 0.f ? 1.f / std::max(1.f - ct, 1e-4f) : 1.f + ct;
  return {k, std::clamp(c.f("Luminosity"), -1.f, 1.f)};
}

void contrast_luminosity_grayscale(NodeContext& c) {
  tone::map_gray(c, 0, 0, contrast_lum(c));
}

void contrast_luminosity_color(NodeContext& c) {
  const ContrastLum f = contrast_lum(c);
  tone::map_color(c, 0, 0, [f](const float* s, float* d) {
    for (int k = 0; k < 3; ++k) d[k] = f(s[k]);
    d[3] = s[3];
  });
}

// ---------------------------------------------------------------------------------------------
// Channel mixer, chrominance, grayscale conversion

void channel_mixer(NodeContext& c) {
  const char* names[3] = {"red_channel", "green_channel", "blue_channel"};
  std::array<Float4, 3> m;
  for (int k = 0; k < 3; ++k) {
    Float4 v = c.f4(names[k]);
    for (int j = 0; j < 4; ++j) m[k][j] = v[j] / 100.f;  // percentages
  }
  if (c.b("monochrome")) m[1] = m[2] = m[0];
  tone::map_color(c, 0, 0, [m](const float* s, float* d) {
    for (int k = 0; k < 3; ++k)
      d[k] = clamp01(m[k][0] * s[0] + m[k][1] * s[1] + m[k][2] * s[2] + m[k][3]);
    d[3] = s[3];
  });
}

void chrominance_extract(NodeContext& c) {
  tone::map_color(c, 0, 0, [](const float* s, float* d) {
    const float y = tone::luma(s[0], s[1], s[2]);
    for (int k = 0; k < 3; ++k) d[k] = clamp01(s[k] - y + 0.5f);
    d[3] = s[3];
  });
}

void grayscale_conversion_advanced(NodeContext& c) {
  const int type = c.i("grayscale_type");
  if (type < 0 || type > 4)
    c.fail("params.grayscale_type", "unknown grayscale type " + std::to_string(type) + " (0..4)");
  const Image* in = c.inputs[0];
  Image& out = c.new_output_uninit(0);
  const size_t n = static_cast<size_t>(c.width);
  const std::vector<float> zeros = tone::const_row(!in, 4 * n, 0.f);
  parallel_rows(c.pool, c.height, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* s = in ? in->row(y) : zeros.data();
      float* d = out.row(y);
      for (size_t x = 0; x < n; ++x) {
        const float r = s[4 * x], g = s[4 * x + 1], b = s[4 * x + 2];
        const float mx = std::max(r, std::max(g, b)), mn = std::min(r, std::min(g, b));
        switch (type) {
          case 0:
            d[x] = 0.5f * (mx + mn);
            break;  // desaturation (HSL lightness)
          case 1:
            d[x] = tone::luma(r, g, b);
            break;
          case 2:
            d[x] = (r + g + b) / 3.f;
            break;
          case 3:
            d[x] = mx;
            break;
          default:
            d[x] = mn;
            break;
        }
      }
    }
  });
}

// ---------------------------------------------------------------------------------------------
// Colour keying and replacement

void color_to_mask(NodeContext& c) {
  const int keying = c.i("keying_type");
  if (keying < 0 || keying > 2)
    c.fail("params.keying_type", "unknown keying type " + std::to_string(keying) + " (0..2)");
  const Float3 key = c.f3("color");
  const float range = std::max(c.f("mask_range"), 0.f);
  const float soft = std::max(c.f("mask_softness"), 0.f);
  const bool flatten = c.b("flatten_alpha");
  const float ky = tone::luma(key[0], key[1], key[2]);
  const Image* in = c.inputs[0];
  Image& out = c.new_output_uninit(0);
  const size_t n = static_cast<size_t>(c.width);
  const std::vector<float> zeros = tone::const_row(!in, 4 * n, 0.f);
  parallel_rows(c.pool, c.height, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* s = in ? in->row(y) : zeros.data();
      float* d = out.row(y);
      for (size_t x = 0; x < n; ++x) {
        const float* p = s + 4 * x;
        float dist;
        if (keying == 2) {
          dist = std::abs(tone::luma(p[0], p[1], p[2]) - ky);
        } else {
          // RGB distance, or the distance of the colours with their luminance removed.
          const float py = keying == 1 ? tone::luma(p[0], p[1], p[2]) : 0.f;
          const float qy = keying == 1 ? ky : 0.f;
          float s2 = 0.f;
          for (int k = 0; k < 3; ++k) {
            const float e = (p[k] - py) - (key[k] - qy);
            s2 += e * e;
          }
          dist = std::sqrt(s2 / 3.f);  // 1 between black and white
        }
        float m = soft > 0.f ? clamp01(1.f - (dist - range) / soft) : (dist <= range ? 1.f : 0.f);
        d[x] = flatten ? m * clamp01(p[3]) : m;
      }
    }
  });
}

// RGB <-> HSL (hue in turns).
inline void rgb_to_hsl(const float* c, float& h, float& s, float& l) {
  const float mx = std::max(c[0], std::max(c[1], c[2])), mn = std::min(c[0], std::min(c[1], c[2]));
  l = 0.5f * (mx + mn);
  const float dlt = mx - mn;
  if (dlt <= 1e-7f) {
    h = s = 0.f;
    return;
  }
  s = l < 0.5f ? dlt / (mx + mn) : dlt / std::max(2.f - mx - mn, 1e-7f);
  if (mx == c[0])
    h = (c[1] - c[2]) / dlt;
  else if (mx == c[1])
    h = 2.f + (c[2] - c[0]) / dlt;
  else
    h = 4.f + (c[0] - c[1]) / dlt;
  h /= 6.f;
  h -= std::floor(h);
}

inline void hsl_to_rgb(float h, float s, float l, float* out) {
  const float q = l < 0.5f ? l * (1.f + s) : l + s - l * s;
  const float p = 2.f * l - q;
  for (int k = 0; k < 3; ++k) {
    float t = h + (1.f - static_cast<float>(k)) / 3.f;
    t -= std::floor(t);
    float v;
    if (t < 1.f / 6.f)
      v = p + (q - p) * 6.f * t;
    else if (t < 0.5f)
      v = q;
    else if (t < 2.f / 3.f)
      v = p + (q - p) * (2.f / 3.f - t) * 6.f;
    else
      v = p;
    out[k] = v;
  }
}

// Moves every colour by the HSL difference between the target and the source colour (a hue
// rotation plus saturation and lightness offsets), so the source becomes the target.
void replace_color(NodeContext& c) {
  const Float3 src = c.f3("SourceColor"), dst = c.f3("TargetColor");
  float hs, ss, ls, ht, st, lt;
  rgb_to_hsl(src.data(), hs, ss, ls);
  rgb_to_hsl(dst.data(), ht, st, lt);
  const float dh = ht - hs, ds = st - ss, dl = lt - ls;
  tone::map_color(c, 0, 0, [=](const float* s, float* d) {
    float h, sat, l;
    float rgb[3] = {clamp01(s[0]), clamp01(s[1]), clamp01(s[2])};
    rgb_to_hsl(rgb, h, sat, l);
    h += dh;
    h -= std::floor(h);
    hsl_to_rgb(h, clamp01(sat + ds), clamp01(l + dl), d);
    d[3] = s[3];
  });
}

// Colours within SourceRange (RGB distance, 1 = black to white) of the source colour are moved
// towards the target by the source-to-target offset, fully at the source colour and fading
// linearly to nothing at the range; threshold scales the move.
void replace_color_range(NodeContext& c) {
  const Float3 src = c.f3("SourceColor"), dst = c.f3("TargetColor");
  const float range = std::max(c.f("SourceRange"), 1e-4f);
  const float strength = clamp01(c.f("threshold"));
  tone::map_color(c, 0, 0, [=](const float* s, float* d) {
    float s2 = 0.f;
    for (int k = 0; k < 3; ++k) s2 += (s[k] - src[k]) * (s[k] - src[k]);
    const float w = clamp01(1.f - std::sqrt(s2 / 3.f) / range) * strength;
    for (int k = 0; k < 3; ++k) d[k] = clamp01(s[k] + (dst[k] - src[k]) * w);
    d[3] = s[3];
  });
}

// ---------------------------------------------------------------------------------------------
// Colour-space and alpha conversions

template <float (*F)(float)>
void convert_gray(NodeContext& c) {
  tone::map_gray(c, 0, 0, [](float v) { return F(v); });
}
template <float (*F)(float)>
void convert_color(NodeContext& c) {
  tone::map_color(c, 0, 0, [](const float* s, float* d) {
    for (int k = 0; k < 3; ++k) d[k] = F(s[k]);
    d[3] = s[3];
  });
}

// The older Convert to Linear / to sRGB graphs use a plain 2.2 power curve.
float gamma_to_linear(float v) {
  return std::pow(std::max(v, 0.f), 2.2f);
}
float linear_to_gamma(float v) {
  return std::pow(std::max(v, 0.f), 1.f / 2.2f);
}
float srgb_decode(float v) {
  return tone::srgb_to_linear(v);
}
float srgb_encode(float v) {
  return tone::linear_to_srgb(v);
}

void straight_to_premult(NodeContext& c) {
  tone::map_color(c, 0, 0, [](const float* s, float* d) {
    for (int k = 0; k < 3; ++k) d[k] = s[k] * s[3];
    d[3] = s[3];
  });
}

void premult_to_straight(NodeContext& c) {
  tone::map_color(c, 0, 0, [](const float* s, float* d) {
    const float inv = s[3] > 1e-6f ? 1.f / s[3] : 0.f;
    for (int k = 0; k < 3; ++k) d[k] = clamp01(s[k] * inv);
    d[3] = s[3];
  });
}

}  // namespace

void register_tone_adjust_nodes(NodeRegistry& r) {
  r.add("invert_grayscale", invert_grayscale);
  r.add("invert", invert_color);
  r.add("histogram_range", histogram_range);
  r.add("histogram_scan", histogram_scan);
  r.add("histogram_shift", histogram_shift);
  r.add("histogram_select", histogram_select);
  r.add("auto_levels", auto_levels);
  r.add("clamp", clamp_color);
  r.add("clamp_grayscale", clamp_grayscale);
  r.add("pow", pow_color);
  r.add("pow_grayscale", pow_grayscale);
  r.add("quantize", quantize_color);
  r.add("quantize_grayscale", quantize_grayscale);
  r.add("contrast_luminosity", contrast_luminosity_color);
  r.add("contrast_luminosity_grayscale", contrast_luminosity_grayscale);
  r.add("channel_mixer", channel_mixer);
  r.add("chrominance_extract", chrominance_extract);
  r.add("grayscale_conversion_advanced", grayscale_conversion_advanced);
  r.add("color_to_mask", color_to_mask);
  r.add("replace_color", replace_color);
  r.add("replace_color_range", replace_color_range);
  r.add("straight_to_premult", straight_to_premult);
  r.add("premult_to_straight", premult_to_straight);
  r.add("convert_to_linear", convert_color<gamma_to_linear>);
  r.add("convert_to_linear_grayscale", convert_gray<gamma_to_linear>);
  r.add("convert_to_srgb", convert_color<linear_to_gamma>);
  r.add("convert_to_srgb_grayscale", convert_gray<linear_to_gamma>);
  r.add("srgb_to_linear_srgb", convert_color<srgb_decode>);
  r.add("srgb_to_linear_srgb_grayscale", convert_gray<srgb_decode>);
  r.add("linear_srgb_to_srgb", convert_color<srgb_encode>);
  r.add("linear_srgb_to_srgb_grayscale", convert_gray<srgb_encode>);
}

}  // namespace mm
