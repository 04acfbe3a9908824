#pragma once
// A periodic field of antialiased strokes for the stroke generators (scratches, herb blades):
// each stroke is a chain of segments with a half width and an intensity at both ends (so a
// stroke can taper and fade), in unwrapped UV. build() bins the segments into a periodic grid
// (a segment across the border is entered on both sides with the tile shift to apply), so a
// pixel only visits the segments of its own cell and the field tiles exactly.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "nodes/lib_common.h"

namespace mm::lib {

struct StrokeSeg {
  float ax, ay;     // start (UV, unwrapped)
  float dx, dy;     // end - start
  float inv_len2;   // 1 / |d|² (0 for a point)
  float wa, dw;     // half width at the start and its change to the end (UV)
  float ia, di;     // intensity at the start and its change to the end
  uint32_t stroke;  // index of the stroke the segment belongs to
};

// Coverage of a pixel by a stroke of half width w at distance d, antialiased over `aa` (one
// pixel in UV). Strokes thinner than a pixel keep their width as a lower intensity, so a thin
// scratch keeps its weight across resolutions.
inline float stroke_coverage(float d, float w, float aa) {
  const float we = std::max(w, 0.5f * aa);
  return clamp01((we - d) / aa + 0.5f) * (w / we);
}

class StrokeField {
 public:
  void add(float ax, float ay, float bx, float by, float wa, float wb, float ia, float ib,
           uint32_t stroke) {
    StrokeSeg s;
    s.ax = ax;
    s.ay = ay;
    s.dx = bx - ax;
    s.dy = by - ay;
    const float l2 = s.dx * s.dx + s.dy * s.dy;
    s.inv_len2 = l2 > 0.f ? 1.f / l2 : 0.f;
    s.wa = wa;
    s.dw = wb - wa;
    s.ia = ia;
    s.di = ib - ia;
    s.stroke = stroke;
    segs_.push_back(s);
  }
  size_t size() const { return segs_.size(); }

  // Bins the segments; `aa` is one pixel in UV (the antialiasing reach).
  void build(float aa) {
    aa_ = aa;
    const size_t n = segs_.size();
    std::vector<float> box(n * 4);
    double extent = 0.0;
    for (size_t k = 0; k < n; ++k) {
      const StrokeSeg& s = segs_[k];
      const float r = std::max(std::max(s.wa, s.wa + s.dw), 0.5f * aa) + aa;
      float* b = &box[4 * k];
      b[0] = std::min(s.ax, s.ax + s.dx) - r;
      b[1] = std::min(s.ay, s.ay + s.dy) - r;
      b[2] = std::max(s.ax, s.ax + s.dx) + r;
      b[3] = std::max(s.ay, s.ay + s.dy) + r;
      extent += std::max(b[2] - b[0], b[3] - b[1]);
    }
    // Cells about twice a segment's extent: a segment lands in a few cells, a cell holds few.
    const double mean_extent = n ? extent / static_cast<double>(n) : 1.0;
    g_ = static_cast<int>(std::clamp(0.5 / std::max(mean_extent, 1e-6), 1.0, 256.0));
    const float gf = static_cast<float>(g_);
    start_.assign(static_cast<size_t>(g_) * g_ + 1, 0);
    // Two passes over the covered cells: count, then fill (deterministic order).
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<uint32_t> fill;
      if (pass == 1) {
        for (size_t i = 1; i < start_.size(); ++i) start_[i] += start_[i - 1];
        entries_.resize(start_.back());
        fill.assign(start_.begin(), start_.end() - 1);
      }
      for (size_t k = 0; k < n; ++k) {
        const float* b = &box[4 * k];
        const int x0 = static_cast<int>(std::floor(b[0] * gf)),
                  x1 = std::min(static_cast<int>(std::floor(b[2] * gf)), x0 + 2 * g_);
        const int y0 = static_cast<int>(std::floor(b[1] * gf)),
                  y1 = std::min(static_cast<int>(std::floor(b[3] * gf)), y0 + 2 * g_);
        for (int j = y0; j <= y1; ++j)
          for (int i = x0; i <= x1; ++i) {
            const int wi = wrap(i, g_), wj = wrap(j, g_);
            const size_t cell = static_cast<size_t>(wj) * g_ + wi;
            if (pass == 0) {
              ++start_[cell + 1];
            } else {
              // Shift (in tiles) taking a pixel of the wrapped cell into the segment's frame.
              entries_[fill[cell]++] = {static_cast<uint32_t>(k), static_cast<float>((i - wi) / g_),
                                        static_cast<float>((j - wj) / g_)};
            }
          }
      }
    }
  }

  // Calls fn(seg, t, d, w) for every segment whose antialiased reach covers UV (u, v) in
  // [0, 1)²: t the position along the segment [0, 1], d the distance to it, w its half width.
  template <class Fn>
  void visit(float u, float v, Fn&& fn) const {
    const int i = std::min(static_cast<int>(u * static_cast<float>(g_)), g_ - 1);
    const int j = std::min(static_cast<int>(v * static_cast<float>(g_)), g_ - 1);
    const size_t cell = static_cast<size_t>(j) * g_ + i;
    for (uint32_t e = start_[cell]; e < start_[cell + 1]; ++e) {
      const Entry& en = entries_[e];
      const StrokeSeg& s = segs_[en.seg];
      const float rx = u + en.sx - s.ax, ry = v + en.sy - s.ay;
      const float t = clamp01((rx * s.dx + ry * s.dy) * s.inv_len2);
      const float ex = rx - t * s.dx, ey = ry - t * s.dy;
      const float w = s.wa + t * s.dw;
      const float d2 = ex * ex + ey * ey;
      const float reach = std::max(w, 0.5f * aa_) + aa_;
      if (d2 >= reach * reach) continue;
      fn(s, t, std::sqrt(d2), w);
    }
  }

  // The brightest stroke at (u, v): max of coverage times intensity.
  float max_value(float u, float v) const {
    float best = 0.f;
    visit(u, v, [&](const StrokeSeg& s, float t, float d, float w) {
      best = std::max(best, stroke_coverage(d, w, aa_) * (s.ia + t * s.di));
    });
    return best;
  }

  float aa() const { return aa_; }

 private:
  struct Entry {
    uint32_t seg;
    float sx, sy;
  };
  std::vector<StrokeSeg> segs_;
  std::vector<uint32_t> start_;
  std::vector<Entry> entries_;
  int g_ = 1;
  float aa_ = 0.f;
};

}  // namespace mm::lib
