// The vectorised row loops and the scalar loops (used for row tails and narrow images) agree:
// the same pixels laid out as one row (vector path) and as one column (scalar path).
#include <gtest/gtest.h>

#include "core/hash.h"
#include "nodes/pixel_test_util.h"

namespace mm::test {
namespace {

Image noise_row(int n, int ch, uint64_t seed, float lo = -0.2f, float hi = 1.2f) {
  Image img(n, 1, ch);
  for (size_t i = 0; i < img.size(); ++i) img.data()[i] = lo + (hi - lo) * hash_float(seed, i);
  return img;
}

Image transpose(const Image& in) {
  Image out(in.height(), in.width(), in.channels());
  for (int y = 0; y < in.height(); ++y)
    for (int x = 0; x < in.width(); ++x)
      for (int k = 0; k < in.channels(); ++k) out.at(y, x)[k] = in.at(x, y)[k];
  return out;
}

// Runs `r` on its inputs as a 64x1 row and as a 1x64 column and compares.
void expect_paths_agree(NodeRun r, float tol = 2e-6f) {
  Image row = r.run();
  for (auto& [slot, img] : r.inputs) img = transpose(img);
  Image col = r.run();
  ASSERT_FALSE(row.empty());
  ASSERT_FALSE(col.empty());
  EXPECT_LE(max_abs_diff(row, transpose(col)), tol);
}

CurveKey key(float x, float y, Float2 l, Float2 rt) {
  CurveKey k;
  k.position = {x, y};
  k.left = l;
  k.right = rt;
  return k;
}

TEST(PixelPaths, BlendModes) {
  for (int mode = 0; mode < 12; ++mode)
    for (int alpha = 0; alpha < 4; ++alpha)
      for (int ch : {1, 4}) {
        SCOPED_TRACE("mode " + std::to_string(mode) + " alpha " + std::to_string(alpha) +
                     " channels " + std::to_string(ch));
        NodeRun r;
        r.type = "blend";
        r.inputs["source"] = noise_row(64, ch, 1, 0.f, 1.f);
        r.inputs["destination"] = noise_row(64, ch, 2, 0.f, 1.f);
        r.inputs["opacity"] = noise_row(64, 1, 3, 0.f, 1.f);
        r.params["blendingmode"] = int32_t{mode};
        r.params["colorblending"] = int32_t{alpha};
        r.params["opacitymult"] = 0.8f;
        // Divide reaches large quotients; compare relative to their size.
        expect_paths_agree(r, mode == 8 ? 1e-3f : 2e-6f);
      }
}

TEST(PixelPaths, LevelsCurveGradient) {
  for (int ch : {1, 4}) {
    NodeRun lv;
    lv.type = "levels";
    lv.inputs["input1"] = noise_row(64, ch, 4);
    lv.params["levelinmid"] = Float4{0.3f, 0.6f, 0.8f, 0.4f};
    lv.params["levelinlow"] = Float4{0.1f, 0.9f, 0.f, 0.f};
    expect_paths_agree(lv);
    lv.params.erase("levelinmid");
    expect_paths_agree(lv);

    NodeRun cv;
    cv.type = "curve";
    cv.inputs["input1"] = noise_row(64, ch, 5);
    Curve s{key(0, 0, {0, 0}, {0.4f, 0}), key(1, 1, {0.6f, 1}, {1, 1})};
    cv.params["curveluminance"] = s;
    cv.params["curvegreen"] = Curve{key(0, 1, {0, 1}, {0, 1}), key(1, 0, {1, 0}, {1, 0})};
    expect_paths_agree(cv);
    cv.params["addressingrepeat"] = true;
    expect_paths_agree(cv);
  }
  NodeRun gm;
  gm.type = "gradient";
  gm.inputs["input1"] = noise_row(64, 1, 6);
  Gradient g(3);
  g[0].position = 0.1f, g[0].color = {1, 0, 0, 1};
  g[1].position = 0.5f, g[1].color = {0, 1, 0, 0.5f};
  g[2].position = 0.9f, g[2].color = {0, 0, 1, 1};
  gm.params["gradientrgba"] = g;
  expect_paths_agree(gm);
  gm.params["colorswitch"] = false;
  expect_paths_agree(gm);
  gm.params.erase("gradientrgba");
  expect_paths_agree(gm);
}

TEST(PixelPaths, HslGrayscale) {
  NodeRun h;
  h.type = "hsl";
  h.inputs["input1"] = noise_row(64, 4, 7);
  h.params = {{"hue", 0.37f}, {"saturation", 0.62f}, {"luminosity", 0.45f}};
  expect_paths_agree(h, 1e-5f);
  h.params.clear();
  expect_paths_agree(h);

  NodeRun g;
  g.type = "grayscaleconversion";
  g.inputs["input1"] = noise_row(64, 4, 8);
  g.params = {{"alphamult", true}, {"mattelevel", 0.3f}};
  expect_paths_agree(g);
}

}  // namespace
}  // namespace mm::test
