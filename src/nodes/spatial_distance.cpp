// Distance: an exact wrap-around distance transform of a binarised mask (Euclidean, Manhattan
// or Chebyshev) in linear time, following the separable lower-envelope scheme of Meijster,
// Roerdink and Hesselink (2000): a column pass gives each pixel its vertical offset to the
// nearest seed of its column, a row pass takes the lower envelope of the per-column distance
// functions over three copies of the row (so the envelope sees the wrap-around).
#include <climits>
#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/engine.h"
#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/spatial_common.h"

namespace mm {
namespace {

enum class Metric { Euclidean = 0, Manhattan = 1, Chebyshev = 2 };

constexpr int16_t kNoSeed = INT16_MIN;
constexpr int64_t kInf = int64_t{1} << 24;  // "no seed in this column"; above any distance
constexpr int64_t kSepInf = int64_t{1} << 40;

struct Envelope {
  Metric metric;
  const int64_t* g;  // column distance per position of the tripled row

  int64_t f(int64_t x, int64_t i) const {
    const int64_t d = x > i ? x - i : i - x;
    switch (metric) {
      case Metric::Euclidean:
        return d * d + g[i] * g[i];
      case Metric::Manhattan:
        return d + g[i];
      case Metric::Chebyshev:
        return d > g[i] ? d : g[i];
    }
    return 0;
  }
  // Last x at which seed column i is at least as close as seed column u (i < u).
  int64_t sep(int64_t i, int64_t u) const {
    switch (metric) {
      case Metric::Euclidean:
        return spatial::floor_div(u * u - i * i + g[u] * g[u] - g[i] * g[i], 2 * (u - i));
      case Metric::Manhattan:
        if (g[u] >= g[i] + u - i) return kSepInf;
        if (g[i] > g[u] + u - i) return -kSepInf;
        return spatial::floor_div(g[u] - g[i] + u + i, 2);
      case Metric::Chebyshev:
        if (g[i] <= g[u]) return std::max(i + g[u], spatial::floor_div(i + u, 2));
        return std::min(u - g[i], spatial::floor_div(i + u, 2));
    }
    return 0;
  }
};

// Per-pixel vertical offset (signed, wrapped) to the nearest seed in the same column, or
// kNoSeed. Columns are processed in bands that walk the rows together (row-major reads).
std::vector<int16_t> column_offsets(const Image* mask, int w, int h, ThreadPool& pool) {
  std::vector<int16_t> off(static_cast<size_t>(w) * h, kNoSeed);
  if (!mask) return off;
  constexpr int kBand = 256;
  pool.parallel_for((w + kBand - 1) / kBand, [&](int64_t b0, int64_t b1) {
    std::vector<int64_t> last(kBand);
    for (int64_t b = b0; b < b1; ++b) {
      const int x0 = static_cast<int>(b * kBand), x1 = std::min(w, x0 + kBand);
      // Forward over two periods: the nearest seed at or above (through the wrap).
      std::fill(last.begin(), last.end(), INT64_MIN);
      for (int y = 0; y < 2 * h; ++y) {
        const int yy = y % h;
        const float* m = mask->row(yy);
        int16_t* o = off.data() + static_cast<size_t>(yy) * w;
        for (int x = x0; x < x1; ++x) {
          if (m[x] > 0.5f) last[x - x0] = y;
          if (y >= h && last[x - x0] != INT64_MIN) o[x] = static_cast<int16_t>(last[x - x0] - y);
        }
      }
      // Backward: the nearest seed at or below; keep whichever is closer.
      std::fill(last.begin(), last.end(), INT64_MIN);
      for (int y = 2 * h - 1; y >= 0; --y) {
        const int yy = y % h;
        const float* m = mask->row(yy);
        int16_t* o = off.data() + static_cast<size_t>(yy) * w;
        for (int x = x0; x < x1; ++x) {
          if (m[x] > 0.5f) last[x - x0] = y;
          if (y < h && last[x - x0] != INT64_MIN) {
            const int64_t down = last[x - x0] - y;
            if (o[x] == kNoSeed || down < -static_cast<int64_t>(o[x]))
              o[x] = static_cast<int16_t>(down);
          }
        }
      }
    }
  });
  return off;
}

void distance(NodeContext& c) {
  const int w = c.width, h = c.height;
  if (w > 16384 || h > 16384) c.fail("params.outputsize", "distance supports at most 16384 px");
  const Image* mask = c.inputs[0];
  const Image* source = c.inputs[1];
  const float dist_param = c.f("distance");
  if (!(dist_param >= 0.f) || !std::isfinite(dist_param))
    c.fail("params.distance", "distance must be a finite value >= 0");
  const int mode = c.i("distancemode");
  if (mode < 0 || mode > 2)
    c.fail("params.distancemode", "unknown distance mode " + std::to_string(mode) +
                                      " (0 euclidean, 1 manhattan, 2 chebyshev)");
  const Metric metric = static_cast<Metric>(mode);
  const bool combine = c.b("combinedistance");
  const double dmax = dist_param * spatial::pixel_scale(c);
  const int ch = c.output_channels[0];

  const std::vector<int16_t> off = column_offsets(mask, w, h, c.pool);
  Image& out = c.new_output_uninit(0);
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    const int64_t m = 3 * static_cast<int64_t>(w);
    std::vector<int64_t> g(m), s(m), t(m), site(w), fval(w);
    for (int y = y0; y < y1; ++y) {
      const int16_t* orow = off.data() + static_cast<size_t>(y) * w;
      for (int64_t i = 0; i < m; ++i) {
        const int16_t o = orow[i % w];
        g[i] = o == kNoSeed ? kInf : (o < 0 ? -o : o);
      }
      Envelope env{metric, g.data()};
      int64_t q = 0;
      s[0] = 0;
      t[0] = 0;
      for (int64_t u = 1; u < m; ++u) {
        while (q >= 0 && env.f(t[q], s[q]) > env.f(t[q], u)) --q;
        if (q < 0) {
          q = 0;
          s[0] = u;
        } else {
          const int64_t wpos = 1 + env.sep(s[q], u);
          if (wpos < m) {
            ++q;
            s[q] = u;
            t[q] = std::max(wpos, t[q - 1] + 1);
          }
        }
      }
      for (int64_t u = m - 1; u >= w; --u) {
        if (u < 2 * w) {
          site[u - w] = s[q];
          fval[u - w] = env.f(u, s[q]);
        }
        if (u == t[q]) --q;
      }
      float* o = out.row(y);
      for (int x = 0; x < w; ++x) {
        const bool found = g[site[x]] < kInf;
        double d = 0;
        if (found) {
          d = metric == Metric::Euclidean ? std::sqrt(static_cast<double>(fval[x]))
                                          : static_cast<double>(fval[x]);
        }
        const int sx = static_cast<int>(site[x] % w);
        const int sy = found ? wrap_index(y + orow[sx], h) : y;
        const double fall =
            !found ? 0.0 : (d == 0 ? 1.0 : (dmax > 0 ? std::clamp(1.0 - d / dmax, 0.0, 1.0) : 0.0));
        float* px = o + static_cast<size_t>(x) * ch;
        if (!source) {
          const float v = static_cast<float>(fall);
          if (ch == 1) {
            px[0] = v;
          } else {
            px[0] = px[1] = px[2] = v;
            px[3] = 1.f;
          }
        } else if (combine) {
          if (!found) {
            for (int k = 0; k < ch; ++k) px[k] = 0.f;
          } else {
            const float* sp = source->at(sx, sy);
            if (ch == 1) {
              px[0] = static_cast<float>(sp[0] * fall);
            } else {
              px[0] = sp[0];
              px[1] = sp[1];
              px[2] = sp[2];
              px[3] = static_cast<float>(sp[3] * fall);
            }
          }
        } else {
          const float* sp = (found && d < dmax) ? source->at(sx, sy) : source->at(x, y);
          for (int k = 0; k < ch; ++k) px[k] = sp[k];
        }
      }
    }
  });
}

}  // namespace

void register_spatial_distance_nodes(NodeRegistry& r) {
  r.add("distance", distance);
}

}  // namespace mm
