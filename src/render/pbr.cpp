#include "render/pbr.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/diagnostic.h"
#include "core/sampling.h"
#include "engine/engine.h"
#include "graph/graph.h"
#include "render/preview.h"

namespace mm {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;
// Smallest GGX alpha: keeps D finite for roughness 0 (a mirror highlight of a few samples).
constexpr float kMinAlpha = 0.002f;
constexpr float kDielectricF0 = 0.04f;
// Sphere scene camera: distance from the sphere centre and tan(half field of view).
constexpr float kSphereCameraDistance = 3.2f;
constexpr float kSphereTanHalfFov = 0.38f;
// Environment pyramid: level 0 is kEnvWidth x kEnvWidth/2 equirectangular.
constexpr int kEnvWidth = 256;
constexpr float kSunCosRadius = 0.99966f;  // cos(1.5 degrees): the drawn sun disc
constexpr float kSunDiscRadiance = 40.f;

struct V3 {
  float x = 0, y = 0, z = 0;
};
inline V3 operator+(V3 a, V3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline V3 operator-(V3 a, V3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline V3 operator*(V3 a, float s) {
  return {a.x * s, a.y * s, a.z * s};
}
inline V3 operator*(V3 a, V3 b) {
  return {a.x * b.x, a.y * b.y, a.z * b.z};
}
inline float dot(V3 a, V3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline V3 normalize(V3 a) {
  float l = std::sqrt(dot(a, a));
  return l > 0 ? a * (1.f / l) : V3{0, 0, 1};
}
inline V3 lerp(V3 a, V3 b, float t) {
  return a + (b - a) * t;
}
inline V3 from_array(const std::array<float, 3>& a) {
  return {a[0], a[1], a[2]};
}

// The material maps converted once for shading: base colour linear RGB (4 channels), normals
// decoded to unit tangent-space vectors (x right, y up the image, z out; 4 channels),
// roughness, metallic and height as 1 channel.
struct Prepared {
  Image base, normal, rough, metal, height;
};

Image constant(int channels, std::array<float, 4> v) {
  Image img(1, 1, channels);
  for (int c = 0; c < channels; ++c) img.data()[c] = v[c];
  return img;
}

void check_map(const ImagePtr& m, const char* field) {
  if (!m) return;
  if (m->empty()) throw UserError("", field, "map is empty");
  if (m->channels() != 1 && m->channels() != 4)
    throw UserError("", field,
                    "map must have 1 or 4 channels, got " + std::to_string(m->channels()));
}

// Shrinks a map to at most `max_w` pixels wide (area averaging) so that a tiled plane does not
// alias; the map's aspect ratio is kept.
Image fit(const Image& m, int max_w, ThreadPool& pool) {
  if (max_w <= 0 || m.width() <= max_w) return m;
  int h = std::max(
      1, static_cast<int>(std::lround(static_cast<double>(m.height()) * max_w / m.width())));
  return box_resize(m, max_w, h, &pool);
}

Prepared prepare(const MaterialMaps& maps, NormalConvention conv, int max_w, ThreadPool& pool) {
  check_map(maps.base_color, "maps.baseColor");
  check_map(maps.normal, "maps.normal");
  check_map(maps.roughness, "maps.roughness");
  check_map(maps.metallic, "maps.metallic");
  check_map(maps.height, "maps.height");
  auto gray = [&](const ImagePtr& m, float def) {
    if (!m) return constant(1, {def, 0, 0, 0});
    Image g = m->channels() == 1 ? *m : convert_channels(*m, 1);
    return fit(g, max_w, pool);
  };
  Prepared p;
  p.rough = gray(maps.roughness, 0.5f);
  p.metal = gray(maps.metallic, 0.f);
  p.height = gray(maps.height, 0.5f);

  // Base colour: decode sRGB before filtering so averages are taken in linear light.
  Image base = maps.base_color ? convert_channels(*maps.base_color, 4)
                               : constant(4, {0.5f, 0.5f, 0.5f, 1.f});
  for (size_t i = 0, n = base.pixel_count(); i < n; ++i)
    for (int c = 0; c < 3; ++c) base.data()[4 * i + c] = srgb_to_linear(base.data()[4 * i + c]);
  p.base = fit(base, max_w, pool);

  Image nm = maps.normal ? convert_channels(*maps.normal, 4) : constant(4, {0.5f, 0.5f, 1.f, 1.f});
  const float ysign = conv == NormalConvention::DirectX ? -1.f : 1.f;
  for (size_t i = 0, n = nm.pixel_count(); i < n; ++i) {
    float* px = nm.data() + 4 * i;
    V3 v{2.f * px[0] - 1.f, ysign * (2.f * px[1] - 1.f), 2.f * px[2] - 1.f};
    // A degenerate or backward-facing texel shades as flat rather than as a black hole.
    v = dot(v, v) > 1e-8f && v.z > 0 ? normalize(v) : V3{0, 0, 1};
    px[0] = v.x, px[1] = v.y, px[2] = v.z, px[3] = 0.f;
  }
  p.normal = fit(nm, max_w, pool);
  return p;
}

// Material values at a texture coordinate (tile units, wrapping).
struct Surface {
  V3 base;      // linear
  V3 n_ts;      // unit tangent-space normal
  float rough;  // perceptual roughness in [0, 1]
  float metal;
};

inline float sample1(const Image& img, float u, float v) {
  float o;
  sample_bilinear(img, u, v, &o);
  return o;
}

inline Surface sample_surface(const Prepared& p, float u, float v) {
  Surface s;
  float b[4], n[4];
  sample_bilinear(p.base, u, v, b);
  sample_bilinear(p.normal, u, v, n);
  s.base = {b[0], b[1], b[2]};
  s.n_ts = normalize({n[0], n[1], n[2]});
  s.rough = std::clamp(sample1(p.rough, u, v), 0.f, 1.f);
  s.metal = std::clamp(sample1(p.metal, u, v), 0.f, 1.f);
  return s;
}

// Texture coordinate after the parallax offset. t, b_up, n: the surface frame; view: unit
// vector towards the eye. A raised texel (height > 0.5) is met by the view ray before the
// reference surface, i.e. further towards the eye.
inline void parallax(const Prepared& p, float scale, V3 t, V3 b_up, V3 n, V3 view, float& u,
                     float& v) {
  if (scale == 0.f) return;
  const float d = scale * (sample1(p.height, u, v) - 0.5f);
  const float vz = std::max(dot(view, n), 0.3f);  // limits the offset at grazing angles
  u += dot(view, t) / vz * d;
  v -= dot(view, b_up) / vz * d;  // texture v runs down, b_up up
}

inline float alpha_of(float rough) {
  return std::max(rough * rough, kMinAlpha);
}

// Microfacet BRDF times cos(theta_l): f(l, v) * (n.l). All vectors unit; linear RGB.
inline V3 brdf_cos(const Surface& s, V3 n, V3 v, V3 l) {
  const float nl = dot(n, l);
  if (nl <= 0.f) return {};
  const float nv = std::max(dot(n, v), 1e-4f);
  const V3 h = normalize(v + l);
  const float nh = std::max(dot(n, h), 0.f);
  const float vh = std::max(dot(v, h), 0.f);
  const float a = alpha_of(s.rough), a2 = a * a;
  const float dd = nh * nh * (a2 - 1.f) + 1.f;
  const float d = a2 / (kPi * dd * dd);
  // Height-correlated Smith: V = G2 / (4 nl nv).
  const float vis = 0.5f / (nl * std::sqrt(nv * nv * (1.f - a2) + a2) +
                            nv * std::sqrt(nl * nl * (1.f - a2) + a2));
  const V3 f0 = lerp(V3{kDielectricF0, kDielectricF0, kDielectricF0}, s.base, s.metal);
  const float fw = std::pow(1.f - vh, 5.f);
  const V3 f = f0 + (V3{1, 1, 1} - f0) * fw;
  const V3 spec = f * (d * vis);
  const V3 diff = s.base * ((1.f - s.metal) / kPi);
  return (diff + spec) * nl;
}

// ---- environment -------------------------------------------------------------------------

inline void dir_to_equirect(V3 d, float& u, float& v) {
  u = std::atan2(d.x, -d.z) / (2.f * kPi) + 0.5f;
  v = std::acos(std::clamp(d.y, -1.f, 1.f)) / kPi;
}
inline V3 equirect_to_dir(float u, float v) {
  const float phi = (u - 0.5f) * 2.f * kPi, theta = v * kPi;
  return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

// Bilinear lookup in an equirectangular RGBA level: wraps in u, clamps in v.
inline V3 sample_equirect(const Image& img, float u, float v) {
  const int w = img.width(), h = img.height();
  float fx = u * w - 0.5f, fy = std::clamp(v * h - 0.5f, 0.f, static_cast<float>(h - 1));
  const float flx = std::floor(fx), fly = std::floor(fy);
  const int x0 = wrap_index(static_cast<int>(flx), w),
            x1 = wrap_index(static_cast<int>(flx) + 1, w);
  const int y0 = static_cast<int>(fly), y1 = std::min(y0 + 1, h - 1);
  const float tx = fx - flx, ty = fy - fly;
  const float *a = img.at(x0, y0), *b = img.at(x1, y0), *c = img.at(x0, y1), *d = img.at(x1, y1);
  V3 r;
  float* o = &r.x;
  for (int k = 0; k < 3; ++k) {
    const float top = a[k] + (b[k] - a[k]) * tx, bot = c[k] + (d[k] - c[k]) * tx;
    o[k] = top + (bot - top) * ty;
  }
  return r;
}

// The sphere's lighting: a pyramid of box-filtered equirectangular levels for the specular
// lobe (a level per roughness), order-2 spherical harmonics for diffuse irradiance, and the
// analytic sun when the procedural sky is used.
struct Environment {
  std::vector<Image> levels;
  V3 sh[9];
  bool sun = false;
  ImagePtr background;  // user map at full resolution; null: procedural sky

  V3 specular(V3 r, float alpha) const {
    // Pick the level whose texel angle matches the lobe width: the half-vector lobe spans
    // ~alpha radians, the reflected lobe twice that; level 0's texels span 2*pi/kEnvWidth.
    const float lod = std::clamp(std::log2(2.f * alpha * kEnvWidth / (2.f * kPi)), 0.f,
                                 static_cast<float>(levels.size() - 1));
    float u, v;
    dir_to_equirect(r, u, v);
    const int l0 = static_cast<int>(lod);
    const int l1 = std::min(l0 + 1, static_cast<int>(levels.size()) - 1);
    const float t = lod - l0;
    return lerp(sample_equirect(levels[l0], u, v), sample_equirect(levels[l1], u, v), t);
  }

  // Irradiance (Ramamoorthi and Hanrahan 2001) for unit normal n.
  V3 irradiance(V3 n) const {
    constexpr float c1 = 0.429043f, c2 = 0.511664f, c3 = 0.743125f, c4 = 0.886227f, c5 = 0.247708f;
    const float x = n.x, y = n.y, z = n.z;
    V3 e = sh[8] * (c1 * (x * x - y * y)) + sh[6] * (c3 * z * z) + sh[0] * c4 - sh[6] * c5 +
           (sh[4] * (x * y) + sh[7] * (x * z) + sh[5] * (y * z)) * (2.f * c1) +
           (sh[3] * x + sh[1] * y + sh[2] * z) * (2.f * c2);
    return {std::max(e.x, 0.f), std::max(e.y, 0.f), std::max(e.z, 0.f)};
  }

  V3 seen(V3 d) const {
    if (background) {
      float u, v, px[4];
      dir_to_equirect(d, u, v);
      sample_bilinear(*background, u, v, px);
      return {px[0], px[1], px[2]};
    }
    V3 c = from_array(sky_radiance({d.x, d.y, d.z}));
    if (dot(d, from_array(kSunDirection)) > kSunCosRadius)
      c = c + V3{kSunDiscRadiance, kSunDiscRadiance, kSunDiscRadiance};
    return c;
  }
};

Environment make_environment(const ImagePtr& user, ThreadPool& pool) {
  Environment env;
  const int w = kEnvWidth, h = kEnvWidth / 2;
  Image base;
  if (user) {
    if (user->empty()) throw UserError("", "environment", "environment map is empty");
    env.background =
        user->channels() == 4 ? user : std::make_shared<const Image>(convert_channels(*user, 4));
    base = box_resize(*env.background, w, h, &pool);
  } else {
    env.sun = true;
    base = Image::uninitialized(w, h, 4);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        V3 d = equirect_to_dir((x + 0.5f) / w, (y + 0.5f) / h);
        auto s = sky_radiance({d.x, d.y, d.z});
        float* px = base.at(x, y);
        px[0] = s[0], px[1] = s[1], px[2] = s[2], px[3] = 1.f;
      }
  }
  // Non-finite or negative texels (a broken EXR) would poison every level.
  for (size_t i = 0; i < base.size(); ++i)
    if (!std::isfinite(base.data()[i]) || base.data()[i] < 0.f) base.data()[i] = 0.f;

  // Spherical-harmonic projection, each texel weighted by its solid angle.
  for (auto& c : env.sh) c = {};
  for (int y = 0; y < h; ++y) {
    const float theta = (y + 0.5f) / h * kPi;
    const float dw = (2.f * kPi / w) * (kPi / h) * std::sin(theta);
    for (int x = 0; x < w; ++x) {
      const V3 d = equirect_to_dir((x + 0.5f) / w, (y + 0.5f) / h);
      const float* px = base.at(x, y);
      const V3 l = V3{px[0], px[1], px[2]} * dw;
      const float ys[9] = {0.282095f,
                           0.488603f * d.y,
                           0.488603f * d.z,
                           0.488603f * d.x,
                           1.092548f * d.x * d.y,
                           1.092548f * d.y * d.z,
                           0.315392f * (3.f * d.z * d.z - 1.f),
                           1.092548f * d.x * d.z,
                           0.546274f * (d.x * d.x - d.y * d.y)};
      for (int k = 0; k < 9; ++k) env.sh[k] = env.sh[k] + l * ys[k];
    }
  }

  env.levels.push_back(std::move(base));
  while (env.levels.back().height() > 1) {
    const Image& prev = env.levels.back();
    env.levels.push_back(box_resize(prev, prev.width() / 2, prev.height() / 2, &pool));
  }
  return env;
}

// Split-sum environment BRDF, analytic fit of Karis ("Physically based shading on mobile"):
// the specular response to a unit environment is F0 * a + b.
inline void env_brdf(float rough, float nv, float& a, float& b) {
  const float r0 = rough * -1.f + 1.f, r1 = rough * -0.0275f + 0.0425f;
  const float r2 = rough * -0.572f + 1.04f, r3 = rough * 0.022f - 0.04f;
  const float a004 = std::min(r0 * r0, std::exp2(-9.28f * nv)) * r0 + r1;
  a = a004 * -1.04f + r2;
  b = a004 * 1.04f + r3;
}

// ---- scenes ------------------------------------------------------------------------------

void validate(const RenderOptions& o) {
  auto bad = [](const char* field, const std::string& msg) { throw UserError("", field, msg); };
  if (o.size < 1 || o.size > 8192)
    bad("render.size", "render size must be in [1, 8192], got " + std::to_string(o.size));
  if (o.supersample < 1 || o.supersample > 8)
    bad("render.supersample",
        "supersampling must be in [1, 8], got " + std::to_string(o.supersample));
  if (o.tiles < 1 || o.tiles > 64)
    bad("render.tiles", "tiling must be in [1, 64], got " + std::to_string(o.tiles));
  if (!std::isfinite(o.height_scale) || std::abs(o.height_scale) > 1.f)
    bad("render.height_scale", "height scale must be in [-1, 1]");
  if (!std::isfinite(o.camera_distance) || o.camera_distance < 1.05f || o.camera_distance > 1e4f)
    bad("render.camera_distance", "camera distance must be in [1.05, 10000]");
  if (!std::isfinite(o.light_intensity) || o.light_intensity < 0.f)
    bad("render.light_intensity", "light intensity must be a finite value >= 0");
  if (!std::isfinite(o.sphere_tiles) || o.sphere_tiles <= 0.f || o.sphere_tiles > 256.f)
    bad("render.sphere_tiles", "sphere tiling must be in (0, 256]");
  if (!std::isfinite(o.ambient) || o.ambient < 0.f)
    bad("render.ambient", "ambient must be a finite value >= 0");
}

// Runs `shade(sample_x, sample_y) -> linear RGB` over the supersampled grid (coordinates in
// [0, 1)^2, y down) and writes the box-filtered pixels.
template <class Shade>
Image raster(const RenderOptions& o, ThreadPool& pool, const Shade& shade) {
  const int n = o.size, s = o.supersample;
  Image img = Image::uninitialized(n, n, 4);
  const float inv = 1.f / (static_cast<float>(n) * s);
  const float weight = 1.f / (s * s);
  parallel_rows(pool, n, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* row = img.row(y);
      for (int x = 0; x < n; ++x) {
        V3 acc;
        for (int sy = 0; sy < s; ++sy)
          for (int sx = 0; sx < s; ++sx) {
            V3 c = shade((x * s + sx + 0.5f) * inv, (y * s + sy + 0.5f) * inv);
            if (!o.linear)
              c = {std::clamp(c.x, 0.f, 1.f), std::clamp(c.y, 0.f, 1.f), std::clamp(c.z, 0.f, 1.f)};
            acc = acc + c;
          }
        acc = acc * weight;
        float* px = row + 4 * x;
        if (o.linear) {
          px[0] = acc.x, px[1] = acc.y, px[2] = acc.z;
        } else {
          px[0] = linear_to_srgb(acc.x), px[1] = linear_to_srgb(acc.y);
          px[2] = linear_to_srgb(acc.z);
        }
        px[3] = 1.f;
      }
    }
  });
  return img;
}

Image render_plane(const MaterialMaps& maps, const RenderOptions& o, ThreadPool& pool) {
  // Screen samples per tile bound the useful map resolution.
  const Prepared p = prepare(maps, o.normal, o.size * o.supersample / o.tiles, pool);
  const float dist = o.camera_distance;
  const V3 cam{0, 0, dist};
  const float intensity = o.light_intensity * kPi * dist * dist;
  const V3 t{1, 0, 0}, b_up{0, 1, 0}, nz{0, 0, 1};
  const float tiles = static_cast<float>(o.tiles);
  return raster(o, pool, [&](float sx, float sy) {
    // The field of view is chosen so that the plane's [-1, 1]^2 exactly fills the image.
    const V3 pos{2.f * sx - 1.f, 1.f - 2.f * sy, 0.f};
    const V3 to_cam = cam - pos;
    const float r2 = dot(to_cam, to_cam);
    const V3 view = to_cam * (1.f / std::sqrt(r2));
    float u = sx * tiles, v = sy * tiles;
    parallax(p, o.height_scale * tiles, t, b_up, nz, view, u, v);
    const Surface s = sample_surface(p, u, v);
    const V3 n = normalize(t * s.n_ts.x + b_up * s.n_ts.y + nz * s.n_ts.z);
    return brdf_cos(s, n, view, view) * (intensity / r2);  // the light is at the camera
  });
}

// The capture setup (docs/render.md): sky radiance kCaptureSky from the whole upper
// hemisphere (diffuse and split-sum specular), plus a directional key light of irradiance
// kCaptureKey (on a surface facing it) from azimuth 135 degrees (upper left) and elevation 35.
constexpr float kCaptureSky = 0.55f;
constexpr float kCaptureKey = 0.75f;
constexpr float kCaptureAzimuth = 2.356194f;    // 135 degrees
constexpr float kCaptureElevation = 0.610865f;  // 35 degrees

Image render_capture(const MaterialMaps& maps, const RenderOptions& o, ThreadPool& pool) {
  const Prepared p = prepare(maps, o.normal, o.size * o.supersample / o.tiles, pool);
  const V3 view{0, 0, 1};
  const V3 key{std::cos(kCaptureElevation) * std::cos(kCaptureAzimuth),
               std::cos(kCaptureElevation) * std::sin(kCaptureAzimuth),
               std::sin(kCaptureElevation)};
  const V3 t{1, 0, 0}, b_up{0, 1, 0}, nz{0, 0, 1};
  const float tiles = static_cast<float>(o.tiles);
  return raster(o, pool, [&](float sx, float sy) {
    const Surface s = sample_surface(p, sx * tiles, sy * tiles);
    const V3 n = normalize(t * s.n_ts.x + b_up * s.n_ts.y + nz * s.n_ts.z);
    const float nv = std::max(dot(n, view), 1e-4f);
    float ea, eb;
    env_brdf(s.rough, nv, ea, eb);
    const V3 f0 = lerp(V3{kDielectricF0, kDielectricF0, kDielectricF0}, s.base, s.metal);
    const V3 sky = (s.base * (1.f - s.metal) + f0 * ea + V3{eb, eb, eb}) * kCaptureSky;
    return sky + brdf_cos(s, n, view, key) * (kCaptureKey * kPi);
  });
}

Image render_sphere(const MaterialMaps& maps, const RenderOptions& o, ThreadPool& pool) {
  const Prepared p = prepare(maps, o.normal, 0, pool);
  const Environment env = make_environment(o.environment, pool);
  const V3 cam{0, 0, kSphereCameraDistance};
  const V3 sun = normalize(from_array(kSunDirection));
  const V3 sun_e = from_array(kSunIrradiance);
  const float ambient = o.ambient * kPi;
  const float tu = 2.f * o.sphere_tiles, tv = o.sphere_tiles;
  return raster(o, pool, [&](float sx, float sy) -> V3 {
    const V3 dir = normalize(
        {(2.f * sx - 1.f) * kSphereTanHalfFov, (1.f - 2.f * sy) * kSphereTanHalfFov, -1.f});
    const float b = dot(cam, dir), c = dot(cam, cam) - 1.f;
    const float disc = b * b - c;
    if (disc < 0.f) return env.seen(dir);
    const V3 pos = cam + dir * (-b - std::sqrt(disc));
    const V3 ng = normalize(pos);
    const V3 view = dir * -1.f;
    // Spherical coordinates: phi around +y (0 facing the camera, growing to the right),
    // theta from the north pole; u follows phi, v follows theta (down the image).
    const float phi = std::atan2(ng.x, ng.z);
    const float theta = std::acos(std::clamp(ng.y, -1.f, 1.f));
    const V3 t{std::cos(phi), 0.f, -std::sin(phi)};
    const V3 b_up{-std::cos(theta) * std::sin(phi), std::sin(theta),
                  -std::cos(theta) * std::cos(phi)};
    float u = (phi / (2.f * kPi) + 0.5f) * tu, v = theta / kPi * tv;
    parallax(p, o.height_scale, t, b_up, ng, view, u, v);
    const Surface s = sample_surface(p, u, v);
    V3 n = normalize(t * s.n_ts.x + b_up * s.n_ts.y + ng * s.n_ts.z);
    float nv = dot(n, view);
    if (nv < 1e-3f) {  // a normal facing away from the eye: bend it back to the silhouette
      n = normalize(n + view * (1e-3f - nv));
      nv = std::max(dot(n, view), 1e-4f);
    }
    const V3 diffuse_albedo = s.base * (1.f - s.metal);
    V3 col = diffuse_albedo * (1.f / kPi) * (env.irradiance(n) + V3{ambient, ambient, ambient});
    const V3 r = n * (2.f * nv) - view;
    float ea, eb;
    env_brdf(s.rough, nv, ea, eb);
    const V3 f0 = lerp(V3{kDielectricF0, kDielectricF0, kDielectricF0}, s.base, s.metal);
    col = col + env.specular(r, alpha_of(s.rough)) * (f0 * ea + V3{eb, eb, eb});
    if (env.sun) col = col + brdf_cos(s, n, view, sun) * sun_e;
    return col;
  });
}

}  // namespace

float srgb_to_linear(float v) {
  if (v <= 0.04045f) return v / 12.92f;
  return std::pow((v + 0.055f) / 1.055f, 2.4f);
}

float linear_to_srgb(float v) {
  if (v <= 0.0031308f) return v * 12.92f;
  return 1.055f * std::pow(v, 1.f / 2.4f) - 0.055f;
}

std::array<float, 3> sky_radiance(const std::array<float, 3>& d) {
  if (d[1] < 0.f) return kSkyGround;
  const float t = std::sqrt(std::min(d[1], 1.f));
  std::array<float, 3> c;
  for (int k = 0; k < 3; ++k) c[k] = kSkyHorizon[k] + (kSkyZenith[k] - kSkyHorizon[k]) * t;
  return c;
}

Image render_material(const MaterialMaps& maps, const RenderOptions& options) {
  validate(options);
  ThreadPool& pool = options.pool ? *options.pool : ThreadPool::global();
  if (options.scene == Scene::Capture) return render_capture(maps, options, pool);
  return options.scene == Scene::Plane ? render_plane(maps, options, pool)
                                       : render_sphere(maps, options, pool);
}

MaterialMaps maps_from_outputs(const Graph& g, const EvalResult& result,
                               std::vector<std::string>* guessed) {
  MaterialMaps m;
  auto slot_of = [&](const std::string& u) -> ImagePtr* {
    return u == "baseColor"   ? &m.base_color
           : u == "normal"    ? &m.normal
           : u == "roughness" ? &m.roughness
           : u == "metallic"  ? &m.metallic
           : u == "height"    ? &m.height
                              : nullptr;
  };
  auto str = [](const Node& n, const char* key) -> std::string {
    auto it = n.params.find(key);
    if (it == n.params.end()) return {};
    const auto* s = std::get_if<std::string>(&it->second.value);
    return s ? *s : std::string();
  };
  auto image_of = [&](size_t i) -> ImagePtr {
    const NodeResult& nr = result.nodes[i];
    return nr.outputs.empty() ? nullptr : nr.outputs[0];
  };
  const size_t n = std::min(g.nodes.size(), result.nodes.size());
  for (size_t i = 0; i < n; ++i) {
    const Node& node = g.nodes[i];
    if (node.type != "output" || str(node, "usage").empty() || !image_of(i)) continue;
    ImagePtr* slot = slot_of(canonical_usage(str(node, "usage")));
    if (slot && !*slot) *slot = image_of(i);
  }
  // Usages missing from the file: Designer's outputs are often named, not tagged.
  for (size_t i = 0; i < n; ++i) {
    const Node& node = g.nodes[i];
    if (node.type != "output" || !str(node, "usage").empty() || !image_of(i)) continue;
    std::string from = str(node, "identifier");
    UsageGuess guess = guess_usage(from);
    if (guess.usage.empty()) {
      from = str(node, "label");
      guess = guess_usage(from);
    }
    ImagePtr* slot = guess.usage.empty() ? nullptr : slot_of(guess.usage);
    if (!slot || *slot) continue;
    ImagePtr img = image_of(i);
    if (guess.inverted) {
      auto inv = std::make_shared<Image>(*img);
      float* p = inv->data();
      const int c = inv->channels();
      for (size_t k = 0, count = inv->pixel_count(); k < count; ++k)
        for (int j = 0; j < std::min(c, 3); ++j) p[k * c + j] = 1.f - p[k * c + j];
      img = std::move(inv);
    }
    *slot = std::move(img);
    if (guessed)
      guessed->push_back(guess.usage + " from output '" + from + "'" +
                         (guess.inverted ? " (glossiness, inverted)" : ""));
  }
  return m;
}

Scene parse_scene(std::string_view s, const std::string& field) {
  if (s == "plane") return Scene::Plane;
  if (s == "sphere") return Scene::Sphere;
  if (s == "capture") return Scene::Capture;
  throw UserError("", field,
                  "unknown scene '" + std::string(s) + "' (expected plane, sphere or capture)");
}

NormalConvention parse_normal_convention(std::string_view s, const std::string& field) {
  if (s == "directx") return NormalConvention::DirectX;
  if (s == "opengl") return NormalConvention::OpenGL;
  throw UserError("", field,
                  "unknown normal format '" + std::string(s) + "' (expected directx or opengl)");
}

}  // namespace mm
