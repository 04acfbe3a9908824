// Library transforms: Safe Transform, Non-Square Transform, Mirror, Skew, Swirl, Cartesian to
// Polar, Polar to Cartesian, Quad Transform, Trapezoid Transform and Shape Mapper. Every node
// is an inverse mapping: each output pixel centre is mapped to a source UV that is sampled
// bilinearly (or nearest) from the input, wrapping on tiled axes. Colour and grayscale variants
// share one implementation (the output's channel count decides).
#include <cmath>

#include "core/hash.h"
#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/xform_common.h"

namespace mm {
namespace {

using spatial::Edge;
using xform::kTau;

double fract(double v) {
  return v - std::floor(v);
}

// ---------------------------------------------------------------------------------------------
// Safe Transform: q = M (p - c) + c + offset with M = scale R(angle), sampled from the mip level
// that matches the minification. Safe rotation snaps the angle to eighths of a turn (an odd
// eighth scales by sqrt 2: the matrix then has integer entries, so the result still tiles);
// offsets snap to whole pixels and the tile lattice is aligned with the output's corner.

void safe_transform(NodeContext& c) {
  Image zero;
  const Image& in = xform::input(c, 0, zero);
  const int tile = c.i("tile");
  if (tile < 1 || tile > 256)
    c.fail("params.tile", "tile must be between 1 and 256, got " + std::to_string(tile));
  const bool safe = c.b("tile_safe_rotation");
  const int symmetry = xform::choice(c, "symmetry", 0, 3);
  const int mipmode = xform::choice(c, "mipmapmode", 0, 1);
  const int manual = c.i("manualmiplevel");
  if (manual < 0 || manual > 13)
    c.fail("params.manualmiplevel", "manualmiplevel must be between 0 and 13");
  const int offset_mode = xform::choice(c, "offset_mode", 0, 1);
  Float2 off = xform::finite_f2(c, "offset");
  const float rotation = xform::finite_f(c, "rotation");

  double angle = rotation, scale = tile;
  bool integer_matrix = false;
  if (safe) {
    const double k = std::round(rotation * 8.0);
    angle = k / 8.0;
    if (std::fmod(std::abs(k), 2.0) == 1.0) scale *= std::sqrt(2.0);
    integer_matrix = true;
  }
  const double ca = std::cos(kTau * angle), sa = std::sin(kTau * angle);
  double m[4] = {scale * ca, scale * sa, -scale * sa, scale * ca};  // column-major like matrix22
  if (integer_matrix)
    for (double& e : m) e = std::round(e);  // exact lattice (cos/sin of eighths are not)
  if (offset_mode == 1) {
    const uint64_t s = hash_u64(0x736166655f6f6666ULL, c.seed);
    off = Float2{hash_float(s, 1), hash_float(s, 2)};
  }
  const int w = c.width, h = c.height;
  double ox = std::round(off[0] * w) / w, oy = std::round(off[1] * h) / h;
  if (integer_matrix) {
    // Put a source tile corner on the output's corner: q(0, 0) must be a whole number.
    ox -= fract(-0.5 * (m[0] + m[2]) + 0.5);
    oy -= fract(-0.5 * (m[1] + m[3]) + 0.5);
  } else if (tile % 2 == 0) {
    ox += 0.5;
    oy += 0.5;
  }
  const int level = mipmode == 0 ? xform::mip_level_for(scale) : manual;
  Image mip_storage;
  const Image& src = xform::mip(in, level, mip_storage, c.pool);
  const bool fx = symmetry == 1 || symmetry == 3, fy = symmetry == 2 || symmetry == 3;
  Image& out = c.new_output_uninit(0);
  const xform::Sampler s = xform::tiled_sampler(c, Edge::Clamp);
  xform::remap(c, src, out, s, nullptr, [&](double u, double v, double& su, double& sv) {
    const double px = u - 0.5, py = v - 0.5;
    su = m[0] * px + m[2] * py + 0.5 + ox;
    sv = m[1] * px + m[3] * py + 0.5 + oy;
    if (fx) su = 1.0 - su;
    if (fy) sv = 1.0 - sv;
    return true;
  });
}

// ---------------------------------------------------------------------------------------------
// Non-Square Transform: the rotation happens in square pixels (so a 2:1 image is not sheared),
// then each axis repeats its own tile count. Safe rotation snaps to quarter turns.

void non_square_transform(NodeContext& c) {
  Image zero;
  const Image& in = xform::input(c, 0, zero);
  const int mode = xform::choice(c, "tile_mode", 0, 1);
  const Int2 tile = c.i2("tile");
  if (tile[0] < 1 || tile[1] < 1 || tile[0] > 256 || tile[1] > 256)
    c.fail("params.tile", "tile counts must be between 1 and 256");
  const bool safe = c.b("tile_safe_rotation");
  const Float2 off = xform::finite_f2(c, "offset");
  const float rotation = xform::finite_f(c, "rotation");
  const xform::Background bg(xform::finite_f4(c, "background_color"), c.output_channels[0]);
  const int w = c.width, h = c.height;
  double tx = tile[0], ty = tile[1];
  if (mode == 0) {  // automatic: tile[0] squares along the shorter side, more along the longer
    tx = tile[0] * std::max(1.0, static_cast<double>(w) / h);
    ty = tile[0] * std::max(1.0, static_cast<double>(h) / w);
  }
  const double angle = safe ? std::round(rotation * 4.0) / 4.0 : rotation;
  double ca = std::cos(kTau * angle), sa = std::sin(kTau * angle);
  if (safe) ca = std::round(ca), sa = std::round(sa);
  const double ox = std::round(off[0] * w) / w, oy = std::round(off[1] * h) / h;
  const int level = xform::mip_level_for(std::max(tx, ty));
  Image mip_storage;
  const Image& src = xform::mip(in, level, mip_storage, c.pool);
  Image& out = c.new_output_uninit(0);
  const xform::Sampler s = xform::tiled_sampler(c, Edge::Matte, bg.v);
  xform::remap(c, src, out, s, bg.v, [&](double u, double v, double& su, double& sv) {
    const double dx = (u - 0.5) * w, dy = (v - 0.5) * h;  // pixels from the centre
    const double rx = ca * dx - sa * dy, ry = sa * dx + ca * dy;
    su = rx / w * tx + 0.5 + ox;
    sv = ry / h * ty + 0.5 + oy;
    return true;
  });
}

// ---------------------------------------------------------------------------------------------
// Mirror: X keeps the side left of axis_x and reflects it onto the right (invert swaps the
// sides); Y measures its axis as 1 - axis_y from the top and keeps the upper side; Corner copies
// one quadrant into the other three.

void mirror(NodeContext& c) {
  Image zero;
  const Image& in = xform::input(c, 0, zero);
  const int type = xform::choice(c, "mirror_type", 0, 2);
  const int corner = xform::choice(c, "corner_type", 0, 3);
  const double ax = xform::finite_f(c, "axis_x"), ay = 1.0 - xform::finite_f(c, "axis_y");
  const bool ix = c.b("invert_x"), iy = c.b("invert_y");
  Image& out = c.new_output_uninit(0);
  const xform::Sampler s = xform::tiled_sampler(c, Edge::Clamp);
  xform::remap(c, in, out, s, nullptr, [&](double u, double v, double& su, double& sv) {
    if (type == 0) {
      if (ix ? u < ax : u > ax) su = 2.0 * ax - u;
    } else if (type == 1) {
      if (iy ? v < ay : v > ay) sv = 2.0 * ay - v;
    } else {
      const bool right = corner == 1 || corner == 3, bottom = corner >= 2;
      if ((u >= 0.5) != right) su = 1.0 - u;
      if ((v >= 0.5) != bottom) sv = 1.0 - v;
    }
    return true;
  });
}

// ---------------------------------------------------------------------------------------------
// Skew: a shear with Amount as the off-diagonal term; the aligned edge (top/left, centre or
// bottom/right) stays in place. The image wraps, so the shear tiles.

void skew(NodeContext& c) {
  Image zero;
  const Image& in = xform::input(c, 0, zero);
  const int axis = xform::choice(c, "Axis", 0, 1);
  const int align = xform::choice(c, "Align", 0, 2);
  const double amount = xform::finite_f(c, "Amount");
  const double pivot = align == 0 ? 0.5 : (align == 1 ? 0.0 : 1.0);
  Image& out = c.new_output_uninit(0);
  const xform::Sampler s = xform::tiled_sampler(c, Edge::Clamp);
  xform::remap(c, in, out, s, nullptr, [&](double u, double v, double& su, double& sv) {
    if (axis == 0)
      su = u + amount * (v - pivot);
    else
      sv = v + amount * (u - pivot);
    return true;
  });
}

// ---------------------------------------------------------------------------------------------
// Swirl: in the space s = M (p - c - offset), a point at distance d turns by
// amount 2 pi max(0.5 - d, 0)^2; with the default 2x matrix the twist covers a disc of radius
// 0.25 around the (offset) centre.

void swirl(NodeContext& c) {
  Image zero;
  const Image& in = xform::input(c, 0, zero);
  const double amount = xform::finite_f(c, "amount");
  const Float2 off = xform::finite_f2(c, "offset");
  const Float4 m = xform::finite_f4(c, "matrix22");
  const double det = static_cast<double>(m[0]) * m[3] - static_cast<double>(m[1]) * m[2];
  if (std::abs(det) < 1e-9) c.fail("params.matrix22", "matrix22 must be invertible");
  const double i0 = m[3] / det, i1 = -m[1] / det, i2 = -m[2] / det, i3 = m[0] / det;
  Image& out = c.new_output_uninit(0);
  const xform::Sampler s = xform::tiled_sampler(c, Edge::Clamp);
  xform::remap(c, in, out, s, nullptr, [&](double u, double v, double& su, double& sv) {
    const double px = u - 0.5 - off[0], py = v - 0.5 - off[1];
    const double sx = m[0] * px + m[2] * py, sy = m[1] * px + m[3] * py;
    const double t = std::max(0.5 - std::hypot(sx, sy), 0.0);
    if (t <= 0.0) return true;
    const double a = kTau * amount * t * t, ca = std::cos(a), sa = std::sin(a);
    const double rx = ca * sx - sa * sy, ry = sa * sx + ca * sy;
    su = i0 * rx + i2 * ry + 0.5 + off[0];
    sv = i1 * rx + i3 * ry + 0.5 + off[1];
    return true;
  });
}

// ---------------------------------------------------------------------------------------------
// Cartesian to Polar: the output's axes are angle (x, one turn from the +x direction, growing
// clockwise on screen) and radius (y, 0 at the centre to 0.5 at the bottom row). Polar to
// Cartesian is its inverse: the input's x is read as angle, y as radius.

void cartesian_to_polar(NodeContext& c) {
  Image zero;
  const Image& in = xform::input(c, 0, zero);
  Image& out = c.new_output_uninit(0);
  const xform::Sampler s = xform::tiled_sampler(c, Edge::Clamp);
  xform::remap(c, in, out, s, nullptr, [&](double u, double v, double& su, double& sv) {
    const double a = kTau * u, r = 0.5 * v;
    su = 0.5 + r * std::cos(a);
    sv = 0.5 + r * std::sin(a);
    return true;
  });
}

void polar_to_cartesian(NodeContext& c) {
  Image zero;
  const Image& in = xform::input(c, 0, zero);
  Image& out = c.new_output_uninit(0);
  xform::Sampler s = xform::tiled_sampler(c, Edge::Clamp);
  s.ey = Edge::Clamp;  // the radius axis never wraps (the corners read the outermost ring)
  xform::remap(c, in, out, s, nullptr, [&](double u, double v, double& su, double& sv) {
    const double dx = u - 0.5, dy = v - 0.5;
    su = fract(std::atan2(dy, dx) / kTau);
    sv = 2.0 * std::hypot(dx, dy);
    return true;
  });
}

// ---------------------------------------------------------------------------------------------
// Quad Transform: the unit square is mapped onto the quad p00 p10 p11 p01 (bilinear patch);
// each output point solves for its patch coordinates (s, t). A patch point is front-facing when
// the patch's Jacobian has a positive determinant (the quad keeps the square's orientation).

struct QuadHit {
  double s, t;
  bool front;
};

// Up to two (s, t) with P(s, t) = p where P(s, t) = a + b s + c t + d s t.
int quad_inverse(const double a[2], const double b[2], const double cc[2], const double d[2],
                 double px, double py, QuadHit hits[2]) {
  // From the x and y equations: (s * (b + d t)) = p - a - c t; eliminate s.
  const double qx = px - a[0], qy = py - a[1];
  // (b + d t) x (q - c t) = 0 (2D cross product) -> A t^2 + B t + C = 0
  auto cross = [](double ux, double uy, double vx, double vy) { return ux * vy - uy * vx; };
  const double A = cross(d[0], d[1], -cc[0], -cc[1]);
  const double B = cross(b[0], b[1], -cc[0], -cc[1]) + cross(d[0], d[1], qx, qy);
  const double C = cross(b[0], b[1], qx, qy);
  double ts[2];
  int nt = 0;
  if (std::abs(A) < 1e-12) {
    if (std::abs(B) > 1e-12) ts[nt++] = -C / B;
  } else {
    const double disc = B * B - 4 * A * C;
    if (disc >= 0) {
      const double r = std::sqrt(disc);
      ts[nt++] = (-B + r) / (2 * A);
      ts[nt++] = (-B - r) / (2 * A);
    }
  }
  int n = 0;
  for (int i = 0; i < nt; ++i) {
    const double t = ts[i];
    const double ex = b[0] + d[0] * t, ey = b[1] + d[1] * t;
    const double fx = qx - cc[0] * t, fy = qy - cc[1] * t;
    const double s = std::abs(ex) > std::abs(ey) ? fx / ex : (std::abs(ey) > 1e-12 ? fy / ey : 0.0);
    // Jacobian columns dP/ds = b + d t, dP/dt = c + d s.
    const double det = cross(ex, ey, cc[0] + d[0] * s, cc[1] + d[1] * s);
    hits[n++] = {s, t, det > 0};
  }
  return n;
}

void quad_transform(NodeContext& c) {
  Image zero;
  const Image& in = xform::input(c, 0, zero);
  const int culling = xform::choice(c, "culling", 0, 3);
  const bool tiling = c.b("enable_tiling");
  xform::Sampler s = xform::tiled_sampler(c, Edge::Clamp);
  s.nearest = xform::choice(c, "sampling", 0, 1) == 1;
  const Float2 p00 = xform::finite_f2(c, "p00"), p01 = xform::finite_f2(c, "p01"),
               p10 = xform::finite_f2(c, "p10"), p11 = xform::finite_f2(c, "p11");
  const xform::Background bg(xform::finite_f4(c, "background_color"), c.output_channels[0]);
  double a[2], b[2], cc[2], d[2];
  for (int k = 0; k < 2; ++k) {
    a[k] = p00[k];
    b[k] = p10[k] - p00[k];
    cc[k] = p01[k] - p00[k];
    d[k] = p11[k] - p10[k] - p01[k] + p00[k];
  }
  Image& out = c.new_output_uninit(0);
  xform::remap(c, in, out, s, bg.v, [&](double u, double v, double& su, double& sv) {
    QuadHit hits[2];
    const int n = quad_inverse(a, b, cc, d, u, v, hits);
    const QuadHit* best = nullptr;
    int best_rank = 0;
    for (int i = 0; i < n; ++i) {
      const QuadHit& hit = hits[i];
      if (!tiling && (hit.s < 0 || hit.s > 1 || hit.t < 0 || hit.t > 1)) continue;
      // Rank: 0 culled; higher wins (f-b: front over back; b-f: back over front).
      int rank = 0;
      switch (culling) {
        case 0:
          rank = hit.front ? 1 : 0;
          break;
        case 1:
          rank = hit.front ? 0 : 1;
          break;
        case 2:
          rank = hit.front ? 2 : 1;
          break;
        default:
          rank = hit.front ? 1 : 2;
          break;
      }
      if (rank > best_rank) best_rank = rank, best = &hit;
    }
    if (!best) return false;
    su = best->s;
    sv = best->t;
    return true;
  });
}

// ---------------------------------------------------------------------------------------------
// Trapezoid Transform: each row is scaled horizontally about the centre by 1 + stretch, the
// stretch interpolated from top_stretch (top row) to bottom_stretch (bottom row); what the
// narrowed rows leave uncovered shows the background.

void trapezoid_transform(NodeContext& c) {
  Image zero;
  const Image& in = xform::input(c, 0, zero);
  xform::Sampler s = xform::tiled_sampler(c, Edge::Clamp);
  s.nearest = xform::choice(c, "sampling", 0, 1) == 1;
  s.ex = Edge::Clamp;
  const double top = xform::finite_f(c, "top_stretch"),
               bottom = xform::finite_f(c, "bottom_stretch");
  const ParamDef* bgdef = c.def.find_param("background_color");
  Float4 bgc{0, 0, 0, 1};
  if (bgdef && bgdef->type == ValueType::Float4)
    bgc = xform::finite_f4(c, "background_color");
  else
    bgc[0] = xform::finite_f(c, "background_color");
  const xform::Background bg(bgc, c.output_channels[0]);
  Image& out = c.new_output_uninit(0);
  xform::remap(c, in, out, s, bg.v, [&](double u, double v, double& su, double& sv) {
    const double k = 1.0 + top + (bottom - top) * v;
    if (k <= 1e-6) return false;
    su = 0.5 + (u - 0.5) / k;
    sv = v;
    return su >= 0.0 && su <= 1.0;
  });
}

// ---------------------------------------------------------------------------------------------
// Shape Mapper: the input pattern is bent around a circle (or a regular polygon) pattern_amount
// times: along the shape runs the pattern's x, across a band of `width` centred on the shape's
// radius runs its y (top outwards). Radius and width are in half the image's shorter side.

void shape_mapper(NodeContext& c) {
  Image zero;
  const Image& in = xform::input(c, 0, zero);
  const int amount = c.i("pattern_amount");
  if (amount < 1 || amount > 1024)
    c.fail("params.pattern_amount", "pattern_amount must be between 1 and 1024");
  const int shape = xform::choice(c, "shape", 0, 1);
  const int segments = c.i("segments");
  if (segments < 3 || segments > 256)
    c.fail("params.segments", "segments must be between 3 and 256");
  const double radius = 0.5 * xform::finite_f(c, "radius"),
               width = 0.5 * xform::finite_f(c, "width");
  if (width <= 0.0) c.fail("params.width", "width must be positive");
  const double rotation = xform::finite_f(c, "rotation");
  const bool flip = c.b("flip_one_in_two");
  xform::Sampler s;
  s.ex = Edge::Wrap;
  s.ey = Edge::Clamp;
  const float zero_px[4] = {0.f, 0.f, 0.f, 0.f};
  const double half_seg = std::numbers::pi / segments;
  const double aspect_x = static_cast<double>(c.width) / std::min(c.width, c.height),
               aspect_y = static_cast<double>(c.height) / std::min(c.width, c.height);
  Image& out = c.new_output_uninit(0);
  xform::remap(c, in, out, s, zero_px, [&](double u, double v, double& su, double& sv) {
    const double dx = (u - 0.5) * aspect_x, dy = (v - 0.5) * aspect_y;
    double r = std::hypot(dx, dy);
    double t = fract(std::atan2(dy, dx) / kTau - rotation);  // fraction of the way around
    if (shape == 1) {
      // Polygon: radial distance measured so the polygon's edges sit at r, and the position
      // along the perimeter measured along each edge.
      const double seg = t * segments;
      const double k = std::floor(seg);
      const double phi = (seg - k) * 2.0 * half_seg - half_seg;  // angle from the edge's middle
      r *= std::cos(phi) / std::cos(half_seg);
      t = (k + 0.5 + 0.5 * std::tan(phi) / std::tan(half_seg)) / segments;
    }
    sv = (radius + 0.5 * width - r) / width;
    if (sv < 0.0 || sv > 1.0) return false;
    const double along = t * amount;
    su = fract(along);
    if (flip && static_cast<int64_t>(std::floor(along)) % 2 == 1) sv = 1.0 - sv;
    return true;
  });
}

}  // namespace

void register_xform_transform_nodes(NodeRegistry& r) {
  r.add("safe_transform", safe_transform);
  r.add("safe_transform_grayscale", safe_transform);
  r.add("non_square_transform", non_square_transform);
  r.add("non_square_transform_grayscale", non_square_transform);
  r.add("non_square_transform_greyscale", non_square_transform);
  r.add("mirror", mirror);
  r.add("mirror_grayscale", mirror);
  r.add("skew", skew);
  r.add("skew_grayscale", skew);
  r.add("swirl", swirl);
  r.add("swirl_grayscale", swirl);
  r.add("cartesian_to_polar", cartesian_to_polar);
  r.add("cartesian_to_polar_grayscale", cartesian_to_polar);
  r.add("polar_to_cartesian", polar_to_cartesian);
  r.add("polar_to_cartesian_grayscale", polar_to_cartesian);
  r.add("quad_transform", quad_transform);
  r.add("quad_transform_grayscale", quad_transform);
  r.add("trapezoid_transform", trapezoid_transform);
  r.add("trapezoid_transform_grayscale", trapezoid_transform);
  r.add("shape_mapper", shape_mapper);
}

}  // namespace mm
