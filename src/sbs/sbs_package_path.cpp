#include "sbs/sbs_package_path.h"

#include <algorithm>
#include <system_error>

namespace mm {
namespace fs = std::filesystem;

PackageSearchPath::PackageSearchPath(std::vector<fs::path> dirs, ReadPolicy policy)
    : policy_(std::move(policy)) {
  for (auto& d : dirs) {
    fs::path a = fs::absolute(d).lexically_normal();
    if (std::find(dirs_.begin(), dirs_.end(), a) == dirs_.end()) dirs_.push_back(a);
  }
}

void PackageSearchPath::index() const {
  if (indexed_) return;
  indexed_ = true;
  for (const auto& d : dirs_) {
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(d, ec); !ec && it != fs::end(it);
         it.increment(ec))
      if (it->is_regular_file(ec) && it->path().extension() == ".sbs") {
        fs::path p = it->path().lexically_normal();
        auto [lo, hi] = by_name_.equal_range(p.filename().string());
        // Overlapping search folders list a file twice: keep it once.
        if (std::none_of(lo, hi, [&](const auto& e) { return e.second == p; }))
          by_name_.emplace(p.filename().string(), p);
      }
  }
}

fs::path PackageSearchPath::find(const std::string& file_name, std::string& error) const {
  index();
  auto [lo, hi] = by_name_.equal_range(file_name);
  if (lo == hi) {
    error = "no '" + file_name + "' under the package path";
    return {};
  }
  if (std::next(lo) != hi) {
    error = "'" + file_name + "' is ambiguous on the package path: '" + lo->second.string() +
            "' and '" + std::next(lo)->second.string() + "'";
    return {};
  }
  return lo->second;
}

fs::path PackageSearchPath::resolve(const fs::path& from_dir, const std::string& dep,
                                    std::string& error) const {
  std::string p = dep.rfind("file://", 0) == 0 ? dep.substr(7) : dep;
  std::replace(p.begin(), p.end(), '\\', '/');
  // Another machine's drive (C:/...) never exists here: only its file name can be looked for.
  const bool foreign = is_foreign_path(dep);
  fs::path written = foreign ? fs::path(p).filename() : fs::path(p);
  fs::path full = (written.is_absolute() ? written : from_dir / written).lexically_normal();
  const bool sbsar = full.extension() == ".sbsar";
  const std::string source_name = full.stem().string() + ".sbs";
  std::error_code ec;
  auto usable = [&](const fs::path& f) {
    if (!fs::is_regular_file(f, ec)) return false;
    policy_.check(f, "dependency");
    return true;
  };
  if (!foreign && !sbsar && usable(full)) return full;
  if (sbsar || full.extension() == ".sbs") {
    if (!foreign) {
      // A compiled archive is built from a source kept beside it, or in a sibling folder of
      // its own (`dist/X.sbsar` from `src/X.sbs`: the usual layout of a package repository);
      // a missing `dist/X.sbs` is found the same way.
      const fs::path dir = full.parent_path();
      if (usable(dir / source_name)) return dir / source_name;
      std::vector<fs::path> siblings;
      for (auto it = fs::directory_iterator(dir.parent_path(), ec); !ec && it != fs::end(it);
           it.increment(ec))
        if (it->is_directory(ec) && it->path() != dir) siblings.push_back(it->path());
      std::sort(siblings.begin(), siblings.end());
      for (const auto& sib : siblings)
        if (usable(sib / source_name)) return sib / source_name;
      ec.clear();
    }
    // Moved, or saved on another machine: the same file name beside the package.
    if (usable(from_dir / source_name)) return from_dir / source_name;
    std::string inner;
    if (!dirs_.empty()) {
      fs::path found = find(source_name, inner);
      if (!found.empty() && usable(found)) return found;
    }
    const std::string where =
        dirs_.empty() ? "; a --package-path folder may hold it" : "; " + inner;
    error = sbsar
                ? "compiled dependency, no source found: " + dep + " (no " + source_name +
                      " beside it, in a folder beside its own, or beside the package" + where + ")"
                : "dependency '" + dep + "' cannot be found" + where;
    return {};
  }
  error = "dependency '" + dep + "' cannot be found";
  return {};
}

}  // namespace mm
