// Library splatters: Splatter (grayscale), Splatter Color and Scratches 1. One stamp per cell of
// a 2^Grid_Number quadtree grid, each moved (disorder), turned, resized and dimmed at random,
// combined by max over a background, then levelled to the output range. Cells wrap, so stamps
// crossing the border reappear on the other side and the result tiles.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/sampling.h"
#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/lib_common.h"
#include "nodes/pattern_stamp_mip.h"

namespace mm {
namespace {

using lib::clamp01;
constexpr float kDeg = std::numbers::pi_v<float> / 180.f;

struct Stamp {
  float cx, cy;    // centre in cell units from the cell corner
  float ca, sa;    // rotation
  float ihx, ihy;  // inverse half size (cell units)
  float lum;       // gray intensity, or colour variation for the colour splatter
  float hue[3];    // per-stamp colour multipliers (colour splatter)
};

struct SplatterSetup {
  int n = 16;  // cells per side
  float reach = 1.f;
  float pan_u = 0.f, pan_v = 0.f;
  float out_min = 0.f, out_max = 1.f;
  bool nearest = false;
  bool mipmap = false;        // image_input_filtering bilinear_mipmap
  float fw = 1.f, fh = 1.f;   // output size in pixels (mip levels)
  std::vector<Stamp> stamps;  // n x n, row-major
};

// Reads the parameters shared by every splatter and draws the per-cell stamps. `lum_param` is
// the name of the luminance (or colour) variation parameter.
SplatterSetup setup_splatter(NodeContext& c, bool has_output_range, const char* lum_param) {
  SplatterSetup s;
  const int grid = lib::grid_param(c, "Grid_Number", 0, 8);
  s.n = 1 << grid;
  const float w = c.f("Pattern_size_width") / 100.f, h = c.f("Pattern_size_height") / 100.f;
  const float rot = c.f("Rotation"), rot_var = c.f("Rotation_Var");
  const float disorder = c.f("Disorder");
  const float size_var = clamp01(c.f("Size_Var"));
  const float lum_var = clamp01(c.f(lum_param));
  float gain = 1.f, dis_angle = 0.f;
  bool dis_random = true;
  if (c.def.find_param("Gain")) gain = c.f("Gain");
  if (c.def.find_param("Disorder_Angle")) dis_angle = c.f("Disorder_Angle");
  if (c.def.find_param("Disorder_Random")) dis_random = c.b("Disorder_Random");
  if (c.def.find_param("Pan_X")) {
    s.pan_u = c.f("Pan_X") / 100.f;
    s.pan_v = c.f("Pan_Y") / 100.f;
  }
  if (has_output_range) {
    s.out_min = c.f("Output_Min");
    s.out_max = c.f("Output_Max");
  }
  if (c.def.find_param("image_input_filtering")) {
    const int filtering = c.i("image_input_filtering");
    s.nearest = filtering == lib::kFilterNearest;
    s.mipmap = filtering == lib::kFilterMipmap;
  }
  s.fw = static_cast<float>(c.width);
  s.fh = static_cast<float>(c.height);
  for (float v :
       {w, h, rot, rot_var, disorder, gain, dis_angle, s.pan_u, s.pan_v, s.out_min, s.out_max})
    if (!std::isfinite(v)) c.fail("params", "splatter parameters must be finite numbers");
  if (w < 0.f) c.fail("params.Pattern_size_width", "Pattern_size_width must not be negative");
  if (h < 0.f) c.fail("params.Pattern_size_height", "Pattern_size_height must not be negative");

  const float nf = static_cast<float>(s.n);
  // Disorder moves a stamp by up to Disorder / 1000 of the image (in cells: times n).
  const float dis_cells = std::abs(disorder) * 1e-3f * nf;
  s.reach = 0.5f * std::sqrt(w * w + h * h) + dis_cells + 0.5f;
  const uint64_t s_dist = lib::stream(c.seed, 301), s_dir = lib::stream(c.seed, 302),
                 s_rot = lib::stream(c.seed, 303), s_size = lib::stream(c.seed, 304),
                 s_lum = lib::stream(c.seed, 305), s_r = lib::stream(c.seed, 306),
                 s_g = lib::stream(c.seed, 307), s_b = lib::stream(c.seed, 308);
  s.stamps.resize(static_cast<size_t>(s.n) * s.n);
  parallel_rows(c.pool, s.n, [&](int j0, int j1) {
    for (int j = j0; j < j1; ++j)
      for (int i = 0; i < s.n; ++i) {
        Stamp& st = s.stamps[static_cast<size_t>(j) * s.n + i];
        const float dist = dis_cells * lib::rnd(s_dist, i, j);
        const float dir = dis_random ? lib::kTau * lib::rnd(s_dir, i, j) : dis_angle * kDeg;
        st.cx = 0.5f + dist * std::cos(dir);
        st.cy = 0.5f - dist * std::sin(dir);  // angles counter-clockwise with y up
        const float a = (rot + rot_var * lib::rnd(s_rot, i, j)) * kDeg;
        st.ca = std::cos(a);
        st.sa = std::sin(a);
        const float k = 1.f - size_var * lib::rnd(s_size, i, j);
        st.ihx = (w * k > 1e-6f) ? 2.f / (w * k) : 0.f;
        st.ihy = (h * k > 1e-6f) ? 2.f / (h * k) : 0.f;
        st.lum = gain * (1.f - lum_var * lib::rnd(s_lum, i, j));
        st.hue[0] = 1.f - lum_var * lib::rnd(s_r, i, j);
        st.hue[1] = 1.f - lum_var * lib::rnd(s_g, i, j);
        st.hue[2] = 1.f - lum_var * lib::rnd(s_b, i, j);
      }
  });
  return s;
}

// Visits the stamps covering UV (u, v): fn(stamp, px, py) with (px, py) in stamp space [-1, 1]².
template <class Fn>
inline void visit_stamps(const SplatterSetup& s, float u, float v, Fn&& fn) {
  lib::for_cells(u - s.pan_u, v - s.pan_v, s.n, s.n, s.reach,
                 [&](int i, int j, float lx, float ly) {
                   const Stamp& st = s.stamps[static_cast<size_t>(j) * s.n + i];
                   if (st.ihx == 0.f || st.ihy == 0.f) return;
                   const float dx = lx - st.cx, dy = ly - st.cy;
                   // Undo the stamp's rotation (counter-clockwise on screen, y down in UV).
                   const float px = (st.ca * dx - st.sa * dy) * st.ihx;
                   const float py = (st.sa * dx + st.ca * dy) * st.ihy;
                   if (std::abs(px) >= 1.f || std::abs(py) >= 1.f) return;
                   fn(st, px, py);
                 });
}

// Mip level of a stamp over `img` for the mipmapped filtering (0 without a pyramid). The stamp's
// half-size in UV is 1 / (ihx n); its turn is the opposite of (ca, sa), which the footprint
// ignores.
inline float splat_lod(const SplatterSetup& s, const Stamp& st, const Image& img,
                       const lib::MipPyramid* mip) {
  if (!mip) return 0.f;
  const float nf = static_cast<float>(s.n);
  return lib::stamp_lod(img, 1.f / (st.ihx * nf), 1.f / (st.ihy * nf), st.ca, -st.sa, s.fw, s.fh);
}

// The Source at stamp coordinates (px, py), with the node's filtering, into out (img.channels()
// values).
inline void sample_source(const Image& img, const SplatterSetup& s, const Stamp& st,
                          const lib::MipPyramid* mip, float px, float py, float* out) {
  const float su = 0.5f * (px + 1.f), sv = 0.5f * (py + 1.f);
  if (s.nearest) {
    std::copy_n(sample_nearest(img, su, sv), img.channels(), out);
  } else if (mip) {
    lib::sample_mip(*mip, splat_lod(s, st, img, mip), su, sv, out);
  } else {
    sample_bilinear(img, su, sv, out);
  }
}

inline float sample_gray(const Image& img, const SplatterSetup& s, const Stamp& st,
                         const lib::MipPyramid* mip, float px, float py) {
  float smp[4];
  sample_source(img, s, st, mip, px, py, smp);
  return smp[0];
}

void splatter(NodeContext& c) {
  const SplatterSetup s = setup_splatter(c, true, "Lum_Var");
  const float bg = c.f("Background_color");
  const Image* src = c.input("Source");
  const lib::StampMips mips(&src, 1, s.mipmap, c.pool);
  lib::generate(c, [&](float u, float v) {
    float acc = bg;
    visit_stamps(s, u, v, [&](const Stamp& st, float px, float py) {
      // Unconnected Source: a bell spot, so the node shows its layout on its own.
      const float p = src ? sample_gray(*src, s, st, mips.pyramid(0), px, py)
                          : lib::pattern_profile(lib::kBell, px, py, 0.f, 0.f);
      acc = std::max(acc, p * st.lum);
    });
    return clamp01(s.out_min + (s.out_max - s.out_min) * clamp01(acc));
  });
}

// Scratches 1: long thin strokes splattered with large random rotations; each stroke is a line
// along the stamp's long (y) axis, one tenth of the stamp wide, fading towards both ends.
void scratches_1(NodeContext& c) {
  const SplatterSetup s = setup_splatter(c, false, "Lum_Var");
  lib::generate(c, [&](float u, float v) {
    float acc = 0.f;
    visit_stamps(s, u, v, [&](const Stamp& st, float px, float py) {
      const float across = std::max(1.f - std::abs(px) * 10.f, 0.f);
      const float along = 1.f - py * py;
      acc = std::max(acc, across * along * st.lum);
    });
    return clamp01(acc);
  });
}

void splatter_color(NodeContext& c) {
  const SplatterSetup s = setup_splatter(c, true, "Color_Var");
  const Float4 bg = c.f4("Background_Color");
  const Image* src = c.input("Source");
  const Image* src_alpha = c.input("Source_alpha");
  const Image* sources[2] = {src, src_alpha};
  const lib::StampMips mips(sources, 2, s.mipmap, c.pool);
  Image& out = c.new_output_uninit(0);
  const int w = out.width(), h = out.height(), ch = out.channels();
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* row = out.row(y);
      const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(h);
      for (int x = 0; x < w; ++x) {
        const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(w);
        float col[4] = {bg[0], bg[1], bg[2], bg[3]};
        float best = 0.f;  // the most opaque stamp wins (max blending by coverage)
        visit_stamps(s, u, v, [&](const Stamp& st, float px, float py) {
          float rgba[4] = {1.f, 1.f, 1.f, 1.f};
          if (src) sample_source(*src, s, st, mips.pyramid(0), px, py, rgba);
          float a = src_alpha
                        ? sample_gray(*src_alpha, s, st, mips.pyramid(1), px, py)
                        : (src ? rgba[3] : lib::pattern_profile(lib::kDisc, px, py, 0.f, 0.f));
          a = clamp01(a * st.lum);
          if (a > best) {
            best = a;
            for (int k = 0; k < 3; ++k) col[k] = bg[k] + (rgba[k] * st.hue[k] - bg[k]) * a;
            col[3] = std::max(bg[3], a);
          }
        });
        for (int k = 0; k < 3; ++k)
          col[k] = clamp01(s.out_min + (s.out_max - s.out_min) * clamp01(col[k]));
        if (ch == 1) {
          row[x] = 0.299f * col[0] + 0.587f * col[1] + 0.114f * col[2];
        } else {
          float* d = row + 4 * x;
          for (int k = 0; k < 4; ++k) d[k] = clamp01(col[k]);
        }
      }
    }
  });
}

}  // namespace

void register_pattern_splatter_nodes(NodeRegistry& r) {
  r.add("splatter", splatter);
  r.add("splatter_color", splatter_color);
  r.add("scratches_1", scratches_1);
}

}  // namespace mm
