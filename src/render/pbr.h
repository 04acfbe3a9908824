#pragma once
// PBR rendering of material maps (metallic-roughness model) for the `render.png` of a material
// and the 512x512 conditioning image of inverse generation. See docs/render.md.
//
// Shading: GGX normal distribution, height-correlated Smith visibility (Heitz 2014),
// Schlick Fresnel with F0 = lerp(0.04, baseColor, metallic), Lambert diffuse scaled by
// (1 - metallic). Base colour is sRGB-encoded in its map and decoded before shading; the result
// is sRGB-encoded (no tone mapping: values over 1 clip).
#include <array>
#include <string>
#include <string_view>

#include "core/image.h"
#include "core/thread_pool.h"

namespace mm {

struct Graph;
struct EvalResult;

// The maps of a material. Any may be null; missing maps take these defaults:
// base colour 0.5 gray (sRGB), flat normal, roughness 0.5, metallic 0, height 0.5.
// Grayscale and colour images are both accepted (a colour roughness/metallic/height map reads
// as the mean of its RGB, a grayscale base colour as gray).
struct MaterialMaps {
  ImagePtr base_color, normal, roughness, metallic, height;
};

// Plane: a perspective view of the tile lit from the camera (pictures). Sphere: an environment-
// lit sphere (pictures). Capture: the comparison render of inverse generation, identical for
// every candidate: the tile seen straight down (orthographic, one texel per pixel area), a soft
// uniform sky and a low key light, so that height and normals shade it, and no specular
// highlight inside the frame (the key light's mirror direction leaves the view).
enum class Scene { Plane, Sphere, Capture };

// Tangent-space normal map convention. DirectX (the Substance default): green points down the
// image (towards increasing rows). OpenGL: green points up.
enum class NormalConvention { DirectX, OpenGL };

struct RenderOptions {
  Scene scene = Scene::Plane;
  int size = 512;  // output width and height in pixels
  NormalConvention normal = NormalConvention::DirectX;
  // Sub-pixel samples per axis (2: four samples per pixel, a box filter over the pixel).
  int supersample = 2;
  // Parallax offset: texture coordinates move by height_scale * (height - 0.5) along the view
  // direction projected on the surface (in tile units). 0 disables it.
  float height_scale = 0.02f;
  // Return linear radiance (no sRGB encoding, no clipping) instead of display values.
  bool linear = false;

  // Plane scene: the tile fills the view, seen head-on by a perspective camera at
  // `camera_distance` tile half-widths from the tile centre (a narrow field of view:
  // 2*atan(1/camera_distance), 28 degrees at the default 4). A point light sits at the camera.
  int tiles = 1;                // repeats of the material across the view (2: a 2x2 tiling)
  float camera_distance = 4.f;  // in tile half-widths (the plane spans [-1, 1]^2)
  // Irradiance at the tile centre in units of pi: at 1 a white Lambertian surface renders as
  // exactly 1 there. The light's radiant intensity is light_intensity * pi * camera_distance^2;
  // irradiance elsewhere falls off with cos(theta) / r^2.
  float light_intensity = 1.f;

  // Sphere scene: a unit sphere seen by a perspective camera, lit by an environment (a
  // procedural gradient sky with an analytic sun, or `environment` when set).
  ImagePtr environment;      // equirectangular, linear RGB (e.g. read from an EXR); null: sky
  float sphere_tiles = 2.f;  // texture repeats around the sphere's height (2x around it)
  float ambient = 0.03f;  // uniform ambient irradiance added to the environment's, in units of pi

  ThreadPool* pool = nullptr;  // null: ThreadPool::global()
};

// Renders the material; returns an RGBA image of size x size, alpha 1. Display values
// (sRGB-encoded, in [0, 1]) unless options.linear. Throws UserError for a bad option or map.
Image render_material(const MaterialMaps& maps, const RenderOptions& options);

// Picks the maps of a graph's evaluated outputs by usage (canonical_usage: baseColor, normal,
// roughness, metallic, height); the first output of each usage wins. A map no usage provides is
// taken from an output without usage whose identifier, else label, names it (guess_usage; a
// glossiness output is inverted into roughness); each such choice is described in `guessed`
// ("roughness from output 'Gloss' (glossiness, inverted)").
MaterialMaps maps_from_outputs(const Graph& g, const EvalResult& result,
                               std::vector<std::string>* guessed = nullptr);

// sRGB transfer functions (IEC 61966-2-1), per channel.
float srgb_to_linear(float v);
float linear_to_srgb(float v);

// The procedural sky of the sphere scene, linear RGB radiance for a unit world direction
// (y up). Above the horizon it blends from kSkyHorizon to kSkyZenith with sqrt(dir.y); below
// it is kSkyGround. The sun (direction kSunDirection) is not included: it is shaded
// analytically as a directional light and drawn as a disc in the background.
inline constexpr std::array<float, 3> kSkyHorizon = {0.85f, 0.88f, 0.92f};
inline constexpr std::array<float, 3> kSkyZenith = {0.22f, 0.42f, 0.78f};
inline constexpr std::array<float, 3> kSkyGround = {0.28f, 0.26f, 0.24f};
inline constexpr std::array<float, 3> kSunDirection = {0.48f, 0.64f, 0.6f};  // normalized
inline constexpr std::array<float, 3> kSunIrradiance = {2.2f, 2.1f, 1.9f};   // linear
std::array<float, 3> sky_radiance(const std::array<float, 3>& dir);

// Parses "plane" | "sphere" and "directx" | "opengl"; throws UserError naming `field`.
Scene parse_scene(std::string_view s, const std::string& field);
NormalConvention parse_normal_convention(std::string_view s, const std::string& field);

}  // namespace mm
