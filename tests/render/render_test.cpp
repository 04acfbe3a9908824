// Analytic checks of the PBR renderer (src/render/pbr.h).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "core/diagnostic.h"
#include "engine/engine.h"
#include "graph/graph.h"
#include "render/pbr.h"
#include "support/golden.h"

namespace mm {
namespace {

constexpr double kPi = std::numbers::pi;

ImagePtr solid(float v) {
  return std::make_shared<const Image>(4, 4, 1, v);
}

ImagePtr solid_rgb(float r, float g, float b) {
  auto img = std::make_shared<Image>(4, 4, 4);
  for (size_t i = 0; i < img->pixel_count(); ++i) {
    float* p = img->data() + 4 * i;
    p[0] = r, p[1] = g, p[2] = b, p[3] = 1.f;
  }
  return img;
}

// sRGB decoding written out independently of the renderer's.
double decode(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

RenderOptions exact_plane(int size = 33) {
  RenderOptions o;
  o.scene = Scene::Plane;
  o.size = size;  // odd: the centre pixel looks exactly along the normal
  o.supersample = 1;
  o.linear = true;
  return o;
}

const float* centre(const Image& img) {
  return img.at(img.width() / 2, img.height() / 2);
}

// At the centre n = v = l = h: D = 1 / (pi a^2), F = F0, Smith G = 1 so V = G / (4 nl nv) = 1/4.
// Radiance = (base / pi + D F / 4) * E with irradiance E = pi * light_intensity.
double expected_centre(double base_linear, double f0, double metallic, double roughness,
                       double intensity) {
  const double a = roughness * roughness;
  const double d = 1.0 / (kPi * a * a);
  const double spec = d * f0 * 0.25;
  const double diff = (1.0 - metallic) * base_linear / kPi;
  return (diff + spec) * kPi * intensity;
}

TEST(PbrPlane, FlatDielectricCentreMatchesTheBrdf) {
  for (double r : {0.3, 0.5, 0.8}) {
    MaterialMaps m;
    m.base_color = solid(0.5f);
    m.roughness = solid(static_cast<float>(r));
    m.metallic = solid(0.f);
    RenderOptions o = exact_plane();
    o.light_intensity = 0.7f;
    Image img = render_material(m, o);
    ASSERT_EQ(img.width(), 33);
    ASSERT_EQ(img.channels(), 4);
    const double want = expected_centre(decode(0.5), 0.04, 0.0, r, 0.7);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(centre(img)[c], want, 1e-4 * want) << "roughness " << r;
    EXPECT_EQ(centre(img)[3], 1.f);
  }
}

TEST(PbrPlane, MissingMapsTakeTheDocumentedDefaults) {
  // Defaults: base 0.5 gray, flat normal, roughness 0.5, metallic 0.
  Image img = render_material(MaterialMaps{}, exact_plane());
  const double want = expected_centre(decode(0.5), 0.04, 0.0, 0.5, 1.0);
  EXPECT_NEAR(centre(img)[0], want, 1e-4 * want);
}

TEST(PbrPlane, DisplayOutputIsSrgbEncodedAndClipped) {
  MaterialMaps m;
  m.roughness = solid(0.6f);
  RenderOptions o = exact_plane();
  o.linear = false;
  Image img = render_material(m, o);
  const double lin = expected_centre(decode(0.5), 0.04, 0.0, 0.6, 1.0);
  const double enc = 1.055 * std::pow(lin, 1 / 2.4) - 0.055;
  EXPECT_NEAR(centre(img)[1], enc, 1e-4);

  m.roughness = solid(0.1f);  // a highlight far over 1
  Image hot = render_material(m, o);
  EXPECT_FLOAT_EQ(centre(hot)[0], 1.f);
}

TEST(PbrPlane, MetallicTintsTheSpecularByBaseColour) {
  MaterialMaps m;
  m.base_color = solid_rgb(0.8f, 0.4f, 0.2f);
  m.roughness = solid(0.5f);
  m.metallic = solid(1.f);
  Image img = render_material(m, exact_plane());
  const float* p = centre(img);
  // Metal: no diffuse, F0 = base colour, so the channels keep the linear base ratios.
  EXPECT_NEAR(p[0] / p[1], decode(0.8) / decode(0.4), 1e-4);
  EXPECT_NEAR(p[1] / p[2], decode(0.4) / decode(0.2), 1e-4);
  EXPECT_NEAR(p[0], expected_centre(0, decode(0.8), 1.0, 0.5, 1.0), 1e-4 * p[0]);

  // A dielectric of the same colour has a neutral highlight: the tint comes from metallic.
  m.metallic = solid(0.f);
  m.base_color = solid_rgb(0.f, 0.f, 0.f);
  Image d = render_material(m, exact_plane());
  EXPECT_FLOAT_EQ(centre(d)[0], centre(d)[2]);
}

// Pixels of the centre row whose specular response is at least half the peak.
int highlight_width(float roughness) {
  MaterialMaps m;
  m.base_color = solid(0.f);  // only the specular lobe
  m.roughness = solid(roughness);
  RenderOptions o = exact_plane(129);
  Image img = render_material(m, o);
  const int y = 64;
  const float peak = img.at(64, y)[0];
  int width = 0;
  float prev = peak;
  for (int x = 64; x < 129; ++x) {
    const float v = img.at(x, y)[0];
    EXPECT_LE(v, prev + 1e-7f) << "falloff not monotone at x=" << x;
    prev = v;
    if (v >= 0.5f * peak) ++width;
  }
  return width;
}

TEST(PbrPlane, RougherSurfacesHaveWiderHighlights) {
  const int w1 = highlight_width(0.2f), w2 = highlight_width(0.35f), w3 = highlight_width(0.5f);
  EXPECT_LT(w1, w2);
  EXPECT_LT(w2, w3);
  EXPECT_GT(w1, 1);  // resolved, not a single pixel
}

TEST(PbrPlane, NormalConventionMirrorsVertically) {
  // A normal map tilted towards +green everywhere.
  const float gy = 0.1f, gz = std::sqrt(1.f - gy * gy);
  MaterialMaps m;
  m.normal = solid_rgb(0.5f, 0.5f + 0.5f * gy, 0.5f + 0.5f * gz);
  m.roughness = solid(0.3f);
  RenderOptions o = exact_plane(64);
  o.normal = NormalConvention::DirectX;
  Image dx = render_material(m, o);
  o.normal = NormalConvention::OpenGL;
  Image gl = render_material(m, o);

  float max_diff = 0, asym = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      for (int c = 0; c < 3; ++c) {
        max_diff = std::max(max_diff, std::abs(gl.at(x, y)[c] - dx.at(x, 63 - y)[c]));
        asym = std::max(asym, std::abs(dx.at(x, y)[c] - dx.at(x, 63 - y)[c]));
      }
  EXPECT_LT(max_diff, 1e-5f);
  EXPECT_GT(asym, 0.05f);  // the tilt really moved the highlight

  // DirectX: green points down the image, so the normal tilts down and faces the camera from
  // points above the centre: where n is parallel to (0, -Y, D), Y = D * 0.1 / sqrt(1 - 0.1^2)
  // = 0.402, i.e. row (1 - Y) / 2 * 64 - 0.5 = 18.6.
  int best_row = 0;
  for (int y = 1; y < 64; ++y)
    if (dx.at(32, y)[0] > dx.at(32, best_row)[0]) best_row = y;
  EXPECT_GE(best_row, 17);
  EXPECT_LE(best_row, 21);
}

TEST(PbrPlane, TilingRepeatsTheTile) {
  auto img = std::make_shared<Image>(8, 8, 4);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      float* p = img->at(x, y);
      p[0] = x / 7.f, p[1] = y / 7.f, p[2] = 0.3f, p[3] = 1.f;
    }
  MaterialMaps m;
  m.base_color = img;
  m.roughness = solid(1.f);
  RenderOptions o = exact_plane(64);
  o.tiles = 2;
  o.light_intensity = 0.f;  // no light: black everywhere...
  Image dark = render_material(m, o);
  EXPECT_EQ(dark.at(10, 10)[0], 0.f);
  o.light_intensity = 1.f;
  Image r = render_material(m, o);
  // Symmetric lighting around the centre, so tile (0,0) and tile (1,1) differ only through
  // the light falloff; their colour gradients match in direction: red rises to the right in
  // both tiles.
  EXPECT_LT(r.at(4, 16)[0], r.at(28, 16)[0]);
  EXPECT_LT(r.at(36, 48)[0], r.at(60, 48)[0]);
  EXPECT_GT(r.at(28, 16)[0], r.at(36, 16)[0]);  // a tile seam between 31 and 32
}

TEST(PbrRender, RejectsBadOptionsWithTheField) {
  RenderOptions o;
  o.size = 0;
  try {
    render_material({}, o);
    FAIL() << "expected a UserError";
  } catch (const UserError& e) {
    EXPECT_EQ(e.diagnostic().field, "render.size");
  }
  o.size = 16;
  o.tiles = 0;
  EXPECT_THROW(render_material({}, o), UserError);
  o.tiles = 1;
  MaterialMaps m;
  m.roughness = std::make_shared<const Image>();  // empty
  try {
    render_material(m, o);
    FAIL() << "expected a UserError";
  } catch (const UserError& e) {
    EXPECT_EQ(e.diagnostic().field, "maps.roughness");
  }
  EXPECT_THROW(parse_scene("cube", "--render"), UserError);
  EXPECT_EQ(parse_normal_convention("opengl", "--normal-format"), NormalConvention::OpenGL);
}

TEST(Srgb, RoundTripAndKnownValues) {
  for (int i = 0; i <= 1000; ++i) {
    const float v = i / 1000.f;
    EXPECT_NEAR(linear_to_srgb(srgb_to_linear(v)), v, 2e-6f);
    EXPECT_NEAR(srgb_to_linear(linear_to_srgb(v)), v, 2e-6f);
  }
  EXPECT_NEAR(srgb_to_linear(0.5f), 0.2140411f, 1e-6f);
  EXPECT_NEAR(srgb_to_linear(0.04045f), 0.04045f / 12.92f, 1e-7f);
  EXPECT_FLOAT_EQ(srgb_to_linear(1.f), 1.f);
  EXPECT_NEAR(linear_to_srgb(0.18f), 0.4613561f, 1e-6f);
}

// ---- sphere ------------------------------------------------------------------------------

RenderOptions exact_sphere(int size = 65) {
  RenderOptions o;
  o.scene = Scene::Sphere;
  o.size = size;
  o.supersample = 1;
  o.linear = true;
  return o;
}

TEST(PbrSphere, SkyFunctionUsesTheDocumentedColours) {
  auto eq = [](std::array<float, 3> a, std::array<float, 3> b) {
    for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(a[k], b[k]);
  };
  eq(sky_radiance({0, 1, 0}), kSkyZenith);
  eq(sky_radiance({1, 0, 0}), kSkyHorizon);
  eq(sky_radiance({0, -1, 0}), kSkyGround);
  auto mid = sky_radiance({0, 0.25f, 0.9682458f});  // sqrt(0.25) = halfway
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(mid[k], 0.5f * (kSkyHorizon[k] + kSkyZenith[k]), 1e-6f);
}

TEST(PbrSphere, SkyOutsideTheSphere) {
  Image img = render_material(MaterialMaps{}, exact_sphere());
  // Bottom corners look below the horizon: the ground colour exactly.
  for (int k = 0; k < 3; ++k) {
    EXPECT_FLOAT_EQ(img.at(0, 64)[k], kSkyGround[k]);
    EXPECT_FLOAT_EQ(img.at(64, 64)[k], kSkyGround[k]);
  }
  // Top corners look above it: a colour on the horizon-zenith segment, the same blend factor
  // for every channel.
  const float* p = img.at(0, 0);
  const float t = (p[2] - kSkyHorizon[2]) / (kSkyZenith[2] - kSkyHorizon[2]);
  EXPECT_GT(t, 0.f);
  EXPECT_LT(t, 1.f);
  for (int k = 0; k < 2; ++k)
    EXPECT_NEAR(p[k], kSkyHorizon[k] + (kSkyZenith[k] - kSkyHorizon[k]) * t, 1e-5f);
  // The sphere covers the centre: not a sky colour.
  const float* c = centre(img);
  EXPECT_GT(std::abs(c[2] - (kSkyHorizon[2] + (kSkyZenith[2] - kSkyHorizon[2]) * t)), 0.01f);
}

TEST(PbrSphere, DeterministicForAnyThreadCount) {
  MaterialMaps m;
  auto base = std::make_shared<Image>(32, 32, 4);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      float* q = base->at(x, y);
      q[0] = ((x / 4 + y / 4) % 2) ? 0.9f : 0.2f, q[1] = 0.5f, q[2] = y / 31.f, q[3] = 1.f;
    }
  m.base_color = base;
  m.roughness = solid(0.4f);
  RenderOptions o;
  o.scene = Scene::Sphere;
  o.size = 96;
  ThreadPool one(1), three(3);
  o.pool = &one;
  Image a = render_material(m, o);
  o.pool = &three;
  Image b = render_material(m, o);
  Image c = render_material(m, o);
  EXPECT_TRUE(a == b);
  EXPECT_TRUE(b == c);
}

TEST(PbrSphere, UniformEnvironmentGivesItsRadiance) {
  // A constant environment L: irradiance pi L, so a white Lambertian centre has radiance L
  // plus the split-sum specular L (0.04 A + B), with Karis' fit at roughness 1, n.v = 1:
  // A = 0.4524, B = -0.0024.
  auto env = std::make_shared<const Image>(64, 32, 4, 0.5f);
  MaterialMaps m;
  m.base_color = solid(1.f);
  m.roughness = solid(1.f);
  RenderOptions o = exact_sphere();
  o.environment = env;
  o.ambient = 0.f;
  Image img = render_material(m, o);
  const double want = 0.5 * (1.0 + 0.04 * 0.4524 - 0.0024);
  EXPECT_NEAR(centre(img)[0], want, 2e-3);
  EXPECT_FLOAT_EQ(img.at(0, 0)[0], 0.5f);  // background: the map itself
}

// ---- goldens -----------------------------------------------------------------------------

// A synthetic material: 64x64 tiles of two coloured squares, a sine bump normal map, rough
// and smooth squares, and metal on one diagonal.
MaterialMaps synthetic_material() {
  const int n = 64;
  auto base = std::make_shared<Image>(n, n, 4);
  auto normal = std::make_shared<Image>(n, n, 4);
  auto rough = std::make_shared<Image>(n, n, 1);
  auto metal = std::make_shared<Image>(n, n, 1);
  auto height = std::make_shared<Image>(n, n, 1);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const bool a = (x / 32) == (y / 32);
      float* b = base->at(x, y);
      b[0] = a ? 0.75f : 0.25f, b[1] = a ? 0.55f : 0.35f, b[2] = a ? 0.3f : 0.6f, b[3] = 1.f;
      const double ph = 2 * kPi * x / n * 4;
      const double dx = -0.35 * std::cos(ph);  // slope of a sine bump along x
      const double l = std::sqrt(dx * dx + 1);
      float* q = normal->at(x, y);
      q[0] = static_cast<float>(0.5 + 0.5 * dx / l), q[1] = 0.5f;
      q[2] = static_cast<float>(0.5 + 0.5 / l), q[3] = 1.f;
      *rough->at(x, y) = (y / 16) % 2 ? 0.25f : 0.6f;
      *metal->at(x, y) = a && x < 32 ? 1.f : 0.f;
      *height->at(x, y) = static_cast<float>(0.5 + 0.5 * std::sin(ph));
    }
  return {base, normal, rough, metal, height};
}

TEST(PbrGolden, Plane) {
  RenderOptions o;
  o.size = 128;
  o.tiles = 2;
  mm::test::expect_golden("render_plane_synthetic", render_material(synthetic_material(), o));
}

TEST(PbrGolden, Sphere) {
  RenderOptions o;
  o.scene = Scene::Sphere;
  o.size = 128;
  mm::test::expect_golden("render_sphere_synthetic", render_material(synthetic_material(), o));
}

// ---- maps from graph outputs -------------------------------------------------------------

TEST(MapsFromOutputs, PicksByCanonicalUsage) {
  Graph g;
  auto add_output = [&](const std::string& id, const std::string& usage) {
    Node n;
    n.id = id;
    n.type = "output";
    if (!usage.empty()) n.params["usage"].value = usage;
    g.nodes.push_back(n);
  };
  add_output("o1", "diffuse");  // alias of baseColor
  add_output("o2", "normal");
  add_output("o3", "baseColor");  // second base colour: the first wins
  add_output("o4", "ambientOcclusion");
  add_output("o5", "roughness");  // failed: no image
  EvalResult r;
  r.nodes.resize(5);
  std::vector<ImagePtr> imgs;
  for (int i = 0; i < 5; ++i) {
    imgs.push_back(solid(i / 10.f));
    if (i != 4) r.nodes[i].outputs = {imgs.back()};
  }
  MaterialMaps m = maps_from_outputs(g, r);
  EXPECT_EQ(m.base_color, imgs[0]);
  EXPECT_EQ(m.normal, imgs[1]);
  EXPECT_EQ(m.roughness, nullptr);
  EXPECT_EQ(m.metallic, nullptr);
  EXPECT_EQ(m.height, nullptr);
}

}  // namespace
}  // namespace mm
