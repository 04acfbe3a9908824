#include "dataset/package_set.h"

#include <set>

#include "core/diagnostic.h"

namespace mm {
namespace fs = std::filesystem;

PackageSet::PackageSet(const std::vector<fs::path>& inputs, std::vector<fs::path> package_paths,
                       const Catalog* catalog, ReadPolicy policy)
    : search_(std::move(package_paths), std::move(policy)) {
  std::map<std::string, fs::path> files;
  for (const auto& in : inputs) {
    std::error_code ec;
    if (fs::is_directory(in, ec)) {
      for (auto it = fs::recursive_directory_iterator(in, ec); !ec && it != fs::end(it);
           it.increment(ec))
        if (it->is_regular_file(ec) && it->path().extension() == ".sbs")
          files.emplace(it->path().lexically_relative(in).generic_string(),
                        it->path().lexically_normal());
      if (ec) throw UserError("", "", "cannot list folder '" + in.string() + "': " + ec.message());
    } else if (fs::is_regular_file(in, ec)) {
      files.emplace(in.filename().generic_string(), in.lexically_normal());
    } else {
      throw UserError("", "", "input '" + in.string() + "' is neither a file nor a folder");
    }
  }
  for (auto& [shown, path] : files) files_.push_back({path, shown});
  ro_.catalog = catalog;
}

const PrepPackage* PackageSet::adopt(const fs::path& file, Package package) {
  fs::path key = fs::absolute(file).lexically_normal();
  errors_.erase(key);
  auto pkg = std::make_unique<Package>(std::move(package));
  auto pp = std::make_unique<PrepPackage>();
  pp->package = pkg.get();
  pp->dir = key.parent_path();
  pp->key = key.string();
  const PrepPackage* result = pp.get();
  cache_[key] = std::make_pair(std::move(pkg), std::move(pp));
  return result;
}

const PrepPackage* PackageSet::load(const fs::path& file, std::string& err) {
  fs::path key = fs::absolute(file).lexically_normal();
  if (auto it = cache_.find(key); it != cache_.end()) return it->second.second.get();
  if (auto it = errors_.find(key); it != errors_.end()) {
    err = it->second;
    return nullptr;
  }
  try {
    search_.policy().check(key, "package");
    auto pkg = std::make_unique<Package>(read_sbs_file(key, ro_));
    auto pp = std::make_unique<PrepPackage>();
    pp->package = pkg.get();
    pp->dir = key.parent_path();
    pp->key = key.string();
    const PrepPackage* result = pp.get();
    cache_.emplace(key, std::make_pair(std::move(pkg), std::move(pp)));
    return result;
  } catch (const UserError& e) {
    err = e.what();
    errors_[key] = err;
    return nullptr;
  }
}

const PrepPackage* PackageSet::load_dependency(const PrepPackage& from, const std::string& path,
                                               std::string& err) {
  fs::path full;
  try {
    full = search_.resolve(from.dir, path, err);
  } catch (const UserError& e) {  // refused by the read policy
    err = e.diagnostic().message;
    return nullptr;
  }
  if (full.empty()) return nullptr;
  std::string inner;
  const PrepPackage* r = load(full, inner);
  if (!r) err = "dependency '" + path + "' cannot be read: " + inner;
  return r;
}

PrepLoader PackageSet::loader() {
  return [this](const PrepPackage& from, const std::string& path, std::string& err) {
    return load_dependency(from, path, err);
  };
}

const std::vector<FunctionDef>& PackageSet::functions_with_dependencies(const PrepPackage& pkg) {
  if (auto it = functions_.find(&pkg); it != functions_.end()) return it->second;
  return functions_[&pkg] = collect_functions(pkg, nullptr);
}

std::vector<FunctionDef> PackageSet::functions_with_dependencies(
    const PrepPackage& pkg, const std::set<std::string>& uids) {
  return collect_functions(pkg, &uids);
}

std::vector<FunctionDef> PackageSet::collect_functions(const PrepPackage& pkg,
                                                       const std::set<std::string>* uids) {
  std::vector<FunctionDef> all;
  std::set<std::string> have;
  // Breadth-first over the dependencies (inlined sub-graphs call their own packages'
  // functions), each package once.
  std::vector<const PrepPackage*> queue{&pkg};
  std::set<const PrepPackage*> seen{&pkg};
  for (size_t k = 0; k < queue.size() && k < 64; ++k) {
    const PrepPackage* p = queue[k];
    for (const auto& f : p->package->functions)
      if (have.insert(f.identifier).second) all.push_back(f);
    for (const Dependency& d : p->package->dependencies) {
      if (d.path == "?himself" || d.path.find("://") != std::string::npos) continue;
      if (k == 0 && uids && !uids->count(d.uid)) continue;
      std::string err;
      const PrepPackage* dep = load_dependency(*p, d.path, err);
      if (dep && seen.insert(dep).second) queue.push_back(dep);
    }
  }
  return all;
}

}  // namespace mm
