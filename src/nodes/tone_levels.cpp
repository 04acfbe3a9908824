// Levels from an image's own range: Min Max, the newer Quantize Grayscale (quantize_2.sbs:
// steps, offset, slope) and the newer Auto Levels (Quality). Substance's graphs are not public:
// each implements what its parameters promise (see the catalog notes).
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

void register_tone_levels_nodes(NodeRegistry& r) {
  r.add("min_max", min_max);
  r.add("quantize_grayscale_2", quantize_grayscale_2);
  r.add("auto_levels_2", auto_levels_2);
}

}  // namespace mm
