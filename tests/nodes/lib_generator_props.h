#pragma once
// The per-generator property table of the library tests: a golden image at the defaults, every
// parameter changing the output, [0, 1] range, seamless tiling, seeding, thread-count
// independence and (for continuous generators) resolution independence. A test file defines its
// specs and instantiates GENERATOR_PROPERTY_SUITE(Suite, specs_fn, sweep_size_log2,
// resolution_tolerance).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "nodes/lib_test_util.h"
#include "support/golden.h"
#include "support/values.h"

namespace mm::test::libgen::props {

using Params = std::map<std::string, Value>;

struct Sweep {
  Params baseline;  // on top of the defaults (empty: the defaults)
  Params changed;   // on top of the baseline
};

struct Spec {
  const char* type;
  bool random;      // uses the seed: different seeds must differ (else: must not matter)
  bool seamless;    // the generic seam check applies (hard-edged patterns are tested per node)
  bool continuous;  // a function of UV: the resolution check applies (not per-pixel noises)
  std::vector<Sweep> sweeps;

  // Noise tables: seeded and seamless; `continuous` gates the resolution check.
  Spec(const char* t, bool continuous_, std::vector<Sweep> s)
      : type(t), random(true), seamless(true), continuous(continuous_), sweeps(std::move(s)) {}
  // Pattern tables: `random` when the seed matters; `smooth` gates the seam and resolution checks.
  Spec(const char* t, bool random_, bool smooth, std::vector<Sweep> s)
      : type(t), random(random_), seamless(smooth), continuous(smooth), sweeps(std::move(s)) {}
};

inline Params merged(const Sweep& s) {
  Params p = s.baseline;
  for (const auto& [k, v] : s.changed) p[k] = v;
  return p;
}

// The golden is 128²; the other checks run at `size_log2` (64² keeps the suites quick under the
// sanitizers) except the 128² / 256² resolution check.
inline void check_golden(const Spec& s) {
  Image img = gen(s.type, {}, 7);
  ASSERT_EQ(img.width(), 128);
  ASSERT_EQ(img.channels(), 1);
  expect_golden(std::string("lib/") + s.type, img);
}
inline void check_sweeps(const Spec& s, int size_log2) {
  for (const Sweep& w : s.sweeps) {
    Image a = gen(s.type, w.baseline, size_log2), b = gen(s.type, merged(w), size_log2);
    EXPECT_GT(mean_abs_diff(a, b), 1e-3)
        << s.type << ": " << w.changed.begin()->first << " does not change the output";
    EXPECT_TRUE(all_in_unit_range(b)) << s.type << " " << w.changed.begin()->first;
  }
  EXPECT_TRUE(all_in_unit_range(gen(s.type, {}, size_log2))) << s.type;
}
inline void check_seamless(const Spec& s) {
  if (!s.seamless) GTEST_SKIP() << "hard-edged or non-periodic: checked per node";
  Image img = gen(s.type, {}, 7);
  const double inside = interior_gradient(img), border = border_gradient(img);
  EXPECT_GT(inside, 0.0) << s.type;
  // A seam shows as a border difference many times the typical neighbour difference.
  EXPECT_LE(border, 2.0 * inside + 1e-4) << s.type << " inside " << inside << " border " << border;
}
inline void check_seeded(const Spec& s, int size_log2) {
  Image a = gen(s.type, {{"randomseed", I(0)}}, size_log2);
  Image a2 = gen(s.type, {{"randomseed", I(0)}}, size_log2);
  Image b = gen(s.type, {{"randomseed", I(7)}}, size_log2);
  EXPECT_EQ(max_abs_diff_f(a, a2), 0.f) << s.type << ": same seed, different output";
  if (s.random)
    EXPECT_GT(mean_abs_diff(a, b), 0.01) << s.type << ": different seeds give the same output";
  else
    EXPECT_EQ(max_abs_diff_f(a, b), 0.f)
        << s.type << ": a deterministic pattern depends on the seed";
}
inline void check_threads(const Spec& s, int size_log2) {
  ThreadPool one(1), three(3);
  GenRun r;
  r.type = s.type;
  r.size_log2 = size_log2;
  r.graph_seed = 12345;
  r.pool = &one;
  Image a = r.run();
  r.pool = &three;
  Image b = r.run();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b) << s.type << " differs between 1 and 3 threads";
}
inline void check_resolution(const Spec& s, double tolerance) {
  if (!s.continuous) GTEST_SKIP() << "per-pixel or hard-edged: depends on the resolution";
  // The 256² picture averaged down to 128² matches the 128² picture up to the finest detail.
  Image small = gen(s.type, {}, 7), big = gen(s.type, {}, 8);
  const double d = mean_abs_diff(small, half_size(big));
  EXPECT_LT(d, tolerance * std::sqrt(variance(small)) + 0.01)
      << s.type << ": mean difference " << d;
}

}  // namespace mm::test::libgen::props

#define GENERATOR_PROPERTY_SUITE(Suite, specs_fn, sweep_size_log2, resolution_tolerance)   \
  class Suite : public ::testing::TestWithParam<size_t> {                                  \
   protected:                                                                              \
    const ::mm::test::libgen::props::Spec& spec() const { return specs_fn()[GetParam()]; } \
  };                                                                                       \
  TEST_P(Suite, GoldenAtDefaults) {                                                        \
    ::mm::test::libgen::props::check_golden(spec());                                       \
  }                                                                                        \
  TEST_P(Suite, EveryParameterChangesTheOutput) {                                          \
    ::mm::test::libgen::props::check_sweeps(spec(), sweep_size_log2);                      \
  }                                                                                        \
  TEST_P(Suite, Seamless) {                                                                \
    ::mm::test::libgen::props::check_seamless(spec());                                     \
  }                                                                                        \
  TEST_P(Suite, Seeded) {                                                                  \
    ::mm::test::libgen::props::check_seeded(spec(), sweep_size_log2);                      \
  }                                                                                        \
  TEST_P(Suite, SameOutputForAnyThreadCount) {                                             \
    ::mm::test::libgen::props::check_threads(spec(), sweep_size_log2);                     \
  }                                                                                        \
  TEST_P(Suite, ResolutionIndependent) {                                                   \
    ::mm::test::libgen::props::check_resolution(spec(), resolution_tolerance);             \
  }                                                                                        \
  INSTANTIATE_TEST_SUITE_P(Lib, Suite, ::testing::Range<size_t>(0, specs_fn().size()),     \
                           [](const ::testing::TestParamInfo<size_t>& info) {              \
                             return std::string(specs_fn()[info.param].type);              \
                           })
