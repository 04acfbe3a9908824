// Library normal-map nodes: Normal Combine, Normal Blend, Normal Color, Normal Invert, Normal
// Normalize, Normal Sobel, Normal to Height, Normal Vector Rotation and Height Normal Blender.
// Normals are tangent space, n = 2 c - 1, DirectX by default (green points down the image, as
// the atomic Normal node writes them); OpenGL maps are read and written with green flipped.
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/xform_common.h"

namespace mm {
namespace {

using xform::Vec3;

const float kFlat[4] = {0.5f, 0.5f, 1.f, 1.f};

// Pixel of input `k` at (x, y), or a flat normal when unconnected.
const float* normal_at(const Image* img, int x, int y) {
  return img ? img->at(x, y) : kFlat;
}

// Reoriented normal mapping: the detail normal d expressed in the frame whose up is the base
// normal b (the exact rotation of (0, 0, 1) onto b applied to d).
Vec3 reorient(Vec3 b, Vec3 d) {
  const Vec3 t{b.x, b.y, b.z + 1.f};
  const Vec3 u{-d.x, -d.y, d.z};
  if (t.z < 1e-6f) return xform::normalized(d);  // base pointing straight down: undefined
  const float k = (t.x * u.x + t.y * u.y + t.z * u.z) / t.z;
  return xform::normalized({t.x * k - u.x, t.y * k - u.y, t.z * k - u.z});
}

// ---------------------------------------------------------------------------------------------
// Normal Combine: whiteout (add slopes, multiply z), channel mixer (add the second map's signed
// XY offset, keep the smaller z) or detail oriented (reoriented normal mapping of Input_1 onto
// Input). Alpha is 1.

void normal_combine(NodeContext& c) {
  const Image* a = c.inputs[0];
  const Image* b = c.inputs[1];
  const int mode = xform::choice(c, "blend_quality", 0, 2);
  Image& out = c.new_output_uninit(0);
  xform::for_pixels(c, [&](int x, int y) {
    const float* pa = normal_at(a, x, y);
    const float* pb = normal_at(b, x, y);
    float* o = out.at(x, y);
    if (mode == 1) {
      o[0] = std::clamp(pa[0] + pb[0] - 0.5f, 0.f, 1.f);
      o[1] = std::clamp(pa[1] + pb[1] - 0.5f, 0.f, 1.f);
      o[2] = std::min(pa[2], pb[2]);
    } else {
      const Vec3 na = xform::decode_normal(pa, false), nb = xform::decode_normal(pb, false);
      const Vec3 n =
          mode == 0 ? xform::normalized({na.x + nb.x, na.y + nb.y, na.z * nb.z}) : reorient(na, nb);
      xform::encode_normal(n, false, o);
    }
    o[3] = 1.f;
  });
}

// ---------------------------------------------------------------------------------------------
// Normal Blend: the two normals' vectors mixed by Opacity (times Mask when Use_Mask), then
// renormalised. An unconnected mask reads as white.

void normal_blend(NodeContext& c) {
  const Image* fg = c.inputs[0];
  const Image* bgi = c.inputs[1];
  const Image* mask = c.b("Use_Mask") ? c.inputs[2] : nullptr;
  const float opacity = std::clamp(xform::finite_f(c, "Opacity"), 0.f, 1.f);
  Image& out = c.new_output_uninit(0);
  xform::for_pixels(c, [&](int x, int y) {
    const float t = opacity * (mask ? std::clamp(*mask->at(x, y), 0.f, 1.f) : 1.f);
    const Vec3 f = xform::decode_normal(normal_at(fg, x, y), false);
    const Vec3 b = xform::decode_normal(normal_at(bgi, x, y), false);
    float* o = out.at(x, y);
    xform::encode_normal(
        xform::normalized({b.x + (f.x - b.x) * t, b.y + (f.y - b.y) * t, b.z + (f.z - b.z) * t}),
        false, o);
    o[3] = 1.f;
  });
}

// ---------------------------------------------------------------------------------------------
// Normal Color: a uniform normal tilted by Slope_Angle (turns from straight up) towards
// Direction (turns from +x, growing clockwise on screen).

void normal_color(NodeContext& c) {
  const bool gl = xform::choice(c, "Invert_Y", 0, 1) == 1;
  const double dir = xform::finite_f(c, "Direction"), slope = xform::finite_f(c, "Slope_Angle");
  const double s = std::sin(xform::kTau * slope);
  const Vec3 n{static_cast<float>(s * std::cos(xform::kTau * dir)),
               static_cast<float>(s * std::sin(xform::kTau * dir)),
               static_cast<float>(std::cos(xform::kTau * slope))};
  float px[4];
  xform::encode_normal(n, gl, px);
  px[3] = 1.f;
  Image& out = c.new_output_uninit(0);
  const int ch = out.channels();
  float* d = out.data();
  for (size_t i = 0, np = out.pixel_count(); i < np; ++i)
    for (int k = 0; k < ch; ++k) d[i * ch + k] = px[k];
}

// ---------------------------------------------------------------------------------------------
// Normal Invert: 1 - c on the chosen channels (green by default: DirectX <-> OpenGL).

void normal_invert(NodeContext& c) {
  const Image* in = c.inputs[0];
  const bool inv[4] = {c.b("invert_red"), c.b("invert_green"), c.b("invert_blue"),
                       c.b("invert_alpha")};
  Image& out = c.new_output_uninit(0);
  xform::for_pixels(c, [&](int x, int y) {
    const float* p = normal_at(in, x, y);
    float* o = out.at(x, y);
    for (int k = 0; k < 4; ++k) o[k] = inv[k] ? 1.f - p[k] : p[k];
  });
}

// ---------------------------------------------------------------------------------------------
// Normal Normalize: rescales every vector to unit length (alpha kept).

void normal_normalise(NodeContext& c) {
  const Image* in = c.inputs[0];
  Image& out = c.new_output_uninit(0);
  xform::for_pixels(c, [&](int x, int y) {
    const float* p = normal_at(in, x, y);
    float* o = out.at(x, y);
    xform::encode_normal(xform::normalized(xform::decode_normal(p, false)), false, o);
    o[3] = p[3];
  });
}

// Height slopes to an encoded normal: n = normalize(-s gx, -s gy, 1), g per pixel.
void slope_normal(float gx, float gy, float s, bool gl, float* o) {
  xform::encode_normal(xform::normalized({-s * gx, -s * gy, 1.f}), gl, o);
  o[3] = 1.f;
}

// ---------------------------------------------------------------------------------------------
// Normal Sobel: a normal map from a height map with 3x3 Sobel derivatives (smoother than the
// atomic Normal's two-pixel differences), intensity scaled like the atomic node (x size / 256).

void normal_sobel(NodeContext& c) {
  const Image* in = c.inputs[0];
  const bool gl = xform::choice(c, "normal_format", 0, 1) == 1;
  const float s = xform::finite_f(c, "intensity") * static_cast<float>(c.width) / 256.f;
  Image& out = c.new_output_uninit(0);
  const int w = c.width, h = c.height;
  const bool wx = c.tiling & 1, wy = c.tiling & 2;
  if (!in) {
    xform::for_pixels(c, [&](int x, int y) { slope_normal(0, 0, s, gl, out.at(x, y)); });
    return;
  }
  auto px = [&](int x, int y) {
    x = wx ? wrap_index(x, w) : std::clamp(x, 0, w - 1);
    y = wy ? wrap_index(y, h) : std::clamp(y, 0, h - 1);
    return *in->at(x, y);
  };
  xform::for_pixels(c, [&](int x, int y) {
    const float gx = (px(x + 1, y - 1) + 2.f * px(x + 1, y) + px(x + 1, y + 1) - px(x - 1, y - 1) -
                      2.f * px(x - 1, y) - px(x - 1, y + 1)) /
                     8.f;
    const float gy = (px(x - 1, y + 1) + 2.f * px(x, y + 1) + px(x + 1, y + 1) - px(x - 1, y - 1) -
                      2.f * px(x, y - 1) - px(x + 1, y - 1)) /
                     8.f;
    slope_normal(gx, gy, s, gl, out.at(x, y));
  });
}

// ---------------------------------------------------------------------------------------------
// Normal to Height: the height whose slopes best match the normals (least squares), solved
// exactly in the Fourier domain for the backward differences the atomic Normal node uses; so a
// height through Normal (intensity 1 / global_opacity) and back returns the height. Relief
// Balance weights low, middle and high frequencies (0.5 = unchanged, log-frequency ramps).

using Cplx = std::complex<double>;

// In-place radix-2 FFT of n (a power of two) values spaced `stride` apart.
void fft(Cplx* a, int n, int stride, bool inverse, std::vector<Cplx>& tmp) {
  tmp.resize(n);
  for (int i = 0; i < n; ++i) tmp[i] = a[static_cast<size_t>(i) * stride];
  for (int i = 1, j = 0; i < n; ++i) {
    int bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(tmp[i], tmp[j]);
  }
  for (int len = 2; len <= n; len <<= 1) {
    const double ang = (inverse ? 2.0 : -2.0) * std::numbers::pi / len;
    const Cplx wl(std::cos(ang), std::sin(ang));
    for (int i = 0; i < n; i += len) {
      Cplx wk(1.0, 0.0);
      for (int k = 0; k < len / 2; ++k) {
        const Cplx u = tmp[i + k], v = tmp[i + k + len / 2] * wk;
        tmp[i + k] = u + v;
        tmp[i + k + len / 2] = u - v;
        wk *= wl;
      }
    }
  }
  for (int i = 0; i < n; ++i) a[static_cast<size_t>(i) * stride] = tmp[i];
}

void fft2(std::vector<Cplx>& a, int w, int h, bool inverse, ThreadPool& pool) {
  parallel_rows(pool, h, [&](int y0, int y1) {
    std::vector<Cplx> tmp;
    for (int y = y0; y < y1; ++y) fft(a.data() + static_cast<size_t>(y) * w, w, 1, inverse, tmp);
  });
  parallel_rows(pool, w, [&](int x0, int x1) {
    std::vector<Cplx> tmp;
    for (int x = x0; x < x1; ++x) fft(a.data() + x, h, w, inverse, tmp);
  });
}

void normal_to_height(NodeContext& c) {
  const Image* in = c.inputs[0];
  const bool gl = xform::choice(c, "normal_format", 0, 1) == 1;
  const Float3 relief = c.f3("Relief_Balance");
  for (float r : relief)
    if (!std::isfinite(r)) c.fail("params.Relief_Balance", "Relief_Balance must be finite numbers");
  const double opacity = xform::finite_f(c, "global_opacity");
  const int w = c.width, h = c.height;
  Image& out = c.new_output_uninit(0);
  if (!in || (w & (w - 1)) || (h & (h - 1))) {
    if (in) c.fail("outputsize", "normal_to_height needs power-of-two sizes");
    std::fill(out.data(), out.data() + out.size(), 0.5f);
    return;
  }
  // Slopes per pixel of the map's normals: g = -n.xy / n.z.
  std::vector<Cplx> gx(static_cast<size_t>(w) * h), gy(gx.size());
  xform::for_pixels(c, [&](int x, int y) {
    const Vec3 n = xform::decode_normal(in->at(x, y), gl);
    const float z = std::max(n.z, 1e-3f);
    gx[static_cast<size_t>(y) * w + x] = -n.x / z;
    gy[static_cast<size_t>(y) * w + x] = -n.y / z;
  });
  fft2(gx, w, h, false, c.pool);
  fft2(gy, w, h, false, c.pool);
  // Backward difference h(x) - h(x - 1) has the transfer function 1 - e^{-i w}.
  const double top_octave = std::log2(std::max(w, h) / 2.0);
  std::vector<Cplx>& hf = gx;
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < w; ++x) {
        const size_t i = static_cast<size_t>(y) * w + x;
        if (x == 0 && y == 0) {
          hf[i] = 0.0;
          continue;
        }
        const double ax = 2.0 * std::numbers::pi * x / w, ay = 2.0 * std::numbers::pi * y / h;
        const Cplx dx = Cplx(1.0, 0.0) - std::polar(1.0, -ax),
                   dy = Cplx(1.0, 0.0) - std::polar(1.0, -ay);
        const double den = std::norm(dx) + std::norm(dy);
        Cplx v = (std::conj(dx) * gx[i] + std::conj(dy) * gy[i]) / den;
        // Frequency band weight from the radial frequency (cycles per image), log scale.
        const int fx = std::min(x, w - x), fy = std::min(y, h - y);
        const double t =
            top_octave > 0 ? std::clamp(std::log2(std::hypot(fx, fy)) / top_octave, 0.0, 1.0) : 0.0;
        const double wgt = 2.0 * (t < 0.5 ? relief[0] + (relief[1] - relief[0]) * 2.0 * t
                                          : relief[1] + (relief[2] - relief[1]) * (2.0 * t - 1.0));
        hf[i] = v * wgt;
      }
  });
  fft2(hf, w, h, true, c.pool);
  // Back to a height: the Normal node scales slopes by intensity x size / 256.
  const double k = opacity * 256.0 / w / (static_cast<double>(w) * h);
  float* d = out.data();
  const int ch = out.channels();
  for (size_t i = 0, n = out.pixel_count(); i < n; ++i) {
    const float v = static_cast<float>(0.5 + hf[i].real() * k);
    for (int q = 0; q < std::min(ch, 3); ++q) d[i * ch + q] = v;
    if (ch == 4) d[i * ch + 3] = 1.f;
  }
}

// ---------------------------------------------------------------------------------------------
// Normal Vector Rotation: turns every vector about the surface normal axis by rotation_angle
// turns, times the rotation map (white when unconnected). Pixels do not move.

void normal_vector_rotation(NodeContext& c) {
  const Image* in = c.inputs[0];
  const Image* map = c.inputs[1];
  const bool gl = xform::choice(c, "normal_format", 0, 1) == 1;
  const double angle = xform::finite_f(c, "rotation_angle");
  Image& out = c.new_output_uninit(0);
  xform::for_pixels(c, [&](int x, int y) {
    const float* p = normal_at(in, x, y);
    const double a = xform::kTau * angle * (map ? *map->at(x, y) : 1.f);
    const float ca = static_cast<float>(std::cos(a)), sa = static_cast<float>(std::sin(a));
    const Vec3 n = xform::decode_normal(p, gl);
    float* o = out.at(x, y);
    xform::encode_normal({ca * n.x - sa * n.y, sa * n.x + ca * n.y, n.z}, gl, o);
    o[3] = p[3];
  });
}

// ---------------------------------------------------------------------------------------------
// Height Normal Blender: the height's normal (the atomic Normal's differences at
// Normal_Intensity) reoriented onto the Normal input, so the height's detail follows the base.

void height_normal_blend(NodeContext& c) {
  const Image* height = c.inputs[0];
  const Image* normal = c.inputs[1];
  const bool gl = xform::choice(c, "Normal_Format", 0, 1) == 1;
  const float s = xform::finite_f(c, "Normal_Intensity") * static_cast<float>(c.width) / 256.f;
  const int w = c.width, h = c.height;
  const bool wx = c.tiling & 1, wy = c.tiling & 2;
  Image& out = c.new_output_uninit(0);
  xform::for_pixels(c, [&](int x, int y) {
    float gx = 0.f, gy = 0.f;
    if (height) {
      const float hc = *height->at(x, y);
      const int xl = wx ? wrap_index(x - 1, w) : std::max(x - 1, 0);
      const int yu = wy ? wrap_index(y - 1, h) : std::max(y - 1, 0);
      gx = hc - *height->at(xl, y);
      gy = hc - *height->at(x, yu);
    }
    const Vec3 detail = xform::normalized({-s * gx, -s * gy, 1.f});
    const float* p = normal_at(normal, x, y);
    float* o = out.at(x, y);
    xform::encode_normal(reorient(xform::decode_normal(p, gl), detail), gl, o);
    o[3] = 1.f;
  });
}

}  // namespace

void register_normal_map_nodes(NodeRegistry& r) {
  r.add("normal_combine", normal_combine);
  r.add("normal_blend", normal_blend);
  r.add("normal_color", normal_color);
  r.add("normal_invert", normal_invert);
  r.add("normal_normalise", normal_normalise);
  r.add("normal_sobel_2", normal_sobel);
  r.add("normal_to_height", normal_to_height);
  r.add("normal_vector_rotation", normal_vector_rotation);
  r.add("height_normal_blend", height_normal_blend);
}

}  // namespace mm
