#include <gtest/gtest.h>

#include <cmath>

#include "core/diagnostic.h"
#include "core/hash.h"
#include "core/image.h"
#include "core/thread_pool.h"
#include "core/value.h"

namespace mm {
namespace {

TEST(Value, FormatFloatIsShortestExact) {
  EXPECT_EQ(format_float(0.5f), "0.5");
  EXPECT_EQ(format_float(0.1f), "0.1");
  EXPECT_EQ(format_float(1.f), "1");
  EXPECT_EQ(format_float(-0.f), "-0");
  for (float f : {0.3f, 1e-7f, 123456.78f, 3.14159265f}) EXPECT_EQ(std::stof(format_float(f)), f);
}

TEST(Value, Convert) {
  EXPECT_EQ(std::get<Float4>(*convert_value(0.5f, ValueType::Float4)),
            (Float4{0.5f, 0.5f, 0.5f, 0.5f}));
  EXPECT_EQ(std::get<int32_t>(*convert_value(2.6f, ValueType::Int)), 3);
  EXPECT_EQ(std::get<Float2>(*convert_value(Float4{1, 2, 3, 4}, ValueType::Float2)),
            (Float2{1, 2}));
  EXPECT_FALSE(convert_value(std::string("x"), ValueType::Float));
  EXPECT_EQ(type_name(ValueType::Float3), "float3");
  EXPECT_EQ(*parse_type_name("float1"), ValueType::Float);
}

TEST(Diagnostic, Format) {
  Diagnostic d{Severity::Error, "a.yaml", "g", "n1", "params.x", "bad"};
  EXPECT_EQ(d.to_string(), "a.yaml: graph g: node n1: field params.x: bad");
  Diagnostic e;
  e.file = "b.sbs";
  e.message = "no such file";
  EXPECT_EQ(e.to_string(), "b.sbs: no such file");
}

TEST(Diagnostic, InternalAssertThrows) {
  EXPECT_THROW(MM_INTERNAL_ASSERT(1 == 2), InternalError);
}

TEST(ThreadPool, CoversEveryIndexOnce) {
  ThreadPool pool(3);
  std::vector<int> hits(10007, 0);
  pool.parallel_for(static_cast<int64_t>(hits.size()), [&](int64_t a, int64_t b) {
    for (int64_t i = a; i < b; ++i) hits[i]++;
  });
  for (int h : hits) ASSERT_EQ(h, 1);
}

TEST(ThreadPool, PropagatesExceptions) {
  ThreadPool pool(2);
  EXPECT_THROW(pool.parallel_for(1000,
                                 [](int64_t a, int64_t) {
                                   if (a > 100) throw std::runtime_error("x");
                                 }),
               std::runtime_error);
  // The pool stays usable.
  std::atomic<int> n{0};
  pool.parallel_for(100, [&](int64_t a, int64_t b) { n += int(b - a); });
  EXPECT_EQ(n.load(), 100);
}

TEST(ThreadPool, NestedCallsRunInline) {
  ThreadPool pool(2);
  std::atomic<int> n{0};
  pool.parallel_for(8, [&](int64_t a, int64_t b) {
    for (int64_t i = a; i < b; ++i)
      pool.parallel_for(8, [&](int64_t c, int64_t d) { n += int(d - c); });
  });
  EXPECT_EQ(n.load(), 64);
}

TEST(Hash, StableAndSpread) {
  EXPECT_EQ(Hasher().add_string("blend").value(), Hasher().add_string("blend").value());
  EXPECT_NE(Hasher().add_float(0.f).value(), Hasher().add_float(-0.f).value());
  EXPECT_NE(Hasher().add_u64(1).add_u64(2).value(), Hasher().add_u64(2).add_u64(1).value());
  double sum = 0;
  for (int i = 0; i < 10000; ++i) sum += hash_float(42, i);
  EXPECT_NEAR(sum / 10000, 0.5, 0.02);
}

TEST(Image, WrapAndConvert) {
  Image img(4, 2, 1);
  for (int i = 0; i < 8; ++i) img.data()[i] = float(i);
  EXPECT_EQ(*img.at_wrap(-1, 0), 3.f);
  EXPECT_EQ(*img.at_wrap(4, 3), 4.f);
  Image c = convert_channels(img, 4);
  EXPECT_EQ(c.at(1, 1)[0], 5.f);
  EXPECT_EQ(c.at(1, 1)[3], 1.f);
  Image g = convert_channels(c, 1);
  EXPECT_EQ(g, img);
}

TEST(Image, ResizeConstantStaysConstant) {
  Image img(8, 8, 4, 0.25f);
  Image r = resize_bilinear(img, 32, 4);
  for (size_t i = 0; i < r.size(); ++i) ASSERT_FLOAT_EQ(r.data()[i], 0.25f);
}

}  // namespace
}  // namespace mm
