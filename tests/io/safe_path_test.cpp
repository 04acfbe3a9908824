#include "io/safe_path.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/diagnostic.h"

namespace mm {
namespace {

namespace fs = std::filesystem;

bool refused(const fs::path& base, const std::string& p) {
  try {
    resolve_inside(base, p);
    return false;
  } catch (const UserError& e) {
    return true;
  }
}

TEST(SafePath, AcceptsPathsInsideTheFolder) {
  fs::path base = fs::temp_directory_path();
  EXPECT_EQ(resolve_inside(base, "a/b.png").filename(), "b.png");
  EXPECT_FALSE(refused(base, "tex/./x.png"));
  EXPECT_FALSE(refused(base, "x..png"));  // dots inside a name are not '..'
}

TEST(SafePath, RefusesEscapes) {
  fs::path base = fs::temp_directory_path();
  EXPECT_TRUE(refused(base, ""));
  EXPECT_TRUE(refused(base, "/etc/passwd"));
  EXPECT_TRUE(refused(base, "../x.png"));
  EXPECT_TRUE(refused(base, "a/../../x.png"));
  EXPECT_TRUE(refused(base, "a/../b.png"));  // any '..' is refused, even when it stays inside
  EXPECT_TRUE(refused(base, "..\\x.png"));
}

TEST(SafePath, RefusesSymlinkOut) {
  fs::path root = fs::temp_directory_path() / ("mm_safe_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "pkg");
  fs::create_directories(root / "outside");
  fs::create_directory_symlink(root / "outside", root / "pkg" / "link");
  EXPECT_TRUE(refused(root / "pkg", "link/x.png"));
  fs::remove_all(root);
}

}  // namespace
}  // namespace mm
