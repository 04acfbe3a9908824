#pragma once
// Building blocks of the noise, dirt and grunge generators (noise_composite.cpp, noise_grunge.cpp):
// periodic value and gradient noise tabulated per lattice, fractal sums of them, a periodic
// Worley field (F1, F2, nearest cell), scattered pattern stamps with size, angle and amplitude
// draws, and domain warping. Every block is a continuous function of UV with an integer period,
// so any composite of them tiles and keeps its look across resolutions; octaves and stamps
// finer than a pixel are dropped or antialiased.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "nodes/lib_common.h"

namespace mm::lib::n2 {

// Quintic fade (C2 continuous interpolation weight).
inline float fade(float t) {
  return t * t * t * (t * (t * 6.f - 15.f) + 10.f);
}
// Triangle wave of period 1 in [0, 1]: moves a uniform draw on a closed loop without changing
// its distribution (used for Disorder on values).
inline float tri(float x) {
  return 1.f - std::abs(2.f * fract(x) - 1.f);
}
inline float lerp(float a, float b, float t) {
  return a + (b - a) * t;
}
// Lattices above this many points are computed on the fly instead of tabulated.
inline constexpr int64_t kMaxTable = 1 << 20;

// Periodic nx × ny lattice of per-point draws: a value in [0, 1] and a unit gradient. Disorder
// moves the value along a triangle wave and turns the gradient, both with period 1.
class Lattice {
 public:
  void build(uint64_t s, int nx, int ny, float disorder) {
    s_ = s;
    nx_ = std::max(nx, 1);
    ny_ = std::max(ny, 1);
    disorder_ = disorder;
    tab_.clear();
    if (static_cast<int64_t>(nx_) * ny_ > kMaxTable) return;
    tab_.resize(static_cast<size_t>(nx_) * ny_);
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i) tab_[static_cast<size_t>(j) * nx_ + i] = draw(i, j);
  }
  int nx() const { return nx_; }
  int ny() const { return ny_; }

  // Value noise in [0, 1].
  float value(float u, float v) const {
    Corners c = corners(u, v);
    const float a = lerp(at(c.i0, c.j0).val, at(c.i1, c.j0).val, c.wx);
    const float b = lerp(at(c.i0, c.j1).val, at(c.i1, c.j1).val, c.wx);
    return lerp(a, b, c.wy);
  }
  // Gradient (Perlin) noise, scaled to about [-1, 1].
  float gradient(float u, float v) const {
    Corners c = corners(u, v);
    auto dot = [&](int i, int j, float dx, float dy) {
      const Pt& p = at(i, j);
      return p.gx * dx + p.gy * dy;
    };
    const float a = lerp(dot(c.i0, c.j0, c.fx, c.fy), dot(c.i1, c.j0, c.fx - 1.f, c.fy), c.wx);
    const float b =
        lerp(dot(c.i0, c.j1, c.fx, c.fy - 1.f), dot(c.i1, c.j1, c.fx - 1.f, c.fy - 1.f), c.wx);
    return 1.41f * lerp(a, b, c.wy);
  }

 private:
  struct Pt {
    float val, gx, gy;
  };
  struct Corners {
    int i0, i1, j0, j1;
    float fx, fy, wx, wy;
  };
  Corners corners(float u, float v) const {
    const float x = u * static_cast<float>(nx_), y = v * static_cast<float>(ny_);
    const float flx = std::floor(x), fly = std::floor(y);
    Corners c;
    c.fx = x - flx;
    c.fy = y - fly;
    c.wx = fade(c.fx);
    c.wy = fade(c.fy);
    c.i0 = wrap(static_cast<int>(flx), nx_);
    c.j0 = wrap(static_cast<int>(fly), ny_);
    c.i1 = c.i0 + 1 == nx_ ? 0 : c.i0 + 1;
    c.j1 = c.j0 + 1 == ny_ ? 0 : c.j0 + 1;
    return c;
  }
  Pt draw(int i, int j) const {
    const float a = kTau * (rnd(s_ ^ 0x5bd1e995ULL, i, j) + disorder_);
    return {tri(rnd(s_, i, j) + disorder_), std::cos(a), std::sin(a)};
  }
  Pt at(int i, int j) const {
    return tab_.empty() ? draw(i, j) : tab_[static_cast<size_t>(j) * nx_ + i];
  }
  std::vector<Pt> tab_;
  uint64_t s_ = 0;
  int nx_ = 1, ny_ = 1;
  float disorder_ = 0.f;
};

enum class Basis { Value, Gradient };
// How each octave is folded before the sum: as is, |g| (billows), 1 - |g| (ridges).
enum class Fold { None, Abs, Ridge };

// Fractal sum of octaves k = 0..octaves-1 on lattices (bx·2^k, by·2^k), weighted roughness^k
// and normalised to sum 1. Value basis gives [0, 1] around 0.5; Gradient basis about [-1, 1]
// around 0 (Abs: [0, 1], Ridge: [0, 1]). Octaves finer than a pixel are replaced by their mean
// so the picture keeps its brightness across resolutions.
class Fbm {
 public:
  static constexpr int kMaxOctaves = 12;
  Basis basis = Basis::Value;
  Fold fold = Fold::None;

  void build(uint64_t s, int bx, int by, int octaves, float roughness, float disorder,
             int max_cells) {
    octaves = std::clamp(octaves, 1, kMaxOctaves);
    float wsum = 0.f;
    for (int k = 0; k < octaves; ++k) wsum += std::pow(roughness, static_cast<float>(k));
    count_ = 0;
    rest_ = 0.f;
    float w2 = 0.f;
    for (int k = 0; k < octaves; ++k) {
      const float w = std::pow(roughness, static_cast<float>(k)) / std::max(wsum, 1e-6f);
      w2 += w * w;
      const int64_t nx = static_cast<int64_t>(bx) << k, ny = static_cast<int64_t>(by) << k;
      if (std::max(nx, ny) > max_cells) {
        rest_ += w * mean_of_fold();
        continue;
      }
      oct_[count_].build(hash_u64(s, 0x100 + k), static_cast<int>(nx), static_cast<int>(ny),
                         disorder);
      w_[count_++] = w;
    }
    spread_ = std::sqrt(w2);
  }
  // sqrt(sum of squared weights): the factor by which the sum's spread shrinks against one
  // octave's; dividing by it gives every preset the same contrast.
  float spread() const { return spread_; }
  float eval(float u, float v) const {
    float sum = rest_;
    for (int k = 0; k < count_; ++k) {
      float g = basis == Basis::Value ? oct_[k].value(u, v) : oct_[k].gradient(u, v);
      if (fold == Fold::Abs) g = std::abs(g);
      if (fold == Fold::Ridge) g = 1.f - std::abs(g);
      sum += w_[k] * g;
    }
    return sum;
  }

 private:
  float mean_of_fold() const {
    if (basis == Basis::Value) return 0.5f;
    return fold == Fold::None ? 0.f : (fold == Fold::Abs ? 0.3f : 0.7f);
  }
  Lattice oct_[kMaxOctaves];
  float w_[kMaxOctaves] = {};
  int count_ = 0;
  float rest_ = 0.f, spread_ = 1.f;
};

// Periodic Worley field on an n × n lattice: one feature point per cell, at a random offset
// inside a disc of radius 0.45·jitter (cell units) around the cell centre; Disorder turns every
// point around its centre. eval() gives F1, F2 (cell units), the nearest cell's random id in
// [0, 1) and the vector from the nearest point.
class Worley {
 public:
  struct Hit {
    float f1 = 1e9f, f2 = 1e9f, id = 0.f, dx = 0.f, dy = 0.f;
  };
  void build(uint64_t s, int n, float jitter, float disorder) {
    s_ = s;
    n_ = std::max(n, 1);
    jitter_ = jitter;
    disorder_ = disorder;
    tab_.clear();
    if (static_cast<int64_t>(n_) * n_ > kMaxTable) return;
    tab_.resize(static_cast<size_t>(n_) * n_);
    for (int j = 0; j < n_; ++j)
      for (int i = 0; i < n_; ++i) tab_[static_cast<size_t>(j) * n_ + i] = draw(i, j);
  }
  int n() const { return n_; }
  Hit eval(float u, float v) const {
    Hit h;
    const float cx = u * static_cast<float>(n_), cy = v * static_cast<float>(n_);
    const int x0 = static_cast<int>(std::floor(cx)), y0 = static_cast<int>(std::floor(cy));
    for (int j = y0 - 1; j <= y0 + 1; ++j)
      for (int i = x0 - 1; i <= x0 + 1; ++i) {
        const P& p = at(wrap(i, n_), wrap(j, n_));
        const float dx = cx - (static_cast<float>(i) + p.ox);
        const float dy = cy - (static_cast<float>(j) + p.oy);
        const float d = std::sqrt(dx * dx + dy * dy);
        if (d < h.f1) {
          h.f2 = h.f1;
          h.f1 = d;
          h.id = p.id;
          h.dx = dx;
          h.dy = dy;
        } else if (d < h.f2) {
          h.f2 = d;
        }
      }
    return h;
  }

 private:
  struct P {
    float ox, oy, id;
  };
  P draw(int i, int j) const {
    const float a = kTau * (rnd(s_, i, j) + disorder_);
    const float r = 0.45f * jitter_ * std::sqrt(rnd(s_ ^ 0x27d4eb2fULL, i, j));
    return {0.5f + r * std::cos(a), 0.5f + r * std::sin(a), rnd(s_ ^ 0x165667b1ULL, i, j)};
  }
  const P at(int i, int j) const {
    return tab_.empty() ? draw(i, j) : tab_[static_cast<size_t>(j) * n_ + i];
  }
  std::vector<P> tab_;
  uint64_t s_ = 0;
  int n_ = 1;
  float jitter_ = 1.f, disorder_ = 0.f;
};

// How a scatter draws its stamps: one per lattice cell (kept with probability `density`), a
// pattern of half-size `size` cells (times 1 - size_random·r), stretched `aspect` times along
// its angle (`angle` ± angle_random turns), pushed up to `jitter` cells from the cell centre
// in a random direction turned by Disorder, with an amplitude of 1, uniform [0, 1], signed
// [-1, 1] or standard normal.
struct SpotStyle {
  enum Amp { kOne, kUniform, kSigned, kNormal };
  int pattern = kDisc;
  float size = 0.5f, size_random = 0.f;
  float aspect = 1.f;
  float angle = 0.f, angle_random = 0.f;
  float jitter = 0.5f;
  float density = 1.f;
  float var = 0.f;  // pattern specific parameter
  Amp amp = kOne;
};

class Scatter {
 public:
  void build(uint64_t s, int n, const SpotStyle& st, float disorder, float pixel_uv) {
    s_ = s;
    n_ = std::max(n, 1);
    st_ = st;
    disorder_ = disorder;
    reach_ = st.size * std::max(st.aspect, 1.f) + st.jitter;
    aa_ = pixel_uv * static_cast<float>(n_);
    tab_.clear();
    if (static_cast<int64_t>(n_) * n_ > kMaxTable) return;
    tab_.resize(static_cast<size_t>(n_) * n_);
    for (int j = 0; j < n_; ++j)
      for (int i = 0; i < n_; ++i) tab_[static_cast<size_t>(j) * n_ + i] = draw(i, j);
  }
  // Sum of the stamps' amplitude × profile at (u, v).
  float sum(float u, float v) const {
    float acc = 0.f;
    visit(u, v, [&](float a, float p) { acc += a * p; });
    return acc;
  }
  // Largest amplitude × profile (overlapping stamps keep the brightest, like a max blend).
  float max(float u, float v) const {
    float acc = 0.f;
    visit(u, v, [&](float a, float p) { acc = std::max(acc, a * p); });
    return acc;
  }

 private:
  struct S {
    float ox, oy, inv_r, inv_long, ca, sa, amp;
  };
  template <class F>
  void visit(float u, float v, F&& f) const {
    for_cells(u, v, n_, n_, reach_, [&](int i, int j, float lx, float ly) {
      const S& s = at(i, j);
      if (s.inv_r <= 0.f) return;
      const float dx = lx - s.ox, dy = ly - s.oy;
      const float along = (s.ca * dx + s.sa * dy) * s.inv_long;
      const float across = (-s.sa * dx + s.ca * dy) * s.inv_r;
      if (std::abs(along) >= 1.f || std::abs(across) >= 1.f) return;
      f(s.amp, pattern_profile(st_.pattern, along, across, st_.var, aa_ * s.inv_r));
    });
  }
  S draw(int i, int j) const {
    auto r = [&](uint64_t salt) { return rnd(hash_u64(s_, salt), i, j); };
    S s{};
    if (r(1) >= st_.density) return s;  // inv_r = 0: no stamp in this cell
    const float a = kTau * (r(2) + disorder_);
    const float rho = st_.jitter * std::sqrt(r(3));
    s.ox = 0.5f + rho * std::cos(a);
    s.oy = 0.5f + rho * std::sin(a);
    const float size = std::max(st_.size * (1.f - st_.size_random * r(4)), 1e-4f);
    s.inv_r = 1.f / size;
    s.inv_long = 1.f / (size * st_.aspect);
    const float ang = kTau * (st_.angle + (2.f * r(5) - 1.f) * st_.angle_random);
    // Image rows grow downwards: a positive angle turns counter-clockwise on screen.
    s.ca = std::cos(ang);
    s.sa = -std::sin(ang);
    switch (st_.amp) {
      case SpotStyle::kOne:
        s.amp = 1.f;
        break;
      case SpotStyle::kUniform:
        s.amp = r(6);
        break;
      case SpotStyle::kSigned:
        s.amp = 2.f * r(6) - 1.f;
        break;
      case SpotStyle::kNormal:
        s.amp = rnd_normal(hash_u64(s_, 6), i, j);
        break;
    }
    return s;
  }
  const S at(int i, int j) const {
    return tab_.empty() ? draw(i, j) : tab_[static_cast<size_t>(j) * n_ + i];
  }
  std::vector<S> tab_;
  uint64_t s_ = 0;
  int n_ = 1;
  SpotStyle st_;
  float disorder_ = 0.f, reach_ = 1.f, aa_ = 0.f;
};

// Domain warp by two value-noise fractals: (u, v) moves by amount·(fx - 0.5, fy - 0.5) UV.
struct Warp {
  Fbm fx, fy;
  float amount = 0.f;
  void build(uint64_t s, int base, int octaves, float roughness, float disorder, int max_cells,
             float amt) {
    fx.build(hash_u64(s, 1), base, base, octaves, roughness, disorder, max_cells);
    fy.build(hash_u64(s, 2), base, base, octaves, roughness, disorder, max_cells);
    amount = amt;
  }
  void apply(float& u, float& v) const {
    const float du = fx.eval(u, v) - 0.5f, dv = fy.eval(u, v) - 0.5f;
    u += amount * du;
    v += amount * dv;
  }
};

// The grunge maps' common controls: Balance shifts the brightness (0.5 keeps it), Contrast
// steepens around 0.5 (0 keeps it, 1 is nearly a threshold), Invert flips the result.
inline float balance_contrast(float x, float balance, float contrast, bool invert) {
  const float k = 1.f / (1.f - 0.95f * clamp01(contrast));
  float y = clamp01(0.5f + k * (x - 0.5f + (balance - 0.5f)));
  return invert ? 1.f - y : y;
}

}  // namespace mm::lib::n2
