#pragma once
// Where the dependencies of .sbs packages are found: the path as written, relative to the
// package's folder (`../` included), as Designer does; for a compiled `X.sbsar` (which multimat
// cannot read), its source `X.sbs` beside the archive or in a folder beside the archive's own
// (`dist/X.sbsar` or a missing `dist/X.sbs` built from `src/X.sbs`); for any missing or foreign
// path, `X.sbs` beside the package; then `X.sbs` under the package search path folders
// (`--package-path`, by exact file name, recursively). Substance's own `sbs://` packages are not
// files: the catalog holds them. A read policy (`--sandbox`) confines what may be opened.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "io/safe_path.h"

namespace mm {

class PackageSearchPath {
 public:
  PackageSearchPath() = default;
  explicit PackageSearchPath(std::vector<std::filesystem::path> dirs, ReadPolicy policy = {});

  bool empty() const { return dirs_.empty(); }
  const std::vector<std::filesystem::path>& dirs() const { return dirs_; }
  const ReadPolicy& policy() const { return policy_; }

  // The .sbs file named `file_name` under the search folders. Returns an empty path with
  // `error` set when there is none, or when several files have that name (the error names
  // two of them).
  std::filesystem::path find(const std::string& file_name, std::string& error) const;

  // Resolves dependency `dep` (as written in a package that lives in `from_dir`: relative,
  // absolute, `file://`, Windows separators and drives allowed) to a readable .sbs file, in the
  // order above. Returns an empty path with `error` set when none exists ("compiled dependency,
  // no source found: PATH" for an .sbsar). Throws UserError when the policy refuses the file
  // found.
  std::filesystem::path resolve(const std::filesystem::path& from_dir, const std::string& dep,
                                std::string& error) const;

 private:
  void index() const;
  std::vector<std::filesystem::path> dirs_;
  ReadPolicy policy_;
  mutable bool indexed_ = false;
  mutable std::multimap<std::string, std::filesystem::path> by_name_;
};

}  // namespace mm
