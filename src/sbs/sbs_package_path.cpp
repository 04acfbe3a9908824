#include "sbs/sbs_package_path.h"

#include <algorithm>
#include <system_error>

namespace mm {
namespace fs = std::filesystem;

PackageSearchPath::PackageSearchPath(std::vector<fs::path> dirs) {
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
  fs::path full = (from_dir / p).lexically_normal();
  std::error_code ec;
  const bool sbsar = full.extension() == ".sbsar";
  if (!sbsar && fs::is_regular_file(full, ec)) return full;
  if (sbsar || full.extension() == ".sbs") {
    if (dirs_.empty()) {
      error = sbsar ? "dependency '" + dep +
                          "' is a compiled .sbsar (no graph to read; a package path may lead to "
                          "its source .sbs)"
                    : "dependency '" + dep + "' cannot be found";
      return {};
    }
    std::string inner;
    fs::path found = find(full.stem().string() + ".sbs", inner);
    if (!found.empty()) return found;
    error = sbsar ? "needs compiled package " + full.filename().string() + "; " + inner
                  : "dependency '" + dep + "' cannot be found; " + inner;
    return {};
  }
  error = "dependency '" + dep + "' cannot be found";
  return {};
}

}  // namespace mm
