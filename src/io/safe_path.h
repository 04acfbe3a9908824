#pragma once
// Resolving paths found inside graph files (bitmap resources, dependencies) relative to the
// file's folder, refusing any that would escape it: a graph from elsewhere must not make us
// read arbitrary files.
#include <filesystem>
#include <string>

namespace mm {

// Returns base / relative when `relative` stays inside `base`. Throws UserError (field left to
// the caller, file = the offending path) for absolute paths, paths with a root name, '..'
// components, empty paths, and paths that leave `base` through a symbolic link.
std::filesystem::path resolve_inside(const std::filesystem::path& base,
                                     const std::string& relative);

}  // namespace mm
