// Library blurs: Blur HQ, Anisotropic Blur, Highpass, Luminance Highpass, Slope Blur and
// Non-uniform Blur (grayscale and colour variants share one implementation each).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/filter_common.h"

namespace mm {
namespace {

using libf::finite_param;

// Pixels of the image per "pixel at 256 px" (the atomic nodes' distance unit).
double px(const NodeContext& c) {
  return spatial::pixel_scale(c);
}

void blur_hq(NodeContext& c) {
  Image zero;
  const Image& in = libf::input_or_black(c, 0, zero, c.output_channels[0]);
  const float intensity = finite_param(c, "Intensity");
  if (intensity < 0.f) c.fail("params.Intensity", "Intensity must be >= 0");
  const double r = 0.66 * intensity * px(c);
  if (r <= 0.5) {
    spatial::pass_through(c, 0, in);
    return;
  }
  c.set_output(0, std::make_shared<Image>(libf::blur_hq(in, r, c.b("Quality"), c.pool)));
}

// Two (three with Quality) directional passes along Angle at full Intensity and as many across
// it at Intensity x (1 - Anisotropy): a Gaussian-like ellipse elongated along Angle.
void anisotropic_blur(NodeContext& c) {
  Image zero;
  const Image& in = libf::input_or_black(c, 0, zero, c.output_channels[0]);
  const float intensity = finite_param(c, "Intensity");
  const float aniso = libf::clamp01(finite_param(c, "Anisotropy"));
  const float angle = finite_param(c, "Angle");
  if (intensity < 0.f) c.fail("params.Intensity", "Intensity must be >= 0");
  const double along = 0.66 * intensity * px(c);
  const double across = along * (1.0 - aniso);
  if (along <= 0.5) {
    spatial::pass_through(c, 0, in);
    return;
  }
  const int passes = c.b("Quality") ? 3 : 2;
  // Repeated boxes of half-width r / sqrt(passes) keep the spread of one box of r.
  const double k = 1.0 / std::sqrt(static_cast<double>(passes));
  Image t = in;
  for (int p = 0; p < passes; ++p) {
    t = spatial::directional_blur(t, along * k, angle, c.pool);
    t = spatial::directional_blur(t, across * k, angle + 0.25, c.pool);
  }
  c.set_output(0, std::make_shared<Image>(std::move(t)));
}

// out = clamp(x - box_blur(x, Radius) + 0.5) on the colour channels; alpha passes through.
void highpass(NodeContext& c) {
  Image zero;
  const Image& in = libf::input_or_black(c, 0, zero, c.output_channels[0]);
  const float radius = finite_param(c, "Radius");
  if (radius < 0.f) c.fail("params.Radius", "Radius must be >= 0");
  const Image blurred = libf::box_blur(in, radius * px(c), c.pool);
  Image& out = c.new_output_uninit(0);
  const int ch = in.channels();
  const float* s = in.data();
  const float* b = blurred.data();
  float* o = out.data();
  parallel_rows(c.pool, c.height, [&](int y0, int y1) {
    for (size_t i = static_cast<size_t>(y0) * c.width; i < static_cast<size_t>(y1) * c.width; ++i)
      for (int k = 0; k < ch; ++k) {
        const size_t j = i * ch + k;
        o[j] = (ch == 4 && k == 3) ? s[j] : libf::clamp01(s[j] - b[j] + 0.5f);
      }
  });
}

// Highpass of the luma only: every colour channel is shifted by 0.5 - blur(luma), which
// removes the large-scale luminance changes and keeps the local colour.
void luminance_highpass(NodeContext& c) {
  Image zero;
  const Image& in = libf::input_or_black(c, 0, zero, 4);
  const float radius = finite_param(c, "Radius");
  if (radius < 0.f) c.fail("params.Radius", "Radius must be >= 0");
  const Image blurred = libf::box_blur(libf::gray_of(in, -1), radius * px(c), c.pool);
  Image& out = c.new_output_uninit(0);
  const float* s = in.data();
  const float* b = blurred.data();
  float* o = out.data();
  parallel_rows(c.pool, c.height, [&](int y0, int y1) {
    for (size_t i = static_cast<size_t>(y0) * c.width; i < static_cast<size_t>(y1) * c.width; ++i) {
      const float shift = 0.5f - b[i];
      for (int k = 0; k < 3; ++k) o[4 * i + k] = libf::clamp01(s[4 * i + k] + shift);
      o[4 * i + 3] = s[4 * i + 3];
    }
  });
}

// Slope Blur: the source is advected along the backward-difference gradient of Effect, one
// step of Intensity / Samples (atomic Warp units) at a time; the Samples warped copies are
// combined by their mean, min or max. Enum values: blur/max/min as stored by the two graph
// versions (`blur_mode` is the stored value meaning blur).
template <int C>
void slope_blur_impl(NodeContext& c, const Image& in, int mode, int blur_mode) {
  const Image* effect = c.inputs[1];
  const float intensity = finite_param(c, "Intensity");
  const int samples = libf::int_param(c, "Samples", 1, 64);
  if (mode != blur_mode && mode != 5 && mode != 6)
    c.fail("params.mode",
           "mode must be blur, max or min, got stored value " + std::to_string(mode));
  if (!effect || intensity == 0.f) {
    spatial::pass_through(c, 0, in);
    return;
  }
  const int w = c.width, h = c.height;
  // Per-step displacement in pixels: the atomic Warp's intensity / 256 x N^2 x delta.
  const float kx = static_cast<float>(intensity / samples / 256.0 * w * w);
  const float ky = static_cast<float>(intensity / samples / 256.0 * h * h);
  // Every step samples the previous step's image at the same positions: the bilinear taps
  // (corner index, wrap flags, weights, as libf::tap_wrap computes them) are resolved once, and
  // each step is then a plain gather. With a strong or noisy Effect the positions scatter over
  // the whole image, so the steps are bound by memory latency; the floor, clamp and modulo of
  // the taps would otherwise be paid Samples times per pixel.
  // The tap arrays are pixel buffers from the image pool, uninitialized: fresh zero-filled
  // vectors cost a page fault per 4 KB and a serial zeroing pass on every call, which took about
  // half the node's time (and more at 2048², where the two threads' faults contend). The packed
  // corners are stored in a float buffer as raw 32-bit words (memcpy, no float conversion).
  const size_t n = static_cast<size_t>(w) * h;
  MM_INTERNAL_ASSERT(n < (size_t{1} << 30));  // packed corner indices (sizes stop at 8192²)
  Image corner_buf = Image::uninitialized(w, h, 1), fxw_buf = Image::uninitialized(w, h, 1),
        fyw_buf = Image::uninitialized(w, h, 1);
  static_assert(sizeof(uint32_t) == sizeof(float));
  float* corner = corner_buf.data();
  float* fxw = fxw_buf.data();
  float* fyw = fyw_buf.data();
  constexpr uint32_t kWrapX = 1u << 30, kWrapY = 1u << 31, kIndex = kWrapX - 1;
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* g = effect->row(y);
      const float* gu = effect->row(wrap_index(y - 1, h));
      for (int x = 0; x < w; ++x) {
        const size_t i = static_cast<size_t>(y) * w + x;
        const float fx = x + (g[x] - g[x == 0 ? w - 1 : x - 1]) * kx;
        const float fy = y + (g[x] - gu[x]) * ky;
        const float flx = std::floor(fx), fly = std::floor(fy);
        int tx0 = static_cast<int>(std::clamp(flx, -1e8f, 1e8f));
        int ty0 = static_cast<int>(std::clamp(fly, -1e8f, 1e8f));
        tx0 = tx0 >= 0 && tx0 < w ? tx0 : wrap_index(tx0, w);
        ty0 = ty0 >= 0 && ty0 < h ? ty0 : wrap_index(ty0, h);
        const uint32_t q = static_cast<uint32_t>(static_cast<size_t>(ty0) * w + tx0) |
                           (tx0 + 1 == w ? kWrapX : 0u) | (ty0 + 1 == h ? kWrapY : 0u);
        std::memcpy(corner + i, &q, sizeof q);
        fxw[i] = fx - flx;
        fyw[i] = fy - fly;
      }
    }
  });
  const int64_t wrap_x = 1 - static_cast<int64_t>(w);
  const int64_t wrap_y = (1 - static_cast<int64_t>(h)) * w;
  const float inv = mode == blur_mode ? 1.f / static_cast<float>(samples) : 1.f;
  Image acc = Image::uninitialized(w, h, C);
  // Steps ping-pong between two buffers; the first reads the source itself.
  Image bufs[2];
  if (samples > 1) bufs[0] = Image::uninitialized(w, h, C);
  if (samples > 2) bufs[1] = Image::uninitialized(w, h, C);
  for (int s = 0; s < samples; ++s) {
    const float* src = s == 0 ? in.data() : bufs[(s - 1) & 1].data();
    // The last step's warped image is only accumulated.
    float* dst = s + 1 < samples ? bufs[s & 1].data() : nullptr;
    const bool last = s + 1 == samples;
    parallel_rows(c.pool, h, [&](int y0, int y1) {
      for (size_t i = static_cast<size_t>(y0) * w; i < static_cast<size_t>(y1) * w; ++i) {
        uint32_t q;
        std::memcpy(&q, corner + i, sizeof q);
        const int64_t i00 = q & kIndex;
        const int64_t ox = (q & kWrapX) ? wrap_x : 1, oy = (q & kWrapY) ? wrap_y : w;
        const float* p00 = src + i00 * C;
        const float* p10 = src + (i00 + ox) * C;
        const float* p01 = src + (i00 + oy) * C;
        const float* p11 = src + (i00 + oy + ox) * C;
        const float tx = fxw[i], ty = fyw[i];
        float* a = acc.data() + i * C;
        for (int k = 0; k < C; ++k) {
          const float top = p00[k] + (p10[k] - p00[k]) * tx;
          const float bot = p01[k] + (p11[k] - p01[k]) * tx;
          const float v = top + (bot - top) * ty;
          if (dst) dst[i * C + k] = v;
          float t;
          if (s == 0)
            t = v;
          else if (mode == 5)
            t = std::max(a[k], v);
          else if (mode == 6)
            t = std::min(a[k], v);
          else
            t = a[k] + v;
          // The mean's division folded into the last step (the same float operations).
          a[k] = last && mode == blur_mode ? t * inv : t;
        }
      }
    });
  }
  c.set_output(0, std::make_shared<Image>(std::move(acc)));
}

void slope_blur_any(NodeContext& c, int blur_mode) {
  Image zero;
  const Image& in = libf::input_or_black(c, 0, zero, c.output_channels[0]);
  const int mode = c.i("mode");
  if (in.channels() == 4)
    slope_blur_impl<4>(c, in, mode, blur_mode);
  else
    slope_blur_impl<1>(c, in, mode, blur_mode);
}
void slope_blur_v1(NodeContext& c) {
  slope_blur_any(c, 7);
}
void slope_blur_v2(NodeContext& c) {
  slope_blur_any(c, 0);
}

// Non-uniform Blur: Samples passes, each averaging Blades taps on an ellipse whose radius is
// Intensity x Effect (pixels at 256 px); each pass blurs the previous one with a radius
// decaying geometrically (to 1/24 of the first over the passes) and the blade ring turned by
// half a blade spacing, so the rings fill into a smooth disc.
template <int C>
void non_uniform_impl(NodeContext& c, const Image& in) {
  const Image* effect = c.inputs[1];
  const float intensity = finite_param(c, "Intensity");
  const float aniso = libf::clamp01(finite_param(c, "Anisotropy"));
  const float asym = libf::clamp01(finite_param(c, "Asymmetry"));
  const float angle = finite_param(c, "Angle");
  const int samples = libf::int_param(c, "Samples", 1, 64);
  const int blades = libf::int_param(c, "Blades", 1, 32);
  if (intensity < 0.f) c.fail("params.Intensity", "Intensity must be >= 0");
  if (!effect || intensity == 0.f) {
    spatial::pass_through(c, 0, in);
    return;
  }
  const int w = c.width, h = c.height;
  const float r0 = static_cast<float>(intensity * px(c));
  const float ca = std::cos(2.f * libf::kPi * angle), sa = std::sin(2.f * libf::kPi * angle);
  const float decay = samples > 1 ? std::log(24.f) / static_cast<float>(samples - 1) : 0.f;
  Image cur = in;
  Image next = Image::uninitialized(w, h, C);
  std::vector<float> ox(blades), oy(blades);
  for (int s = 0; s < samples; ++s) {
    const float rs = r0 * std::exp(-decay * static_cast<float>(s));
    for (int b = 0; b < blades; ++b) {
      const float t = 2.f * libf::kPi * (static_cast<float>(b) + 0.5f * static_cast<float>(s)) /
                      static_cast<float>(blades);
      // Ellipse in the blur's frame: minor axis shrunk by Anisotropy, centre pushed along the
      // major axis by Asymmetry; then turned by Angle.
      const float ex = std::cos(t) * (1.f - 0.5f * asym) + 0.5f * asym;
      const float ey = std::sin(t) * (1.f - aniso);
      ox[b] = rs * (ex * ca - ey * sa);
      oy[b] = rs * (ex * sa + ey * ca);
    }
    const float inv = 1.f / static_cast<float>(blades);
    parallel_rows(c.pool, h, [&](int y0, int y1) {
      float tap[C];
      for (int y = y0; y < y1; ++y) {
        const float* e = effect->row(y);
        float* o = next.row(y);
        for (int x = 0; x < w; ++x) {
          const float m = e[x];
          float acc[C] = {};
          for (int b = 0; b < blades; ++b) {
            libf::tap_wrap<C>(cur, x + m * ox[b], y + m * oy[b], tap);
            for (int k = 0; k < C; ++k) acc[k] += tap[k];
          }
          for (int k = 0; k < C; ++k) o[x * C + k] = acc[k] * inv;
        }
      }
    });
    std::swap(cur, next);
  }
  c.set_output(0, std::make_shared<Image>(std::move(cur)));
}

void non_uniform_blur(NodeContext& c) {
  Image zero;
  const Image& in = libf::input_or_black(c, 0, zero, c.output_channels[0]);
  if (in.channels() == 4)
    non_uniform_impl<4>(c, in);
  else
    non_uniform_impl<1>(c, in);
}

}  // namespace

void register_filter_blur_nodes(NodeRegistry& r) {
  r.add("blur_hq", blur_hq);
  r.add("blur_hq_grayscale", blur_hq);
  r.add("anisotropic_blur", anisotropic_blur);
  r.add("anisotropic_blur_grayscale", anisotropic_blur);
  r.add("highpass", highpass);
  r.add("highpass_grayscale", highpass);
  r.add("luminance_highpass", luminance_highpass);
  r.add("slope_blur", slope_blur_v1);
  r.add("slope_blur_grayscale", slope_blur_v1);
  r.add("slope_blur_grayscale_2", slope_blur_v2);
  r.add("non_uniform_blur", non_uniform_blur);
  r.add("non_uniform_blur_grayscale", non_uniform_blur);
}

}  // namespace mm
