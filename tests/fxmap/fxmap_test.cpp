// FX-map node (`fxmaps`): pattern goldens, analytic coverage and blending checks, the tree
// semantics (quadrant placement, Iterate/$number, Switch, roughness), determinism, limits and
// malformed trees, and the corpus FX-maps.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "compact/compact.h"
#include "core/hash.h"
#include "core/thread_pool.h"
#include "engine/engine.h"
#include "fn/fn_text.h"
#include "graph/graph.h"
#include "sbs/sbs_reader.h"
#include "support/golden.h"

namespace mm {
namespace {

namespace fs = std::filesystem;

using Params = std::map<std::string, Value>;

std::shared_ptr<const FunctionGraph> fn(const std::string& text) {
  return std::make_shared<const FunctionGraph>(parse_function(text));
}

FxNode quadrant(Params params = {}, std::vector<int> children = {-1, -1, -1, -1}) {
  FxNode n;
  n.kind = FxNodeKind::Quadrant;
  n.params = std::move(params);
  n.children = std::move(children);
  return n;
}

FxNode iterate(Value count, int once, int repeated) {
  FxNode n;
  n.kind = FxNodeKind::Iterate;
  n.params["numberadded"] = count;
  n.children = {once, repeated};
  return n;
}

FxNode switch_node(bool on, int off_child, int on_child) {
  FxNode n;
  n.kind = FxNodeKind::Switch;
  n.params["switch"] = on;
  n.children = {off_child, on_child};
  return n;
}

// A quadrant drawing one pattern (depth 0 when it is the root).
FxNode pattern(int type, float size, float lum, int blend = 0, Params extra = {}) {
  Params p{{"patterntype", int32_t(type)},
           {"patternsize", Float2{size, size}},
           {"opacity", Float4{lum, lum, lum, 1.f}},
           {"blendingmode", int32_t(blend)}};
  for (auto& [k, v] : extra) p[k] = v;
  return quadrant(p);
}

FxMap tree(std::vector<FxNode> nodes, int root = 0) {
  FxMap fx;
  fx.nodes = std::move(nodes);
  fx.root = root;
  return fx;
}

struct FxRun {
  FxMap fx;
  Params params;  // node parameters
  int size_log2 = 7;
  uint32_t seed = 0;
  ThreadPool* pool = nullptr;
  bool color = false;
  std::vector<GraphParam> graph_params;
  std::map<std::string, Value> values;  // exposed parameter values
  Engine* engine = nullptr;

  Graph graph() const {
    Graph g;
    g.name = "fx";
    g.base_params["format"] = Param{Value{int32_t{3}}, nullptr, std::nullopt};  // float32
    g.params = graph_params;
    Node n;
    n.id = "fx";
    n.type = "fxmaps";
    n.params["colorswitch"] = Param{Value{color}, nullptr, std::nullopt};
    for (const auto& [k, v] : params) n.params[k] = Param{v, nullptr, std::nullopt};
    n.fxmap = std::make_shared<const FxMap>(fx);
    g.nodes.push_back(n);
    return g;
  }

  EvalResult eval() const {
    Graph g = graph();
    EvalOptions opts;
    opts.size_log2 = Int2{size_log2, size_log2};
    opts.seed = seed;
    opts.pool = pool;
    opts.params = values;
    Engine local;
    return (engine ? *engine : local).evaluate(g, opts);
  }

  Image run() const {
    Graph g = graph();
    EvalResult r = eval();
    EXPECT_TRUE(r.ok()) << to_string(r.diagnostics);
    ImagePtr img = r.image(g, "fx");
    if (!img) return Image();
    return *img;
  }

  // The first error diagnostic (the run must fail).
  Diagnostic error() const {
    EvalResult r = eval();
    EXPECT_FALSE(r.ok());
    for (const auto& d : r.diagnostics)
      if (d.severity == Severity::Error) return d;
    ADD_FAILURE() << "no error diagnostic";
    return {};
  }
};

Image run_tree(FxMap fx, Params params = {}, int size_log2 = 7) {
  FxRun r;
  r.fx = std::move(fx);
  r.params = std::move(params);
  r.size_log2 = size_log2;
  return r.run();
}

float px(const Image& img, int x, int y, int c = 0) {
  return img.at(x, y)[c];
}

int count_equal(const Image& img, float v, float eps = 1e-6f) {
  int n = 0;
  for (size_t i = 0; i < img.pixel_count(); ++i)
    if (std::abs(img.data()[i * img.channels()] - v) <= eps) ++n;
  return n;
}

bool bit_equal(const Image& a, const Image& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a.data()[i] != b.data()[i]) return false;
  return true;
}

const char* kPatternNames[] = {
    "none",      "image",       "square",   "disc",    "paraboloid", "bell",
    "gaussian",  "thorn",       "pyramid",  "brick",   "gradation",  "waves",
    "half_bell", "ridged_bell", "crescent", "capsule", "cone",       "gradation_offset"};

// ---- patterns ----

TEST(FxMapPatterns, EachShapeMatchesItsGolden) {
  for (int type = 2; type <= 17; ++type) {
    SCOPED_TRACE(kPatternNames[type]);
    // A single quadrant at depth 0, slightly rotated so the rotation path is covered too.
    Image img = run_tree(
        tree({pattern(type, 0.8f, 1.f, 0, {{"patternsuppl", 0.3f}, {"patternrotation", 0.05f}})}));
    ASSERT_FALSE(img.empty());
    test::expect_golden(std::string("fxmap/") + kPatternNames[type], img);
    // Nothing is drawn outside the rotated pattern square (the corners stay black).
    EXPECT_EQ(px(img, 0, 0), 0.f);
    EXPECT_EQ(px(img, 127, 127), 0.f);
  }
}

TEST(FxMapPatterns, ShapeValuesAtTheCentre) {
  // At the centre pixel pair (u = ±1/128): square, disc, bell, paraboloid, cone, pyramid ~1.
  for (int type : {2, 3, 4, 5, 7, 8, 16}) {
    Image img = run_tree(tree({pattern(type, 1.f, 1.f)}));
    EXPECT_NEAR(px(img, 64, 64), 1.f, 0.05f) << kPatternNames[type];
  }
  // Gradation runs from 0 (left) to 1 (right) along x.
  Image g = run_tree(tree({pattern(10, 1.f, 1.f)}));
  EXPECT_NEAR(px(g, 0, 64), 0.5f / 128.f, 1e-4f);
  EXPECT_NEAR(px(g, 127, 64), 1.f - 0.5f / 128.f, 1e-4f);
  // Gradation offset adds the variation.
  Image go = run_tree(tree({pattern(17, 1.f, 1.f, 0, {{"patternsuppl", 0.25f}})}));
  EXPECT_NEAR(px(go, 0, 64), 0.25f + 0.5f / 128.f, 1e-4f);
}

TEST(FxMapPatterns, ImagePatternReproducesItsInputAtFullSize) {
  // Source: a gradation drawn by a first FX-map; the second draws it as an image pattern of size
  // 1 at the centre with copy blending, nearest and bilinear filtering alike.
  for (int filtering : {1, 2}) {
    Graph g;
    g.name = "img";
    g.base_params["format"] = Param{Value{int32_t{3}}, nullptr, std::nullopt};
    Node src;
    src.id = "src";
    src.type = "fxmaps";
    src.params["colorswitch"] = Param{Value{false}, nullptr, std::nullopt};
    src.fxmap = std::make_shared<const FxMap>(
        tree({pattern(10, 1.f, 1.f, 0, {{"patternrotation", 0.25f}})}));
    Node n;
    n.id = "fx";
    n.type = "fxmaps";
    n.params["colorswitch"] = Param{Value{false}, nullptr, std::nullopt};
    n.inputs["inputpattern"] = Connection{"src", ""};
    n.fxmap = std::make_shared<const FxMap>(
        tree({pattern(1, 1.f, 1.f, 2, {{"imagefiltering", int32_t(filtering)}})}));
    g.nodes = {src, n};
    EvalOptions opts;
    opts.size_log2 = Int2{6, 6};
    Engine e;
    EvalResult r = e.evaluate(g, opts);
    ASSERT_TRUE(r.ok()) << to_string(r.diagnostics);
    const Image& a = *r.image(g, "src");
    const Image& b = *r.image(g, "fx");
    float m = 0.f;
    for (size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a.data()[i] - b.data()[i]));
    EXPECT_LT(m, 1e-5f) << "filtering " << filtering;
  }
}

TEST(FxMapPatterns, ImagePatternMatchesItsGolden) {
  // A colour source (gradation and disc) drawn small and rotated: mip level 1, bilinear.
  Graph g;
  g.name = "img";
  g.base_params["format"] = Param{Value{int32_t{3}}, nullptr, std::nullopt};
  Node src;
  src.id = "src";
  src.type = "fxmaps";
  src.fxmap =
      std::make_shared<const FxMap>(tree({iterate(int32_t(1), 1, 2), pattern(10, 1.f, 1.f),
                                          quadrant({{"patterntype", int32_t(3)},
                                                    {"patternsize", Float2{0.5f, 0.5f}},
                                                    {"opacity", Float4{0.f, 0.4f, 1.f, 1.f}},
                                                    {"blendingmode", int32_t(2)}})}));
  Node n;
  n.id = "fx";
  n.type = "fxmaps";
  n.inputs["inputpattern"] = Connection{"src", ""};
  n.fxmap = std::make_shared<const FxMap>(
      tree({pattern(1, 0.3f, 1.f, 0, {{"patternrotation", 0.125f}})}));
  n.params["background"] = Param{Value{Float4{0.1f, 0.1f, 0.1f, 1.f}}, nullptr, std::nullopt};
  g.nodes = {src, n};
  EvalOptions opts;
  opts.size_log2 = Int2{7, 7};
  Engine e;
  EvalResult r = e.evaluate(g, opts);
  ASSERT_TRUE(r.ok()) << to_string(r.diagnostics);
  const Image& img = *r.image(g, "fx");
  ASSERT_EQ(img.channels(), 4);
  test::expect_golden("fxmap/image", img);
  EXPECT_FLOAT_EQ(px(img, 0, 0, 0), 0.1f);  // outside the pattern: the background
}

TEST(FxMapPatterns, ImagePatternWithoutInputDrawsNothingAndWarns) {
  FxRun r;
  r.fx = tree({pattern(1, 1.f, 1.f)});
  EvalResult res = r.eval();
  ASSERT_TRUE(res.ok()) << to_string(res.diagnostics);
  EXPECT_NE(to_string(res.diagnostics).find("no connected input"), std::string::npos);
}

// ---- coverage, blending, wrap ----

TEST(FxMapBlend, SquareOfHalfSizeCoversExactlyAQuarter) {
  Image img = run_tree(tree({pattern(2, 0.5f, 1.f)}), {}, 8);
  EXPECT_EQ(count_equal(img, 1.f), 256 * 256 / 4);
  EXPECT_EQ(count_equal(img, 0.f), 256 * 256 * 3 / 4);
  // The covered block is [64, 191]^2.
  EXPECT_EQ(px(img, 64, 64), 1.f);
  EXPECT_EQ(px(img, 191, 191), 1.f);
  EXPECT_EQ(px(img, 63, 100), 0.f);
  EXPECT_EQ(px(img, 192, 100), 0.f);
}

TEST(FxMapBlend, AddOfTwoHalfOpacitiesGivesOne) {
  // An Iterate drawing the same full-size square of luminance 0.5 twice.
  Image img = run_tree(tree({iterate(int32_t(2), -1, 1), pattern(2, 1.f, 0.5f, 0)}));
  EXPECT_EQ(count_equal(img, 1.f), 128 * 128);
}

TEST(FxMapBlend, MaxKeepsTheLarger) {
  for (bool reversed : {false, true}) {
    const float a = reversed ? 0.4f : 0.6f, b = reversed ? 0.6f : 0.4f;
    FxNode first = pattern(2, 1.f, a, 1), second = pattern(2, 1.f, b, 1);
    FxMap fx = tree({iterate(int32_t(1), 1, 2), first, second});
    Image img = run_tree(fx, {{"background", Float4{0.3f, 0.3f, 0.3f, 1.f}}});
    EXPECT_EQ(count_equal(img, 0.6f), 128 * 128);
    // A brighter background stays.
    Image bright = run_tree(fx, {{"background", Float4{0.8f, 0.8f, 0.8f, 1.f}}});
    EXPECT_EQ(count_equal(bright, 0.8f), 128 * 128);
  }
}

TEST(FxMapBlend, CopyReplacesInsideThePatternSquare) {
  FxMap fx =
      tree({iterate(int32_t(1), 1, 2), pattern(2, 0.5f, 0.6f, 2), pattern(2, 0.5f, 0.2f, 2)});
  Image img = run_tree(fx, {{"background", Float4{0.8f, 0.8f, 0.8f, 1.f}}});
  EXPECT_FLOAT_EQ(px(img, 64, 64), 0.2f);  // the last copy wins
  EXPECT_FLOAT_EQ(px(img, 10, 10), 0.8f);  // outside: the background
  // Copy of a disc also replaces the corners of its square with the pattern's zero.
  Image disc =
      run_tree(tree({pattern(3, 1.f, 1.f, 2)}), {{"background", Float4{0.5f, 0.5f, 0.5f, 1.f}}});
  EXPECT_FLOAT_EQ(px(disc, 0, 0), 0.f);
  EXPECT_FLOAT_EQ(px(disc, 64, 64), 1.f);
}

TEST(FxMapBlend, PatternsWrapAroundTheBorders) {
  // Centre moved to (1, 1) by the pattern offset: the square reappears in the four corners.
  Image img = run_tree(tree({pattern(2, 0.5f, 1.f, 0, {{"frameoffset", Float2{0.5f, 0.5f}}})}));
  EXPECT_EQ(count_equal(img, 1.f), 128 * 128 / 4);
  EXPECT_EQ(px(img, 0, 0), 1.f);
  EXPECT_EQ(px(img, 127, 0), 1.f);
  EXPECT_EQ(px(img, 0, 127), 1.f);
  EXPECT_EQ(px(img, 127, 127), 1.f);
  EXPECT_EQ(px(img, 64, 64), 0.f);
  // The image is the centred square shifted by half a period.
  Image centred = run_tree(tree({pattern(5, 0.7f, 1.f)}));
  Image shifted =
      run_tree(tree({pattern(5, 0.7f, 1.f, 0, {{"branchoffset", Float2{0.5f, 0.25f}}})}));
  float m = 0.f;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x)
      m = std::max(m, std::abs(px(centred, x, y) - px(shifted, (x + 64) % 128, (y + 32) % 128)));
  EXPECT_LT(m, 1e-5f);
  // Culling drops a pattern whose centre is outside the image instead of wrapping it.
  Image culled = run_tree(tree({pattern(2, 0.5f, 1.f, 0, {{"frameoffset", Float2{0.6f, 0.f}}})}),
                          {{"culling", true}});
  EXPECT_EQ(count_equal(culled, 0.f), 128 * 128);
}

TEST(FxMapBlend, ColorModeUsesTheRgbaOpacity) {
  FxRun r;
  r.color = true;
  r.fx = tree({quadrant({{"patterntype", int32_t(2)},
                         {"patternsize", Float2{0.5f, 0.5f}},
                         {"opacity", Float4{1.f, 0.5f, 0.25f, 1.f}}})});
  r.params = {{"background", Float4{0.f, 0.f, 0.2f, 0.f}}};
  Image img = r.run();
  ASSERT_EQ(img.channels(), 4);
  EXPECT_FLOAT_EQ(px(img, 64, 64, 0), 1.f);
  EXPECT_FLOAT_EQ(px(img, 64, 64, 1), 0.5f);
  EXPECT_FLOAT_EQ(px(img, 64, 64, 2), 0.45f);
  EXPECT_FLOAT_EQ(px(img, 64, 64, 3), 1.f);
  EXPECT_FLOAT_EQ(px(img, 0, 0, 2), 0.2f);
  EXPECT_FLOAT_EQ(px(img, 0, 0, 3), 0.f);
}

TEST(FxMapBlend, BackgroundInputIsTheCanvas) {
  Graph g;
  g.name = "bg";
  g.base_params["format"] = Param{Value{int32_t{3}}, nullptr, std::nullopt};
  Node u;
  u.id = "u";
  u.type = "uniform";
  u.params["colorswitch"] = Param{Value{false}, nullptr, std::nullopt};
  u.params["outputcolor"] = Param{Value{Float4{0.25f, 0.25f, 0.25f, 1.f}}, nullptr, std::nullopt};
  Node n;
  n.id = "fx";
  n.type = "fxmaps";
  n.params["colorswitch"] = Param{Value{false}, nullptr, std::nullopt};
  n.inputs["background"] = Connection{"u", ""};
  n.fxmap = std::make_shared<const FxMap>(tree({pattern(2, 0.5f, 0.5f)}));
  g.nodes = {u, n};
  EvalOptions opts;
  opts.size_log2 = Int2{6, 6};
  Engine e;
  EvalResult r = e.evaluate(g, opts);
  ASSERT_TRUE(r.ok()) << to_string(r.diagnostics);
  const Image& img = *r.image(g, "fx");
  EXPECT_FLOAT_EQ(px(img, 32, 32), 0.75f);
  EXPECT_FLOAT_EQ(px(img, 2, 2), 0.25f);
}

// ---- tree semantics ----

TEST(FxMapTree, QuadrantChildrenFillTheirCellsInOrder) {
  // Root draws nothing; child k draws a full-cell square of luminance (k+1)/4 at depth 1.
  // Depth opacity with roughness 1 over depths {0, 1}: 1/2 each.
  std::vector<FxNode> nodes{quadrant({}, {1, 2, 3, 4})};
  for (int k = 0; k < 4; ++k) nodes.push_back(pattern(2, 1.f, float(k + 1) / 4.f));
  Image img = run_tree(tree(nodes));
  EXPECT_FLOAT_EQ(px(img, 10, 10), 0.125f);   // top-left
  EXPECT_FLOAT_EQ(px(img, 100, 10), 0.25f);   // top-right
  EXPECT_FLOAT_EQ(px(img, 10, 100), 0.375f);  // bottom-left
  EXPECT_FLOAT_EQ(px(img, 100, 100), 0.5f);   // bottom-right
  EXPECT_EQ(count_equal(img, 0.f), 0);        // the four cells tile the image
}

TEST(FxMapTree, RoughnessWeightsTheDepths) {
  // A root square (depth 0) over children that draw nothing: with roughness r the root's
  // opacity is 1 / (1 + r); with the children drawing too the weights sum to 1.
  for (float r : {0.25f, 0.5f, 1.f}) {
    FxMap fx = tree({pattern(2, 1.f, 1.f), quadrant()});
    fx.nodes[0].children = {1, 1, 1, 1};
    Image img = run_tree(fx, {{"hurst", r}});
    EXPECT_NEAR(px(img, 5, 5), 1.f / (1.f + r), 1e-6f);
    fx.nodes[1] = pattern(2, 1.f, 1.f);
    Image both = run_tree(fx, {{"hurst", r}});
    EXPECT_NEAR(px(both, 5, 5), 1.f, 1e-6f);
  }
  // Global opacity multiplies everything.
  Image half = run_tree(tree({pattern(2, 1.f, 1.f)}), {{"opacitymult", 0.5f}});
  EXPECT_EQ(count_equal(half, 0.5f), 128 * 128);
}

TEST(FxMapTree, IterateVisitsOutput0OnceAndOutput1NTimesWithNumber) {
  // output1: a 0.25-wide square moved by $number * 0.25 (centres 0.125 ... 0.875): a band.
  FxNode step = pattern(2, 0.25f, 1.f);
  step.dynamic["frameoffset"] = fn("vector2(sub(mul(get_float1('$number'), 0.25), 0.375), 0.0)");
  // output0: one square of luminance 0.5 at the centre.
  FxMap fx = tree({iterate(int32_t(4), 2, 1), step, pattern(2, 0.25f, 0.5f)});
  Image img = run_tree(fx);
  for (int x = 0; x < 128; ++x) {
    const float want = (x >= 48 && x < 80) ? 1.5f : 1.f;
    ASSERT_FLOAT_EQ(px(img, x, 64), want) << x;
  }
  EXPECT_EQ(px(img, 64, 20), 0.f);
  // Zero iterations draw only output0.
  fx.nodes[0].params["numberadded"] = int32_t(0);
  Image once = run_tree(fx);
  EXPECT_EQ(count_equal(once, 0.5f), 32 * 32);
}

TEST(FxMapTree, NestedIterateReadsTheNearestNumber) {
  // Outer Iterate 3 x inner Iterate 2: luminance = ($number + 1) / 8 of the inner loop.
  FxNode p = pattern(2, 1.f, 0.f);
  p.dynamic["opacity"] = fn("div(add(get_float1('$number'), 1.0), 8.0)");
  FxMap fx = tree({iterate(int32_t(3), -1, 1), iterate(int32_t(2), -1, 2), p});
  Image img = run_tree(fx);
  // 3 x (1/8 + 2/8).
  EXPECT_NEAR(px(img, 0, 0), 3.f * 3.f / 8.f, 1e-6f);
}

TEST(FxMapTree, SwitchPicksItsBranch) {
  for (bool on : {false, true}) {
    FxMap fx = tree({switch_node(on, 1, 2), pattern(2, 1.f, 0.25f), pattern(2, 1.f, 0.75f)});
    Image img = run_tree(fx);
    EXPECT_EQ(count_equal(img, on ? 0.75f : 0.25f), 128 * 128);
  }
  // A dynamic switch inside an Iterate: only even iterations draw (0 and 2 of 0..3).
  FxNode sw = switch_node(false, 2, -1);
  sw.dynamic["switch"] = fn("gt(mod(get_float1('$number'), 2.0), 0.5)");
  FxMap fx = tree({iterate(int32_t(4), -1, 1), sw, pattern(2, 1.f, 0.25f)});
  Image img = run_tree(fx);
  EXPECT_EQ(count_equal(img, 0.5f), 128 * 128);
}

TEST(FxMapTree, DynamicParametersSeeDepthAndPosition) {
  // Two levels; the leaf's luminance is its $pos.x and its size $depthpow2 * 2 (one cell).
  FxNode leaf = pattern(2, 1.f, 0.f);
  leaf.dynamic["opacity"] = fn("swizzle1(get_float2('$pos'); 0)");
  leaf.dynamic["patternsize"] =
      fn("vector2(mul(get_float1('$depthpow2'), 2.0), mul(get_float1('$depthpow2'), 2.0))");
  FxMap fx = tree({quadrant({}, {1, 1, 1, 1}), leaf});
  Image img = run_tree(fx, {{"hurst", 0.f}, {"opacitymult", 1.f}});
  // Roughness 0 gives depth 1 no weight: nothing drawn.
  EXPECT_EQ(count_equal(img, 0.f), 128 * 128);
  Image lit = run_tree(fx);
  // Depth 1 weight 1/2; leaf cells at x centre 0.25 / 0.75, each filling its cell.
  EXPECT_FLOAT_EQ(px(lit, 10, 10), 0.125f);
  EXPECT_FLOAT_EQ(px(lit, 100, 100), 0.375f);
}

TEST(FxMapTree, ExposedParametersReachTheFunctions) {
  FxNode p = pattern(2, 1.f, 0.f);
  p.dynamic["opacity"] = fn("get_float1('level')");
  FxRun r;
  r.fx = tree({p});
  GraphParam gp;
  gp.id = "level";
  gp.type = ValueType::Float;
  gp.default_value = 0.25f;
  r.graph_params = {gp};
  Engine engine;
  r.engine = &engine;
  EXPECT_EQ(count_equal(r.run(), 0.25f), 128 * 128);
  r.values = {{"level", 0.75f}};  // same engine: the cache must see the new value
  EXPECT_EQ(count_equal(r.run(), 0.75f), 128 * 128);
}

TEST(FxMapTree, ValueInputsReachTheFunctions) {
  // A value processor's output connected to the value input "#lum" read by the opacity.
  for (float lum : {0.25f, 0.75f}) {
    Graph g;
    g.name = "values";
    g.base_params["format"] = Param{Value{int32_t{3}}, nullptr, std::nullopt};
    Node vp;
    vp.id = "vp";
    vp.type = "valueprocessor";
    vp.params["function"] =
        Param{Value{std::string()}, fn(lum == 0.25f ? "0.25" : "0.75"), std::nullopt};
    Node n;
    n.id = "fx";
    n.type = "fxmaps";
    n.params["colorswitch"] = Param{Value{false}, nullptr, std::nullopt};
    n.value_inputs["#lum"] = ValueType::Float;
    n.inputs["#lum"] = Connection{"vp", ""};
    FxNode p = pattern(2, 1.f, 0.f);
    p.dynamic["opacity"] = fn("get_float1('#lum')");
    n.fxmap = std::make_shared<const FxMap>(tree({p}));
    g.nodes = {vp, n};
    EvalOptions opts;
    opts.size_log2 = Int2{5, 5};
    Engine e;
    EvalResult r = e.evaluate(g, opts);
    ASSERT_TRUE(r.ok()) << to_string(r.diagnostics);
    EXPECT_EQ(count_equal(*r.image(g, "fx"), lum), 32 * 32);
  }
}

TEST(FxMapTree, TheTreeIsPartOfTheCacheKey) {
  Engine engine;
  FxRun a;
  a.engine = &engine;
  a.fx = tree({pattern(2, 1.f, 0.25f)});
  FxRun b = a;
  b.fx = tree({pattern(2, 1.f, 0.5f)});
  EXPECT_EQ(count_equal(a.run(), 0.25f), 128 * 128);
  EXPECT_EQ(count_equal(b.run(), 0.5f), 128 * 128);
}

TEST(FxMapTree, CompactSbsTextExecutesAndRoundTrips) {
  // The node as a model writes it: defaults elided, the tree nested, a dynamic parameter.
  const char* text =
      "graph: fx\n"
      "nodes:\n"
      "- {id: fx, type: fxmaps, params: {colorswitch: false, opacitymult: 0.5}, fxmap: "
      "{iterate: {numberadded: 2}, out: [~, {quadrant: {patterntype: square, patternsize: [0.5, "
      "0.5], frameoffset: \"=vector2(mul(get_float1('$number'), 0.5), 0.0)\"}}]}}\n";
  Graph g = read_compact_graph(text);
  ASSERT_EQ(g.nodes.size(), 1u);
  ASSERT_TRUE(g.nodes[0].fxmap);
  EXPECT_FALSE(g.nodes[0].custom_def);  // bound to the catalog entry
  EXPECT_EQ(read_compact_graph(write_compact_graph(g)), g);
  EvalOptions opts;
  opts.size_log2 = Int2{6, 6};
  Engine e;
  EvalResult r = e.evaluate(g, opts);
  ASSERT_TRUE(r.ok()) << to_string(r.diagnostics);
  // Two half-opacity squares side by side (centres x 0.5 and 1.0): half the image at 0.5.
  EXPECT_EQ(count_equal(*r.image(g, "fx"), 0.5f), 64 * 64 / 2);
}

// ---- randomness and determinism ----

FxMap random_tree() {
  // Depth-3 quadrant chain; the leaf draws bells with random size, rotation and luminance.
  FxNode leaf = pattern(5, 1.f, 1.f);
  leaf.dynamic["patternsize"] = fn("vector2(add(rand(1.0), 0.5), add(rand(1.0), 0.5))");
  leaf.dynamic["patternrotation"] = fn("rand(1.0)");
  leaf.dynamic["opacity"] = fn("rand(1.0)");
  leaf.dynamic["branchoffset"] = fn("vector2(rand(0.2), rand(0.2))");
  return tree(
      {quadrant({}, {1, 1, 1, 1}), quadrant({}, {2, 2, 2, 2}), quadrant({}, {3, 3, 3, 3}), leaf});
}

TEST(FxMapRandom, SeededAndDeterministic) {
  FxRun r;
  r.fx = random_tree();
  Image a = r.run(), b = r.run();
  EXPECT_TRUE(bit_equal(a, b));
  r.seed = 7;
  Image c = r.run();
  EXPECT_FALSE(bit_equal(a, c));
  r.seed = 0;
  r.params = {{"randomseed", int32_t(7)}};
  EXPECT_TRUE(bit_equal(c, r.run()));  // node seed relative to the graph seed
  // The four quadrants of a cell differ (the random key follows the path).
  EXPECT_NE(px(a, 8, 8), px(a, 24, 8));
}

TEST(FxMapRandom, ThreadCountIndependent) {
  ThreadPool one(1), four(4);
  FxRun r;
  r.fx = random_tree();
  r.size_log2 = 8;
  r.pool = &one;
  Image a = r.run();
  r.pool = &four;
  Image b = r.run();
  EXPECT_TRUE(bit_equal(a, b));
  // Copy and max blends are order-sensitive: same for them.
  r.fx.nodes[3].params["blendingmode"] = int32_t(2);
  Image c = r.run();
  r.pool = &one;
  EXPECT_TRUE(bit_equal(c, r.run()));
}

// ---- limits and malformed trees ----

TEST(FxMapErrors, HugeIterationCountIsAUserError) {
  FxRun r;
  r.fx = tree({iterate(int32_t(2000000000), -1, 1), pattern(2, 1.f, 1.f)});
  Diagnostic d = r.error();
  EXPECT_EQ(d.node, "fx");
  EXPECT_EQ(d.field, "fxmap[0].numberadded");
  // A dynamic count is checked the same way.
  r.fx.nodes[0].params.erase("numberadded");
  r.fx.nodes[0].dynamic["numberadded"] = fn("mul(get_float1('$number'), 1e12)");
  r.fx.nodes.insert(r.fx.nodes.begin(), iterate(int32_t(2), -1, 1));
  r.fx.nodes[1].children = {-1, 2};
  EXPECT_EQ(r.error().field, "fxmap[1].numberadded");
}

TEST(FxMapErrors, TooManyElementsIsAUserError) {
  // A quadrant chain 12 levels deep expands to 4^12 quadrants.
  std::vector<FxNode> nodes;
  for (int k = 0; k < 12; ++k) nodes.push_back(quadrant({}, {k + 1, k + 1, k + 1, k + 1}));
  nodes.push_back(quadrant());
  FxRun r;
  r.fx = tree(nodes);
  r.size_log2 = 5;
  Diagnostic d = r.error();
  EXPECT_EQ(d.field, "fxmap");
  EXPECT_NE(d.message.find("elements"), std::string::npos);
  // Iterations multiply: 2048 x 4096.
  r.fx = tree({iterate(int32_t(2048), -1, 1), iterate(int32_t(4096), -1, 2), quadrant()});
  EXPECT_EQ(r.error().field, "fxmap");
}

TEST(FxMapErrors, MalformedTrees) {
  FxRun r;
  r.size_log2 = 5;
  // A cycle.
  r.fx = tree({quadrant({}, {1, -1, -1, -1}), switch_node(false, 0, -1)});
  EXPECT_NE(r.error().message.find("cycle"), std::string::npos);
  // A child or root index out of range.
  r.fx = tree({quadrant({}, {5, -1, -1, -1})});
  EXPECT_EQ(r.error().field, "fxmap[0].out");
  r.fx = tree({quadrant()}, 3);
  EXPECT_EQ(r.error().field, "fxmap");
  // A string where a number is expected; a function of the wrong type or an unknown variable.
  r.fx = tree({quadrant({{"patternsize", std::string("big")}})});
  EXPECT_EQ(r.error().field, "fxmap[0].patternsize");
  FxNode bad = pattern(2, 1.f, 1.f);
  bad.dynamic["patternrotation"] = fn("get_float1('$nothere')");
  r.fx = tree({bad});
  EXPECT_EQ(r.error().field, "fxmap[0].patternrotation");
  // Missing children and an empty map are fine: they draw nothing.
  r.fx = tree({quadrant({}, {-1, -1}), iterate(int32_t(3), -1, -1)});
  EXPECT_TRUE(r.eval().ok());
  r.fx = FxMap{};
  Image empty = r.run();
  EXPECT_EQ(count_equal(empty, 0.f), 32 * 32);
}

TEST(FxMapErrors, RandomTreesFailCleanlyOrRun) {
  // Random kinds, links (cycles, out of range, missing), counts and patterns: every run ends
  // with an image or a user error naming an FX-map field, never a crash or a hang.
  for (uint64_t t = 0; t < 150; ++t) {
    const int n = 1 + int(hash_u64(t, 0) % 6);
    std::vector<FxNode> nodes;
    for (int i = 0; i < n; ++i) {
      uint64_t h = hash_u64(t, uint64_t(i) + 1);
      FxNode f;
      f.kind = FxNodeKind(h % 3);
      const int slots = f.kind == FxNodeKind::Quadrant ? 4 : 2;
      for (int k = 0; k < slots; ++k)
        f.children.push_back(int(hash_u64(h, k) % uint64_t(n + 3)) - 2);
      f.params["patterntype"] = int32_t(hash_u64(h, 9) % 20);
      f.params["patternsize"] = Float2{hash_float(h, 10) * 2.f, hash_float(h, 11)};
      f.params["numberadded"] = int32_t(hash_u64(h, 12) % 2 ? 3 : 1 << 30);
      f.params["switch"] = bool(hash_u64(h, 13) % 2);
      nodes.push_back(f);
    }
    FxRun r;
    r.size_log2 = 5;
    r.fx = tree(nodes, int(hash_u64(t, 99) % uint64_t(n + 1)) - (t % 7 == 0 ? 1 : 0));
    EvalResult res = r.eval();
    if (!res.ok()) {
      bool named = false;
      for (const auto& d : res.diagnostics)
        if (d.severity == Severity::Error && d.field.rfind("fxmap", 0) == 0) named = true;
      EXPECT_TRUE(named) << t << ": " << to_string(res.diagnostics);
    }
  }
}

// ---- corpus ----

TEST(FxMapCorpus, CorpusFxMapsExecute) {
  const fs::path dir = fs::path(MM_SHARED_DIR) / "corpus" / "sbs";
  if (!fs::exists(dir)) GTEST_SKIP() << "no corpus at " << dir;
  int found = 0, executed = 0, package_functions = 0, skipped = 0;
  int calling_package_functions = 0;  // executed nodes whose functions call package functions
  std::string failures;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.path().extension() != ".sbs") continue;
    Package pkg;
    try {
      pkg = read_sbs_file(entry.path());
    } catch (const UserError&) {
      continue;
    }
    for (const Graph& g : pkg.graphs) {
      EvalOptions opts;
      opts.size_log2 = Int2{8, 8};
      opts.functions = &pkg.functions;
      for (const Node& n : g.nodes)
        if (n.fxmap && n.type == "fxmaps") opts.targets.push_back(n.id);
      if (opts.targets.empty()) continue;
      Engine e;
      EvalResult r = e.evaluate(g, opts);
      for (const std::string& id : opts.targets) {
        ++found;
        const int i = g.index_of(id);
        bool inputs_ok = true;
        for (const auto& d : r.diagnostics)
          if (d.node == id && d.field == "inputs") inputs_ok = false;
        std::string own;  // this node's own errors
        for (const auto& d : r.diagnostics)
          if (d.node == id && d.severity == Severity::Error) own += d.field + ": " + d.message;
        const std::string where = entry.path().filename().string() + " " + g.name + " " + id;
        if (r.nodes[i].ok) {
          ++executed;
          bool calls = false;
          for (const FxNode& fx : g.nodes[i].fxmap->nodes)
            for (const auto& [name, fn] : fx.dynamic)
              if (fn)
                for (const FnNode& f : fn->nodes)
                  if (f.op == "instance")
                    for (const FunctionDef& d : pkg.functions)
                      if (std::get<std::string>(f.data.at("instance")).find(d.identifier) !=
                          std::string::npos)
                        calls = true;
          calling_package_functions += calls;
        } else if (own.find("unknown function") != std::string::npos) {
          // A function of another package (a dependency multimat does not read).
          ++package_functions;
          std::cout << "[ info ] " << where << ": " << own << "\n";
        } else if (!inputs_ok) {
          ++skipped;  // an upstream node failed (e.g. a library node or an .sbsar dependency)
          std::cout << "[ info ] " << where << ": not executed, an input failed\n";
        } else {
          failures += where + ": " + own + "\n";
        }
      }
    }
  }
  std::cout << "[ info ] corpus FX-maps: " << executed << " of " << found << " execute, "
            << calling_package_functions << " of them calling package functions, "
            << package_functions << " call unknown functions, " << skipped
            << " have failing inputs\n";
  EXPECT_GE(found, 12);
  EXPECT_TRUE(failures.empty()) << failures;
  EXPECT_EQ(executed + package_functions + skipped, found);
  EXPECT_GE(executed, 3);
  // The six nodes of Clouds.sbs and Animated_Spots_3.sbs that call their package's sin_animated.
  EXPECT_GE(calling_package_functions, 6);
  EXPECT_EQ(package_functions, 0);
}

}  // namespace
}  // namespace mm
