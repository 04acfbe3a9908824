// Blur (box), Directional Blur and the obsolete Motion Blur.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/engine.h"
#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/spatial_common.h"

namespace mm {
namespace {

using spatial::box_line;
using spatial::ChainCursor;

void blur(NodeContext& c) {
  Image zero;
  const Image& in = spatial::input_or_zero(c, 0, zero, c.output_channels[0]);
  const float intensity = c.f("intensity");
  if (!(intensity >= 0.f) || !std::isfinite(intensity))
    c.fail("params.intensity", "intensity must be a finite value >= 0");
  const double r = intensity * spatial::pixel_scale(c);
  if (r <= 0.5) {  // a one-tap kernel: Designer passes the image through
    spatial::pass_through(c, 0, in);
    return;
  }
  // Rows straight into the output, then columns in place: one full-size allocation.
  Image& out = c.new_output_uninit(0);
  spatial::box_rows(in, out, r, c.pool);
  spatial::box_columns_inplace(out, r, c.pool);
}

// Blur along lines of slope m = dy/dx, |m| <= 1, half-length r pixels along the line. Uses two
// full-size buffers (the sheared image is reused for the result).
Image blur_shallow_lines(const Image& in, double r, double m, ThreadPool& pool) {
  const int w = in.width(), h = in.height(), ch = in.channels();
  // Rounding the rise over one image width to whole rows makes the sheared rows chain into
  // closed wrapped lines: row k continues on row k + s.
  const int s = static_cast<int>(std::lround(m * w));
  if (s == 0) {
    Image out = Image::uninitialized(w, h, ch);
    spatial::box_rows(in, out, r, pool);
    return out;
  }
  const double slope = static_cast<double>(s) / w;
  const double rx = r / std::sqrt(1.0 + slope * slope);  // half-length measured along x
  // Shear: J(x, k) = I(x, k + slope x), linear between the two rows.
  std::vector<int> shift(w);
  std::vector<float> frac(w);
  for (int x = 0; x < w; ++x) {
    int64_t num = static_cast<int64_t>(x) * s;
    int64_t n = spatial::floor_div(num, w);
    shift[x] = static_cast<int>(n);
    frac[x] = static_cast<float>(num - n * w) / static_cast<float>(w);
  }
  // Each output row reads along a slanted line of the source, one row per few pixels: in tiles
  // of kShearTile columns, consecutive output rows reuse the same few source rows, which stay in
  // cache (a whole 2048-wide image does not).
  constexpr int kShearTile = 64;
  Image sheared = Image::uninitialized(w, h, ch);
  parallel_rows(pool, h, [&](int k0, int k1) {
    for (int xa = 0; xa < w; xa += kShearTile) {
      const int xb = std::min(w, xa + kShearTile);
      for (int k = k0; k < k1; ++k) {
        float* o = sheared.row(k);
        for (int x = xa; x < xb; ++x) {
          const float* p0 = in.at(x, wrap_index(k + shift[x], h));
          const float* p1 = in.at(x, wrap_index(k + shift[x] + 1, h));
          const float f = frac[x];
          for (int q = 0; q < ch; ++q) o[x * ch + q] = p0[q] + (p1[q] - p0[q]) * f;
        }
      }
    }
  });
  // Box along the chains of rows; long chains are cut into segments for the threads.
  const int g = std::gcd(std::abs(s), h);
  const int64_t len = static_cast<int64_t>(w) * (h / g);
  const int threads = pool.size();
  const int64_t segs = g >= 2 * threads ? 1 : (2 * threads + g - 1) / g;
  Image blurred = Image::uninitialized(w, h, ch);
  pool.parallel_for(static_cast<int64_t>(g) * segs, [&](int64_t t0, int64_t t1) {
    for (int64_t t = t0; t < t1; ++t) {
      const int chain = static_cast<int>(t / segs);
      const int64_t seg = t % segs;
      const int64_t i0 = len * seg / segs, i1 = len * (seg + 1) / segs;
      ChainCursor src{sheared.data(), w, h, ch, s, chain};
      ChainCursor dst{blurred.data(), w, h, ch, s, chain};
      box_line(src, src, dst, len, ch, rx, i0, i1);
    }
  });
  // Unshear: out(x, y) = B(x, y - slope x), into the sheared buffer (no longer needed).
  Image& out = sheared;
  parallel_rows(pool, h, [&](int y0, int y1) {
    for (int xa = 0; xa < w; xa += kShearTile) {
      const int xb = std::min(w, xa + kShearTile);
      for (int y = y0; y < y1; ++y) {
        float* o = out.row(y);
        for (int x = xa; x < xb; ++x) {
          const float* p0 = blurred.at(x, wrap_index(y - shift[x], h));
          const float* p1 = blurred.at(x, wrap_index(y - shift[x] - 1, h));
          const float f = frac[x];
          for (int q = 0; q < ch; ++q) o[x * ch + q] = p0[q] + (p1[q] - p0[q]) * f;
        }
      }
    }
  });
  return sheared;
}

void dirmotionblur(NodeContext& c) {
  Image zero;
  const Image& in = spatial::input_or_zero(c, 0, zero, c.output_channels[0]);
  const float intensity = c.f("intensity");
  const float angle = c.f("mblurangle");
  if (!(intensity >= 0.f) || !std::isfinite(intensity))
    c.fail("params.intensity", "intensity must be a finite value >= 0");
  if (!std::isfinite(angle)) c.fail("params.mblurangle", "angle must be a finite number");
  const double r = intensity * spatial::pixel_scale(c);
  if (r <= 0.5) {
    spatial::pass_through(c, 0, in);
    return;
  }
  // The line is symmetric: half a turn covers every direction.
  const double a = spatial::kPi * 2.0 * (angle - std::floor(angle * 2.0) * 0.5);
  const double dx = std::cos(a), dy = std::sin(a);
  if (std::abs(dx) >= std::abs(dy)) {
    c.set_output(0, std::make_shared<Image>(blur_shallow_lines(in, r, dy / dx, c.pool)));
  } else {
    // Steep lines: blur the transpose, where they are shallow.
    Image t = spatial::transpose(in, c.pool);
    t = blur_shallow_lines(t, r, dx / dy, c.pool);
    c.set_output(0, std::make_shared<Image>(spatial::transpose(t, c.pool)));
  }
}

void motionblur(NodeContext& c) {
  Image zero;
  const Image& in = spatial::input_or_zero(c, 0, zero, c.output_channels[0]);
  const Image* grad = c.inputs[1];
  if (!grad) {  // flat gradient: no motion
    spatial::pass_through(c, 0, in);
    return;
  }
  const float intensity = c.f("intensity");
  const double a = 2.0 * spatial::kPi * c.f("shiftangle");
  const double ca = std::cos(a), sa = std::sin(a);
  const int w = c.width, h = c.height, ch = in.channels();
  const double k = intensity * w / 768.0;
  Image& out = c.new_output_uninit(0);
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    float tap[4];
    for (int y = y0; y < y1; ++y) {
      float* o = out.row(y);
      const float* g = grad->row(y);
      const float* gu = grad->row(wrap_index(y - 1, h));
      for (int x = 0; x < w; ++x) {
        const double hx = (g[x] - g[wrap_index(x - 1, w)]) * k;
        const double hy = (g[x] - gu[x]) * k;
        // Motion vector in UV, rotated by the angle (y down).
        const double vx = hx * ca - hy * sa, vy = hx * sa + hy * ca;
        float acc[4] = {0, 0, 0, 0};
        for (int t = 0; t < 6; ++t) {
          const double f = t - 2.5;
          const double u = (x + 0.5) / w + f * vx, v = (y + 0.5) / h + f * vy;
          spatial::bilinear_tap(in, u * w - 0.5, v * h - 0.5, spatial::Edge::Wrap,
                                spatial::Edge::Wrap, nullptr, tap);
          for (int q = 0; q < ch; ++q) acc[q] += tap[q];
        }
        for (int q = 0; q < ch; ++q) o[x * ch + q] = acc[q] * (1.f / 6.f);
      }
    }
  });
}

}  // namespace

namespace spatial {
Image directional_blur(const Image& in, double r, double angle_turns, ThreadPool& pool) {
  if (r <= 0.5) return in;
  const double a = kPi * 2.0 * (angle_turns - std::floor(angle_turns * 2.0) * 0.5);
  const double dx = std::cos(a), dy = std::sin(a);
  if (std::abs(dx) >= std::abs(dy)) return blur_shallow_lines(in, r, dy / dx, pool);
  Image t = transpose(in, pool);
  t = blur_shallow_lines(t, r, dx / dy, pool);
  return transpose(t, pool);
}
}  // namespace spatial

void register_spatial_blur_nodes(NodeRegistry& r) {
  r.add("blur", blur);
  r.add("dirmotionblur", dirmotionblur);
  r.add("motionblur", motionblur);
}

}  // namespace mm
