#pragma once
// Test helpers: a temporary directory removed at scope exit, and running the real `multimat`
// executable (MM_BINARY) with captured stdout, stderr and exit code.
#include <filesystem>
#include <string>
#include <vector>

namespace mm::test {

class TempDir {
 public:
  // A fresh empty directory under the system temp dir; `tag` makes it recognizable.
  explicit TempDir(const std::string& tag = "mm_test");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  // Writes a text file (creating folders) and returns its path.
  std::filesystem::path write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

struct CliRun {
  int exit_code = -1;  // -1: killed by a signal
  std::string out, err;
};

// Runs `multimat args...` with working directory `cwd` (empty: current), without a shell.
CliRun run_multimat(const std::vector<std::string>& args, const std::filesystem::path& cwd = {});

}  // namespace mm::test
