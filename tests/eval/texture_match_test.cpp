// The match judge of inverse generation: an image matches itself, a quarter turn is the same
// texture, a flat patch or a blurred copy never matches (fine detail), a colour shift beyond 0.2
// does not match, and a texture is judged nearer to another seed of its process than to other
// processes.
#include <gtest/gtest.h>

#include <cmath>

#include "core/diagnostic.h"
#include "eval/texture_match.h"
#include "support/one_node.h"

namespace mm {
namespace {

Image generated(const std::string& type, uint32_t seed, std::map<std::string, Value> params = {}) {
  test::OneNodeGraph g;
  g.type = type;
  g.seed = seed;
  g.size_log2 = 8;
  g.params = std::move(params);
  g.params["randomseed"] = int32_t(seed);
  Image out = g.output(g.evaluate(), true);
  Image rgb(out.width(), out.height(), 4, 1.f);
  for (int y = 0; y < out.height(); ++y)
    for (int x = 0; x < out.width(); ++x)
      for (int k = 0; k < 3; ++k)
        rgb.at(x, y)[k] =
            std::clamp(out.channels() == 1 ? out.at(x, y)[0] : out.at(x, y)[k], 0.f, 1.f);
  return rgb;
}

Image turned(const Image& img) {
  Image out(img.height(), img.width(), img.channels());
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x)
      std::copy(img.at(x, y), img.at(x, y) + img.channels(), out.at(img.height() - 1 - y, x));
  return out;
}

Image mean_patch(const Image& img) {
  double m[3] = {0, 0, 0};
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x)
      for (int k = 0; k < 3; ++k) m[k] += img.at(x, y)[k];
  Image out(img.width(), img.height(), 4, 1.f);
  for (int y = 0; y < out.height(); ++y)
    for (int x = 0; x < out.width(); ++x)
      for (int k = 0; k < 3; ++k)
        out.at(x, y)[k] =
            static_cast<float>(m[k] / (static_cast<double>(img.width()) * img.height()));
  return out;
}

// A 9x9 box blur (periodic), three times (about a Gaussian of 4.5 px): little fine detail left.
Image blurred(Image img) {
  for (int pass = 0; pass < 3; ++pass) {
    Image out = img;
    const int w = img.width(), h = img.height();
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int k = 0; k < 3; ++k) {
          double s = 0;
          for (int dy = -4; dy <= 4; ++dy)
            for (int dx = -4; dx <= 4; ++dx) s += img.at((x + dx + w) % w, (y + dy + h) % h)[k];
          out.at(x, y)[k] = static_cast<float>(s / 81);
        }
    img = std::move(out);
  }
  return img;
}

// The set the judge ranks against: a few processes.
std::vector<MatchFeatures> set_of(const std::vector<Image>& images) {
  std::vector<MatchFeatures> out;
  for (const auto& i : images) out.push_back(match_features(i));
  return out;
}

const std::vector<Image>& processes() {
  static const std::vector<Image> v = {generated("perlin_noise", 1), generated("cells_1", 1),
                                       generated("brick_generator", 1), generated("fibers_1", 1),
                                       generated("clouds_2", 1)};
  return v;
}

TEST(TextureMatch, AnImageMatchesItselfAndItsQuarterTurn) {
  const auto set = set_of(processes());
  for (size_t i = 0; i < set.size(); ++i) {
    const MatchVerdict v = judge_match(set[i], set, i);
    EXPECT_TRUE(v.matched) << i << ": " << v.why;
    EXPECT_EQ(v.rank, 1);
    EXPECT_NEAR(v.distance, 0, 1e-9);
    EXPECT_NEAR(v.color_gap, 0, 1e-9);
    EXPECT_NEAR(v.detail, 1, 1e-9);
    const MatchFeatures t = match_features(turned(processes()[i]));
    // Not exactly 0: the Nyquist row of an even grid has no turned counterpart.
    EXPECT_LT(match_distance(set[i], t), 1e-3) << i;
    EXPECT_TRUE(judge_match(t, set, i).matched) << i;
  }
}

TEST(TextureMatch, FlatAndBlurredResultsNeverMatch) {
  const auto set = set_of(processes());
  for (size_t i = 0; i < set.size(); ++i) {
    const MatchVerdict flat = judge_match(match_features(mean_patch(processes()[i])), set, i);
    EXPECT_FALSE(flat.matched) << i;
    EXPECT_LT(flat.detail, 0.01) << i;
    EXPECT_LT(flat.color_gap, 1e-3) << i;  // the right colour does not save it
    const MatchVerdict blur = judge_match(match_features(blurred(processes()[i])), set, i);
    EXPECT_FALSE(blur.matched) << i;
    EXPECT_LT(blur.detail, 0.25) << i;
  }
}

TEST(TextureMatch, AColourShiftBeyondTheRuleDoesNotMatch) {
  const auto set = set_of(processes());
  Image shifted = processes()[0];
  for (int y = 0; y < shifted.height(); ++y)
    for (int x = 0; x < shifted.width(); ++x) shifted.at(x, y)[0] *= 0.5f;
  const MatchVerdict v = judge_match(match_features(shifted), set, 0);
  EXPECT_GT(v.color_gap, 0.2);
  EXPECT_FALSE(v.matched);
  EXPECT_NE(v.why.find("colour"), std::string::npos) << v.why;
}

TEST(TextureMatch, AnotherSeedOfTheProcessIsNearerThanOtherProcesses) {
  const auto set = set_of(processes());
  for (const auto& [i, type] : std::vector<std::pair<size_t, std::string>>{
           {0, "perlin_noise"}, {1, "cells_1"}, {2, "brick_generator"}, {3, "fibers_1"}}) {
    const MatchFeatures other = match_features(generated(type, 7));
    const MatchVerdict v = judge_match(other, set, i);
    EXPECT_EQ(v.rank, 1) << type;
  }
}

TEST(TextureMatch, BadInputsAreUserErrors) {
  EXPECT_THROW(match_features(Image()), UserError);
  EXPECT_THROW(match_features(processes()[0], 100), UserError);
  EXPECT_THROW(match_features(processes()[0], 32), UserError);
}

}  // namespace
}  // namespace mm
