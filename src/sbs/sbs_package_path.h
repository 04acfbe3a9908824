#pragma once
// Package search path: where dependencies of .sbs packages are looked for when the file a
// package names is not there. A package often depends on the compiled form of another one
// (`../dist/X.sbsar`) or on a build location that is absent, while the source `X.sbs` sits
// elsewhere in the same collection. With a search path, such a dependency resolves to the one
// readable `X.sbs` found under the search folders (exact file-name match, recursive).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace mm {

class PackageSearchPath {
 public:
  PackageSearchPath() = default;
  explicit PackageSearchPath(std::vector<std::filesystem::path> dirs);

  bool empty() const { return dirs_.empty(); }
  const std::vector<std::filesystem::path>& dirs() const { return dirs_; }

  // The .sbs file named `file_name` under the search folders. Returns an empty path with
  // `error` set when there is none, or when several files have that name (the error names
  // two of them).
  std::filesystem::path find(const std::string& file_name, std::string& error) const;

  // Resolves dependency `dep` (as written in a package that lives in `from_dir`: relative,
  // `file://`, backslashes allowed) to a readable .sbs file. The file itself when it is an .sbs
  // that exists; otherwise, for an `X.sbsar` or a missing `X.sbs`, the `X.sbs` of the search
  // path. Returns an empty path with `error` set when neither exists.
  std::filesystem::path resolve(const std::filesystem::path& from_dir, const std::string& dep,
                                std::string& error) const;

 private:
  void index() const;
  std::vector<std::filesystem::path> dirs_;
  mutable bool indexed_ = false;
  mutable std::multimap<std::string, std::filesystem::path> by_name_;
};

}  // namespace mm
