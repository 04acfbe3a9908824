#pragma once
// Where paths found inside graph files (dependencies, bitmap resources, fonts, SVG documents)
// may lead. On the command line the user's own files are trusted, as in Designer: a package may
// refer to `../textures/wood.png`. Where the input is not trusted (`serve`, the studio, or
// `--sandbox DIR` on any command) reads are confined to named folders.
#include <filesystem>
#include <string>
#include <vector>

namespace mm {

struct ReadPolicy {
  // Folders reads are confined to (absolute, normalized); empty: unconfined.
  std::vector<std::filesystem::path> roots;
  // The flag that adds a folder, named in refusals ("--sandbox DIR").
  std::string flag = "--sandbox DIR";

  bool confined() const { return !roots.empty(); }
  // Adds `dir` (made absolute and canonical where it exists).
  void add_root(const std::filesystem::path& dir);
  // True when `path`, with its symbolic links resolved, lies under one of the roots (always
  // true when unconfined).
  bool allows(const std::filesystem::path& path) const;
  // Throws UserError (the caller names the file) when `allows(path)` is false: "WHAT 'PATH'
  // resolves to 'REAL', outside the sandbox folders (A, B); add FLAG to allow it".
  void check(const std::filesystem::path& path, const std::string& what) const;
};

// Returns base / relative when `relative` stays inside `base`. Throws UserError (field left to
// the caller, file = the offending path) for absolute paths, paths with a root name, '..'
// components, empty paths, and paths that leave `base` through a symbolic link.
std::filesystem::path resolve_inside(const std::filesystem::path& base,
                                     const std::string& relative);

// A path as written in a package (relative to `base`, `file://`, Windows separators, `..`
// allowed) resolved as Designer does, then checked against `policy`. Absolute paths stay
// absolute. Throws UserError for an empty path, a NUL character, or a refusal of the policy.
std::filesystem::path resolve_package_path(const std::filesystem::path& base,
                                           const std::string& written, const ReadPolicy& policy,
                                           const std::string& what);

// True for a path that names another machine's file system: a Windows drive (`C:/...`,
// `F:\...`) or a UNC share (`\\host\...`).
bool is_foreign_path(const std::string& written);

}  // namespace mm
