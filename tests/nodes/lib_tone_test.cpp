// Tone and channel library nodes: one property table (golden at the defaults, every parameter
// changes the output, shifting a periodic input shifts the output (no seams), seeding, thread
// count independence) plus analytic checks of what each node means, bad parameters, and the
// binding of the corpus instances to these catalog entries.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "catalog/catalog.h"
#include "core/image.h"
#include "core/thread_pool.h"
#include "core/value.h"
#include "engine/engine.h"
#include "graph/graph.h"
#include "nodes/lib_test_util.h"
#include "sbs/sbs_reader.h"
#include "support/golden.h"
#include "support/one_node.h"
#include "support/test_images.h"
#include "support/values.h"

namespace mm::test {
namespace {

namespace fs = std::filesystem;
using Params = std::map<std::string, Value>;
using Inputs = std::map<std::string, Image>;

constexpr float kTau = 6.28318530718f;

// Periodic synthetic inputs (so a wrap shift is meaningful); `phase` makes variants differ.
Image wave_gray(int n, float phase = 0.f) {
  return gray_image(n, n, [=](int x, int y) {
    const float u = static_cast<float>(x) / n, v = static_cast<float>(y) / n;
    return 0.5f + 0.3f * std::sin(kTau * (u + phase)) + 0.18f * std::cos(kTau * (2.f * v - phase));
  });
}
Image wave_color(int n, float phase = 0.f) {
  return color_image(n, n, [=](int x, int y, int k) {
    const float u = static_cast<float>(x) / n, v = static_cast<float>(y) / n;
    if (k == 3) return 0.6f + 0.35f * std::sin(kTau * (v + u + phase));
    const float p = phase + 0.21f * static_cast<float>(k);
    return 0.5f + 0.3f * std::sin(kTau * (u + p)) + 0.18f * std::cos(kTau * (2.f * v + 3.f * p));
  });
}
Image solid(int n, std::vector<float> px) {
  const int ch = static_cast<int>(px.size());
  Image img(n, n, ch);
  for (size_t i = 0; i < img.pixel_count(); ++i)
    for (int k = 0; k < ch; ++k) img.data()[i * ch + k] = px[k];
  return img;
}

// One node with graph inputs bound to images; returns every output of the node.
struct ToneRun {
  std::string type;
  Params params;
  Inputs inputs;
  int size_log2 = 6;
  uint32_t seed = 0;
  ThreadPool* pool = nullptr;

  std::vector<Image> outputs(Diagnostics* diags = nullptr) const {
    OneNodeGraph one;
    one.type = type;
    one.params = params;
    one.inputs = inputs;
    one.size_log2 = size_log2;
    one.size_from_inputs = false;  // the graph size is size_log2 whatever the inputs' size
    one.seed = seed;
    one.pool = pool;
    const EvalResult r = one.evaluate();
    if (diags) *diags = r.diagnostics;
    if (!diags) {
      EXPECT_TRUE(r.ok()) << type << ": " << to_string(r.diagnostics);
    }
    std::vector<Image> out;
    const NodeResult& nr = r.nodes.back();  // the node under test is the graph's last
    for (const ImagePtr& p : nr.outputs) out.push_back(p ? *p : Image());
    if (out.empty() && !diags) ADD_FAILURE() << type << " produced no image";
    return out;
  }
  Image image(int k = 0) const {
    auto o = outputs();
    return k < static_cast<int>(o.size()) ? o[k] : Image();
  }
};

using libgen::max_abs_diff_f;
using libgen::mean;
using libgen::mean_abs_diff;

// ---------------------------------------------------------------------------------------------
// Property table

struct Sweep {
  Params baseline;
  Params changed;
};

// Which synthetic image feeds a slot.
enum class Src { Gray, Gray2, Color, Color2 };

struct Spec {
  const char* type;
  std::vector<std::pair<const char*, Src>> inputs;
  bool random = false;      // uses the seed
  bool shift_equiv = true;  // per-pixel or wrap filter: shifting the input shifts the output
  std::vector<Sweep> sweeps;
};

Inputs make_inputs(const Spec& s, int n) {
  Inputs in;
  for (const auto& [slot, src] : s.inputs) {
    switch (src) {
      case Src::Gray:
        in[slot] = wave_gray(n);
        break;
      case Src::Gray2:
        in[slot] = wave_gray(n, 0.37f);
        break;
      case Src::Color:
        in[slot] = wave_color(n);
        break;
      case Src::Color2:
        in[slot] = wave_color(n, 0.29f);
        break;
    }
  }
  return in;
}

const std::vector<Spec>& specs() {
  using P = std::pair<const char*, Src>;
  const std::vector<P> fbm = {
      {"Foreground", Src::Color2}, {"Background", Src::Color}, {"Mask", Src::Gray}};
  const std::vector<Sweep> blend_sweeps = {{{}, {{"Opacity", F(0.4f)}}},
                                           {{}, {{"Alpha_Blending", B(false)}}}};
  static const std::vector<Spec> s = {
      {"invert_grayscale", {P{"Source", Src::Gray}}, false, true, {{{}, {{"invert", B(false)}}}}},
      {"invert", {P{"Source", Src::Color}}, false, true, {{{}, {{"invert", B(false)}}}}},
      {"histogram_range",
       {P{"input", Src::Gray}},
       false,
       true,
       {{{}, {{"range", F(0.9f)}}}, {{}, {{"position", F(0.3f)}}}}},
      {"difference", fbm, false, true, blend_sweeps},
      {"multi_switch_grayscale",
       {P{"input_1", Src::Gray}, P{"input_2", Src::Gray2}, P{"input_3", Src::Gray}},
       false,
       true,
       {{{{"input_number", I(3)}}, {{"input_selection", I(2)}}},
        {{{"input_selection", I(3)}}, {{"input_number", I(3)}}}}},
      {"multi_switch",
       {P{"input_1", Src::Color}, P{"input_2", Src::Color2}},
       false,
       true,
       {{{}, {{"input_selection", I(2)}}},
        {{{"input_selection", I(2)}}, {{"input_number", I(1)}}}}},
      {"switch",
       {P{"input_1", Src::Color}, P{"input_2", Src::Color2}},
       false,
       true,
       {{{}, {{"switch", B(false)}}}}},
      {"switch_grayscale",
       {P{"input_1", Src::Gray}, P{"input_2", Src::Gray2}},
       false,
       true,
       {{{}, {{"switch", B(false)}}}}},
      {"pbr_metal_reflectance", {}, false, true, {{{}, {{"metal_color", I(4)}}}}},
      {"pbr_base_material",
       {P{"basecolor_input", Src::Color}, P{"height_input", Src::Gray},
        P{"roughness_input", Src::Gray2}, P{"grunge_input", Src::Gray2},
        P{"diffuse_input", Src::Color2}, P{"normal_input", Src::Color2},
        P{"specular_input", Src::Color}, P{"glossiness_input", Src::Gray2},
        P{"metallic_input", Src::Gray}, P{"ambientOcclusion_input", Src::Gray2}},
       false,
       true,
       {{{}, {{"pbr_workflow", I(1)}}},
        {{}, {{"material_preset", I(1)}}},
        {{}, {{"material_preset", I(3)}}},
        {{}, {{"basecolor", F3(0.2f, 0.5f, 0.1f)}}},
        {{}, {{"metallic", F(0.3f)}}},
        {{{"pbr_workflow", I(1)}}, {{"diffuse_color", F3(0.2f, 0.5f, 0.1f)}}},
        {{{"pbr_workflow", I(1)}}, {{"specular", F3(0.04f, 0.04f, 0.04f)}}},
        {{}, {{"roughness", F(0.7f)}}},
        {{{"grunge_custom_input", B(true)}}, {{"roughness_grunge_amount", F(0.6f)}}},
        {{{"pbr_workflow", I(1)}}, {{"glossiness", F(0.2f)}}},
        {{{"pbr_workflow", I(1)}, {"grunge_custom_input", B(true)}},
         {{"glossiness_grunge_amount", F(0.6f)}}},
        {{{"grunge_custom_input", B(true)}, {"roughness_grunge_amount", F(0.6f)}},
         {{"grunge_tiling", I(3)}}},
        {{{"roughness_grunge_amount", F(0.6f)}}, {{"grunge_custom_input", B(true)}}},
        {{{"user_height", B(true)}}, {{"normal_from_height_intensity", F(4.f)}}},
        {{}, {{"height_position", F(0.2f)}}},
        {{{"user_height", B(true)}}, {{"height_range", F(1.f)}}},
        {{{"pbr_workflow", I(1)}}, {{"user_diffuse", B(true)}}},
        {{}, {{"user_basecolor", B(true)}}},
        {{}, {{"user_normal", B(true)}}},
        {{{"pbr_workflow", I(1)}}, {{"user_specular", B(true)}}},
        {{{"pbr_workflow", I(1)}}, {{"user_glossiness", B(true)}}},
        {{}, {{"user_roughness", B(true)}}},
        {{}, {{"user_metallic", B(true)}}},
        {{}, {{"user_ao", B(true)}}},
        {{}, {{"user_height", B(true)}}}}},
      {"histogram_scan",
       {P{"Input_1", Src::Gray}},
       false,
       true,
       {{{{"Position", F(0.5f)}}, {{"Invert_Position", B(true)}, {"Position", F(0.3f)}}},
        {{}, {{"Position", F(0.5f)}}},
        {{{"Position", F(0.5f)}}, {{"Contrast", F(0.8f)}}}}},
      {"histogram_shift", {P{"input", Src::Gray}}, false, true, {{{}, {{"position", F(0.2f)}}}}},
      {"histogram_select",
       {P{"input", Src::Gray}},
       false,
       true,
       {{{}, {{"position", F(0.3f)}}}, {{}, {{"range", F(0.1f)}}}, {{}, {{"constrast", F(0.7f)}}}}},
      {"auto_levels", {P{"Input", Src::Gray}}, false, true, {}},
      {"clamp",
       {P{"input", Src::Color}},
       false,
       true,
       {{{}, {{"min", F(0.4f)}}},
        {{}, {{"max", F(0.6f)}}},
        {{{"max", F(0.6f)}}, {{"apply_to_alpha", B(false)}}}}},
      {"clamp_grayscale",
       {P{"input", Src::Gray}},
       false,
       true,
       {{{}, {{"min", F(0.4f)}}}, {{}, {{"max", F(0.6f)}}}}},
      {"pow", {P{"input", Src::Color}}, false, true, {{{}, {{"exponent", F(0.5f)}}}}},
      {"pow_grayscale", {P{"input", Src::Gray}}, false, true, {{{}, {{"exponent", F(0.5f)}}}}},
      {"quantize",
       {P{"Input", Src::Color}},
       false,
       true,
       {{{}, {{"Quantize_R", I(2)}}},
        {{}, {{"Quantize_G", I(2)}}},
        {{}, {{"Quantize_B", I(2)}}},
        {{}, {{"Quantize_A", I(2)}}}}},
      {"quantize_grayscale", {P{"Input", Src::Gray}}, false, true, {{{}, {{"Quantize", I(6)}}}}},
      {"channel_mixer",
       {P{"Input", Src::Color}},
       false,
       true,
       {{{}, {{"monochrome", B(true)}}},
        {{}, {{"red_channel", F4(0, 100, 0, 0)}}},
        {{}, {{"green_channel", F4(50, 50, 0, 10)}}},
        {{}, {{"blue_channel", F4(0, 0, 60, -10)}}}}},
      {"chrominance_extract", {P{"Source", Src::Color}}, false, true, {}},
      {"color_to_mask",
       {P{"Input", Src::Color}},
       false,
       true,
       {{{{"mask_range", F(0.15f)}, {"color", F3(0.6f, 0.5f, 0.45f)}}, {{"keying_type", I(1)}}},
        {{{"mask_range", F(0.05f)}, {"color", F3(0.6f, 0.5f, 0.45f)}}, {{"keying_type", I(2)}}},
        {{{"mask_range", F(0.15f)}, {"color", F3(0.6f, 0.5f, 0.45f)}},
         {{"flatten_alpha", B(true)}}},
        {{{"mask_range", F(0.15f)}, {"color", F3(0.6f, 0.5f, 0.45f)}},
         {{"color", F3(0.4f, 0.6f, 0.5f)}}},
        {{{"color", F3(0.6f, 0.5f, 0.45f)}}, {{"mask_range", F(0.15f)}}},
        {{{"mask_range", F(0.15f)}, {"color", F3(0.6f, 0.5f, 0.45f)}},
         {{"mask_softness", F(0.3f)}}}}},
      {"replace_color",
       {P{"Input", Src::Color}},
       false,
       true,
       {{{}, {{"SourceColor", F3(0.8f, 0.3f, 0.2f)}}},
        {{}, {{"TargetColor", F3(0.2f, 0.3f, 0.8f)}}}}},
      {"replace_color_range",
       {P{"Input", Src::Color}},
       false,
       true,
       {{{}, {{"SourceColor", F3(0.8f, 0.3f, 0.2f)}}},
        {{}, {{"TargetColor", F3(0.2f, 0.3f, 0.8f)}}},
        {{{"TargetColor", F3(0.2f, 0.3f, 0.8f)}}, {{"SourceRange", F(0.2f)}}},
        {{{"TargetColor", F3(0.2f, 0.3f, 0.8f)}}, {{"threshold", F(0.4f)}}}}},
      {"color_match",
       {P{"input", Src::Color}, P{"input_src_color", Src::Color2},
        P{"input_target_color", Src::Color2}, P{"mask_input", Src::Gray}},
       false,
       true,
       {{{{"target_color", F3(0.7f, 0.3f, 0.2f)},
          {"src_color", F3(0.3f, 0.5f, 0.6f)},
          {"use_mask", B(false)}},
         {{"source_color_mode", I(1)}}},
        {{{"source_color_mode", I(1)}, {"target_color", F3(0.7f, 0.3f, 0.2f)}},
         {{"src_color", F3(0.3f, 0.5f, 0.6f)}}},
        {{{"target_color", F3(0.7f, 0.3f, 0.2f)}, {"use_mask", B(false)}},
         {{"source_color_mode", I(2)}}},
        {{{"use_mask", B(false)}}, {{"target_color_mode", I(1)}}},
        {{}, {{"target_color", F3(0.7f, 0.3f, 0.2f)}}},
        {{{"target_color", F3(0.7f, 0.3f, 0.2f)},
          {"use_mask", B(false)},
          {"variation_hue", F(40.f)}},
         {{"custom_color_variation", B(true)}}},
        {{{"target_color", F3(0.7f, 0.3f, 0.2f)},
          {"use_mask", B(false)},
          {"custom_color_variation", B(true)}},
         {{"variation_hue", F(40.f)}}},
        {{{"target_color", F3(0.7f, 0.3f, 0.2f)},
          {"use_mask", B(false)},
          {"custom_color_variation", B(true)}},
         {{"variation_chroma", F(0.3f)}}},
        {{{"target_color", F3(0.7f, 0.3f, 0.2f)},
          {"use_mask", B(false)},
          {"custom_color_variation", B(true)}},
         {{"variation_luma", F(0.f)}}},
        {{{"target_color", F3(0.7f, 0.3f, 0.2f)}}, {{"use_mask", B(false)}}},
        {{{"target_color", F3(0.7f, 0.3f, 0.2f)}}, {{"mask_mode", I(1)}}},
        {{{"target_color", F3(0.7f, 0.3f, 0.2f)}}, {{"mask_hue_range", F(90.f)}}},
        {{{"target_color", F3(0.7f, 0.3f, 0.2f)}}, {{"mask_chroma_range", F(0.1f)}}},
        {{{"target_color", F3(0.7f, 0.3f, 0.2f)}}, {{"mask_luma_range", F(0.1f)}}},
        {{{"target_color", F3(0.7f, 0.3f, 0.2f)}}, {{"mask_blur", F(8.f)}}},
        {{{"target_color", F3(0.7f, 0.3f, 0.2f)}}, {{"mask_smoothness", F(1.f)}}}}},
      {"contrast_luminosity",
       {P{"Source", Src::Color}},
       false,
       true,
       {{{}, {{"Contrast", F(0.5f)}}}, {{}, {{"Luminosity", F(-0.2f)}}}}},
      {"contrast_luminosity_grayscale",
       {P{"Source", Src::Gray}},
       false,
       true,
       {{{}, {{"Contrast", F(-0.5f)}}}, {{}, {{"Luminosity", F(0.2f)}}}}},
      {"grayscale_conversion_advanced",
       {P{"input", Src::Color}},
       false,
       true,
       {{{}, {{"grayscale_type", I(1)}}},
        {{}, {{"grayscale_type", I(2)}}},
        {{}, {{"grayscale_type", I(3)}}},
        {{}, {{"grayscale_type", I(4)}}}}},
      {"luminosity", fbm, false, true, blend_sweeps},
      {"color", fbm, false, true, blend_sweeps},
      {"color_burn", fbm, false, true, blend_sweeps},
      {"color_dodge", fbm, false, true, blend_sweeps},
      {"linear_burn", fbm, false, true, blend_sweeps},
      {"dissolve",
       fbm,
       true,
       false,
       {{{}, {{"Opacity", F(0.4f)}}}, {{}, {{"alpha_blending", B(false)}}}}},
      {"dissolve_2",
       {P{"foreground", Src::Color2}, P{"background", Src::Color}, P{"mask", Src::Gray}},
       true,
       false,
       {{{}, {{"opacity", F(0.4f)}}}, {{}, {{"Alpha_Blending", B(false)}}}}},
      {"height_blend",
       {P{"height_top", Src::Gray}, P{"height_bottom", Src::Gray2}, P{"mask", Src::Gray2}},
       false,
       true,
       {{{}, {{"height_position", F(0.7f)}}},
        {{}, {{"contrast", F(0.5f)}}},
        {{}, {{"mode", I(1)}}},
        {{}, {{"opacity", F(0.5f)}}}}},
      {"rgba_split", {P{"RGBA", Src::Color}}, false, true, {}},
      {"rgba_merge",
       {P{"R", Src::Gray}, P{"G", Src::Gray2}, P{"B", Src::Gray}, P{"A", Src::Gray2}},
       false,
       true,
       {}},
      {"rgb_a_split", {P{"RGBA", Src::Color}}, false, true, {}},
      {"rgb_a_merge", {P{"RGB", Src::Color}, P{"A", Src::Gray}}, false, true, {}},
      {"convert_to_linear", {P{"input", Src::Color}}, false, true, {}},
      {"convert_to_linear_grayscale", {P{"input", Src::Gray}}, false, true, {}},
      {"convert_to_srgb", {P{"input", Src::Color}}, false, true, {}},
      {"convert_to_srgb_grayscale", {P{"input", Src::Gray}}, false, true, {}},
      {"linear_srgb_to_srgb", {P{"input", Src::Color}}, false, true, {}},
      {"linear_srgb_to_srgb_grayscale", {P{"input", Src::Gray}}, false, true, {}},
      {"srgb_to_linear_srgb", {P{"input", Src::Color}}, false, true, {}},
      {"srgb_to_linear_srgb_grayscale", {P{"input", Src::Gray}}, false, true, {}},
      {"premult_to_straight", {P{"input", Src::Color}}, false, true, {}},
      {"straight_to_premult", {P{"input", Src::Color}}, false, true, {}},
      {"basecolor_metallic_roughness_to_diffuse_specular_glossiness",
       {P{"basecolor", Src::Color}, P{"metallic", Src::Gray}, P{"roughness", Src::Gray2}},
       false,
       true,
       {}},
      {"height_map_frequencies_mapper",
       {P{"Height", Src::Gray}},
       false,
       true,
       {{{}, {{"Relief", F(4.f)}}}}},
  };
  return s;
}

class LibTone : public ::testing::TestWithParam<size_t> {
 protected:
  const Spec& spec() const { return specs()[GetParam()]; }
  ToneRun run(Params p = {}, int size_log2 = 6) const {
    ToneRun r;
    r.type = spec().type;
    r.params = std::move(p);
    r.inputs = make_inputs(spec(), 1 << size_log2);
    r.size_log2 = size_log2;
    return r;
  }
};

TEST_P(LibTone, GoldenAtDefaults) {
  const std::vector<Image> outs = run().outputs();
  const NodeDef* def = Catalog::builtin().find(spec().type);
  ASSERT_NE(def, nullptr);
  ASSERT_EQ(outs.size(), def->outputs.size());
  for (size_t k = 0; k < outs.size(); ++k) {
    ASSERT_EQ(outs[k].width(), 64);
    const std::string name = std::string("lib/") + spec().type +
                             (outs.size() > 1 ? "_" + def->outputs[k].name : std::string());
    expect_golden(name, outs[k]);
  }
}

TEST_P(LibTone, EveryParameterChangesTheOutput) {
  for (const Sweep& s : spec().sweeps) {
    Params changed = s.baseline;
    for (const auto& [k, v] : s.changed) changed[k] = v;
    const auto a = run(s.baseline).outputs(), b = run(changed).outputs();
    ASSERT_EQ(a.size(), b.size());
    double d = 0;
    for (size_t k = 0; k < a.size(); ++k) d = std::max(d, mean_abs_diff(a[k], b[k]));
    EXPECT_GT(d, 1e-3) << spec().type << ": " << s.changed.begin()->first
                       << " does not change the output";
  }
}

// Shifting every (periodic) input by a wrap shift shifts every output alike: the node has no
// seam and no position dependence.
TEST_P(LibTone, NoSeams) {
  if (!spec().shift_equiv) GTEST_SKIP() << "per-pixel random draws: checked by the seed tests";
  ToneRun a = run();
  ToneRun b = a;
  for (auto& [slot, img] : b.inputs) img = shift_wrap(img, 13, 7);
  const auto oa = a.outputs(), ob = b.outputs();
  ASSERT_EQ(oa.size(), ob.size());
  for (size_t k = 0; k < oa.size(); ++k)
    EXPECT_LE(max_abs_diff_f(shift_wrap(oa[k], 13, 7), ob[k]), 2e-5f)
        << spec().type << " output " << k;
}

TEST_P(LibTone, Seeded) {
  const auto a = run({{"randomseed", I(0)}}).outputs(), a2 = run({{"randomseed", I(0)}}).outputs();
  const auto b = run({{"randomseed", I(7)}}).outputs();
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(max_abs_diff_f(a[k], a2[k]), 0.f) << "same seed, different output";
    if (spec().random)
      EXPECT_GT(mean_abs_diff(a[k], b[k]), 0.01) << "different seeds give the same output";
    else
      EXPECT_EQ(max_abs_diff_f(a[k], b[k]), 0.f) << spec().type << " depends on the seed";
  }
}

TEST_P(LibTone, SameOutputForAnyThreadCount) {
  ThreadPool one(1), three(3);
  ToneRun r = run();
  r.seed = 4242;
  r.pool = &one;
  const auto a = r.outputs();
  r.pool = &three;
  const auto b = r.outputs();
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) EXPECT_TRUE(a[k] == b[k]) << spec().type;
}

std::string name_of(const ::testing::TestParamInfo<size_t>& info) {
  return specs()[info.param].type;
}

INSTANTIATE_TEST_SUITE_P(Lib, LibTone, ::testing::Range<size_t>(0, specs().size()), name_of);

// ---------------------------------------------------------------------------------------------
// Analytic checks

Image gray_at(float v, int n = 8) {
  return solid(n, {v});
}

float gray_of(const std::string& type, const std::string& slot, float v, Params p = {}) {
  ToneRun r;
  r.type = type;
  r.inputs[slot] = gray_at(v);
  r.params = std::move(p);
  r.size_log2 = 3;
  Image img = r.image();
  return img.empty() ? -1.f : img.data()[0];
}

TEST(LibToneExact, InvertGrayAndColor) {
  EXPECT_NEAR(gray_of("invert_grayscale", "Source", 0.25f), 0.75f, 1e-6f);
  EXPECT_NEAR(gray_of("invert_grayscale", "Source", 0.25f, {{"invert", B(false)}}), 0.25f, 1e-6f);
  ToneRun r;
  r.type = "invert";
  r.inputs["Source"] = solid(8, {0.1f, 0.5f, 0.8f, 0.3f});
  r.size_log2 = 3;
  Image img = r.image();
  ASSERT_FALSE(img.empty());
  EXPECT_NEAR(img.data()[0], 0.9f, 1e-6f);
  EXPECT_NEAR(img.data()[1], 0.5f, 1e-6f);
  EXPECT_NEAR(img.data()[2], 0.2f, 1e-6f);
  EXPECT_NEAR(img.data()[3], 0.3f, 1e-6f) << "alpha is kept";
}

TEST(LibToneExact, HistogramScanAtKnownPoints) {
  // Position 0.5, Contrast 1: a hard threshold at 0.5.
  const Params hard = {{"Position", F(0.5f)}, {"Contrast", F(1.f)}};
  EXPECT_EQ(gray_of("histogram_scan", "Input_1", 0.45f, hard), 0.f);
  EXPECT_EQ(gray_of("histogram_scan", "Input_1", 0.55f, hard), 1.f);
  // Position 0.5, Contrast 0: the identity ramp.
  EXPECT_NEAR(gray_of("histogram_scan", "Input_1", 0.3f, {{"Position", F(0.5f)}}), 0.3f, 1e-6f);
  // Position 0.75 (p' = 0.25), Contrast 0: window [0, 0.5].
  EXPECT_NEAR(gray_of("histogram_scan", "Input_1", 0.2f, {{"Position", F(0.75f)}}), 0.4f, 1e-6f);
  // Position 0 is black, even for white.
  EXPECT_EQ(gray_of("histogram_scan", "Input_1", 0.99f), 0.f);
  // Invert_Position mirrors: Position 0.25 inverted acts like 0.75.
  EXPECT_NEAR(gray_of("histogram_scan", "Input_1", 0.2f,
                      {{"Position", F(0.25f)}, {"Invert_Position", B(true)}}),
              gray_of("histogram_scan", "Input_1", 0.2f, {{"Position", F(0.75f)}}), 1e-6f);
}

TEST(LibToneExact, HistogramRangeShiftSelect) {
  EXPECT_NEAR(gray_of("histogram_range", "input", 0.8f, {{"range", F(1.f)}}), 0.8f, 1e-6f);
  EXPECT_NEAR(gray_of("histogram_range", "input", 0.8f, {{"range", F(0.f)}, {"position", F(0.3f)}}),
              0.3f, 1e-6f);
  // Default range 0.5 around 0.5: [0.25, 0.75].
  EXPECT_NEAR(gray_of("histogram_range", "input", 1.f), 0.75f, 1e-6f);
  EXPECT_NEAR(gray_of("histogram_shift", "input", 0.7f), 0.2f, 1e-6f);
  EXPECT_NEAR(gray_of("histogram_shift", "input", 0.3f), 0.8f, 1e-6f);
  EXPECT_NEAR(gray_of("histogram_shift", "input", 1.f, {{"position", F(0.f)}}), 1.f, 1e-6f);
  EXPECT_NEAR(gray_of("histogram_select", "input", 0.5f), 1.f, 1e-6f);
  EXPECT_NEAR(gray_of("histogram_select", "input", 0.625f), 0.5f, 1e-6f);
  EXPECT_NEAR(gray_of("histogram_select", "input", 0.8f), 0.f, 1e-6f);
  EXPECT_NEAR(gray_of("histogram_select", "input", 0.7f, {{"constrast", F(1.f)}}), 1.f, 1e-6f);
}

TEST(LibToneExact, AutoLevelsStretchesToTheFullRange) {
  ToneRun r;
  r.type = "auto_levels";
  r.inputs["Input"] =
      gray_image(16, 16, [](int x, int y) { return 0.2f + 0.4f * (x + 16 * y) / 255.f; });
  r.size_log2 = 4;
  Image img = r.image();
  ASSERT_FALSE(img.empty());
  EXPECT_NEAR(img.data()[0], 0.f, 1e-6f);
  EXPECT_NEAR(img.data()[255], 1.f, 1e-6f);
  EXPECT_NEAR(img.data()[51], 51.f / 255.f, 1e-5f);
}

TEST(LibToneExact, ClampPowQuantizeContrast) {
  EXPECT_NEAR(gray_of("clamp_grayscale", "input", 0.9f, {{"max", F(0.6f)}}), 0.6f, 1e-6f);
  EXPECT_NEAR(gray_of("pow_grayscale", "input", 0.5f, {{"exponent", F(2.f)}}), 0.25f, 1e-6f);
  EXPECT_NEAR(gray_of("pow_grayscale", "input", 0.25f, {{"exponent", F(0.5f)}}), 0.5f, 1e-6f);
  EXPECT_NEAR(gray_of("quantize_grayscale", "Input", 0.3f), 0.5f, 1e-6f);  // 3 levels
  EXPECT_NEAR(gray_of("quantize_grayscale", "Input", 0.2f), 0.f, 1e-6f);
  EXPECT_NEAR(gray_of("contrast_luminosity_grayscale", "Source", 0.7f, {{"Contrast", F(-1.f)}}),
              0.5f, 1e-6f);
  EXPECT_NEAR(gray_of("contrast_luminosity_grayscale", "Source", 0.7f, {{"Luminosity", F(0.1f)}}),
              0.8f, 1e-6f);
  EXPECT_NEAR(gray_of("contrast_luminosity_grayscale", "Source", 0.6f, {{"Contrast", F(0.5f)}}),
              0.7f, 1e-6f);
  // Color clamp leaves alpha alone when asked.
  ToneRun r;
  r.type = "clamp";
  r.inputs["input"] = solid(8, {0.9f, 0.1f, 0.5f, 0.95f});
  r.params = {{"max", F(0.6f)}, {"min", F(0.2f)}, {"apply_to_alpha", B(false)}};
  r.size_log2 = 3;
  Image img = r.image();
  ASSERT_FALSE(img.empty());
  EXPECT_NEAR(img.data()[0], 0.6f, 1e-6f);
  EXPECT_NEAR(img.data()[1], 0.2f, 1e-6f);
  EXPECT_NEAR(img.data()[3], 0.95f, 1e-6f);
}

TEST(LibToneExact, SwitchesPassTheChosenInputThrough) {
  ToneRun r;
  r.type = "multi_switch_grayscale";
  for (int k = 1; k <= 4; ++k) r.inputs["input_" + std::to_string(k)] = gray_at(0.1f * k);
  r.size_log2 = 3;
  r.params = {{"input_number", I(4)}, {"input_selection", I(3)}};
  EXPECT_NEAR(r.image().data()[0], 0.3f, 1e-6f);
  r.params = {{"input_number", I(4)}, {"input_selection", I(9)}};  // beyond: the last slot
  EXPECT_NEAR(r.image().data()[0], 0.4f, 1e-6f);
  r.params = {{"input_number", I(4)}, {"input_selection", I(0)}};
  EXPECT_NEAR(r.image().data()[0], 0.1f, 1e-6f);
  ToneRun s;
  s.type = "switch_grayscale";
  s.inputs = {{"input_1", gray_at(0.2f)}, {"input_2", gray_at(0.7f)}};
  s.size_log2 = 3;
  EXPECT_NEAR(s.image().data()[0], 0.2f, 1e-6f);
  s.params = {{"switch", B(false)}};
  EXPECT_NEAR(s.image().data()[0], 0.7f, 1e-6f);
  s.inputs.erase("input_2");  // unconnected choice: black
  EXPECT_EQ(s.image().data()[0], 0.f);
}

TEST(LibToneExact, SplitMergeRoundTrips) {
  const Image src = wave_color(32);
  ToneRun split;
  split.type = "rgba_split";
  split.inputs["RGBA"] = src;
  split.size_log2 = 5;
  const auto ch = split.outputs();
  ASSERT_EQ(ch.size(), 4u);
  ToneRun merge;
  merge.type = "rgba_merge";
  merge.inputs = {{"R", ch[0]}, {"G", ch[1]}, {"B", ch[2]}, {"A", ch[3]}};
  merge.size_log2 = 5;
  EXPECT_EQ(max_abs_diff_f(merge.image(), src), 0.f);
  ToneRun asplit;
  asplit.type = "rgb_a_split";
  asplit.inputs["RGBA"] = src;
  asplit.size_log2 = 5;
  const auto ra = asplit.outputs();
  ASSERT_EQ(ra.size(), 2u);
  EXPECT_EQ(ra[0].data()[3], 1.f) << "RGB output is opaque";
  EXPECT_EQ(ra[1].data()[0], src.data()[3]);
  ToneRun amerge;
  amerge.type = "rgb_a_merge";
  amerge.inputs = {{"RGB", ra[0]}, {"A", ra[1]}};
  amerge.size_log2 = 5;
  EXPECT_EQ(max_abs_diff_f(amerge.image(), src), 0.f);
}

TEST(LibToneExact, ConversionsRoundTripAndKnownValues) {
  EXPECT_NEAR(gray_of("linear_srgb_to_srgb_grayscale", "input", 0.5f), 0.735357f, 1e-5f);
  EXPECT_NEAR(gray_of("srgb_to_linear_srgb_grayscale", "input", 0.735357f), 0.5f, 1e-5f);
  EXPECT_NEAR(gray_of("convert_to_linear_grayscale", "input", 0.5f), std::pow(0.5f, 2.2f), 1e-6f);
  EXPECT_NEAR(gray_of("convert_to_srgb_grayscale", "input", std::pow(0.5f, 2.2f)), 0.5f, 1e-5f);
  const Image src = wave_color(16);
  ToneRun a;
  a.type = "straight_to_premult";
  a.inputs["input"] = src;
  a.size_log2 = 4;
  ToneRun b;
  b.type = "premult_to_straight";
  b.inputs["input"] = a.image();
  b.size_log2 = 4;
  EXPECT_LE(max_abs_diff_f(b.image(), src), 1e-5f);
}

std::vector<float> blend_px(const std::string& type, std::vector<float> fg, std::vector<float> bg,
                            Params p = {}) {
  ToneRun r;
  r.type = type;
  r.inputs = {{"Foreground", solid(8, fg)}, {"Background", solid(8, bg)}};
  r.params = std::move(p);
  r.size_log2 = 3;
  Image img = r.image();
  return std::vector<float>(img.data(), img.data() + 4);
}

TEST(LibToneExact, BlendModes) {
  auto d = blend_px("difference", {0.7f, 0.2f, 0.5f, 1.f}, {0.2f, 0.6f, 0.5f, 1.f});
  EXPECT_NEAR(d[0], 0.5f, 1e-6f);
  EXPECT_NEAR(d[1], 0.4f, 1e-6f);
  EXPECT_NEAR(d[2], 0.f, 1e-6f);
  EXPECT_NEAR(blend_px("color_dodge", {0.5f, 0.5f, 0.5f, 1}, {0.25f, 0.25f, 0.25f, 1})[0], 0.5f,
              1e-6f);
  EXPECT_NEAR(blend_px("color_burn", {0.5f, 0.5f, 0.5f, 1}, {0.75f, 0.75f, 0.75f, 1})[0], 0.5f,
              1e-6f);
  EXPECT_NEAR(blend_px("linear_burn", {0.7f, 0.7f, 0.7f, 1}, {0.6f, 0.6f, 0.6f, 1})[0], 0.3f,
              1e-6f);
  // Half opacity: halfway between background and mode result.
  EXPECT_NEAR(blend_px("linear_burn", {0.7f, 0.7f, 0.7f, 1}, {0.6f, 0.6f, 0.6f, 1},
                       {{"Opacity", F(0.5f)}})[0],
              0.45f, 1e-6f);
  // Foreground alpha 0 with alpha blending: the background unchanged.
  auto t = blend_px("difference", {0.7f, 0.2f, 0.5f, 0.f}, {0.2f, 0.6f, 0.5f, 0.5f});
  EXPECT_NEAR(t[0], 0.2f, 1e-6f);
  EXPECT_NEAR(t[3], 0.5f, 1e-6f);
  // Luminosity: the result has the foreground's luminance and the background's hue.
  auto l = blend_px("luminosity", {0.3f, 0.3f, 0.3f, 1}, {0.5f, 0.4f, 0.3f, 1});
  EXPECT_NEAR(0.3f * l[0] + 0.59f * l[1] + 0.11f * l[2], 0.3f, 1e-5f);
  EXPECT_NEAR(l[0] - l[1], 0.1f, 1e-5f);
  // Color: the foreground's chroma at the background's luminance.
  auto c = blend_px("color", {0.6f, 0.4f, 0.4f, 1}, {0.5f, 0.5f, 0.5f, 1});
  EXPECT_NEAR(0.3f * c[0] + 0.59f * c[1] + 0.11f * c[2], 0.5f, 1e-5f);
  EXPECT_NEAR(c[0] - c[1], 0.2f, 1e-5f);
}

TEST(LibToneExact, DissolveProportions) {
  ToneRun r;
  r.type = "dissolve";
  r.inputs = {{"Foreground", solid(64, {1, 1, 1, 1})}, {"Background", solid(64, {0, 0, 0, 1})}};
  r.size_log2 = 6;
  r.params = {{"Opacity", F(0.f)}};
  EXPECT_EQ(mean(r.image()), 0.25);  // black with alpha 1
  r.params = {{"Opacity", F(1.f)}};
  EXPECT_EQ(mean(r.image()), 1.0);
  r.params = {{"Opacity", F(0.3f)}};
  const double m = (mean(r.image()) - 0.25) / 0.75;  // fraction of foreground pixels
  EXPECT_NEAR(m, 0.3, 0.03);
}

TEST(LibToneExact, HeightBlendCoverage) {
  ToneRun r;
  r.type = "height_blend";
  r.inputs = {{"height_top", gray_at(0.9f)}, {"height_bottom", gray_at(0.2f)}};
  r.size_log2 = 3;
  auto o = r.outputs();
  ASSERT_EQ(o.size(), 2u);
  EXPECT_NEAR(o[0].data()[0], 0.9f, 1e-6f);  // the top is well above: it shows
  EXPECT_NEAR(o[1].data()[0], 1.f, 1e-6f);
  r.inputs = {{"height_top", gray_at(0.2f)}, {"height_bottom", gray_at(0.9f)}};
  o = r.outputs();
  EXPECT_NEAR(o[0].data()[0], 0.9f, 1e-6f);
  EXPECT_NEAR(o[1].data()[0], 0.f, 1e-6f);
  // Equal heights at the balanced position: half coverage.
  r.inputs = {{"height_top", gray_at(0.5f)}, {"height_bottom", gray_at(0.5f)}};
  EXPECT_NEAR(r.outputs()[1].data()[0], 0.5f, 1e-6f);
}

TEST(LibToneExact, PbrNodes) {
  ToneRun m;
  m.type = "pbr_metal_reflectance";
  m.size_log2 = 3;
  Image gold = m.image();
  ASSERT_FALSE(gold.empty());
  EXPECT_NEAR(gold.data()[0], 1.f, 1e-5f);
  EXPECT_NEAR(gold.data()[1], 0.88909f, 1e-4f);  // sRGB of 0.766
  EXPECT_NEAR(gold.data()[3], 1.f, 1e-6f);

  ToneRun c;
  c.type = "basecolor_metallic_roughness_to_diffuse_specular_glossiness";
  c.inputs = {{"basecolor", solid(8, {0.8f, 0.4f, 0.2f, 1.f})},
              {"metallic", gray_at(0.f)},
              {"roughness", gray_at(0.3f)}};
  c.size_log2 = 3;
  auto o = c.outputs();
  ASSERT_EQ(o.size(), 3u);
  EXPECT_NEAR(o[0].data()[0], 0.8f, 1e-5f);      // dielectric: diffuse = base
  EXPECT_NEAR(o[1].data()[0], 0.22092f, 1e-4f);  // sRGB of 0.04
  EXPECT_NEAR(o[2].data()[0], 0.7f, 1e-6f);      // glossiness
  c.inputs["metallic"] = gray_at(1.f);
  o = c.outputs();
  EXPECT_NEAR(o[0].data()[0], 0.f, 1e-6f);   // metal: no diffuse
  EXPECT_NEAR(o[1].data()[1], 0.4f, 1e-5f);  // specular = base

  ToneRun b;
  b.type = "pbr_base_material";
  b.size_log2 = 3;
  b.params = {{"metallic", F(0.f)}, {"roughness", F(0.6f)}, {"basecolor", F3(0.2f, 0.4f, 0.6f)}};
  o = b.outputs();
  const NodeDef* def = Catalog::builtin().find("pbr_base_material");
  ASSERT_EQ(o.size(), def->outputs.size());
  EXPECT_NEAR(o[def->output_index("basecolor")].data()[2], 0.6f, 1e-6f);
  EXPECT_NEAR(o[def->output_index("roughness")].data()[0], 0.6f, 1e-6f);
  EXPECT_NEAR(o[def->output_index("glossiness")].data()[0], 0.4f, 1e-6f);
  EXPECT_NEAR(o[def->output_index("metallic")].data()[0], 0.f, 1e-6f);
  EXPECT_NEAR(o[def->output_index("height")].data()[0], 0.5f, 1e-6f);
  EXPECT_NEAR(o[def->output_index("ambientOcclusion")].data()[0], 1.f, 1e-6f);
  const float* n = o[def->output_index("normal")].data();
  EXPECT_NEAR(n[0], 0.5f, 1e-6f);
  EXPECT_NEAR(n[2], 1.f, 1e-6f);
  // A metal preset sets the colour and metallic 1.
  b.params = {{"material_preset", I(2)}};
  o = b.outputs();
  EXPECT_NEAR(o[def->output_index("basecolor")].data()[0], 1.f, 1e-5f);
  EXPECT_NEAR(o[def->output_index("metallic")].data()[0], 1.f, 1e-6f);
}

TEST(LibToneExact, HeightFrequenciesSplitAddsBackToTheHeight) {
  ToneRun r;
  r.type = "height_map_frequencies_mapper";
  r.inputs["Height"] = wave_gray(64);
  r.size_log2 = 6;
  const auto o = r.outputs();
  ASSERT_EQ(o.size(), 2u);
  EXPECT_NEAR(mean(o[0]), mean(r.inputs["Height"]), 1e-4);  // a blur keeps the mean
  float worst = 0.f;
  for (size_t i = 0; i < o[0].size(); ++i)
    worst = std::max(
        worst, std::abs(o[0].data()[i] + o[1].data()[i] - 0.5f - r.inputs["Height"].data()[i]));
  EXPECT_LE(worst, 1e-5f);
  // The blur removes detail: less variation than the input.
  EXPECT_LT(max_abs_diff_f(o[0], solid(64, {static_cast<float>(mean(o[0]))})),
            max_abs_diff_f(r.inputs["Height"], solid(64, {static_cast<float>(mean(o[0]))})));
}

TEST(LibToneExact, ChannelsAndKeying) {
  ToneRun r;
  r.type = "channel_mixer";
  r.inputs["Input"] = solid(8, {0.1f, 0.6f, 0.3f, 0.5f});
  r.params = {{"red_channel", F4(0, 100, 0, 0)}, {"blue_channel", F4(50, 0, 0, 20)}};
  r.size_log2 = 3;
  Image img = r.image();
  EXPECT_NEAR(img.data()[0], 0.6f, 1e-6f);   // red takes green
  EXPECT_NEAR(img.data()[2], 0.25f, 1e-6f);  // half red plus 0.2
  EXPECT_NEAR(img.data()[3], 0.5f, 1e-6f);

  ToneRun g;
  g.type = "grayscale_conversion_advanced";
  g.inputs["input"] = solid(8, {0.2f, 0.8f, 0.5f, 1.f});
  g.size_log2 = 3;
  const float want[5] = {0.5f, 0.2126f * 0.2f + 0.7152f * 0.8f + 0.0722f * 0.5f, 0.5f, 0.8f, 0.2f};
  for (int t = 0; t < 5; ++t) {
    g.params = {{"grayscale_type", I(t)}};
    EXPECT_NEAR(g.image().data()[0], want[t], 1e-6f) << "type " << t;
  }

  ToneRun k;
  k.type = "color_to_mask";
  k.inputs["Input"] = solid(8, {0.f, 1.f, 0.f, 1.f});
  k.size_log2 = 3;
  EXPECT_EQ(k.image().data()[0], 1.f);
  k.inputs["Input"] = solid(8, {1.f, 0.f, 0.f, 1.f});
  EXPECT_EQ(k.image().data()[0], 0.f);

  ToneRun rc;
  rc.type = "replace_color";
  rc.inputs["Input"] = solid(8, {0.8f, 0.3f, 0.2f, 1.f});
  rc.params = {{"SourceColor", F3(0.8f, 0.3f, 0.2f)}, {"TargetColor", F3(0.2f, 0.4f, 0.9f)}};
  rc.size_log2 = 3;
  img = rc.image();
  EXPECT_NEAR(img.data()[0], 0.2f, 1e-4f);
  EXPECT_NEAR(img.data()[1], 0.4f, 1e-4f);
  EXPECT_NEAR(img.data()[2], 0.9f, 1e-4f);

  ToneRun ch;
  ch.type = "chrominance_extract";
  ch.inputs["Source"] = solid(8, {0.3f, 0.3f, 0.3f, 1.f});
  ch.size_log2 = 3;
  EXPECT_NEAR(ch.image().data()[0], 0.5f, 1e-6f);  // a gray has no chrominance
}

TEST(LibToneExact, ColorMatchMapsTheSourceOntoTheTarget) {
  ToneRun r;
  r.type = "color_match";
  r.inputs["input"] = solid(8, {0.3f, 0.5f, 0.6f, 0.8f});
  r.params = {{"source_color_mode", I(1)},
              {"src_color", F3(0.3f, 0.5f, 0.6f)},
              {"target_color", F3(0.7f, 0.3f, 0.2f)},
              {"use_mask", B(false)}};
  r.size_log2 = 3;
  auto o = r.outputs();
  ASSERT_EQ(o.size(), 2u);
  EXPECT_NEAR(o[0].data()[0], 0.7f, 1e-4f);
  EXPECT_NEAR(o[0].data()[1], 0.3f, 1e-4f);
  EXPECT_NEAR(o[0].data()[2], 0.2f, 1e-4f);
  EXPECT_NEAR(o[0].data()[3], 0.8f, 1e-6f) << "alpha is kept";
  EXPECT_EQ(o[1].data()[0], 1.f);
  // Average mode on a flat image: the average is the pixel, so it maps onto the target, and
  // the computed mask selects it fully.
  r.params = {{"target_color", F3(0.7f, 0.3f, 0.2f)}};
  o = r.outputs();
  EXPECT_NEAR(o[0].data()[0], 0.7f, 1e-4f);
  EXPECT_NEAR(o[1].data()[0], 1.f, 1e-5f);
  // A colour far from the source is left alone by the computed mask.
  r.inputs["input"] = solid(8, {0.9f, 0.1f, 0.1f, 1.f});
  r.params = {{"source_color_mode", I(1)},
              {"src_color", F3(0.1f, 0.3f, 0.9f)},
              {"target_color", F3(0.5f, 0.5f, 0.5f)}};
  o = r.outputs();
  EXPECT_NEAR(o[0].data()[0], 0.9f, 1e-5f);
  EXPECT_EQ(o[1].data()[0], 0.f);
}

TEST(LibToneExact, BadParametersAreUserErrorsNamingTheField) {
  struct Bad {
    const char* type;
    const char* slot;
    const char* param;
    Value value;
  };
  const Bad bad[] = {{"quantize_grayscale", "Input", "Quantize", I(1)},
                     {"multi_switch_grayscale", "input_1", "input_number", I(30)},
                     {"pow_grayscale", "input", "exponent", F(-1.f)},
                     {"grayscale_conversion_advanced", "input", "grayscale_type", I(9)},
                     {"height_blend", "height_top", "mode", I(5)},
                     {"height_map_frequencies_mapper", "Height", "Relief", F(-2.f)},
                     {"pbr_metal_reflectance", "", "metal_color", I(40)}};
  for (const Bad& b : bad) {
    ToneRun r;
    r.type = b.type;
    if (*b.slot)
      r.inputs[b.slot] = b.type == std::string("grayscale_conversion_advanced")
                             ? solid(8, {0.5f, 0.5f, 0.5f, 1.f})
                             : gray_at(0.5f);
    r.params[b.param] = b.value;
    r.size_log2 = 3;
    Diagnostics diags;
    r.outputs(&diags);
    const std::string text = to_string(diags);
    EXPECT_TRUE(has_errors(diags)) << b.type;
    EXPECT_NE(text.find(b.param), std::string::npos) << b.type << ": " << text;
  }
}

// ---------------------------------------------------------------------------------------------
// Corpus: the instances of these graphs bind to the catalog entries.

TEST(LibToneCorpus, InstancesBindToTheCatalog) {
  const fs::path dir = fs::path(MM_SHARED_DIR) / "corpus" / "sbs";
  if (!fs::exists(dir)) GTEST_SKIP() << "no corpus at " << dir;
  std::set<std::string> mine;
  for (const Spec& s : specs()) mine.insert(Catalog::builtin().find(s.type)->sbs_graph);
  std::map<std::string, int> bound, custom;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().extension() != ".sbs") continue;
    Package pkg;
    try {
      pkg = read_sbs_file(e.path());
    } catch (const std::exception&) {
      continue;  // the reader's own tests cover unreadable files
    }
    for (const Graph& g : pkg.graphs)
      for (const Node& n : g.nodes) {
        if (n.custom_def) {
          if (mine.count(n.custom_def->sbs_graph) && n.custom_def->kind == NodeKind::Library &&
              n.custom_def->sbs_package.rfind("sbs://", 0) == 0)
            ++custom[n.custom_def->sbs_graph];
        } else if (const NodeDef* d = Catalog::builtin().find(n.type);
                   d && mine.count(d->sbs_graph)) {
          ++bound[d->sbs_graph];
        }
      }
  }
  // The graphs the corpus uses most must bind.
  for (const char* g :
       {"invert_grayscale", "invert", "histogram_range", "histogram_scan", "histogram_select",
        "auto_levels", "switch", "switch_grayscale", "multi_switch", "multi_switch_grayscale",
        "rgba_merge", "rgba_split", "rgb-a_merge", "rgb-a_split", "pbr_metal_reflectance",
        "pbr_base_material", "difference", "contrast_luminosity_grayscale"})
    EXPECT_GT(bound[g], 0) << g << " never binds (" << custom[g] << " custom)";
  int b = 0, c = 0;
  for (auto& [k, v] : bound) b += v;
  for (auto& [k, v] : custom) c += v;
  EXPECT_GT(b, 4 * c) << "bound " << b << ", kept custom " << c;
  std::string report;
  for (auto& [k, v] : custom) report += k + ":" + std::to_string(v) + " ";
  std::cout << "tone instances bound " << b << ", custom " << c << " (" << report << ")\n";
}

}  // namespace
}  // namespace mm::test
