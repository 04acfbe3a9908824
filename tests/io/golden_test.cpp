// Tests of the golden-image helper itself, in a temporary directory (never the real references).
#include "support/golden.h"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "io/image_io.h"

namespace mm::test {
namespace {

namespace fs = std::filesystem;

class GoldenTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("mm_golden_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
    // Saved and restored: the update script runs this binary with these set.
    for (const char* k : kVars)
      if (const char* v = std::getenv(k)) saved_.emplace_back(k, v);
    setenv("MM_GOLDEN_DIR", (root_ / "golden").c_str(), 1);
    setenv("MM_GOLDEN_FAILURE_DIR", (root_ / "failures").c_str(), 1);
    unsetenv("MM_UPDATE_GOLDENS");
  }
  void TearDown() override {
    for (const char* k : kVars) unsetenv(k);
    for (const auto& [k, v] : saved_) setenv(k.c_str(), v.c_str(), 1);
    fs::remove_all(root_);
  }
  static constexpr const char* kVars[] = {"MM_GOLDEN_DIR", "MM_GOLDEN_FAILURE_DIR",
                                          "MM_UPDATE_GOLDENS"};
  std::vector<std::pair<std::string, std::string>> saved_;
  static Image ramp() {
    Image img(16, 8, 4);
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 16; ++x) {
        float* p = img.at(x, y);
        p[0] = x / 15.f;
        p[1] = y / 7.f;
        p[2] = 0.25f;
        p[3] = 1.f;
      }
    return img;
  }
  fs::path root_;
};

TEST_F(GoldenTest, MissingReferenceFailsWithInstructions) {
  EXPECT_NONFATAL_FAILURE(expect_golden("ramp", ramp()), "MM_UPDATE_GOLDENS=1");
  EXPECT_FALSE(fs::exists(root_ / "golden" / "ramp.exr"));
  EXPECT_TRUE(fs::exists(root_ / "failures" / "ramp_actual.png"));
}

TEST_F(GoldenTest, UpdateWritesExactReferenceReportedAsSkip) {
  Image img = ramp();
  // Intercept what the update reports, so its skip does not end this test.
  ::testing::TestPartResultArray results;
  {
    ::testing::ScopedFakeTestPartResultReporter reporter(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &results);
    setenv("MM_UPDATE_GOLDENS", "1", 1);
    expect_golden("sub/ramp", img);
    unsetenv("MM_UPDATE_GOLDENS");
  }
  ASSERT_EQ(results.size(), 1);
  EXPECT_TRUE(results.GetTestPartResult(0).skipped());
  EXPECT_NE(std::string(results.GetTestPartResult(0).message()).find("written"), std::string::npos);
  ASSERT_TRUE(fs::exists(root_ / "golden" / "sub" / "ramp.exr"));
  EXPECT_EQ(read_image(root_ / "golden" / "sub" / "ramp.exr"), img);
  // Now a normal run compares against it.
  expect_golden("sub/ramp", img);
  Image other = img;
  other.at(0, 0)[2] = 1.f;
  EXPECT_NONFATAL_FAILURE(expect_golden("sub/ramp", other), "does not match");
}

TEST_F(GoldenTest, MatchPassesAndMismatchReportsSummaryAndImages) {
  Image img = ramp();
  write_image(root_ / "golden" / "ramp.exr", img);
  expect_golden("ramp", img);  // must not fail
  Image bad = img;
  bad.at(5, 2)[1] += 0.5f;
  EXPECT_NONFATAL_FAILURE(expect_golden("ramp", bad), "max diff 0.5 at pixel (5, 2)");
  EXPECT_TRUE(fs::exists(root_ / "failures" / "ramp_actual.png"));
  EXPECT_TRUE(fs::exists(root_ / "failures" / "ramp_diff.png"));
  Image diff = read_image(root_ / "failures" / "ramp_diff.png");
  EXPECT_FLOAT_EQ(diff.at(5, 2)[0], 1.f);
  EXPECT_FLOAT_EQ(diff.at(4, 2)[0], 0.f);
}

TEST_F(GoldenTest, ThresholdsAreHonoured) {
  Image img = ramp();
  write_image(root_ / "golden" / "ramp.exr", img);
  Image close = img;
  close.at(0, 0)[0] += 0.003f;  // under the default 1/255
  expect_golden("ramp", close);
  Image off = img;
  off.at(0, 0)[0] += 0.01f;  // over `fail` (1/255) but under `hard` (4/255)
  EXPECT_NONFATAL_FAILURE(expect_golden("ramp", off), "of pixels over");
  DiffThresholds loose;
  loose.fail_fraction = 0.01f;  // 1 of 128 pixels = 0.0078
  expect_golden("ramp", off, loose);
}

TEST_F(GoldenTest, SizeMismatchAndBadNamesFail) {
  write_image(root_ / "golden" / "ramp.exr", ramp());
  EXPECT_NONFATAL_FAILURE(expect_golden("ramp", Image(4, 4, 4)), "sizes differ");
  EXPECT_NONFATAL_FAILURE(expect_golden("../escape", ramp()), "invalid golden name");
  EXPECT_NONFATAL_FAILURE(expect_golden("ramp", Image()), "empty");
}

}  // namespace
}  // namespace mm::test
