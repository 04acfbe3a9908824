// Pixel processor, value processor and dynamic parameters through the engine.
#include <gtest/gtest.h>

#include <cmath>

#include "catalog/catalog.h"
#include "engine/engine.h"
#include "engine/node_registry.h"
#include "fn/fn_dynamic.h"
#include "fn/fn_text.h"

namespace mm {
namespace {

Param fn_param(const std::string& text, Value value = std::string()) {
  Param p;
  p.value = std::move(value);
  p.function = std::make_shared<FunctionGraph>(parse_function(text));
  return p;
}

Node pixel_node(const std::string& id, const std::string& perpixel, bool color = true) {
  Node n;
  n.id = id;
  n.type = "pixelprocessor";
  n.params["perpixel"] = fn_param(perpixel);
  Param c;
  c.value = color;
  n.params["colorswitch"] = c;
  return n;
}

GraphParam float_param(const std::string& id, float v) {
  GraphParam p;
  p.id = id;
  p.type = ValueType::Float;
  p.default_value = v;
  return p;
}

EvalOptions small() {
  EvalOptions o;
  o.size_log2 = Int2{5, 4};  // 32 x 16: non-square catches swapped axes
  return o;
}

TEST(FnNodes, PixelProcessorComputesFormulaFromPosAndInputs) {
  Graph g;
  g.name = "pp";
  g.params = {float_param("gain", 1.5f)};
  g.nodes.push_back(pixel_node("src", "vector4(get_float2('$pos'), [0.5, 1.0])"));
  g.nodes.push_back(pixel_node("ramp", "swizzle1(get_float2('$pos'); 0)", false));
  // A levels-style remap of a gray input: clamp((v - 0.2) / 0.6 * gain, 0, 1).
  Node lv = pixel_node("lv",
                       "max(min(mul(div(sub(samplelum(get_float2('$pos'); [0, 0]), 0.2), 0.6), "
                       "get_float1('gain')), 1.0), 0.0)",
                       false);
  lv.inputs["input"] = {"ramp", ""};
  g.nodes.push_back(lv);
  Engine e;
  EvalResult r = e.evaluate(g, small());
  ASSERT_TRUE(r.ok()) << to_string(r.diagnostics);
  ImagePtr src = r.image(g, "src");
  ImagePtr out = r.image(g, "lv");
  ASSERT_EQ(src->width(), 32);
  ASSERT_EQ(src->height(), 16);
  ASSERT_EQ(src->channels(), 4);
  ASSERT_EQ(out->channels(), 1);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 32; ++x) {
      const float* s = src->at(x, y);
      EXPECT_FLOAT_EQ(s[0], (x + 0.5f) / 32.f);
      EXPECT_FLOAT_EQ(s[1], (y + 0.5f) / 16.f);
      EXPECT_EQ(s[2], 0.5f);
      EXPECT_EQ(s[3], 1.f);
      float want = std::clamp((s[0] - 0.2f) / 0.6f * 1.5f, 0.f, 1.f);
      EXPECT_NEAR(out->at(x, y)[0], want, 1e-6f) << x << "," << y;
    }
}

TEST(FnNodes, PixelProcessorMatchesBlendMultiply) {
  if (!find_node_impl("blend")) GTEST_SKIP() << "blend is not implemented in this build";
  Graph g;
  g.name = "bm";
  g.nodes.push_back(pixel_node("a", "vector4(get_float2('$pos'), [0.25, 1.0])"));
  g.nodes.push_back(pixel_node("b", "vector4(swizzle2(get_float2('$pos'); [1, 0]), [0.8, 1.0])"));
  Node bl;
  bl.id = "bl";
  bl.type = "blend";
  bl.inputs["source"] = {"a", ""};
  bl.inputs["destination"] = {"b", ""};
  Param mode;
  mode.value = int32_t(3);  // multiply
  bl.params["blendingmode"] = mode;
  g.nodes.push_back(bl);
  Node pp = pixel_node(
      "pp", "v1 = get_float2('$pos'); mul(samplecol(v1; [0, 0]), samplecol(v1; [1, 0]))");
  pp.inputs["input"] = {"a", ""};
  pp.inputs["input:1"] = {"b", ""};
  g.nodes.push_back(pp);
  Engine e;
  EvalResult r = e.evaluate(g, small());
  ASSERT_TRUE(r.ok()) << to_string(r.diagnostics);
  ImagePtr want = r.image(g, "bl"), got = r.image(g, "pp");
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 32; ++x)
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(got->at(x, y)[k], want->at(x, y)[k], 1e-5f);
}

TEST(FnNodes, ExposedParameterChangesReexecuteExactlyItsReaders) {
  Graph g;
  g.name = "dyn";
  g.params = {float_param("gain", 0.5f), float_param("other", 0.f)};
  GraphParam seedp;
  seedp.id = "seedp";
  seedp.type = ValueType::Int;
  seedp.default_value = int32_t(1);
  g.params.push_back(seedp);
  g.nodes.push_back(
      pixel_node("reads_gain", "mul(swizzle1(get_float2('$pos'); 0), get_float1('gain'))", false));
  g.nodes.push_back(pixel_node("constant", "0.5", false));
  Node seeded = pixel_node("seeded", "rand(1.0)", false);
  seeded.params["randomseed"] = fn_param("get_integer1('seedp')", int32_t(0));
  g.nodes.push_back(seeded);
  Node down = pixel_node("downstream", "samplelum(get_float2('$pos'); [0, 0])", false);
  down.inputs["input"] = {"reads_gain", ""};
  g.nodes.push_back(down);

  Engine e;
  EvalOptions o = small();
  EvalResult r0 = e.evaluate(g, o);
  ASSERT_TRUE(r0.ok()) << to_string(r0.diagnostics);
  EXPECT_EQ(r0.executed, 4);
  auto executed = [&](const EvalResult& r) {
    std::vector<std::string> ids;
    for (size_t i = 0; i < g.nodes.size(); ++i)
      if (r.nodes[i].executed) ids.push_back(g.nodes[i].id);
    return ids;
  };
  EXPECT_EQ(executed(e.evaluate(g, o)), std::vector<std::string>{});
  o.params["gain"] = 0.75f;
  EvalResult r1 = e.evaluate(g, o);
  EXPECT_EQ(executed(r1), (std::vector<std::string>{"reads_gain", "downstream"}));
  EXPECT_NEAR(r1.image(g, "reads_gain")->at(31, 0)[0], (31.5f / 32.f) * 0.75f, 1e-6f);
  o.params["other"] = 1.f;  // read by nobody
  EXPECT_EQ(executed(e.evaluate(g, o)), std::vector<std::string>{});
  o.params["seedp"] = int32_t(7);
  EvalResult r2 = e.evaluate(g, o);
  EXPECT_EQ(executed(r2), std::vector<std::string>{"seeded"});
  EXPECT_FALSE(*r2.image(g, "seeded") == *r0.image(g, "seeded"));
  // Back to the first values: everything comes from the cache again.
  o.params.clear();
  EXPECT_EQ(executed(e.evaluate(g, o)), std::vector<std::string>{});
}

TEST(FnNodes, DynamicValueOfAnOrdinaryParameter) {
  FunctionGraph fn =
      parse_function("add(mul(get_float1('gain'), 2.0), swizzle1(get_float2('$size'); 0))");
  Graph g;
  g.params = {float_param("gain", 0.25f)};
  EvalOptions o;
  DynamicContext ctx{g, &o.params, o.functions, Int2{3, 2}, 0};
  EXPECT_EQ(resolve_dynamic_param(fn, ValueType::Float, ctx), Value(8.5f));
  o.params["gain"] = 1.f;
  EXPECT_EQ(resolve_dynamic_param(fn, ValueType::Float, ctx), Value(10.f));
  // An int function for a float parameter converts; a float2 does not fit a float.
  EXPECT_EQ(resolve_dynamic_param(parse_function("3"), ValueType::Float, ctx), Value(3.f));
  EXPECT_THROW(resolve_dynamic_param(parse_function("[1.0, 2.0]"), ValueType::Float, ctx),
               UserError);
  // String parameters get the specialized function text.
  Value text = resolve_dynamic_param(fn, ValueType::String, ctx);
  EXPECT_EQ(std::get<std::string>(text), "add(mul(1.0, 2.0), swizzle1(get_float2('$size'); 0))");
}

TEST(FnNodes, ValueProcessorReturnsItsValue) {
  Graph g;
  g.name = "vp";
  g.params = {float_param("gain", 0.8f)};
  g.nodes.push_back(pixel_node("src", "vector4(get_float2('$pos'), [0.5, 1.0])"));
  Node vp;
  vp.id = "vp";
  vp.type = "valueprocessor";
  vp.params["function"] =
      fn_param("mul(get_float1('gain'), swizzle1(samplecol([0.25, 0.75]; [0, 0]); 0))");
  vp.inputs["input"] = {"src", ""};
  g.nodes.push_back(vp);
  Node v2;
  v2.id = "v2";
  v2.type = "valueprocessor";
  v2.params["function"] = fn_param("[0.25, 0.5]");
  g.nodes.push_back(v2);
  Engine e;
  EvalResult r = e.evaluate(g, small());
  ASSERT_TRUE(r.ok()) << to_string(r.diagnostics);
  ImagePtr v = r.image(g, "vp");
  ASSERT_EQ(v->width(), 1);
  // Nearest sample at u = 0.25 of a 32-wide ramp: pixel 8, value 8.5/32.
  float want = 0.8f * (8.5f / 32.f);
  EXPECT_NEAR(v->at(0, 0)[0], want, 1e-6f);
  EXPECT_NEAR(v->at(0, 0)[1], want, 1e-6f);
  EXPECT_EQ(v->at(0, 0)[3], 1.f);
  ImagePtr w = r.image(g, "v2");
  EXPECT_EQ(w->at(0, 0)[0], 0.25f);
  EXPECT_EQ(w->at(0, 0)[1], 0.5f);
  EXPECT_EQ(w->at(0, 0)[2], 0.f);
}

TEST(FnNodes, ValueProcessorOutputIsAValueNeverQuantised) {
  const NodeDef* def = Catalog::builtin().find("valueprocessor");
  ASSERT_NE(def, nullptr);
  ASSERT_EQ(def->outputs.size(), 1u);
  EXPECT_TRUE(def->outputs[0].value);
  Graph g;
  g.name = "vq";
  g.base_params["format"].value = int32_t{0};  // 8-bit graph
  for (int fmt : {0, 1}) {
    Node vp;
    vp.id = "vp" + std::to_string(fmt);
    vp.type = "valueprocessor";
    vp.params["function"] = fn_param("[2.5, -0.75]");
    vp.params["format"].value = int32_t{fmt};
    vp.params["format"].inherit = Inherit::Absolute;
    g.nodes.push_back(vp);
  }
  // An ordinary image output of the same graph is still clamped at 8 bits.
  g.nodes.push_back(pixel_node("img", "[2.5, -0.75, 0.5, 1.0]"));
  Engine e;
  EvalResult r = e.evaluate(g, small());
  ASSERT_TRUE(r.ok()) << to_string(r.diagnostics);
  for (const char* id : {"vp0", "vp1"}) {
    ImagePtr v = r.image(g, id);
    EXPECT_EQ(v->at(0, 0)[0], 2.5f) << id;
    EXPECT_EQ(v->at(0, 0)[1], -0.75f) << id;
  }
  ImagePtr img = r.image(g, "img");
  EXPECT_EQ(img->at(0, 0)[0], 1.f);
  EXPECT_EQ(img->at(0, 0)[1], 0.f);
}

TEST(FnNodes, BoolValueReachesAValueInputAsBool) {
  // A value processor's bool, read through a declared bool value input ("#flag"), stays a bool
  // (GBT_Blend_Tools switches read get_bool('#input') of such a processor).
  Graph g;
  g.name = "vb";
  for (const char* cond : {"gt(1.0, 0.5)", "gt(0.5, 1.0)"}) {
    Node vp;
    vp.id = std::string("vp") + std::to_string(g.nodes.size());
    vp.type = "valueprocessor";
    vp.params["function"] = fn_param(cond);
    g.nodes.push_back(vp);
    Node pp = pixel_node("pp" + vp.id, "ifelse(get_bool('#flag'), 0.75, 0.25)", false);
    pp.inputs["#flag"] = {vp.id, ""};
    pp.value_inputs["#flag"] = ValueType::Bool;
    g.nodes.push_back(pp);
  }
  Engine e;
  EvalResult r = e.evaluate(g, small());
  ASSERT_TRUE(r.ok()) << to_string(r.diagnostics);
  EXPECT_EQ(r.image(g, "ppvp0")->at(3, 2)[0], 0.75f);
  EXPECT_EQ(r.image(g, "ppvp2")->at(3, 2)[0], 0.25f);
}

TEST(FnNodes, BadFunctionsFailTheNodeWithItsField) {
  Graph g;
  g.name = "bad";
  g.nodes.push_back(pixel_node("typed", "add(1.0, 2)", false));
  g.nodes.push_back(pixel_node("wrong_result", "[1, 2]", true));
  g.nodes.push_back(pixel_node("unknown", "get_float1('nope')", false));
  Engine e;
  EvalResult r = e.evaluate(g, small());
  EXPECT_EQ(r.failed, 2);
  int seen = 0;
  for (const Diagnostic& d : r.diagnostics) {
    if (d.severity != Severity::Error) continue;
    ++seen;
    EXPECT_EQ(d.field, "params.perpixel") << d.to_string();
    if (d.node == "typed") {
      EXPECT_NE(d.message.find("slot 'b'"), std::string::npos);
    }
    EXPECT_NE(d.node, "unknown");
  }
  EXPECT_EQ(seen, 2);
}

// Undefined variables follow one rule in every kind of function: the zero of the read type,
// with a warning naming the variable and the field.
TEST(FnNodes, UndefinedVariablesReadZeroWithAWarningEverywhere) {
  Graph g;
  g.name = "undef";
  // Pixel processor: 0.25 + undefined.
  g.nodes.push_back(pixel_node("pp", "add(0.25, get_float1('gone_pp'))", false));
  // Value processor: (undefined float3 + 0.5, 1).
  Node vp;
  vp.id = "vp";
  vp.type = "valueprocessor";
  vp.params["function"] = fn_param("vector4(add(get_float3('gone_vp'), [0.5, 0.5, 0.5]), 1.0)");
  g.nodes.push_back(vp);
  // Dynamic parameter of an ordinary node: a uniform colour of 0.75 - undefined.
  Node u;
  u.id = "u";
  u.type = "uniform";
  u.params["colorswitch"].value = true;
  u.params["outputcolor"] = fn_param(
      "vector4(vector2(sub(0.75, get_float1('gone_dyn')), 0.0), [0.0, 1.0])", Float4{0, 0, 0, 1});
  g.nodes.push_back(u);
  Engine e;
  EvalResult r = e.evaluate(g, small());
  ASSERT_TRUE(r.ok()) << to_string(r.diagnostics);
  EXPECT_EQ(r.image(g, "pp")->at(3, 5)[0], 0.25f);
  EXPECT_EQ(r.image(g, "vp")->at(0, 0)[0], 0.5f);
  EXPECT_EQ(r.image(g, "u")->at(7, 1)[0], 0.75f);
  std::map<std::string, std::string> warned;  // variable -> node
  for (const Diagnostic& d : r.diagnostics)
    if (d.severity == Severity::Warning && d.message.find("defined nowhere") != std::string::npos)
      for (const char* name : {"gone_pp", "gone_vp", "gone_dyn"})
        if (d.message.find(std::string("'") + name + "'") != std::string::npos)
          warned[name] = d.node;
  EXPECT_EQ(warned, (std::map<std::string, std::string>{
                        {"gone_pp", "pp"}, {"gone_vp", "vp"}, {"gone_dyn", "u"}}));
}

}  // namespace
}  // namespace mm
