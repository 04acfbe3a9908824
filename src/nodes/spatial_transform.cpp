// Transformation 2D: inverse-mapped affine resampling with tiling or a matte, bilinear or
// nearest, from a mip level chosen by the matrix.
#include <cmath>

#include "engine/engine.h"
#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/spatial_common.h"

namespace mm {
namespace {

using spatial::Edge;

// One 2x2 box reduction (an axis of 1 pixel stays 1).
Image halve(const Image& src, ThreadPool& pool) {
  const int w = src.width(), h = src.height(), c = src.channels();
  const int nw = std::max(1, w / 2), nh = std::max(1, h / 2);
  const int sx = w / nw, sy = h / nh;  // 2 or 1
  const float norm = 1.f / static_cast<float>(sx * sy);
  Image out = Image::uninitialized(nw, nh, c);
  parallel_rows(pool, nh, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* o = out.row(y);
      for (int x = 0; x < nw; ++x)
        for (int k = 0; k < c; ++k) {
          float acc = 0.f;
          for (int j = 0; j < sy; ++j)
            for (int i = 0; i < sx; ++i) acc += src.at(x * sx + i, y * sy + j)[k];
          o[x * c + k] = acc * norm;
        }
    }
  });
  return out;
}

bool near_int(double v) {
  return std::abs(v - std::round(v)) < 1e-4;
}

// Mip level of the automatic mode: log2 of the minification, rounded; one less for exact
// power-of-two scalings (and their 90 degree variants) with a whole-pixel offset, which bilinear
// sampling of the full image already averages exactly.
int automatic_level(const Float4& m, const Float2& offset) {
  const double k = std::max(std::hypot(m[0], m[2]), std::hypot(m[1], m[3]));
  int level = 0;
  for (int i = 0; i < 12; ++i)
    if (k >= std::pow(2.0, i + 0.5)) ++level;
  if (level > 0) {
    const bool diag = m[1] == 0.f && m[2] == 0.f && std::abs(m[0]) == std::abs(m[3]);
    const bool anti = m[0] == 0.f && m[3] == 0.f && std::abs(m[1]) == std::abs(m[2]);
    const double scale = diag ? std::abs(m[0]) : std::abs(m[1]);
    const double lg = std::log2(scale);
    if ((diag || anti) && scale >= 2 && near_int(lg) && near_int(offset[0] * scale) &&
        near_int(offset[1] * scale))
      --level;
  }
  return level;
}

void transformation(NodeContext& c) {
  Image zero;
  const int ch = c.output_channels[0];
  const Image& in = spatial::input_or_zero(c, 0, zero, ch);
  const Float4 m = c.f4("matrix22");
  const Float2 off = c.f2("offset");
  for (float v : m)
    if (!std::isfinite(v)) c.fail("params.matrix22", "matrix entries must be finite numbers");
  if (!std::isfinite(off[0]) || !std::isfinite(off[1]))
    c.fail("params.offset", "offset must be finite");
  const int filtering = c.i("filtering");
  if (filtering < 0 || filtering > 1)
    c.fail("params.filtering",
           "unknown filtering " + std::to_string(filtering) + " (0 bilinear, 1 nearest)");
  const int mipmode = c.i("mipmapmode");
  if (mipmode < 0 || mipmode > 1)
    c.fail("params.mipmapmode",
           "unknown mip mode " + std::to_string(mipmode) + " (0 automatic, 1 manual)");
  const Float4 matte4 = c.f4("mattecolor");
  float matte[4] = {matte4[0], matte4[1], matte4[2], matte4[3]};

  int max_level = 0;
  while ((in.width() >> max_level) > 1 || (in.height() >> max_level) > 1) ++max_level;
  int level = mipmode == 0 ? automatic_level(m, off) : c.i("manualmiplevel");
  if (level < 0) c.fail("params.manualmiplevel", "mip level must be >= 0");
  level = std::min(level, max_level);
  Image mip_storage;
  const Image* src = &in;
  for (int l = 0; l < level; ++l) {
    mip_storage = halve(*src, c.pool);
    src = &mip_storage;
  }

  const int w = c.width, h = c.height;
  const int sw = src->width(), sh = src->height();
  const Edge ex = spatial::edge_x(c.tiling, Edge::Matte),
             ey = spatial::edge_y(c.tiling, Edge::Matte);
  const bool nearest = filtering == 1;
  Image& out = c.new_output_uninit(0);
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* o = out.row(y);
      const double py = (y + 0.5) / h - 0.5;
      for (int x = 0; x < w; ++x) {
        const double px = (x + 0.5) / w - 0.5;
        const double qx = m[0] * px + m[2] * py + 0.5 + off[0];
        const double qy = m[1] * px + m[3] * py + 0.5 + off[1];
        float* dst = o + static_cast<size_t>(x) * ch;
        if (nearest) {
          const double fx = std::floor(qx * sw), fy = std::floor(qy * sh);
          const double lim = 1e9;
          const int ix = spatial::edge_index(static_cast<int>(std::clamp(fx, -lim, lim)), sw, ex);
          const int iy = spatial::edge_index(static_cast<int>(std::clamp(fy, -lim, lim)), sh, ey);
          const float* p = (ix < 0 || iy < 0) ? matte : src->at(ix, iy);
          for (int k = 0; k < ch; ++k) dst[k] = p[k];
        } else {
          spatial::bilinear_tap(*src, qx * sw - 0.5, qy * sh - 0.5, ex, ey, matte, dst);
        }
      }
    }
  });
}

// Gradient Map (Dynamic): reads a row (horizontal) or column (vertical) of input2 at the
// positions given by input1; corner-aligned bilinear, clamped at the ends.
void dyngradient(NodeContext& c) {
  const int ch = c.output_channels[0];
  Image zero;
  const Image& grad = spatial::input_or_zero(c, 1, zero, ch);
  const Image* value = c.inputs[0];
  const int sel = c.i("uvselector");
  if (sel < 0 || sel > 1)
    c.fail("params.uvselector",
           "unknown selector " + std::to_string(sel) + " (0 horizontal, 1 vertical)");
  const float coord = c.f("coordinate");
  if (!std::isfinite(coord)) c.fail("params.coordinate", "coordinate must be a finite number");
  const bool repeat = c.b("addressingrepeat");
  const int gw = grad.width(), gh = grad.height();
  auto address = [repeat](float v) -> float {
    if (!std::isfinite(v)) return 0.f;
    if (repeat) return v - std::floor(v);
    return std::clamp(v, 0.f, 1.f);
  };
  const float fixed = std::clamp(coord, 0.f, 1.f);
  Image& out = c.new_output_uninit(0);
  parallel_rows(c.pool, c.height, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* o = out.row(y);
      const float* vrow = value ? value->row(y) : nullptr;
      for (int x = 0; x < c.width; ++x) {
        const float v = address(vrow ? vrow[x] : 0.f);
        const float u = sel == 0 ? v : fixed, w = sel == 0 ? fixed : v;
        spatial::bilinear_tap(grad, u * (gw - 1), w * (gh - 1), spatial::Edge::Clamp,
                              spatial::Edge::Clamp, nullptr, o + static_cast<size_t>(x) * ch);
      }
    }
  });
}

}  // namespace

void register_spatial_transform_nodes(NodeRegistry& r) {
  r.add("transformation", transformation);
  r.add("dyngradient", dyngradient);
}

}  // namespace mm
