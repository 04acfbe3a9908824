// Text and SVG nodes: where the text lands (position, alignment, tiling), its colour, the
// background, SVG coverage, and clear failures for bad resources.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/engine.h"
#include "raster/svg_render.h"
#include "support/run_cli.h"

namespace mm {
namespace {

struct NodeRun {
  Image image;
  Diagnostics diags;
};

NodeRun run_node(const std::string& type, std::map<std::string, Value> params, int size_log2 = 7,
                 const std::string& resource_dir = {}, ImagePtr background = nullptr,
                 ThreadPool* pool = nullptr) {
  Graph g;
  g.name = "t";
  g.base_params["format"] = Param{Value{int32_t{3}}, nullptr, std::nullopt};  // float32
  EvalOptions o;
  o.size_log2 = Int2{size_log2, size_log2};
  o.resource_dir = resource_dir;
  o.pool = pool;
  if (background) {
    Node in;
    in.id = "bg";
    in.type = background->is_color() ? "input_color" : "input_grayscale";
    in.params["identifier"].value = std::string("bg");
    g.nodes.push_back(in);
    o.inputs["bg"] = background;
  }
  Node n;
  n.id = "n";
  n.type = type;
  for (auto& [k, v] : params) {
    n.params[k].value = v;
    if (k == "tiling") n.params[k].inherit = Inherit::Absolute;  // not the graph's
  }
  if (background) n.inputs["background"] = {"bg", ""};
  g.nodes.push_back(n);
  Engine e;
  EvalResult r = e.evaluate(g, o);
  NodeRun out;
  out.diags = r.diagnostics;
  if (ImagePtr img = r.image(g, "n")) out.image = *img;
  return out;
}

// Ink statistics of a gray image: bounding box and centroid of pixels above 0.5.
struct Ink {
  int x0 = 1 << 30, x1 = -1, y0 = 1 << 30, y1 = -1;
  double cx = 0, cy = 0;
  int count = 0;
};
Ink ink(const Image& img) {
  Ink k;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x)
      if (img.at(x, y)[0] > 0.5f) {
        k.x0 = std::min(k.x0, x);
        k.x1 = std::max(k.x1, x);
        k.y0 = std::min(k.y0, y);
        k.y1 = std::max(k.y1, y);
        k.cx += x + 0.5;
        k.cy += y + 0.5;
        ++k.count;
      }
  if (k.count) {
    k.cx /= k.count;
    k.cy /= k.count;
  }
  return k;
}

TEST(TextNode, AlignmentAndPositionPlaceTheText) {
  const std::map<std::string, Value> base = {{"text", std::string("HH")}, {"fontsize", 0.25f}};
  auto with = [&](int align, Float2 pos) {
    auto p = base;
    p["alignment"] = int32_t{align};
    p["position"] = pos;
    NodeRun r = run_node("text", p);
    EXPECT_FALSE(has_errors(r.diags)) << to_string(r.diags);
    return ink(r.image);
  };
  const Ink center = with(1, {0, 0});
  ASSERT_GT(center.count, 50);
  EXPECT_NEAR(center.cx, 64, 2.0);
  EXPECT_NEAR(center.cy, 64, 2.0);  // vertically centred on the anchor
  EXPECT_NEAR((center.y1 - center.y0 + 1), 0.25 * 128 * 0.73, 4.0);  // cap height of DejaVu
  const Ink left = with(0, {0, 0});
  EXPECT_GE(left.x0, 64);  // starts at the anchor (plus the side bearing)
  EXPECT_LE(left.x0, 68);
  const Ink right = with(2, {0, 0});
  EXPECT_LE(right.x1, 63);
  EXPECT_GE(right.x1, 59);
  const Ink moved = with(1, {0.25f, -0.125f});
  EXPECT_NEAR(moved.cx - center.cx, 32, 1.0);
  EXPECT_NEAR(moved.cy - center.cy, -16, 1.0);
}

TEST(TextNode, ColourAndBackground) {
  NodeRun r = run_node("text", {{"text", std::string("#")},
                                {"fontsize", 0.8f},
                                {"colorswitch", true},
                                {"frontcolor", Float4{1, 0, 0, 1}},
                                {"background", Float4{0, 0, 1, 1}}});
  ASSERT_EQ(r.image.channels(), 4);
  int full = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      const float* p = r.image.at(x, y);
      // Every pixel is a mix of the two colours: red + blue = 1, no green, opaque.
      EXPECT_NEAR(p[0] + p[2], 1.f, 1e-5f);
      EXPECT_EQ(p[1], 0.f);
      EXPECT_EQ(p[3], 1.f);
      full += p[0] == 1.f;
    }
  EXPECT_GT(full, 100);
  EXPECT_EQ(r.image.at(0, 0)[2], 1.f);  // a corner is background
}

TEST(TextNode, EmptyTextGivesTheBackground) {
  NodeRun r = run_node("text", {{"background", Float4{0.3f, 0.3f, 0.3f, 1}}});
  ASSERT_EQ(r.image.channels(), 1);  // gray by default
  for (size_t i = 0; i < r.image.size(); ++i) ASSERT_NEAR(r.image.data()[i], 0.3f, 1e-6f);
  // A connected background image shows through unchanged.
  auto bg = std::make_shared<Image>(128, 128, 1, 0.7f);
  NodeRun r2 = run_node("text", {}, 7, {}, bg);
  ASSERT_EQ(r2.image.size(), bg->size());
  for (size_t i = 0; i < r2.image.size(); ++i) ASSERT_NEAR(r2.image.data()[i], 0.7f, 1e-6f);
}

TEST(TextNode, TextAcrossTheEdgeWrapsWhenTiling) {
  const std::map<std::string, Value> p = {
      {"text", std::string("HHHH")}, {"fontsize", 0.25f}, {"position", Float2{0.5f, 0}}};
  NodeRun tiled = run_node("text", p);
  const Ink k = ink(tiled.image);
  EXPECT_LE(k.x0, 8);  // the right half of the text wrapped around to the left edge
  EXPECT_GE(k.x1, 119);
  auto q = p;
  q["tiling"] = int32_t{0};
  NodeRun clipped = run_node("text", q);
  const Ink c = ink(clipped.image);
  EXPECT_GT(c.x0, 60);  // only the right half remains
}

TEST(TextNode, DeterministicForAnyThreadCountAndBadFontFails) {
  const std::map<std::string, Value> p = {{"text", std::string("multimat")},
                                          {"matrix22", Float4{0.8f, 0.3f, -0.3f, 0.8f}}};
  ThreadPool one(1), two(2);
  const NodeRun a = run_node("text", p, 7, {}, nullptr, &one);
  const NodeRun b = run_node("text", p, 7, {}, nullptr, &two);
  EXPECT_TRUE(a.image == b.image);
  // A system font name falls back to DejaVu: same picture as no font.
  auto named = p;
  named["fontdata"] = std::string("Arial|Regular");
  EXPECT_TRUE(run_node("text", named).image == a.image);
  auto missing = p;
  missing["fontdata"] = std::string("nowhere.ttf");
  const NodeRun m = run_node("text", missing);
  EXPECT_TRUE(m.image.empty());
  ASSERT_TRUE(has_errors(m.diags));
  EXPECT_NE(to_string(m.diags).find("fontdata"), std::string::npos);
}

TEST(SvgRender, SquarePathCoversItsFraction) {
  const std::string svg = R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">)"
                          R"(<path d="M25 25 H75 V75 H25 Z" fill="#ffffff"/></svg>)";
  const Image img = render_svg(svg, 64, 64);
  double cover = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) cover += img.at(x, y)[3];
  EXPECT_NEAR(cover / (64 * 64), 0.25, 1e-6);
  EXPECT_EQ(img.at(32, 32)[0], 1.f);
  EXPECT_EQ(img.at(5, 5)[3], 0.f);
  // A relative path with an arc (a full circle of radius 25) covers pi/16 of the image.
  const Image c = render_svg(
      R"(<svg viewBox="0 0 100 100"><path d="m25 50 a25 25 0 1 0 50 0 a25 25 0 1 0 -50 0z" fill="red" /></svg>)",
      128, 128);
  double cc = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) cc += c.at(x, y)[3];
  EXPECT_NEAR(cc / (128 * 128), M_PI / 16, 2e-3);
  EXPECT_THROW(render_svg("not xml <", 8, 8), UserError);
}

TEST(SvgNode, RendersAFileOverTheBackgroundAndFailsClearly) {
  test::TempDir dir("mm_svg");
  dir.write("square.svg",
            R"svg(<svg viewBox="0 0 10 10"><rect x="0" y="0" width="5" height="10" )svg"
            R"svg(fill="#808080" fill-opacity="0.5"/><g transform="translate(5 0)">)svg"
            R"svg(<rect width="5" height="5" style="fill: white"/></g></svg>)svg");
  NodeRun r = run_node(
      "svg",
      {{"vectorresourcepath", std::string("square.svg")}, {"background", Float4{0, 0, 0, 1}}}, 6,
      dir.path().string());
  ASSERT_FALSE(has_errors(r.diags)) << to_string(r.diags);
  ASSERT_EQ(r.image.channels(), 4);
  EXPECT_NEAR(r.image.at(10, 40)[0], 0.5f * 128 / 255, 1e-3);  // half-transparent gray on black
  EXPECT_NEAR(r.image.at(50, 10)[1], 1.f, 1e-6);               // translated white square
  EXPECT_NEAR(r.image.at(50, 50)[0], 0.f, 1e-6);               // background
  EXPECT_EQ(r.image.at(50, 50)[3], 1.f);
  for (const auto& [path, part] : std::vector<std::pair<std::string, std::string>>{
           {"missing.svg", "missing.svg"},
           {"../escape.svg", "escape.svg"},
           {"pkg:///Resources/logo?dependency=1", "embedded"}}) {
    NodeRun bad = run_node("svg", {{"vectorresourcepath", path}}, 6, dir.path().string());
    EXPECT_TRUE(bad.image.empty()) << path;
    const std::string msg = to_string(bad.diags);
    EXPECT_NE(msg.find("vectorresourcepath"), std::string::npos) << msg;
    EXPECT_NE(msg.find(part), std::string::npos) << msg;
  }
  dir.write("bad.svg", "<html></html>");
  NodeRun bad =
      run_node("svg", {{"vectorresourcepath", std::string("bad.svg")}}, 6, dir.path().string());
  EXPECT_NE(to_string(bad.diags).find("no <svg> root"), std::string::npos);
}

}  // namespace
}  // namespace mm
