// Neighbourhood filters: sharpen, emboss and normal. Neighbours wrap along tiled axes (materials
// tile) and clamp to the edge along axes whose tiling is off.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/pixel_common.h"

namespace mm {
namespace {

// Horizontal neighbour pixel indices of x on a row of w pixels.
inline int left_of(int x, int w, bool wrap) {
  return pixel::neighbour(x - 1, w, wrap);
}
inline int right_of(int x, int w, bool wrap) {
  return pixel::neighbour(x + 1, w, wrap);
}

// ---------------------------------------------------------------------------------------------
// Sharpen: c + k (4c - l - r - u - d)

template <int C>
void sharpen_row(const float* row, const float* up, const float* dn, float* o, int w, bool wrap,
                 float k) {
  auto px = [&](int x, int xl, int xr) {
    for (int ch = 0; ch < C; ++ch) {
      float c = row[C * x + ch];
      float lap = 4.f * c - row[C * xl + ch] - row[C * xr + ch] - up[C * x + ch] - dn[C * x + ch];
      o[C * x + ch] = c + k * lap;
    }
  };
  px(0, left_of(0, w, wrap), right_of(0, w, wrap));
  for (int x = 1; x < w - 1; ++x) px(x, x - 1, x + 1);
  if (w > 1) px(w - 1, w - 2, right_of(w - 1, w, wrap));
}

void sharpen(NodeContext& c) {
  const float k = c.f("intensity");
  const Image* in = c.input("input1");
  if (!in) {
    c.new_output(0);  // black stays black
    return;
  }
  Image& out = c.new_output_uninit(0);
  const bool wx = pixel::tiles_x(c), wy = pixel::tiles_y(c);
  const int w = c.width, h = c.height;
  parallel_rows(c.pool, h, [&](int ya, int yb) {
    for (int y = ya; y < yb; ++y) {
      const float* up = in->row(pixel::neighbour(y - 1, h, wy));
      const float* dn = in->row(pixel::neighbour(y + 1, h, wy));
      if (out.channels() == 1)
        sharpen_row<1>(in->row(y), up, dn, out.row(y), w, wx, k);
      else
        sharpen_row<4>(in->row(y), up, dn, out.row(y), w, wx, k);
    }
  });
}

// ---------------------------------------------------------------------------------------------
// Normal: n = normalize(s (h(x-1) - h(x)), s (h(y-1) - h(y)), 1), RGB = n / 2 + 0.5

void normal_map(NodeContext& c) {
  const float intensity = c.f("intensity");
  const bool opengl = c.b("inversedy");
  const bool height_alpha = c.b("input2alpha");
  Image& out = c.new_output_uninit(0);
  const Image* in = c.input("input1");
  const int w = c.width, h = c.height;
  const bool wx = pixel::tiles_x(c), wy = pixel::tiles_y(c);
  // Slopes are per pixel; intensity is defined for a 256-pixel image.
  const float sx = intensity * static_cast<float>(w) / 256.f;
  const float sy = intensity * static_cast<float>(h) / 256.f * (opengl ? -1.f : 1.f);
  const std::vector<float> zeros = pixel::constant_row(in ? 0 : w, 0.f);
  parallel_rows(c.pool, h, [&](int ya, int yb) {
    // Per-row scratch (one allocation per band): slopes in contiguous arrays vectorize.
    std::vector<float> gx(w), gy(w);
    for (int y = ya; y < yb; ++y) {
      const float* __restrict row = in ? in->row(y) : zeros.data();
      const float* __restrict up = in ? in->row(pixel::neighbour(y - 1, h, wy)) : zeros.data();
      float* __restrict o = out.row(y);
      gx[0] = sx * (row[left_of(0, w, wx)] - row[0]);
      for (int x = 1; x < w; ++x) gx[x] = sx * (row[x - 1] - row[x]);
      for (int x = 0; x < w; ++x) gy[x] = sy * (up[x] - row[x]);
      int x = 0;
#if MM_PIXEL_SSE
      // Four pixels per step: normalise, then transpose to four RGBA pixels.
      const __m128 half = _mm_set1_ps(0.5f), one = _mm_set1_ps(1.f);
      for (; x + 4 <= w; x += 4) {
        __m128 nx = _mm_loadu_ps(gx.data() + x), ny = _mm_loadu_ps(gy.data() + x);
        __m128 len2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(nx, nx), _mm_mul_ps(ny, ny)), one);
        __m128 inv = _mm_div_ps(one, _mm_sqrt_ps(len2));
        __m128 r = _mm_add_ps(_mm_mul_ps(_mm_mul_ps(half, nx), inv), half);
        __m128 g = _mm_add_ps(_mm_mul_ps(_mm_mul_ps(half, ny), inv), half);
        __m128 b = _mm_add_ps(_mm_mul_ps(half, inv), half);
        __m128 a = height_alpha ? _mm_loadu_ps(row + x) : one;
        _MM_TRANSPOSE4_PS(r, g, b, a);
        _mm_storeu_ps(o + 4 * x, r);
        _mm_storeu_ps(o + 4 * x + 4, g);
        _mm_storeu_ps(o + 4 * x + 8, b);
        _mm_storeu_ps(o + 4 * x + 12, a);
      }
#endif
      for (; x < w; ++x) {
        float nx = gx[x], ny = gy[x];
        float inv = 1.f / std::sqrt(nx * nx + ny * ny + 1.f);
        o[4 * x] = 0.5f * nx * inv + 0.5f;
        o[4 * x + 1] = 0.5f * ny * inv + 0.5f;
        o[4 * x + 2] = 0.5f * inv + 0.5f;
        o[4 * x + 3] = height_alpha ? row[x] : 1.f;
      }
    }
  });
}

// ---------------------------------------------------------------------------------------------
// Emboss: w = -(gx Lx + gy Ly); out = in + max(w, 0) highlight + max(-w, 0) (shadow - 1)

template <int C>
void emboss_row(const float* base, const float* hrow, const float* hup, float* o, int w, bool wrap,
                float ax, float ay, const float* hl, const float* sh) {
  auto px = [&](int x, int xl) {
    float hc = hrow[x];
    // Lit where the height rises along the light's direction of travel (see emboss()).
    float lit = ax * (hc - hrow[xl]) + ay * (hc - hup[x]);
    float pos = std::max(lit, 0.f), neg = std::max(-lit, 0.f);
    constexpr int kShaded = C == 1 ? 1 : 3;
    for (int ch = 0; ch < kShaded; ++ch)
      o[C * x + ch] = base[C * x + ch] + pos * hl[ch] + neg * (sh[ch] - 1.f);
    if constexpr (C == 4) o[C * x + 3] = base[C * x + 3];
  };
  px(0, left_of(0, w, wrap));
  for (int x = 1; x < w; ++x) px(x, x - 1);
}

void emboss(NodeContext& c) {
  const float intensity = c.f("intensity");
  const float angle = c.f("lightangle") * 2.f * std::numbers::pi_v<float>;
  const Float4 hl = c.f4("highlightcolor"), sh = c.f4("shadowcolor");
  Image& out = c.new_output_uninit(0);
  const int w = c.width, h = c.height, nc = out.channels();
  const Image* base = c.input("input1");
  const Image* hm = c.input("inputgradient");
  const bool wx = pixel::tiles_x(c), wy = pixel::tiles_y(c);
  // The light travels along (cos, sin) of the angle in y-down image space: at 0 it comes from
  // the left, and slopes rising to the right face it. DiffMat and Adobe's MATch code agree on
  // this orientation (shared/reference/atomic_nodes.md, section 9).
  // Light components folded with the per-axis slope scale (intensity at 256 pixels).
  const float ax = std::cos(angle) * intensity * static_cast<float>(w) / 256.f;
  const float ay = std::sin(angle) * intensity * static_cast<float>(h) / 256.f;
  const std::vector<float> zeros = pixel::constant_row(static_cast<size_t>(w) * nc, 0.f);
  parallel_rows(c.pool, h, [&](int ya, int yb) {
    for (int y = ya; y < yb; ++y) {
      const float* b = base ? base->row(y) : zeros.data();
      const float* hr = hm ? hm->row(y) : zeros.data();
      const float* hu = hm ? hm->row(pixel::neighbour(y - 1, h, wy)) : zeros.data();
      if (nc == 1)
        emboss_row<1>(b, hr, hu, out.row(y), w, wx, ax, ay, hl.data(), sh.data());
      else
        emboss_row<4>(b, hr, hu, out.row(y), w, wx, ax, ay, hl.data(), sh.data());
    }
  });
}

}  // namespace

void register_pixel_filter_local_nodes(NodeRegistry& r) {
  r.add("sharpen", sharpen);
  r.add("normal", normal_map);
  r.add("emboss", emboss);
}

}  // namespace mm
