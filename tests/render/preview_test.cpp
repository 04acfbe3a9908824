// Node previews: exact area-averaging downscale and display conversion (src/render/preview.h).
#include <gtest/gtest.h>

#include <memory>

#include "core/diagnostic.h"
#include "engine/engine.h"
#include "graph/graph.h"
#include "render/preview.h"

namespace mm {
namespace {

Image checker(int n, int cell) {
  Image img(n, n, 1);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) *img.at(x, y) = ((x / cell + y / cell) % 2) ? 1.f : 0.f;
  return img;
}

TEST(BoxResize, CheckerAveragesToItsMean) {
  // Each 140x140 output pixel covers one 2x2 block of a one-pixel checker.
  Image p = box_resize(checker(280, 1), 140, 140);
  for (size_t i = 0; i < p.size(); ++i) ASSERT_NEAR(p.data()[i], 0.5f, 1e-6f);
  Image one = box_resize(checker(64, 8), 1, 1);
  EXPECT_NEAR(one.data()[0], 0.5f, 1e-6f);
}

TEST(BoxResize, NonIntegerRatioPreservesTheMean) {
  Image p = box_resize(checker(100, 1), 30, 30);
  double sum = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    EXPECT_GE(p.data()[i], 0.f);
    EXPECT_LE(p.data()[i], 1.f);
    sum += p.data()[i];
  }
  EXPECT_NEAR(sum / p.size(), 0.5, 1e-5);
  // Not point sampling: a point-sampled one-pixel checker would give only 0s and 1s.
  EXPECT_GT(p.data()[0], 0.01f);
  EXPECT_LT(p.data()[0], 0.99f);
}

TEST(BoxResize, FractionalCoverageByHand) {
  // 3 -> 2 pixels: output 0 covers [0, 1.5) = a + b/2 over 1.5, output 1 covers [1.5, 3).
  Image src(3, 1, 1);
  src.data()[0] = 1.f, src.data()[1] = 4.f, src.data()[2] = 10.f;
  Image d = box_resize(src, 2, 1);
  EXPECT_NEAR(d.data()[0], (1.f + 0.5f * 4.f) / 1.5f, 1e-6f);
  EXPECT_NEAR(d.data()[1], (0.5f * 4.f + 10.f) / 1.5f, 1e-6f);
  // Enlarging 2 -> 3: the middle output straddles both pixels equally.
  Image s2(2, 1, 1);
  s2.data()[0] = 0.f, s2.data()[1] = 1.f;
  Image u = box_resize(s2, 3, 1);
  EXPECT_FLOAT_EQ(u.data()[0], 0.f);
  EXPECT_NEAR(u.data()[1], 0.5f, 1e-6f);
  EXPECT_FLOAT_EQ(u.data()[2], 1.f);
}

TEST(Preview, GrayBecomesGrayRgbWithOpaqueAlpha) {
  Image g(16, 16, 1, 0.3f);
  *g.at(0, 0) = 0.7f;
  Image p = make_preview(g, 8);
  ASSERT_EQ(p.width(), 8);
  ASSERT_EQ(p.height(), 8);
  ASSERT_EQ(p.channels(), 4);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      const float* q = p.at(x, y);
      EXPECT_EQ(q[0], q[1]);
      EXPECT_EQ(q[1], q[2]);
      EXPECT_EQ(q[3], 1.f);
    }
  EXPECT_NEAR(p.at(0, 0)[0], (0.7f + 3 * 0.3f) / 4, 1e-6f);
  EXPECT_NEAR(p.at(5, 5)[0], 0.3f, 1e-6f);
}

TEST(Preview, ColourKeepsRgbAndDropsAlpha) {
  Image c(4, 4, 4);
  for (size_t i = 0; i < c.pixel_count(); ++i) {
    float* q = c.data() + 4 * i;
    q[0] = 0.5f, q[1] = 0.5f, q[2] = 1.f, q[3] = 0.25f;  // a flat normal, translucent
  }
  Image p = make_preview(c, kPreviewSize);
  ASSERT_EQ(p.width(), 140);
  const float* q = p.at(70, 70);
  EXPECT_FLOAT_EQ(q[0], 0.5f);
  EXPECT_FLOAT_EQ(q[2], 1.f);
  EXPECT_FLOAT_EQ(q[3], 1.f);
  EXPECT_THROW(make_preview(c, 0), UserError);
  EXPECT_THROW(make_preview(Image(), 8), UserError);
}

TEST(Preview, AllNodesWithAnImageInNodeOrder) {
  Graph g;
  for (const char* id : {"a", "b", "c"}) {
    Node n;
    n.id = id;
    n.type = "uniform";
    g.nodes.push_back(n);
  }
  EvalResult r;
  r.nodes.resize(3);
  r.nodes[0].outputs = {std::make_shared<const Image>(8, 8, 1, 0.2f)};
  // b failed: no outputs.
  r.nodes[2].outputs = {std::make_shared<const Image>(32, 16, 4, 0.6f)};
  auto all = preview_all(g, r, 10);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].node, "a");
  EXPECT_EQ(all[1].node, "c");
  EXPECT_EQ(all[1].image.width(), 10);
  EXPECT_EQ(all[1].image.height(), 10);  // stretched to the square
  EXPECT_NEAR(all[0].image.at(3, 3)[1], 0.2f, 1e-6f);
}

}  // namespace
}  // namespace mm
