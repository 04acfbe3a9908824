// Package functions (<function> graphs of the package) called from every kind of function the
// engine runs: pixel processor, value processor, dynamic parameters and FX-map parameters.
#include <gtest/gtest.h>

#include <string>

#include "compact/compact.h"
#include "core/diagnostic.h"
#include "engine/engine.h"

namespace mm {
namespace {

// `half_of(x, k = 0.5)` = x * k; `ramp_half()` calls it with the pixel's x; `loop_a` and
// `loop_b` call each other.
const char* kHeader =
    "package: fns\n"
    "functions:\n"
    "- {identifier: half_of, type: float, inputs: {x: {type: float, default: 1.0}, k: {type: "
    "float, default: 0.5}}, body: \"=mul(get_float1('x'), get_float1('k'))\"}\n"
    "- {identifier: loop_a, type: float, body: \"=instance:float(; 'pkg:///loop_b')\"}\n"
    "- {identifier: loop_b, type: float, body: \"=add(instance:float(; 'pkg:///loop_a'), 1.0)\"}\n";

Package package(const std::string& graph) {
  return read_compact_package(std::string(kHeader) + "---\n" + graph);
}

EvalOptions options(const Package& pkg) {
  EvalOptions o;
  o.size_log2 = Int2{5, 5};
  o.functions = &pkg.functions;
  return o;
}

std::string errors(const EvalResult& r) {
  std::string s;
  for (const auto& d : r.diagnostics)
    if (d.severity == Severity::Error) s += d.node + " " + d.field + ": " + d.message + "\n";
  return s;
}

TEST(FnPackage, FunctionsReachProcessorsDynamicParametersAndFxMaps) {
  const Package pkg = package(
      "graph: g\n"
      "nodes:\n"
      "- {id: pp, type: pixelprocessor, params: {colorswitch: false, perpixel: "
      "\"=instance:float(x=swizzle1(get_float2('$pos'); 0); 'pkg:///half_of?dependency=1')\"}}\n"
      "- {id: vp, type: valueprocessor, params: {function: "
      "\"=instance:float(x=0.5, k=0.5; 'pkg:///half_of')\"}}\n"
      "- {id: u, type: uniform, params: {outputcolor: \"=vector4(vector2(instance:float(x=0.75; "
      "'pkg:///half_of'), 0.0), [0.0, 1.0])\"}}\n"
      "- {id: fx, type: fxmaps, params: {colorswitch: false}, fxmap: {quadrant: {patterntype: "
      "square, opacity: \"=instance:float(x=0.25, k=2.0; 'pkg:///half_of')\"}}}\n");
  ASSERT_EQ(pkg.graphs.size(), 1u);
  const Graph& g = pkg.graphs[0];
  Engine e;
  EvalResult r = e.evaluate(g, options(pkg));
  ASSERT_TRUE(r.ok()) << to_string(r.diagnostics);
  // Pixel processor: x * 0.5 at pixel centres.
  const Image& pp = *r.image(g, "pp");
  for (int x : {0, 7, 31}) EXPECT_FLOAT_EQ(pp.at(x, 9)[0], (x + 0.5f) / 32.f * 0.5f) << x;
  EXPECT_FLOAT_EQ(r.image(g, "vp")->at(0, 0)[0], 0.25f);
  EXPECT_FLOAT_EQ(r.image(g, "u")->at(4, 4)[0], 0.375f);
  // One square over the whole image at opacity 0.25 * 2.
  const Image& fx = *r.image(g, "fx");
  EXPECT_FLOAT_EQ(fx.at(16, 16)[0], 0.5f);
  EXPECT_FLOAT_EQ(fx.at(1, 30)[0], 0.5f);

  // Without the package's functions the calls are unknown.
  EvalOptions none = options(pkg);
  none.functions = nullptr;
  Engine e2;
  EvalResult r2 = e2.evaluate(g, none);
  EXPECT_EQ(r2.failed, 4);
  EXPECT_NE(errors(r2).find("unknown function 'half_of'"), std::string::npos) << errors(r2);
}

TEST(FnPackage, EditingAFunctionReexecutesTheNodesThatMayCallIt) {
  Package pkg = package(
      "graph: g\n"
      "nodes:\n"
      "- {id: vp, type: valueprocessor, params: {function: "
      "\"=instance:float(; 'pkg:///half_of')\"}}\n"
      "- {id: plain, type: uniform, params: {outputcolor: [0.1, 0.2, 0.3, 1.0]}}\n");
  const Graph& g = pkg.graphs[0];
  Engine e;
  EvalResult a = e.evaluate(g, options(pkg));
  ASSERT_TRUE(a.ok()) << to_string(a.diagnostics);
  EXPECT_FLOAT_EQ(a.image(g, "vp")->at(0, 0)[0], 0.5f);
  pkg.functions[0].inputs[1].default_value = 0.25f;  // k
  EvalResult b = e.evaluate(g, options(pkg));
  ASSERT_TRUE(b.ok()) << to_string(b.diagnostics);
  EXPECT_FLOAT_EQ(b.image(g, "vp")->at(0, 0)[0], 0.25f);
  EXPECT_EQ(b.executed, 1);  // the value processor; the plain uniform came from the cache
  EXPECT_EQ(b.reused, 1);
}

TEST(FnPackage, CyclesAndMissingFunctionsAreUserErrorsOfTheirField) {
  const Package pkg = package(
      "graph: g\n"
      "nodes:\n"
      "- {id: cyc, type: pixelprocessor, params: {colorswitch: false, perpixel: "
      "\"=instance:float(; 'pkg:///loop_a')\"}}\n"
      "- {id: miss, type: valueprocessor, params: {function: "
      "\"=instance:float(; 'pkg:///nothing')\"}}\n"
      "- {id: fxc, type: fxmaps, fxmap: {quadrant: {patterntype: square, opacity: "
      "\"=instance:float(; 'pkg:///loop_b')\"}}}\n");
  const Graph& g = pkg.graphs[0];
  Engine e;
  EvalResult r = e.evaluate(g, options(pkg));
  EXPECT_EQ(r.failed, 3);
  int seen = 0;
  for (const auto& d : r.diagnostics) {
    if (d.severity != Severity::Error) continue;
    ++seen;
    if (d.node == "cyc") {
      EXPECT_EQ(d.field, "params.perpixel");
      EXPECT_NE(d.message.find("cycle: 'loop_a' -> 'loop_b' -> 'loop_a'"), std::string::npos)
          << d.message;
    } else if (d.node == "miss") {
      EXPECT_EQ(d.field, "params.function");
      EXPECT_NE(d.message.find("unknown function 'nothing'"), std::string::npos) << d.message;
    } else {
      EXPECT_EQ(d.node, "fxc");
      EXPECT_EQ(d.field, "fxmap[0].opacity");
      EXPECT_NE(d.message.find("cycle: 'loop_b' -> 'loop_a' -> 'loop_b'"), std::string::npos)
          << d.message;
    }
  }
  EXPECT_EQ(seen, 3) << errors(r);
}

}  // namespace
}  // namespace mm
