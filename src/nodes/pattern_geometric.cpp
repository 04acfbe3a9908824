// Geometric library patterns: star, cube 3D, meshes, bricks 1-3 and the two-point
// and angular gradients. All analytic per pixel (continuous functions of UV, antialiased over
// one pixel); the periodic ones use integer repetitions so they tile.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/lib_common.h"

namespace mm {
namespace {

using lib::clamp01;
using lib::kTau;
constexpr float kPi = std::numbers::pi_v<float>;

void require_finite(const NodeContext& c, std::initializer_list<float> values, const char* field) {
  for (float v : values)
    if (!std::isfinite(v))
      c.fail(std::string("params.") + field, std::string(field) + " must be a finite number");
}

// ---------------------------------------------------------------------------------------------
// Star: a regular star of `branches` points, tip up, filled white, antialiased.

// Signed distance (positive inside) from (x, y) (y up, centre at the origin) to a regular star
// with n tips at radius r_out and inner vertices at radius r_in. The plane is folded into one
// half sector, where the nearest edge is the segment from the tip to the inner vertex.
float star_sdf(float x, float y, int n, float r_out, float r_in) {
  const float half = kPi / static_cast<float>(n);
  const float r = std::sqrt(x * x + y * y);
  float a = std::atan2(x, y);  // angle from the up axis
  a = std::fmod(a + half, 2.f * half);
  if (a < 0.f) a += 2.f * half;
  a = std::abs(a - half);
  const float qx = r * std::sin(a), qy = r * std::cos(a);
  const float ex = r_in * std::sin(half), ey = r_in * std::cos(half) - r_out;  // B - A
  const float wx = qx, wy = qy - r_out;                                        // q - A
  const float t = clamp01((wx * ex + wy * ey) / (ex * ex + ey * ey));
  const float dx = wx - ex * t, dy = wy - ey * t;
  const float d = std::sqrt(dx * dx + dy * dy);
  return (ex * wy - ey * wx) < 0.f ? d : -d;
}

constexpr float kStarInnerRatio = 0.4f;

void star(NodeContext& c) {
  const int n = lib::grid_param(c, "branches", 2, 64);
  const float scale = c.f("scale");
  require_finite(c, {scale}, "scale");
  const float r_out = 0.5f * std::max(scale, 0.f);
  const float r_in = kStarInnerRatio * r_out;
  const float aa = lib::pixel_uv(c);
  lib::generate(c, [&](float u, float v) {
    if (r_out <= 0.f) return 0.f;
    return clamp01(star_sdf(u - 0.5f, 0.5f - v, n, r_out, r_in) / aa + 0.5f);
  });
}

// ---------------------------------------------------------------------------------------------
// Cube 3D: an isometric view of a box, the three visible faces in three grays.

constexpr float kCubeTop = 1.f, kCubeLeft = 0.6f, kCubeRight = 0.3f;
constexpr float kCubeView = 2.f;  // world span of the image (a unit cube fills ~80% of it)

// Shade of the box face hit by the orthographic ray through screen point (sx, sy) (y up), or 0.
float cube_shade(float sx, float sy, float hx, float hy, float hz) {
  // Camera looking along -(1, 1, 1): screen right (1, -1, 0)/sqrt2, up (-1, -1, 2)/sqrt6.
  constexpr float r2 = 0.70710678f, r6 = 0.40824829f, r3 = 0.57735027f;
  const float ox = sx * r2 - sy * r6 + 10.f * r3;
  const float oy = -sx * r2 - sy * r6 + 10.f * r3;
  const float oz = 2.f * sy * r6 + 10.f * r3;
  const float d = -r3;  // every component of the ray direction
  // Slabs: entering time per axis is (o - h) / -d on the visible (+) side.
  const float tx0 = (ox - hx) / -d, tx1 = (ox + hx) / -d;
  const float ty0 = (oy - hy) / -d, ty1 = (oy + hy) / -d;
  const float tz0 = (oz - hz) / -d, tz1 = (oz + hz) / -d;
  const float t_in = std::max({tx0, ty0, tz0});
  const float t_out = std::min({tx1, ty1, tz1});
  if (t_in > t_out) return 0.f;
  if (t_in == tz0) return kCubeTop;
  return t_in == ty0 ? kCubeLeft : kCubeRight;
}

void cube_3d(NodeContext& c) {
  const Float3 size = c.f3("size");
  require_finite(c, {size[0], size[1], size[2]}, "size");
  const float hx = 0.5f * std::max(size[0], 0.f), hy = 0.5f * std::max(size[1], 0.f),
              hz = 0.5f * std::max(size[2], 0.f);
  // 2 x 2 supersampling of the hard face edges.
  const float du = 0.25f / static_cast<float>(c.width), dv = 0.25f / static_cast<float>(c.height);
  lib::generate(c, [&](float u, float v) {
    if (hx <= 0.f || hy <= 0.f) return 0.f;
    float s = 0.f;
    for (float oy : {-dv, dv})
      for (float ox : {-du, du})
        s += cube_shade((u + ox - 0.5f) * kCubeView, (0.5f - v - oy) * kCubeView, hx, hy, hz);
    return 0.25f * s;
  });
}

// ---------------------------------------------------------------------------------------------
// Meshes: woven wire meshes on a Tiling x Tiling lattice, optionally turned by 45 degrees (the
// lattice is then laid along the diagonals, which keeps the image periodic).

// Lattice coordinates of UV: Tiling cells per side, or the diagonal lattice.
inline void mesh_coords(float u, float v, float t, bool diag, float& x, float& y) {
  if (diag) {
    x = (u + v) * t;
    y = (v - u) * t;
  } else {
    x = u * t;
    y = v * t;
  }
}

// Height of a plain-weave mesh: round wires of half-width hw (cell units) along both axes, each
// going over and under its crossings (horizontal wire j is on top where i + j is even).
float plain_weave(float x, float y, float hw, float amp) {
  const float fx = lib::fract(x) - 0.5f, fy = lib::fract(y) - 0.5f;
  const float i = std::floor(x), j = std::floor(y);
  float best = 0.f;
  // Horizontal wire of row j (centre line y = j + 0.5).
  if (std::abs(fy) < hw) {
    const float prof = std::sqrt(1.f - (fy / hw) * (fy / hw));
    const float e = amp * std::cos(kPi * (x - 0.5f + j));
    best = std::max(best, 0.5f * prof + e + amp);
  }
  // Vertical wire of column i.
  if (std::abs(fx) < hw) {
    const float prof = std::sqrt(1.f - (fx / hw) * (fx / hw));
    const float e = -amp * std::cos(kPi * (y - 0.5f + i));
    best = std::max(best, 0.5f * prof + e + amp);
  }
  return best / (0.5f + 2.f * amp);
}

void mesh_1(NodeContext& c) {
  const int t = lib::grid_param(c, "Tiling", 1, 256);
  const bool diag = c.b("Rotate_45_Degrees");
  // The over-under order repeats every two wires, so Tiling counts 2 x 2 wire units.
  lib::generate(c, [&](float u, float v) {
    float x, y;
    mesh_coords(u, v, 2.f * static_cast<float>(t), diag, x, y);
    return clamp01(plain_weave(x, y, 0.3f, 0.25f));
  });
}

// Mesh 2: a perforated plate, one rounded square hole per cell with bevelled rims.
void mesh_2(NodeContext& c) {
  const int t = lib::grid_param(c, "Tiling", 1, 256);
  const bool diag = c.b("Rotate_45_Degrees");
  const float aa = lib::pixel_uv(c) * static_cast<float>(t) * (diag ? 2.f : 1.f);
  lib::generate(c, [&](float u, float v) {
    float x, y;
    mesh_coords(u, v, static_cast<float>(t), diag, x, y);
    const float fx = std::abs(lib::fract(x) - 0.5f), fy = std::abs(lib::fract(y) - 0.5f);
    // Rounded square of half-size 0.32 and corner radius 0.12 (cell units).
    const float qx = std::max(fx - 0.2f, 0.f), qy = std::max(fy - 0.2f, 0.f);
    const float d = std::sqrt(qx * qx + qy * qy) - 0.12f;  // > 0 on the plate
    // Bevel 0.08 wide from the hole rim, antialiased at the rim.
    return clamp01(lib::smoothstep01(d / 0.08f) * clamp01(d / aa + 0.5f));
  });
}

// ---------------------------------------------------------------------------------------------
// Bricks 1-3: running-bond layouts of 4 x 8 bricks (repeated Tiling times) with mortar gaps,
// bevels, optional rounded corners and per-brick random luminance.

struct BrickStyle {
  int tiling = 1;
  float gap = 0.04f;      // mortar, fraction of the brick half extent (x; y uses the same UV)
  float bevel = 0.15f;    // bevel width, fraction of the brick half height
  float roundness = 0.f;  // 0 sharp corners, 1 round
  float lum_var = 0.f;    // random darkening of each brick
  bool pillow = false;    // smooth (pillowed) profile instead of a linear bevel
  uint64_t s_lum = 0;
};

constexpr int kBrickCols = 4, kBrickRows = 8;

float brick_height(const BrickStyle& s, float u, float v, float px_uv) {
  const int nx = kBrickCols * s.tiling, ny = kBrickRows * s.tiling;
  const float y = v * static_cast<float>(ny);
  const int row = std::min(static_cast<int>(y), ny - 1);
  const float x = u * static_cast<float>(nx) - 0.5f * static_cast<float>(row & 1);
  const int col = lib::wrap(static_cast<int>(std::floor(x)), nx);
  // Local position in UV from the brick centre, and the brick half extents.
  const float cw = 1.f / static_cast<float>(nx), ch = 1.f / static_cast<float>(ny);
  const float lx = (lib::fract(x) - 0.5f) * cw, ly = (y - static_cast<float>(row) - 0.5f) * ch;
  const float gap_uv = s.gap * 0.5f * ch;
  const float hx = 0.5f * cw - gap_uv, hy = 0.5f * ch - gap_uv;
  if (hx <= 0.f || hy <= 0.f) return 0.f;
  // Distance inside the brick (UV) per axis, combined sharp (min) to round (euclidean).
  const float bw = std::max(s.bevel * hy, 1e-6f);
  const float dx = hx - std::abs(lx), dy = hy - std::abs(ly);
  if (dx <= 0.f || dy <= 0.f) return 0.f;
  const float sharp = std::min(dx, dy);
  const float ox = std::max(bw - dx, 0.f), oy = std::max(bw - dy, 0.f);
  const float rounded = bw - std::sqrt(ox * ox + oy * oy);
  const float dist = sharp + (rounded - sharp) * clamp01(s.roundness);
  if (dist <= 0.f) return 0.f;
  float h = clamp01(dist / bw);
  if (s.pillow) h = std::sqrt(h * (2.f - h));  // quarter-circle shoulder
  h *= clamp01(dist / px_uv + 0.5f);           // antialiased outer edge
  if (s.lum_var > 0.f) h *= 1.f - s.lum_var * lib::rnd(s.s_lum, col, row);
  return h;
}

uint64_t lum_stream(const NodeContext& c) {
  return lib::stream(c.seed ^ (static_cast<uint32_t>(c.i("Lum_seed")) * 2654435761u), 201);
}

void brick_1(NodeContext& c) {
  BrickStyle s;
  s.tiling = lib::grid_param(c, "Tiling", 1, 64);
  s.bevel = clamp01(c.f("Bevel"));
  s.gap = clamp01(c.f("Gap"));
  const float px = lib::pixel_uv(c);
  lib::generate(c, [&](float u, float v) { return brick_height(s, u, v, px); });
}

void brick_2(NodeContext& c) {
  BrickStyle s;
  s.tiling = lib::grid_param(c, "Tiling", 1, 64);
  s.bevel = clamp01(c.f("Bevel"));
  s.gap = clamp01(c.f("Gap"));
  s.lum_var = clamp01(c.f("Lum_Var"));
  s.s_lum = lum_stream(c);
  const float px = lib::pixel_uv(c);
  lib::generate(c, [&](float u, float v) { return brick_height(s, u, v, px); });
}

void brick_3(NodeContext& c) {
  BrickStyle s;
  s.tiling = lib::grid_param(c, "Tiling", 1, 64);
  s.bevel = 0.5f;
  s.gap = 0.16f;
  s.pillow = true;
  s.roundness = clamp01(c.f("Roundness"));
  s.lum_var = clamp01(c.f("Lum_Var"));
  s.s_lum = lum_stream(c);
  const float px = lib::pixel_uv(c);
  lib::generate(c, [&](float u, float v) { return brick_height(s, u, v, px); });
}

// ---------------------------------------------------------------------------------------------
// Gradients.

// Gradient Linear 3: a triangle ramp per repetition, 0 at both ends and 1 at `position`.
void gradient_linear_3(NodeContext& c) {
  const int tiling = lib::grid_param(c, "Tiling", 1, 256);
  const float pos = clamp01(c.f("position"));
  const int rot = c.i("rotation");
  if (rot < 0 || rot > 1)
    c.fail("params.rotation", "rotation must be 0 (vertical) or 1 (horizontal)");
  const float t = static_cast<float>(tiling);
  lib::generate(c, [&](float u, float v) {
    const float s = lib::fract(t * (rot == 0 ? 1.f - v : u));
    if (pos <= 0.f) return 1.f - s;
    if (pos >= 1.f) return s;
    return clamp01(std::min(s / pos, (1.f - s) / (1.f - pos)));
  });
}

// Gradient Axial: black at point_1 rising linearly to white at point_2, clamped beyond.
void gradient_axial(NodeContext& c) {
  const Float2 p1 = c.f2("point_1"), p2 = c.f2("point_2");
  require_finite(c, {p1[0], p1[1], p2[0], p2[1]}, "point_1");
  const float dx = p2[0] - p1[0], dy = p2[1] - p1[1], len2 = dx * dx + dy * dy;
  lib::generate(c, [&](float u, float v) {
    if (len2 <= 1e-12f) return 0.f;
    return clamp01(((u - p1[0]) * dx + (v - p1[1]) * dy) / len2);
  });
}

// Gradient Radial: white at point_1 falling linearly to black at the distance of point_2.
void gradient_radial(NodeContext& c) {
  const Float2 p1 = c.f2("point_1"), p2 = c.f2("point_2");
  require_finite(c, {p1[0], p1[1], p2[0], p2[1]}, "point_1");
  const float radius = std::hypot(p2[0] - p1[0], p2[1] - p1[1]);
  lib::generate(c, [&](float u, float v) {
    if (radius <= 1e-6f) return 0.f;
    return clamp01(1.f - std::hypot(u - p1[0], v - p1[1]) / radius);
  });
}

// Gradient Circular: the angle around the image centre as a 0-1 ramp (a conic gradient),
// starting at `angle` turns from the right-pointing axis and running counter-clockwise.
void gradient_circular(NodeContext& c) {
  const float angle = c.f("angle");
  require_finite(c, {angle}, "angle");
  lib::generate(c, [&](float u, float v) {
    const float a = std::atan2(0.5f - v, u - 0.5f) / kTau;  // turns, counter-clockwise, y up
    return lib::fract(a - angle);
  });
}

// ---------------------------------------------------------------------------------------------
// Polygon 2: a regular polygon with sides bent outward (Curve > 0, towards the circumcircle) or
// inward (Curve < 0), filled white or with a ramp from the rim (Gradient), repeated Tiling times.

void polygon_2(NodeContext& c) {
  const int sides = lib::grid_param(c, "Sides", 3, 256);
  const int tiling = lib::grid_param(c, "Tiling", 1, 256);
  const float scale = c.f("Scale"), curve = std::clamp(c.f("Curve"), -1.f, 1.f);
  const float grad = clamp01(c.f("Gradient"));
  require_finite(c, {scale, curve, grad}, "Scale");
  const float t = static_cast<float>(tiling);
  const float r_circ = 0.5f * std::max(scale, 0.f);  // in tile units
  const float half = kPi / static_cast<float>(sides);
  const float apothem = r_circ * std::cos(half);
  const float aa = lib::pixel_uv(c) * t;
  const float shift = (tiling % 2 == 0) ? 0.5f : 0.f;  // a shape at the image centre, as shape
  lib::generate(c, [&](float u, float v) {
    if (r_circ <= 0.f) return 0.f;
    const float x = lib::fract(u * t + shift) - 0.5f, y = 0.5f - lib::fract(v * t + shift);
    const float rho = std::sqrt(x * x + y * y);
    // Angle from the top vertex folded into [-half, half] around an edge normal.
    float a = std::atan2(x, y) - half;
    a = std::fmod(a, 2.f * half);
    if (a < 0.f) a += 2.f * half;
    a -= half;
    const float r_poly = apothem / std::cos(a);
    const float r = r_poly + curve * (r_circ - r_poly);
    const float inside = r - rho;
    if (inside <= -aa) return 0.f;
    const float cover = clamp01(inside / aa + 0.5f);
    if (grad <= 0.f) return cover;
    return cover * clamp01(inside / (grad * std::max(r, 1e-6f)));
  });
}

// ---------------------------------------------------------------------------------------------
// Alveolus: a honeycomb of domed cells separated by dark walls.

void alveolus(NodeContext& c) {
  const int cols = lib::grid_param(c, "Tiling", 1, 256);
  const float wall = clamp01(c.f("Interstice_Width"));
  // An even number of rows keeps the half-cell row offset periodic; rows are spaced by
  // sqrt(3)/2 so the cells are close to regular hexagons.
  constexpr float kRowH = 0.8660254f;
  const int rows = std::max(2, 2 * static_cast<int>(std::lround(cols / (2.f * kRowH))));
  const float sx = static_cast<float>(cols), sy = static_cast<float>(rows) * kRowH;
  const float w = 0.12f * wall;  // half wall width in cell units
  lib::generate(c, [&](float u, float v) {
    const float X = u * sx, Y = v * sy;
    const int j0 = static_cast<int>(std::floor(Y / kRowH));
    float d1 = 1e9f, d2 = 1e9f, c1x = 0, c1y = 0, c2x = 0, c2y = 0;
    for (int j = j0 - 1; j <= j0 + 1; ++j) {
      const float off = (lib::wrap(j, rows) & 1) ? 0.5f : 0.f;
      const float cy = (static_cast<float>(j) + 0.5f) * kRowH;
      const int i0 = static_cast<int>(std::floor(X - off));
      for (int i = i0 - 1; i <= i0 + 1; ++i) {
        const float cx = static_cast<float>(i) + 0.5f + off;
        const float d = (X - cx) * (X - cx) + (Y - cy) * (Y - cy);
        if (d < d1) {
          d2 = d1, c2x = c1x, c2y = c1y;
          d1 = d, c1x = cx, c1y = cy;
        } else if (d < d2) {
          d2 = d, c2x = cx, c2y = cy;
        }
      }
    }
    // Exact distance to the wall (the bisector of the two nearest centres).
    const float sep = std::hypot(c2x - c1x, c2y - c1y);
    const float e = (d2 - d1) / (2.f * sep);
    const float inner = 0.5f - w;  // wall-to-centre distance left for the dome
    if (e <= w) return 0.f;
    const float t = std::min((e - w) / inner, 1.f);
    return clamp01(std::sqrt(t * (2.f - t)));  // round dome from the wall to the centre
  });
}

}  // namespace

void register_pattern_geometric_nodes(NodeRegistry& r) {
  r.add("star", star);
  r.add("cube_3d", cube_3d);
  r.add("mesh_1", mesh_1);
  r.add("mesh_2", mesh_2);
  r.add("brick_1", brick_1);
  r.add("brick_2", brick_2);
  r.add("brick_3", brick_3);
  r.add("gradient_linear_3", gradient_linear_3);
  r.add("gradient_axial", gradient_axial);
  r.add("gradient_radial", gradient_radial);
  r.add("gradient_circular", gradient_circular);
  r.add("polygon_2", polygon_2);
  r.add("alveolus", alveolus);
}

}  // namespace mm
