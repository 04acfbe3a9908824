// Catalog-wide parameter audit of the library nodes: every parameter the catalog lists must change
// some output of its node when it moves across its range, on textured inputs. The per-family
// property tables sweep hand-picked parameters; this one walks the catalog, so a parameter that
// is parsed but never read (or a new node whose table forgets one) fails here. Parameters that
// only act in a context the defaults do not give are listed with that context, and the audit
// checks them in it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "catalog/catalog.h"
#include "core/hash.h"
#include "support/one_node.h"
#include "support/test_images.h"

namespace mm::test {
namespace {

// Textured inputs: smooth waves plus hashed noise, different per channel and per input (a blend
// of two equal images hides its opacity), so that filters, warps and blends all have something
// to act on.
float texture(int x, int y, int c, int n, int salt) {
  const float u = (x + 0.5f) / n, v = (y + 0.5f) / n;
  const float waves = 0.5f + 0.25f * std::sin(6.2831853f * ((2 + salt) * u + c)) *
                                 std::cos(6.2831853f * (3 * v + 0.5f * c));
  const float noise =
      hash_float(uint64_t(c) + 17u * uint64_t(salt + 1), uint64_t(y) * uint64_t(n) + uint64_t(x));
  return std::clamp(0.75f * waves + 0.25f * noise, 0.f, 1.f);
}

// Alpha varies too (in [alpha_lo, 1]), or alpha blending would have nothing to do.
Image input_for(const PortDef& port, int n, int salt, float alpha_lo = 0.5f) {
  if (port.type == PortType::Gray)
    return gray_image(n, n, [n, salt](int x, int y) { return texture(x, y, 0, n, salt); });
  return color_image(n, n, [n, salt, alpha_lo](int x, int y, int c) {
    const float t = texture(x, y, c, n, salt);
    return c == 3 ? alpha_lo + (1.f - alpha_lo) * t : t;
  });
}

// Values to try for a parameter, other than its default.
std::vector<Value> alternatives(const ParamDef& p) {
  std::vector<Value> out;
  const double lo = p.min ? *p.min : (p.hard_min ? *p.hard_min : 0.0);
  double hi = p.max ? *p.max : (p.hard_max ? *p.hard_max : 1.0);
  if (hi <= lo) hi = lo + 1.0;
  auto scalars = [&](bool integer) {
    std::vector<double> v = {hi, lo, lo + 0.5 * (hi - lo), lo + 0.25 * (hi - lo)};
    if (integer)
      for (double& x : v) x = std::round(x);
    return v;
  };
  switch (p.type) {
    case ValueType::Bool:
      out.push_back(Value{!std::get<bool>(p.default_value)});
      break;
    case ValueType::Int:
      if (p.is_enum()) {
        for (size_t i = 0; i < p.enum_labels.size(); ++i) {
          const int stored = p.enum_values.empty() ? int(i) : p.enum_values[i];
          out.push_back(Value{int32_t(stored)});
        }
      } else {
        for (double x : scalars(true)) out.push_back(Value{int32_t(x)});
      }
      break;
    case ValueType::Float:
      for (double x : scalars(false)) out.push_back(Value{float(x)});
      break;
    case ValueType::Float2:
      for (double x : scalars(false)) out.push_back(Value{Float2{float(x), float(lo)}});
      for (double x : scalars(false)) out.push_back(Value{Float2{float(lo), float(x)}});
      break;
    case ValueType::Float3:
      for (double x : scalars(false)) out.push_back(Value{Float3{float(x), float(lo), float(x)}});
      break;
    case ValueType::Float4:
      for (double x : scalars(false))
        out.push_back(Value{Float4{float(x), float(lo), float(0.5 * (lo + x)), 1.f}});
      out.push_back(Value{Float4{float(lo), float(hi), float(lo), float(lo)}});
      break;
    case ValueType::Int2:
      for (double x : scalars(true)) out.push_back(Value{Int2{int32_t(x), int32_t(lo)}});
      for (double x : scalars(true)) out.push_back(Value{Int2{int32_t(lo), int32_t(x)}});
      break;
    default:
      break;  // strings, gradients, curves, Int3/Int4: not swept generically
  }
  std::erase_if(out, [&](const Value& v) { return v == p.default_value; });
  return out;
}

// Parameters that act only in a context the defaults do not give: the audit sets `context`
// (on top of the defaults; `tiling` >= 0 also sets the graph's tiling) for both the reference
// and the changed run, for each node in `nodes` (a family's colour and grayscale variants).
struct Context {
  std::vector<std::string> nodes;
  const char* param;
  std::map<std::string, Value> context;
  const char* why;
  int tiling = -1;
  float alpha_lo = 0.5f;              // lowest alpha of the colour inputs
  std::set<std::string> unconnected;  // inputs left unconnected
};

Value vi(int v) {
  return Value{int32_t(v)};
}
Value vf(float v) {
  return Value{v};
}
Value vb(bool v) {
  return Value{v};
}
Value vf2(float x, float y) {
  return Value{Float2{x, y}};
}

const std::vector<Context>& contexts() {
  static const std::vector<std::string> mirror = {"mirror", "mirror_grayscale"},
                                        skew = {"skew", "skew_grayscale"},
                                        non_square = {"non_square_transform",
                                                      "non_square_transform_grayscale",
                                                      "non_square_transform_greyscale"},
                                        quad = {"quad_transform", "quad_transform_grayscale"},
                                        safe = {"safe_transform", "safe_transform_grayscale"},
                                        trapezoid = {"trapezoid_transform",
                                                     "trapezoid_transform_grayscale"},
                                        ts = {"tile_sampler", "tile_sampler_color"},
                                        sc = {"splatter_circular", "splatter_circular_color"},
                                        tg = {"tile_generator", "tile_generator_color"},
                                        tr = {"tile_random", "tile_random_color"};
  static const std::vector<Context> c = {
      // Transforms: at the defaults most of them are the identity mapping.
      {mirror, "corner_type", {{"mirror_type", vi(2)}}, "picks the quadrant of the corner mode"},
      {mirror, "axis_y", {{"mirror_type", vi(1)}}, "the axis of the Y mode"},
      {mirror, "invert_y", {{"mirror_type", vi(1)}}, "swaps the kept side of the Y mode"},
      {skew, "Axis", {{"Amount", vf(0.3f)}}, "no shear at Amount 0"},
      {skew, "Align", {{"Amount", vf(0.3f)}}, "no shear at Amount 0"},
      {non_square,
       "tile_mode",
       {{"tile", Value{Int2{1, 2}}}},
       "manual differs from automatic only when the y count differs from the x count (on a "
       "square image)"},
      {non_square,
       "tile_safe_rotation",
       {{"rotation", vf(0.1f)}},
       "snaps only angles that are not already quarter turns"},
      {non_square,
       "background_color",
       {{"tile_safe_rotation", vb(false)}, {"rotation", vf(0.125f)}},
       "shows only where a rotation uncovers the untiled image's outside",
       0},
      {quad,
       "enable_tiling",
       {{"p11", vf2(0.6f, 0.7f)}},
       "repeats the input only outside a quad that does not cover the image"},
      {quad,
       "sampling",
       {{"p11", vf2(0.6f, 0.7f)}},
       "nearest equals bilinear on the identity mapping (pixel centres map to pixel centres)"},
      {quad, "background_color", {{"p11", vf2(0.6f, 0.7f)}}, "shows only outside the quad"},
      {safe,
       "tile_safe_rotation",
       {{"rotation", vf(0.1f)}},
       "snaps only angles that are not already eighths of a turn"},
      {safe,
       "mipmapmode",
       {{"manualmiplevel", vi(2)}},
       "auto picks level 0 at tile 1, as the manual level 0 does"},
      {safe, "manualmiplevel", {{"mipmapmode", vi(1)}}, "read only in the manual mip mode"},
      {trapezoid,
       "sampling",
       {{"top_stretch", vf(0.5f)}},
       "nearest equals bilinear on the identity mapping"},
      {trapezoid,
       "background_color",
       {{"top_stretch", vf(-0.5f)}},
       "shows only beside rows narrowed by a negative stretch"},
      {{"shape_mapper"}, "segments", {{"shape", vi(1)}}, "sides of the polygon shape only"},
      {{"shape_mapper"},
       "rotation",
       {{"pattern_amount", vi(5)}},
       "the swept quarter and half turns move the default 12 copies by whole copies"},
      // Warps.
      {{"multi_directional_warp_color", "multi_directional_warp_grayscale"},
       "warp_angle",
       {{"directions", vi(1)}},
       "four directions (eight senses) are symmetric under the swept eighth turns"},
      {{"make_it_tile_patch", "make_it_tile_patch_grayscale"},
       "Background_color",
       {{"Pattern_size_width", vf(40.f)}, {"Pattern_size_height", vf(40.f)}},
       "shows only between patches smaller than their cells"},
      // Adjustments: at the defaults several of them are the identity.
      {{"clamp"},
       "apply_to_alpha",
       {{"max", vf(0.7f)}},
       "the test alpha lies in [0.5, 1]: clamping it to [0, 1] keeps it"},
      {{"color_match"},
       "src_color",
       {{"source_color_mode", vi(1)}},
       "read in the parameter source mode only"},
      // Color Match: the default grey target has no chroma (the result's chroma is 0, so no hue
      // shows) and about the luma of the test images' average (no luma change to scale).
      {{"color_match"},
       "custom_color_variation",
       {{"variation_hue", vf(45.f)}, {"target_color", Value{Float3{0.8f, 0.3f, 0.2f}}}},
       "the default variations (0 degrees, x1, x1) add nothing"},
      {{"color_match"},
       "variation_hue",
       {{"custom_color_variation", vb(true)}, {"target_color", Value{Float3{0.8f, 0.3f, 0.2f}}}},
       "read only with custom_color_variation; no hue shows on the grey target"},
      {{"color_match"},
       "variation_chroma",
       {{"custom_color_variation", vb(true)}},
       "read only with custom_color_variation"},
      {{"color_match"},
       "variation_luma",
       {{"custom_color_variation", vb(true)}, {"target_color", Value{Float3{0.8f, 0.3f, 0.2f}}}},
       "read only with custom_color_variation; scales a luma change the grey target lacks"},
      {{"color_to_mask"},
       "keying_type",
       {{"mask_range", vf(0.3f)}, {"mask_softness", vf(0.2f)}},
       "at range and softness 0 only the exact key colour is selected (no test pixel is)"},
      {{"color_to_mask"},
       "flatten_alpha",
       {{"mask_range", vf(0.3f)}, {"mask_softness", vf(0.2f)}},
       "multiplies an empty mask otherwise"},
      {{"color_to_mask"},
       "color",
       {{"mask_range", vf(0.3f)}, {"mask_softness", vf(0.2f)}},
       "at range and softness 0 no test pixel matches any swept colour exactly"},
      {{"histogram_scan"},
       "Contrast",
       {{"Position", vf(0.5f)}},
       "at Position 0 (and 1) the scan window has zero width whatever the contrast"},
      {{"replace_color_range"},
       "SourceRange",
       {{"TargetColor", Value{Float3{1.f, 0.f, 0.f}}}},
       "the default target equals the source: nothing moves"},
      {{"replace_color_range"},
       "threshold",
       {{"TargetColor", Value{Float3{1.f, 0.f, 0.f}}}},
       "the default target equals the source: nothing moves"},
      {{"multi_switch", "multi_switch_grayscale"},
       "input_number",
       {{"input_selection", vi(5)}},
       "limits the selection only when the selection is above the count"},
      {{"quantize_grayscale_2"},
       "slope_curve",
       {{"slope", vf(0.5f)}},
       "shapes the slope, which is 0 by default"},
      // PBR Base Material: the specular/glossiness values, the grunge and the height-derived
      // normal are read only in their workflow or with their switch.
      {{"pbr_base_material"}, "diffuse_color", {{"pbr_workflow", vi(1)}}, "specular/glossiness"},
      {{"pbr_base_material"}, "specular", {{"pbr_workflow", vi(1)}}, "specular/glossiness"},
      {{"pbr_base_material"}, "glossiness", {{"pbr_workflow", vi(1)}}, "specular/glossiness"},
      {{"pbr_base_material"},
       "glossiness_grunge_amount",
       {{"pbr_workflow", vi(1)}},
       "specular/glossiness"},
      {{"pbr_base_material"}, "user_diffuse", {{"pbr_workflow", vi(1)}}, "specular/glossiness"},
      {{"pbr_base_material"}, "user_specular", {{"pbr_workflow", vi(1)}}, "specular/glossiness"},
      {{"pbr_base_material"}, "user_glossiness", {{"pbr_workflow", vi(1)}}, "specular/glossiness"},
      {{"pbr_base_material"},
       "grunge_tiling",
       {{"roughness_grunge_amount", vf(0.5f)}},
       "no grunge at amount 0"},
      {{"pbr_base_material"},
       "grunge_custom_input",
       {{"roughness_grunge_amount", vf(0.5f)}},
       "no grunge at amount 0"},
      {{"pbr_base_material"},
       "normal_from_height_intensity",
       {{"user_height", vb(true)}},
       "the uniform height is flat"},
      {{"pbr_base_material"},
       "height_range",
       {{"user_height", vb(true)}},
       "scales the user height map only"},
      // Normal maps: flat or unrotated at the defaults.
      {{"height_normal_blend"},
       "Normal_Format",
       {{"Normal_Intensity", vf(4.f)}},
       "intensity 0 returns the normal input unchanged"},
      {{"normal_color"},
       "Invert_Y",
       {{"Slope_Angle", vf(0.1f)}, {"Direction", vf(0.2f)}},
       "a normal tilted towards +x (or straight up) has no green to flip"},
      {{"normal_color"},
       "Direction",
       {{"Slope_Angle", vf(0.1f)}},
       "a straight-up normal has no direction"},
      {{"normal_vector_rotation"},
       "normal_format",
       {{"rotation_angle", vf(0.2f)}},
       "no rotation at angle 0"},
      // Edge effects. The shape effects treat coverage >= 0.5 as the shape: with the colour
      // input's alpha in [0.5, 1] everything is shape, so they run on an alpha in [0, 1].
      {{"bevel"},
       "non_uniform_blur",
       {{"smoothing", vf(1.f)}},
       "restricts the smoothing, 0 by default"},
      {{"shape_glow_color"},
       "pre_multiply_output",
       {{"opacity", vf(0.3f)}},
       "the default full-opacity glow makes the alpha 1 everywhere"},
      {{"shape_glow_color"}, "spread", {}, "spreads the glow only where coverage is low", -1, 0.f},
      {{"shape_stroke"}, "width", {}, "the stroke lies outside the shape", -1, 0.f},
      {{"shape_stroke"}, "opacity", {}, "the stroke lies outside the shape", -1, 0.f},
      {{"shape_stroke"}, "outline_color", {}, "the stroke lies outside the shape", -1, 0.f},
      // Patterns.
      {{"shape"},
       "Pattern_Specific",
       {{"Pattern", vi(8)}},
       "the default square has no variation; brick's is its bevel width"},
      {{"shape"},
       "Angle",
       {{"Pattern", vi(9)}},
       "the swept quarter turns leave the default square unchanged; the gradation turns"},
      {{"moisture_noise"},
       "pattern_angle",
       {{"pattern_size", vf2(2.f, 0.5f)}},
       "turns only stretched discs"},
      {{"moisture_noise"},
       "pattern_angle_random",
       {{"pattern_size", vf2(2.f, 0.5f)}},
       "turns only stretched discs"},
      // Tile Sampler: the defaults stamp squares (symmetric under quarter turns and flips) on
      // a regular 16 x 16 grid, with every map at multiplier 0 and a background input connected.
      {ts, "pattern_input_number", {{"pattern", vi(1)}}, "picks among the pattern inputs"},
      {ts,
       "pattern_input_distribution",
       {{"pattern", vi(1)}, {"pattern_input_number", vi(3)}},
       "distributes several pattern inputs"},
      {ts, "pattern_input_filtering", {{"pattern", vi(1)}}, "samples the pattern inputs"},
      {ts, "pattern_specific", {{"pattern", vi(9)}}, "squares have no variation; brick bevels"},
      {ts,
       "pattern_specific_random",
       {{"pattern", vi(9)}},
       "squares have no variation; brick bevels"},
      {ts, "pattern_rotation", {{"pattern", vi(10)}}, "turns the (asymmetric) gradation"},
      {ts, "pattern_rotation_random", {{"pattern", vi(10)}}, "turns the (asymmetric) gradation"},
      {ts, "pattern_symmetry_random", {{"pattern", vi(10)}}, "flips the (asymmetric) gradation"},
      {ts,
       "pattern_symmetry_random_mode",
       {{"pattern", vi(10)}, {"pattern_symmetry_random", vf(0.5f)}},
       "chooses the flips of pattern_symmetry_random"},
      {ts, "size_absolute", {{"size_mode", vi(3)}}, "read in the absolute size mode"},
      {ts, "size_pixel", {{"size_mode", vi(4)}}, "read in the pixel size mode"},
      {ts,
       "scale_parametrization_affect",
       {{"scale_map_multiplier", vf(1.f)}},
       "the axes the scale map affects"},
      {ts, "offset_type", {{"offset", vf(0.5f)}}, "the way rows or columns are offset"},
      {ts,
       "global_offset",
       {{"x_amount", vi(5)}, {"y_amount", vi(5)}},
       "the swept quarter and half offsets move a 16 x 16 grid by whole cells"},
      {ts,
       "displacement_angle",
       {{"displacement_map_intensity", vf(0.5f)}},
       "direction of the map displacement"},
      {ts, "rotation", {{"pattern", vi(10)}}, "the swept quarter turns leave squares unchanged"},
      {ts,
       "mask_map_invert",
       {{"mask_map_threshold", vf(0.5f)}},
       "at threshold 0 the mask and its inverse both pass"},
      {ts,
       "mask_map_sampling_technique",
       {{"mask_map_threshold", vf(0.5f)}},
       "at threshold 0 every point passes"},
      {ts, "mask_invert", {{"mask_random", vf(0.3f)}}, "inverts the random mask"},
      {ts,
       "color_parametrization_mode",
       {{"color_parametrization_multiplier", vf(1.f)}},
       "the parametrisation is blended in by its multiplier (0 by default)"},
      {{"tile_sampler_color"},
       "color_parametrization_affect",
       {{"color_parametrization_multiplier", vf(1.f)}},
       "the parametrisation is blended in by its multiplier (0 by default)"},
      {ts,
       "background_color",
       {},
       "the connected background input replaces it",
       -1,
       0.5f,
       {"background_input"}},
      {{"tile_sampler_color"},
       "reverse_rendering_order",
       {{"scale", vf(2.f)}, {"color_random", vf(0.5f)}},
       "the order shows only where tiles of different colours overlap"},
      {{"hbao"},
       "use_world_units",
       {{"height_depth", vf(0.5f)}},
       "the world-unit defaults (30 cm over 300 cm) equal the relative default depth 0.1"},
      {{"hbao"}, "surface_size", {{"use_world_units", vb(true)}}, "read in world units only"},
      {{"hbao"}, "height_depth_cm", {{"use_world_units", vb(true)}}, "read in world units only"},
      {{"splatter", "splatter_color"},
       "Pan_X",
       {{"Grid_Number", vi(0)}},
       "the swept pans move a 16 x 16 grid by whole cells; one stamp shows them"},
      {{"splatter", "splatter_color"},
       "Pan_Y",
       {{"Grid_Number", vi(0)}},
       "the swept pans move a 16 x 16 grid by whole cells; one stamp shows them"},
      {{"splatter", "splatter_color"},
       "Disorder_Angle",
       {{"Disorder", vf(50.f)}},
       "the direction of a displacement that is zero at Disorder 0"},
      {{"splatter", "splatter_color"},
       "Disorder_Random",
       {{"Disorder", vf(50.f)}},
       "the direction of a displacement that is zero at Disorder 0"},
      {{"scratches_generator", "scratches_generator_normal"},
       "fade_length",
       {{"fade_mode", vi(3)}},
       "the fade has no length to act on while fade_mode is none"},
      // RT AO.
      {{"rt_ao"},
       "physical_size",
       {{"use_physical_size", vb(true)}},
       "replaces height_scale only with use_physical_size"},
      // Splatter Circular: the defaults stamp one ring of 10 paraboloids (symmetric under turns
      // and flips) with every by-number factor at 0 and a background input connected.
      {sc,
       "pattern_amount_random_min",
       {{"pattern_amount_random", vf(1.f)}},
       "bounds the random pattern count, fixed at pattern_amount_random 0"},
      {sc, "pattern_input_number", {{"pattern", vi(1)}}, "picks among the pattern inputs"},
      {sc,
       "pattern_input_distribution",
       {{"pattern", vi(1)}, {"pattern_input_number", vi(3)}},
       "distributes several pattern inputs"},
      {sc, "image_input_filtering", {{"pattern", vi(1)}}, "samples the pattern inputs"},
      {sc, "pattern_specific", {{"pattern", vi(9)}}, "paraboloids have no variation; brick bevels"},
      {sc,
       "pattern_symmetry_random",
       {{"pattern", vi(1)}},
       "flips the (asymmetric) pattern inputs; paraboloids are symmetric"},
      {sc,
       "pattern_symmetry_random_mode",
       {{"pattern", vi(1)}, {"pattern_symmetry_random", vf(1.f)}},
       "chooses the flips of pattern_symmetry_random"},
      {sc, "ring_radius_mutliplier", {{"ring_amount", vi(3)}}, "spaces rings: needs more than one"},
      {sc,
       "pattern_size_connected",
       {{"connect_patterns", vb(true)}},
       "replaces pattern_size only with connect_patterns"},
      {sc,
       "pattern_scale_by_pattern_number_invert",
       {{"pattern_scale_by_pattern_number", vf(0.5f)}},
       "inverts a factor that is off by default"},
      {sc,
       "pattern_scale_by_ring_number",
       {{"ring_amount", vi(3)}},
       "a single ring is the last one (factor 1)"},
      {sc,
       "pattern_scale_by_ring_number_invert",
       {{"ring_amount", vi(3)}, {"pattern_scale_by_ring_number", vf(0.5f)}},
       "inverts a factor that is off by default and needs more than one ring"},
      {sc, "pattern_rotation", {{"pattern", vi(1)}}, "paraboloids are symmetric under turns"},
      {sc,
       "pattern_rotation_random",
       {{"pattern", vi(1)}},
       "paraboloids are symmetric under turns"},
      {sc, "center_orientation", {{"pattern", vi(1)}}, "paraboloids are symmetric under turns"},
      {sc, "ring_rotation_offset", {{"ring_amount", vi(3)}}, "turns ring r by r x the offset"},
      {sc,
       "luminance_by_scale",
       {{"pattern_scale_random", vf(0.5f)}},
       "every pattern has the largest scale without scale randomness"},
      {sc,
       "luminance_by_pattern_number_invert",
       {{"luminance_by_pattern_number", vf(0.5f)}},
       "inverts a factor that is off by default"},
      {sc,
       "luminance_by_ring_number",
       {{"ring_amount", vi(3)}},
       "a single ring is the last one (factor 1)"},
      {sc,
       "luminance_by_ring_number_invert",
       {{"ring_amount", vi(3)}, {"luminance_by_ring_number", vf(0.5f)}},
       "inverts a factor that is off by default and needs more than one ring"},
      {sc,
       "background_color",
       {},
       "the connected background input replaces it",
       -1,
       0.5f,
       {"background"}},
      // Tile Generator (both variants share the layout core): the defaults tile a 10 x 10 grid
      // with bricks that fill their cells (symmetric under quarter turns and flips), every
      // random amount at 0 and a background input connected.
      {tg, "pattern_input_number", {{"pattern", vi(1)}}, "picks among the pattern inputs"},
      {tg,
       "pattern_input_distribution",
       {{"pattern", vi(1)}, {"pattern_input_number", vi(3)}},
       "distributes several pattern inputs"},
      {tg, "image_input_filtering", {{"pattern", vi(1)}}, "samples the pattern inputs"},
      {tg, "pattern_rotation", {{"pattern", vi(1)}}, "square bricks are symmetric under turns"},
      {tg,
       "pattern_rotation_random",
       {{"pattern", vi(1)}},
       "square bricks are symmetric under turns"},
      {tg,
       "pattern_quincunx_flip",
       {{"pattern", vi(1)}},
       "square bricks are symmetric under turns"},
      {tg,
       "pattern_symmetry_random",
       {{"pattern", vi(1)}},
       "square bricks are symmetric under flips"},
      {tg,
       "pattern_symmetry_random_mode",
       {{"pattern", vi(1)}, {"pattern_symmetry_random", vf(1.f)}},
       "chooses the flips of pattern_symmetry_random"},
      {tg, "pattern_size", {{"size_mode", vi(1)}}, "read in the scale size mode"},
      {tg, "pattern_size_absolute", {{"size_mode", vi(3)}}, "read in the absolute size mode"},
      {tg, "pattern_size_pixel", {{"size_mode", vi(4)}}, "read in the pixel size mode"},
      {tg, "scale_random_seed", {{"scale_random", vf(0.5f)}}, "seeds the scale randomness"},
      {tg,
       "offset_random_seed",
       {{"position_offset_random", vf(0.5f)}},
       "seeds the row offset randomness"},
      {tg,
       "vertical_offset",
       {{"position_offset", vf(0.5f)}},
       "turns the row offset into a column offset"},
      {tg,
       "global_offset",
       {{"x_amount", vi(3)}, {"y_amount", vi(3)}},
       "the swept half and whole offsets move a 10 x 10 grid by whole cells"},
      {tg,
       "rotation",
       {{"pattern", vi(1)}},
       "the swept quarter turns leave square bricks unchanged"},
      {tg,
       "luminance_by_scale",
       {{"scale_random", vf(0.5f)}},
       "every tile has the full scale without scale randomness"},
      {tg, "invert_mask", {{"random_mask", vf(0.3f)}}, "inverts a mask that is off by default"},
      {tg,
       "background_color",
       {},
       "the connected background input replaces it",
       -1,
       0.5f,
       {"background"}},
      // Tile Random: bricks (symmetric under flips) in split rectangles, a background input
      // connected.
      {tr, "image_input_filtering", {{"pattern", vi(1)}}, "samples the pattern input"},
      {tr, "pattern_symmetry_random", {{"pattern", vi(1)}}, "bricks are symmetric under flips"},
      {tr,
       "pattern_symmetry_random_mode",
       {{"pattern", vi(1)}, {"pattern_symmetry_random", vf(1.f)}},
       "chooses the flips of pattern_symmetry_random"},
      {tr,
       "interstice_mode",
       {{"interstice", vf(0.3f)}},
       "the reference of a gap that is 0 by default"},
      {tr,
       "rotation_constraint",
       {{"rotation", vf(0.1f)}},
       "shrinks only rotated patterns to fit their rectangle"},
      {tr,
       "position_random_constraint",
       {{"position_random", vf(0.3f)}},
       "constrains a jitter that is 0 by default"},
      {tr,
       "color_parametrization_intensity",
       {{"color_parametrization", vi(1)}},
       "scales the colour parametrisation, none by default"},
      {tr, "mask_invert", {{"mask_random", vf(0.3f)}}, "inverts a mask that is off by default"},
      {tr,
       "background_color",
       {},
       "the connected background input replaces it",
       -1,
       0.5f,
       {"background_input"}},
  };
  return c;
}

// Parameters we parse but do not honour (the node's catalog note says [not implemented]): they
// must stay inert; one that starts changing the output fails until moved out of this table.
struct NotImplemented {
  std::vector<std::string> nodes;
  const char* param;
  const char* why;
};

const std::vector<NotImplemented>& not_implemented() {
  static const std::vector<NotImplemented> t = {
      {{"clamp_grayscale"},
       "apply_to_alpha",
       "a grayscale image has no alpha; Designer's interface has the switch all the same"},
      {{"shape_glow_grayscale", "shape_drop_shadow_grayscale"},
       "input_is_premult",
       "the gray input is a mask: there is no colour to divide by the alpha"},
      {{"tile_generator", "tile_generator_color"},
       "reverse_rendering_order",
       "all of Tile Generator's blends (add, max, alpha-free colour add/max) are order "
       "independent, so the order cannot show"},
      {{"hbao"}, "gpu_optim", "a GPU speed option of Designer; the CPU engine has no use for it"},
      {{"tile_sampler"},
       "reverse_rendering_order",
       "both gray blends (add/sub, max) are commutative here, so the order cannot show; "
       "Designer's FX-map may clamp between tiles"},
  };
  return t;
}

// Parameters the audit found inert and that are not explained yet: each is a bug to fix, a
// context to add above, or a parameter we do not implement (then the node's catalog note says
// so). The table may only shrink: an entry that now changes the output fails until removed.
const std::map<std::string, std::set<std::string>>& untriaged() {
  static const std::map<std::string, std::set<std::string>> t = {};
  return t;
}

struct Audit {
  int params = 0, swept = 0;
  std::vector<std::string> dead;         // swept parameters that changed nothing
  std::vector<std::string> swept_names;  // every swept parameter
  std::string error;
};

double max_diff(const std::vector<ImagePtr>& a, const std::vector<ImagePtr>& b) {
  if (a.size() != b.size()) return 1.0;
  double d = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    if (!a[k] || !b[k]) {
      if (a[k] != b[k]) return 1.0;
      continue;
    }
    if (a[k]->width() != b[k]->width() || a[k]->height() != b[k]->height() ||
        a[k]->channels() != b[k]->channels())
      return 1.0;
    for (size_t i = 0; i < a[k]->size(); ++i)
      d = std::max(d, double(std::abs(a[k]->data()[i] - b[k]->data()[i])));
  }
  return d;
}

Audit audit(const NodeDef& def) {
  constexpr int kLog2 = 6, kSize = 1 << kLog2;
  Audit a;
  OneNodeGraph base;
  base.type = def.name;
  base.size_log2 = kLog2;
  base.size_from_inputs = false;
  int salt = 0;
  for (const PortDef& in : def.inputs) base.inputs[in.name] = input_for(in, kSize, salt++);

  auto run = [&](const OneNodeGraph& g, std::vector<ImagePtr>& outputs) {
    EvalResult r = g.evaluate();
    if (!r.ok()) return to_string(r.diagnostics);
    // The node's index depends on how many inputs are connected (contexts may leave some out).
    outputs = r.nodes[size_t(g.graph().index_of(g.node_id))].outputs;
    return std::string();
  };

  std::vector<ImagePtr> reference;
  if (std::string e = run(base, reference); !e.empty()) {
    a.error = "defaults: " + e;
    return a;
  }
  for (const ParamDef& p : def.params) {
    if (p.common) continue;
    ++a.params;
    OneNodeGraph ctx = base;
    std::vector<ImagePtr> ref = reference;
    for (const Context& c : contexts())
      if (p.name == c.param && std::ranges::find(c.nodes, def.name) != c.nodes.end()) {
        for (const auto& [k, v] : c.context) ctx.params[k] = v;
        if (c.tiling >= 0) ctx.tiling = c.tiling;
        if (c.alpha_lo != 0.5f) {
          int k = 0;
          for (const PortDef& in : def.inputs)
            ctx.inputs[in.name] = input_for(in, kSize, k++, c.alpha_lo);
        }
        for (const std::string& in : c.unconnected) ctx.inputs.erase(in);
        if (std::string e = run(ctx, ref); !e.empty()) {
          a.error = p.name + " context: " + e;
          return a;
        }
      }
    const std::vector<Value> alts = alternatives(p);
    if (alts.empty()) continue;
    ++a.swept;
    a.swept_names.push_back(p.name);
    bool changed = false;
    for (const Value& v : alts) {
      OneNodeGraph g = ctx;
      g.params[p.name] = v;
      std::vector<ImagePtr> outs;
      if (!run(g, outs).empty()) {
        changed = true;  // an error is a change of behaviour (e.g. a value outside a hard range)
        break;
      }
      if (max_diff(ref, outs) > 1e-4) {
        changed = true;
        break;
      }
    }
    if (!changed) a.dead.push_back(p.name);
  }
  return a;
}

std::vector<std::string> library_nodes() {
  std::vector<std::string> names;
  for (const auto& def : Catalog::builtin().nodes())
    if (def->kind == NodeKind::Library) names.push_back(def->name);
  std::sort(names.begin(), names.end());
  return names;
}

class LibParamAudit : public ::testing::TestWithParam<std::string> {};

TEST_P(LibParamAudit, EveryParameterChangesAnOutput) {
  const NodeDef* def = Catalog::builtin().find(GetParam());
  ASSERT_NE(def, nullptr);
  Audit a = audit(*def);
  ASSERT_TRUE(a.error.empty()) << def->name << ": " << a.error;
  std::set<std::string> listed;
  if (auto it = untriaged().find(def->name); it != untriaged().end()) listed = it->second;
  std::set<std::string> unimplemented;
  for (const NotImplemented& n : not_implemented())
    if (std::ranges::find(n.nodes, def->name) != n.nodes.end()) unimplemented.insert(n.param);
  std::string dead, stale;
  for (const std::string& d : a.dead)
    if (!listed.erase(d) && !unimplemented.erase(d)) dead += " " + d;
  for (const std::string& l : listed) stale += " " + l;
  for (const std::string& l : unimplemented)
    if (std::ranges::find(a.swept_names, l) != a.swept_names.end()) stale += " " + l;
  EXPECT_TRUE(dead.empty()) << def->name << ": swept parameters that change no output:" << dead;
  EXPECT_TRUE(stale.empty()) << def->name
                             << ": listed as inert but now change the output (remove them "
                                "from untriaged() or not_implemented()):"
                             << stale;
}

INSTANTIATE_TEST_SUITE_P(Lib, LibParamAudit, ::testing::ValuesIn(library_nodes()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace mm::test
