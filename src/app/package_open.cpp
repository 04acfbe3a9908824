#include "app/package_open.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <memory>
#include <set>
#include <system_error>

#include "catalog/catalog.h"
#include "compact/compact.h"
#include "core/file_util.h"
#include "dataset/package_set.h"
#include "dataset/prep.h"
#include "io/image_io.h"
#include "sbs/sbs_reader.h"

namespace mm::app {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail_file(const std::string& file, const std::string& msg) {
  Diagnostic d;
  d.file = file;
  d.message = msg;
  throw UserError(d);
}

bool is_local_instance(const Node& n) {
  if (!n.custom_def || n.custom_def->kind != NodeKind::Library) return false;
  const std::string& p = n.custom_def->sbs_package;
  return p == "?himself" || p.find("://") == std::string::npos;
}

// Files named `name` under `dir`, at most `depth` folders down and `budget` entries looked at
// (a package in a home folder must not make us walk the disk); symbolic links to folders are
// not followed, so a loop cannot hold the walk.
void find_by_name(const fs::path& dir, const std::string& name, int depth, size_t& budget,
                  std::vector<fs::path>& out) {
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    if (budget == 0) return;
    --budget;
    if (it.depth() >= depth) it.disable_recursion_pending();
    if (it->path().filename() == name && it->is_regular_file(ec))
      out.push_back(it->path().lexically_normal());
  }
}

// Of several files of the same name, the one whose path ends with the most components of the
// written path (`C:/work/tex/wood.png` prefers `.../tex/wood.png`), then the first by path.
fs::path best_match(std::vector<fs::path> found, const fs::path& written) {
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  std::vector<std::string> w;
  for (const auto& part : written) w.push_back(part.string());
  size_t best = 0, best_len = 0;
  for (size_t i = 0; i < found.size(); ++i) {
    std::vector<std::string> f;
    for (const auto& part : found[i]) f.push_back(part.string());
    size_t len = 0;
    while (len < w.size() && len < f.size() && w[w.size() - 1 - len] == f[f.size() - 1 - len])
      ++len;
    if (len > best_len) best = i, best_len = len;
  }
  return found[best];
}

// Uids of the local dependencies graph `g` uses: its sub-graph instances, and the `instance`
// calls of its functions and of the package's own functions (which may call other packages').
std::set<std::string> used_dependency_uids(const Graph& g, const Package& pkg) {
  std::set<std::string> uids;
  std::map<std::string, std::string> uid_of_path;
  for (const Dependency& d : pkg.dependencies) uid_of_path.emplace(d.path, d.uid);
  auto fn_uses = [&](const FunctionGraph& f) {
    for (const FnNode& n : f.nodes) {
      if (n.op != "instance") continue;
      auto it = n.data.find("instance");
      const auto* path = it == n.data.end() ? nullptr : std::get_if<std::string>(&it->second);
      if (!path) continue;
      if (auto q = path->find("?dependency="); q != std::string::npos)
        uids.insert(path->substr(q + 12));
    }
  };
  for (const Node& n : g.nodes) {
    if (is_local_instance(n))
      if (auto it = uid_of_path.find(n.custom_def->sbs_package); it != uid_of_path.end())
        uids.insert(it->second);
    for (const auto& [name, p] : n.params)
      if (p.function) fn_uses(*p.function);
    if (n.fxmap)
      for (const auto& fx : n.fxmap->nodes)
        for (const auto& [name, fn] : fx.dynamic)
          if (fn) fn_uses(*fn);
  }
  for (const FunctionDef& f : pkg.functions) fn_uses(f.body);
  // Only dependencies that are files of their own.
  std::set<std::string> local;
  for (const Dependency& d : pkg.dependencies)
    if (uids.count(d.uid) && d.path != "?himself" && d.path.find("://") == std::string::npos)
      local.insert(d.uid);
  return local;
}

}  // namespace

bool is_sbs_path(const fs::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".sbs";
}

bool OpenedPackage::is_sbs() const {
  return is_sbs_path(file);
}

size_t OpenedPackage::pick(const std::string& name) const {
  const auto& graphs = package.graphs;
  if (graphs.empty()) fail_file(file.string(), "the file holds no graph");
  std::string names;
  for (const auto& g : graphs) names += (names.empty() ? "" : ", ") + g.name;
  if (name.empty()) {
    if (graphs.size() > 1)
      fail_file(file.string(), "the file holds " + std::to_string(graphs.size()) + " graphs (" +
                                   names + "); choose one with --graph NAME");
    return 0;
  }
  for (size_t i = 0; i < graphs.size(); ++i)
    if (graphs[i].name == name) return i;
  fail_file(file.string(), "no graph '" + name + "' in the file (it has: " + names + ")");
}

OpenedPackage open_package(const fs::path& file, const OpenOptions& options) {
  OpenedPackage out;
  out.file = file;
  out.options = options;
  // Under a sandbox, the package path folders are named folders too.
  if (out.options.policy.confined())
    for (const auto& d : options.package_paths) out.options.policy.add_root(d);
  const std::string name = file.string();
  try {
    out.options.policy.check(file, "package");
    if (is_sbs_path(file))
      out.package = read_sbs_file(file);
    else
      out.package = read_compact_package(read_file(file), Catalog::builtin(), name);
  } catch (const UserError& e) {
    rethrow_with(e, name);
  }
  return out;
}

RunnableGraph runnable_graph(const OpenedPackage& pkg, size_t index, int max_nodes) {
  MM_INTERNAL_ASSERT(index < pkg.package.graphs.size());
  const Graph& g = pkg.package.graphs[index];
  RunnableGraph out;
  const std::set<std::string> uids =
      pkg.is_sbs() ? used_dependency_uids(g, pkg.package) : std::set<std::string>{};
  const bool inline_any =
      pkg.is_sbs() && std::any_of(g.nodes.begin(), g.nodes.end(), is_local_instance);
  if (!inline_any && uids.empty()) {
    out.graph = g;
    out.functions = pkg.package.functions;
    return out;
  }
  PackageSet set({}, pkg.options.package_paths, nullptr, pkg.options.policy);
  const PrepPackage* pp = set.adopt(pkg.file, pkg.package);
  if (!inline_any) {
    out.graph = g;
    out.functions = set.functions_with_dependencies(*pp, uids);
    return out;
  }
  PrepGraphOptions io;
  io.foreign_functions = true;  // evaluated with the inlined packages' functions
  io.max_nodes = max_nodes;
  io.keep_uninlinable = true;
  PrepGraphResult r = inline_sub_graphs(*pp, pp->package->graphs[index], set.loader(), io);
  if (!r.kept) {
    Diagnostic d;
    d.file = pkg.file.string();
    d.graph = g.name;
    d.message = r.category + ": " + r.reason;
    throw UserError(d);
  }
  out.graph = std::move(r.graph);
  out.functions = set.functions_with_dependencies(*pp, uids);
  for (const PrepLibraryCopy& c : r.library_copies) {
    Diagnostic d;
    d.severity = Severity::Warning;
    d.file = pkg.file.string();
    d.graph = g.name;
    d.node = c.node;
    d.message = "dependency '" + c.dependency +
                "' not found; its graph is a copy of a library "
                "graph, rendered with the library's " +
                c.form;
    out.diagnostics.push_back(std::move(d));
  }
  for (const PrepLeftInstance& l : r.left) {
    Diagnostic d;
    d.severity = Severity::Warning;
    d.file = pkg.file.string();
    d.graph = g.name;
    d.node = l.node;
    const std::string self = "node " + l.node + ": ";
    d.message = "instance not inlined (" + l.category +
                "): " + (l.reason.rfind(self, 0) == 0 ? l.reason.substr(self.size()) : l.reason) +
                "; what depends on it is not rendered";
    out.diagnostics.push_back(std::move(d));
  }
  return out;
}

ResourceLoader resource_loader(const OpenedPackage& pkg) {
  fs::path base = pkg.file.parent_path();
  if (base.empty()) base = ".";
  const std::string file = pkg.file.string();
  return [base, file, resources = pkg.package.resources,
          options = pkg.options](const std::string& ref) -> ImagePtr {
    std::string written = ref;
    if (ref.rfind("pkg://", 0) == 0) {
      std::string id = ref.substr(6);
      while (!id.empty() && id[0] == '/') id.erase(0, 1);
      if (auto q = id.find('?'); q != std::string::npos) id.erase(q);
      const Resource* found = nullptr;
      for (const auto& r : resources)
        if (r.identifier == id) found = &r;
      if (!found) fail_file(file, "no resource '" + id + "' in the package");
      if (found->embedded || found->path.empty())
        fail_file(file, "resource '" + id +
                            "' is embedded in the package; only linked files can be read");
      written = found->path;
    }
    fs::path path;
    try {
      path = resolve_package_path(base, written, ReadPolicy{}, "bitmap");
    } catch (const UserError& e) {
      rethrow_with(e, file);
    }
    std::error_code ec;
    const bool foreign = is_foreign_path(written);
    if (foreign || !fs::is_regular_file(path, ec)) {
      // Saved on another machine (C:/Users/..., a temporary folder): Designer users relink by
      // file name; look for it under the package folder and the package path.
      std::string norm = written;
      std::replace(norm.begin(), norm.end(), '\\', '/');
      const fs::path w(norm);
      const std::string name = w.filename().string();
      std::vector<fs::path> found;
      if (!name.empty()) {
        size_t budget = 20000;
        find_by_name(base, name, 6, budget, found);
        for (const auto& d : options.package_paths) {
          budget = 20000;
          find_by_name(d, name, 16, budget, found);
        }
      }
      if (found.empty()) return nullptr;  // the Bitmap node warns and draws the missing image
      path = best_match(std::move(found), w);
    }
    try {
      options.policy.check(path, "bitmap");
      return std::make_shared<const Image>(read_image(path));
    } catch (const UserError& e) {
      rethrow_with(e, file);
    }
  };
}

void bind_sources(EvalOptions& eo, const OpenedPackage& pkg, const RunnableGraph& rg) {
  eo.load_resource = resource_loader(pkg);
  eo.functions = &rg.functions;
  eo.resource_dir = pkg.file.has_parent_path() ? pkg.file.parent_path().string() : ".";
  eo.read_policy = pkg.options.policy;
}

}  // namespace mm::app
