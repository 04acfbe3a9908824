// Shape Stroke (filter_shape_stroke.cpp) and the range-driven levels (tone_levels.cpp: Min Max,
// Quantize Grayscale of quantize_2.sbs, Auto Levels with Quality): a property table (golden at the
// defaults, every parameter changes the output, seams, thread-count independence, seed), analytic
// checks and the binding of the corpus instances.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/thread_pool.h"
#include "engine/engine.h"
#include "graph/graph.h"
#include "nodes/lib_test_util.h"
#include "support/corpus_binding.h"
#include "support/golden.h"
#include "support/one_node.h"
#include "support/test_images.h"
#include "support/values.h"

namespace mm::test::libcov {
namespace {

using libgen::max_abs_diff_f;
using libgen::mean_abs_diff;
using Params = std::map<std::string, Value>;
using Inputs = std::map<std::string, Image>;

constexpr float kTau = 6.28318530717958647692f;
constexpr int kN = 64;

// Smooth periodic values in [0.15, 0.85].
Image smooth_gray(int n = kN) {
  return gray_image(n, n, [n](int x, int y) {
    const float u = (x + 0.5f) / n, v = (y + 0.5f) / n;
    return 0.5f + 0.2f * std::sin(kTau * u) * std::cos(kTau * 2 * v) +
           0.15f * std::cos(kTau * (u + v));
  });
}
// The smooth values plus one bright and one dark pixel (isolated extremes).
Image spiky_gray(int n = kN) {
  Image g = smooth_gray(n);
  *g.at(5, 9) = 1.f;
  *g.at(40, 30) = 0.f;
  return g;
}
// A horizontal ramp 0..1 (values (x + 0.5) / n); not periodic.
Image ramp(int n = kN) {
  return gray_image(n, n, [n](int x, int) { return (x + 0.5f) / n; });
}

struct NodeRun {
  std::string type;
  Params params;
  Inputs inputs;
  uint32_t seed = 0;
  ThreadPool* pool = nullptr;
  Image run(int output = 0) const {
    OneNodeGraph g;
    g.type = type;
    g.params = params;
    g.inputs = inputs;
    g.size_log2 = 6;
    g.seed = seed;
    g.pool = pool;
    const EvalResult r = g.evaluate();
    EXPECT_TRUE(r.ok()) << type << ": " << to_string(r.diagnostics);
    const NodeResult& nr = r.nodes.back();  // the node under test is the graph's last
    if (static_cast<int>(nr.outputs.size()) <= output || !nr.outputs[output]) {
      ADD_FAILURE() << type << " output " << output << " missing";
      return Image();
    }
    return *nr.outputs[output];
  }
};

struct Sweep {
  Params baseline;
  Params changed;
};
struct Spec {
  const char* type;
  std::function<Inputs()> inputs;
  int outputs;
  bool shift_equivariant;  // periodic filter: shifting the input shifts the output
  std::vector<Sweep> sweeps;
};

const std::vector<Spec>& specs() {
  static const std::vector<Spec> s = {
      {"shape_stroke",
       [] {
         return Inputs{{"input", disc_shape()}};
       },
       2,
       true,
       {{{}, {{"width", F(0.1f)}}},
        {{}, {{"width", F(-0.2f)}}},
        {{}, {{"opacity", F(0.5f)}}},
        {{}, {{"outline_color", F3(1.f, 0.f, 0.f)}}},
        {{}, {{"input_is_premult", B(false)}}},
        {{}, {{"pre_multiply_output", B(true)}}}}},
      {"shape_stroke_grayscale",
       [] {
         return Inputs{{"input", disc_mask()}};
       },
       2,
       true,
       {{{}, {{"width", F(0.1f)}}},
        {{}, {{"width", F(-0.2f)}}},
        {{}, {{"opacity", F(0.5f)}}},
        {{}, {{"outline_color", F3(1.f, 0.f, 0.f)}}},
        {{}, {{"mask_color", F3(0.f, 1.f, 0.f)}}},
        // A black stroke premultiplies to itself: only a coloured one shows it.
        {{{"outline_color", F3(1.f, 0.f, 0.f)}}, {{"pre_multiply_output", B(true)}}}}},
      {"min_max",
       [] {
         return Inputs{{"Input", smooth_gray()}};
       },
       2,
       true,
       {}},
      {"quantize_grayscale_2",
       [] {
         return Inputs{{"input", smooth_gray()}};
       },
       1,
       true,
       {{{}, {{"steps", I(7)}}},
        {{}, {{"offset", F(0.4f)}}},
        {{}, {{"slope", F(0.5f)}}},
        {{{"slope", F(0.5f)}}, {{"slope_curve", I(1)}}}}},
      {"auto_levels_2",
       [] {
         return Inputs{{"Input", spiky_gray()}};
       },
       1,
       false,  // Low measures on a 4 x 4 reduction whose cells a shift moves
       {{{}, {{"Quality", I(0)}}}}},
  };
  return s;
}

class LibCov : public ::testing::TestWithParam<size_t> {
 protected:
  const Spec& spec() const { return specs()[GetParam()]; }
  Image run(Params p = {}, int output = 0) const {
    return NodeRun{spec().type, std::move(p), spec().inputs()}.run(output);
  }
};

TEST_P(LibCov, GoldenAtDefaults) {
  for (int o = 0; o < spec().outputs; ++o) {
    Image img = run({}, o);
    ASSERT_EQ(img.width(), kN);
    expect_golden(std::string("lib/") + spec().type + (o == 0 ? "" : "_" + std::to_string(o)), img);
  }
}

TEST_P(LibCov, EveryParameterChangesTheOutput) {
  for (const Sweep& s : spec().sweeps) {
    Params changed = s.baseline;
    for (const auto& [k, v] : s.changed) changed[k] = v;
    double d = 0;
    for (int o = 0; o < spec().outputs; ++o)
      d = std::max(d, mean_abs_diff(run(s.baseline, o), run(changed, o)));
    EXPECT_GT(d, 1e-4) << spec().type << ": " << s.changed.begin()->first
                       << " does not change the output";
  }
}

TEST_P(LibCov, SeamlessShiftEquivariant) {
  Inputs in = spec().inputs(), moved;
  for (const auto& [slot, img] : in) moved[slot] = shift_wrap(img, 19, 7);
  if (!spec().shift_equivariant) {
    // Periodic input: the wrap-around border differs no more than the inside.
    Image img = run({{"Quality", I(0)}});
    EXPECT_LE(libgen::border_gradient(img), 2.0 * libgen::interior_gradient(img) + 1e-4);
    return;
  }
  for (int o = 0; o < spec().outputs; ++o) {
    const Image a = NodeRun{spec().type, {}, in}.run(o), b = NodeRun{spec().type, {}, moved}.run(o);
    EXPECT_LT(max_abs_diff_f(shift_wrap(a, 19, 7), b), 2e-4f) << spec().type << " output " << o;
  }
}

TEST_P(LibCov, SameOutputForAnyThreadCountAndNoSeed) {
  ThreadPool one(1), three(3);
  NodeRun a{spec().type, {}, spec().inputs()};
  a.pool = &one;
  NodeRun b = a;
  b.pool = &three;
  b.seed = 9;  // deterministic nodes: the seed changes nothing
  for (int o = 0; o < spec().outputs; ++o) EXPECT_TRUE(a.run(o) == b.run(o)) << spec().type;
}

std::string name_of(const ::testing::TestParamInfo<size_t>& info) {
  return specs()[info.param].type;
}
INSTANTIATE_TEST_SUITE_P(Lib, LibCov, ::testing::Range<size_t>(0, specs().size()), name_of);

// ---- analytic checks --------------------------------------------------------------------------

// Outer stroke: opaque (mask output 1) up to |width| x 0.1 x 64 px outside the disc, nothing
// beyond it nor inside the disc; inner stroke the mirror image.
TEST(LibCovShapeStroke, BandHasTheWidthAndSide) {
  const Image m = disc_mask();
  const float r = 32 * 0.3f;  // disc radius around the tile centre (15.5, 15.5)
  for (float width : {0.25f, -0.25f}) {
    const Image e = NodeRun{"shape_stroke_grayscale", {{"width", F(width)}}, {{"input", m}}}.run(1);
    const float wpx = 0.25f * 0.1f * kN;  // 1.6 px
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) {
        const float dx = x - 15.5f, dy = y - 15.5f;
        const float d = std::sqrt(dx * dx + dy * dy);
        const float v = *e.at(x, y);
        const bool inside = *m.at(x, y) >= 0.5f;
        const bool zero = (width > 0 ? inside : !inside) || (width > 0 && d > r + wpx + 2.f) ||
                          (width < 0 && d < r - wpx - 2.f);
        if (zero) {
          EXPECT_EQ(v, 0.f) << x << "," << y;
        }
      }
    // The ring touching the edge is fully covered: pixels next to the other side.
    int full = 0;
    for (size_t i = 0; i < e.size(); ++i) full += e.data()[i] == 1.f;
    EXPECT_GT(full, 4 * 20) << width;
  }
}

TEST(LibCovShapeStroke, CompositesShapeOverStroke) {
  const Image m = disc_mask();
  const Image out = NodeRun{
      "shape_stroke_grayscale",
      {{"outline_color", F3(1.f, 0.f, 0.f)}, {"mask_color", F3(0.f, 0.f, 1.f)}},
      {{"input", m}}}.run(0);
  const Image e = NodeRun{"shape_stroke_grayscale", {}, {{"input", m}}}.run(1);
  ASSERT_EQ(out.channels(), 4);
  // Disc centre: the mask colour, opaque. Far away: transparent. On the full stroke: red, opaque.
  const float* c = out.at(16, 16);
  EXPECT_FLOAT_EQ(c[2], 1.f);
  EXPECT_FLOAT_EQ(c[3], 1.f);
  EXPECT_FLOAT_EQ(out.at(0, 0)[3], 0.f);
  for (size_t i = 0; i < e.pixel_count(); ++i)
    if (e.data()[i] == 1.f) {
      EXPECT_FLOAT_EQ(out.data()[4 * i], 1.f);
      EXPECT_FLOAT_EQ(out.data()[4 * i + 3], 1.f);
    }
  // Zero width: the shape alone, no stroke.
  const Image none = NodeRun{"shape_stroke_grayscale", {{"width", F(0.f)}}, {{"input", m}}}.run(1);
  for (size_t i = 0; i < none.size(); ++i) ASSERT_EQ(none.data()[i], 0.f);
}

TEST(LibCovMinMax, OutputsAreTheExactExtremes) {
  const Image g = spiky_gray();
  const Image lo = NodeRun{"min_max", {}, {{"Input", g}}}.run(0);
  const Image hi = NodeRun{"min_max", {}, {{"Input", g}}}.run(1);
  for (size_t i = 0; i < lo.size(); ++i) {
    ASSERT_EQ(lo.data()[i], 0.f);
    ASSERT_EQ(hi.data()[i], 1.f);
  }
  const Image r = ramp();
  const NodeRun on_ramp{"min_max", {}, {{"Input", r}}};
  EXPECT_FLOAT_EQ(*on_ramp.run(0).at(7, 3), 0.5f / kN);
  EXPECT_FLOAT_EQ(*on_ramp.run(1).at(7, 3), (kN - 0.5f) / kN);
}

TEST(LibCovQuantize, StepsOffsetAndSlope) {
  const Image r = ramp();
  // 4 steps: x in [0, 1/4) -> 0, [1/4, 1/2) -> 1/3, ... [3/4, 1] -> 1.
  const Image q = NodeRun{"quantize_grayscale_2", {}, {{"input", r}}}.run();
  for (int x = 0; x < kN; ++x) {
    const float v = (x + 0.5f) / kN;
    const float want = std::min(std::floor(v * 4.f), 3.f) / 3.f;
    EXPECT_NEAR(*q.at(x, 0), want, 1e-6f) << x;
  }
  // Offset of half a step moves every boundary down by 1/8.
  const Image o = NodeRun{"quantize_grayscale_2", {{"offset", F(0.5f)}}, {{"input", r}}}.run();
  EXPECT_NEAR(*o.at(9, 0), 1.f / 3.f, 1e-6f);  // v = 0.148 + 0.125 -> step 1
  EXPECT_NEAR(*o.at(6, 0), 0.f, 1e-6f);        // v = 0.102 + 0.125 -> step 0
  // Linear slope 0.5: the second half of a step ramps to the next level.
  const Image s = NodeRun{"quantize_grayscale_2", {{"slope", F(0.5f)}}, {{"input", r}}}.run();
  // v = 0.1953 (x = 12): u = 0.78, t = (0.78 - 0.5) / 0.5 = 0.5625 -> 0.5625 / 3.
  EXPECT_NEAR(*s.at(12, 0), (4.f * 12.5f / kN - 0.5f) / 0.5f / 3.f, 1e-5f);
  EXPECT_NEAR(*s.at(3, 0), 0.f, 1e-6f);  // first half of the step stays flat
}

TEST(LibCovAutoLevels2, HighIsExactLowIgnoresIsolatedExtremes) {
  const Image g = spiky_gray();
  const Image hi = NodeRun{"auto_levels_2", {{"Quality", I(1)}}, {{"Input", g}}}.run();
  // The range is [0, 1] (the two spikes): the stretch is the identity.
  EXPECT_LT(max_abs_diff_f(hi, g), 1e-6f);
  const Image lo = NodeRun{"auto_levels_2", {{"Quality", I(0)}}, {{"Input", g}}}.run();
  // Averaged 4 x 4 the spikes fade: the smooth range gets stretched, so smooth values spread.
  EXPECT_GT(libgen::variance(lo), libgen::variance(hi) * 1.2);
  EXPECT_TRUE(libgen::all_in_unit_range(lo));
}

TEST(LibCovErrors, BadParametersNameTheField) {
  OneNodeGraph g;
  g.type = "quantize_grayscale_2";
  g.inputs = {{"input", ramp()}};
  g.params = {{"steps", I(1)}};
  const EvalResult r = g.evaluate();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(to_string(r.diagnostics).find("steps"), std::string::npos) << to_string(r.diagnostics);
  OneNodeGraph s;
  s.type = "shape_stroke_grayscale";
  s.inputs = {{"input", disc_mask()}};
  s.params = {{"width", F(std::nanf(""))}};
  const EvalResult rs = s.evaluate();
  ASSERT_FALSE(rs.ok());
  EXPECT_NE(to_string(rs.diagnostics).find("width"), std::string::npos);
}

// The corpus instances bind to these entries (not kept as custom nodes).
TEST(LibCovCorpus, InstancesBindToTheCatalog) {
  if (!std::filesystem::exists(corpus_dir())) GTEST_SKIP() << "no corpus";
  const std::map<std::string, std::pair<std::vector<std::string>, int>> files = {
      {"shape_stroke_grayscale",
       {{"Synthoid__substance-for-unity-extensions/Substances/Examples/Core/"
         "EngineInitialization.sbs",
         "Synthoid__substance-for-unity-extensions/Substances/Examples/Core/RuntimeExample.sbs"},
        2}},
      {"min_max",
       {{"frugbug__sd-nodes-fj/centred_auto_levels/centred_auto_levels.sbs",
         "gbtunney__gbt-substance2023/packages/autotransform/src/GBT_Autotransform_v3.sbs"},
        5 + 2}},
      {"quantize_grayscale_2",
       {{"gbtunney__gbt-substance2023/packages/sd-utilities/src/GBT_Rickrack.sbs"}, 1}},
      {"auto_levels_2",
       {{"grondag__Hard-Science-Old/textures/procedural/Bruno_Caustics_Generator.sbs"}, 1}},
      {"auto_levels", {{"frugbug__sd-nodes-fj/grunge_master/grunge_master.sbs"}, 2}},
  };
  for (const auto& [type, fc] : files) {
    CorpusBindingQuery q;
    q.types = {type};
    q.files = fc.first;
    if (type == "quantize_grayscale_2") q.graph_of[type] = "quantize_grayscale";
    if (type == "auto_levels_2") q.graph_of[type] = "auto_levels";
    const CorpusBinding b = corpus_binding(q);
    EXPECT_TRUE(b.missing.empty() && b.unread.empty()) << type;
    EXPECT_EQ(b.bound_count(type), size_t(fc.second)) << type;
    EXPECT_TRUE(b.unbound.empty()) << type << ": " << b.unbound.size() << " unbound, first "
                                   << (b.unbound.empty() ? "" : b.unbound[0]);
  }
}

}  // namespace
}  // namespace mm::test::libcov
