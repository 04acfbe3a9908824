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

// Alpha varies too (in [0.5, 1]), or alpha blending would have nothing to do.
Image input_for(const PortDef& port, int n, int salt) {
  if (port.type == PortType::Gray)
    return gray_image(n, n, [n, salt](int x, int y) { return texture(x, y, 0, n, salt); });
  return color_image(n, n, [n, salt](int x, int y, int c) {
    const float t = texture(x, y, c, n, salt);
    return c == 3 ? 0.5f + 0.5f * t : t;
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
                                                     "trapezoid_transform_grayscale"};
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
  static const std::vector<NotImplemented> t = {};
  return t;
}

// Parameters the audit found inert and that are not explained yet: each is a bug to fix, a
// context to add above, or a parameter we do not implement (then the node's catalog note says
// so). The table may only shrink: an entry that now changes the output fails until removed.
const std::map<std::string, std::set<std::string>>& untriaged() {
  static const std::map<std::string, std::set<std::string>> t = {
      {"bevel", {"non_uniform_blur"}},
      {"clamp", {"apply_to_alpha"}},
      {"clamp_grayscale", {"apply_to_alpha"}},
      {"color_match",
       {"src_color", "custom_color_variation", "variation_hue", "variation_chroma",
        "variation_luma"}},
      {"color_to_mask", {"keying_type", "flatten_alpha", "color"}},
      {"hbao", {"use_world_units", "surface_size", "height_depth_cm", "gpu_optim"}},
      {"height_normal_blend", {"Normal_Format"}},
      {"histogram_scan", {"Contrast"}},
      {"make_it_tile_patch", {"Background_color"}},
      {"make_it_tile_patch_grayscale", {"Background_color"}},
      {"moisture_noise", {"pattern_angle", "pattern_angle_random"}},
      {"multi_directional_warp_color", {"warp_angle"}},
      {"multi_directional_warp_grayscale", {"warp_angle"}},
      {"multi_switch", {"input_number"}},
      {"multi_switch_grayscale", {"input_number"}},
      {"normal_color", {"Invert_Y", "Direction"}},
      {"normal_vector_rotation", {"normal_format"}},
      {"pbr_base_material",
       {"diffuse_color", "specular", "glossiness", "glossiness_grunge_amount", "grunge_tiling",
        "grunge_custom_input", "normal_from_height_intensity", "height_range", "user_diffuse",
        "user_specular", "user_glossiness"}},
      {"quantize_grayscale_2", {"slope_curve"}},
      {"replace_color_range", {"SourceRange", "threshold"}},
      {"shape", {"Pattern_Specific", "Angle"}},
      {"shape_drop_shadow_grayscale", {"input_is_premult"}},
      {"shape_glow_color", {"pre_multiply_output", "spread"}},
      {"shape_glow_grayscale", {"input_is_premult"}},
      {"shape_stroke", {"width", "opacity", "outline_color"}},
      {"splatter", {"Pan_X", "Pan_Y", "Disorder_Angle", "Disorder_Random"}},
      {"splatter_color", {"Pan_X", "Pan_Y", "Disorder_Angle", "Disorder_Random"}},
      {"tile_generator",
       {"pattern_input_number",
        "pattern_input_distribution",
        "image_input_filtering",
        "pattern_rotation",
        "pattern_rotation_random",
        "pattern_quincunx_flip",
        "pattern_symmetry_random",
        "pattern_symmetry_random_mode",
        "pattern_size",
        "pattern_size_absolute",
        "pattern_size_pixel",
        "scale_random_seed",
        "offset_random_seed",
        "vertical_offset",
        "global_offset",
        "rotation",
        "luminance_by_scale",
        "invert_mask",
        "background_color",
        "reverse_rendering_order"}},
      {"tile_sampler",
       {"pattern_input_number",
        "pattern_input_distribution",
        "pattern_input_filtering",
        "pattern_specific",
        "pattern_specific_random",
        "pattern_rotation",
        "pattern_rotation_random",
        "pattern_symmetry_random",
        "pattern_symmetry_random_mode",
        "size_absolute",
        "size_pixel",
        "scale_parametrization_affect",
        "offset_type",
        "global_offset",
        "displacement_angle",
        "rotation",
        "mask_map_invert",
        "mask_map_sampling_technique",
        "mask_invert",
        "color_parametrization_mode",
        "background_color",
        "reverse_rendering_order"}},
      {"tile_sampler_color",
       {"pattern_input_number",
        "pattern_input_distribution",
        "pattern_input_filtering",
        "pattern_specific",
        "pattern_specific_random",
        "pattern_rotation",
        "pattern_rotation_random",
        "pattern_symmetry_random",
        "pattern_symmetry_random_mode",
        "size_absolute",
        "size_pixel",
        "scale_parametrization_affect",
        "offset_type",
        "global_offset",
        "displacement_angle",
        "rotation",
        "mask_map_invert",
        "mask_map_sampling_technique",
        "mask_invert",
        "color_parametrization_mode",
        "color_parametrization_affect",
        "background_color",
        "reverse_rendering_order"}},
  };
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
  const int index = base.graph().index_of(base.node_id);

  auto run = [&](const OneNodeGraph& g, std::vector<ImagePtr>& outputs) {
    EvalResult r = g.evaluate();
    if (!r.ok()) return to_string(r.diagnostics);
    outputs = r.nodes[size_t(index)].outputs;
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
