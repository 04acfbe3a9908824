#include "cli/cli_util.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "compact/compact.h"
#include "core/file_util.h"
#include "dataset/package_set.h"
#include "dataset/prep.h"
#include "graph/validate.h"
#include "io/image_io.h"
#include "io/safe_path.h"
#include "sbs/sbs_reader.h"

namespace mm::cli {

std::string format_diagnostic(const Diagnostic& d) {
  Diagnostic plain = d;
  // The severity goes in front ("multimat: warning: ..."), not after the location.
  plain.severity = Severity::Error;
  const char* kind = d.severity == Severity::Warning ? "warning"
                     : d.severity == Severity::Note  ? "note"
                                                     : "error";
  return std::string("multimat: ") + kind + ": " + plain.to_string();
}

void print_diagnostic(const Diagnostic& d) {
  std::fprintf(stderr, "%s\n", format_diagnostic(d).c_str());
}

int print_diagnostics(const Diagnostics& ds) {
  int errors = 0;
  for (const auto& d : ds) {
    print_diagnostic(d);
    errors += d.severity == Severity::Error;
  }
  return errors;
}

namespace {
[[noreturn]] void fail_file(const std::string& file, const std::string& msg) {
  Diagnostic d;
  d.file = file;
  d.message = msg;
  throw UserError(d);
}
}  // namespace

namespace {
bool is_sbs_path(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".sbs";
}
}  // namespace

LoadedGraph load_package(const std::filesystem::path& path,
                         const std::vector<std::string>& package_paths) {
  const std::string file = path.string();
  LoadedGraph out;
  try {
    if (is_sbs_path(path)) {
      SbsReadOptions ro;
      for (const auto& d : package_paths) ro.search_paths.emplace_back(d);
      out.package = read_sbs_file(path, ro);
    } else
      out.package = read_compact_package(read_file(path), Catalog::builtin(), file);
  } catch (const UserError& e) {
    rethrow_with(e, file);
  }
  if (out.package.graphs.empty()) fail_file(file, "the file holds no graph");
  return out;
}

bool report_validation_errors(const Graph& g, const std::string& file) {
  Diagnostics diags = validate(g, Catalog::builtin());
  for (auto& d : diags)
    if (d.file.empty()) d.file = file;
  return print_diagnostics(diags) > 0;
}

int log2_ceil(int n) {
  int k = 0;
  while ((1 << k) < n) ++k;
  return k;
}

LoadedGraph load_graph(const std::filesystem::path& path, const std::string& name,
                       const std::vector<std::string>& package_paths) {
  LoadedGraph out = load_package(path, package_paths);
  pick_graph(out, name, path.string());
  return out;
}

void inline_local_sub_graphs(LoadedGraph& loaded, const std::filesystem::path& path,
                             const std::vector<std::string>& package_paths,
                             const std::string& only) {
  if (!is_sbs_path(path)) return;
  auto local = [](const Node& n) {
    if (!n.custom_def || n.custom_def->kind != NodeKind::Library) return false;
    const std::string& p = n.custom_def->sbs_package;
    return p == "?himself" || p.find("://") == std::string::npos;
  };
  auto wanted = [&](const Graph& g) {
    return (only.empty() || g.name == only) && std::any_of(g.nodes.begin(), g.nodes.end(), local);
  };
  const bool any = std::any_of(loaded.package.graphs.begin(), loaded.package.graphs.end(), wanted);
  if (!any) return;
  std::vector<std::filesystem::path> dirs(package_paths.begin(), package_paths.end());
  PackageSet set({path}, dirs);
  std::string err;
  const PrepPackage* pp = set.load(path, err);
  if (!pp) fail_file(path.string(), err);
  PrepGraphOptions io;
  io.foreign_functions = true;  // evaluated with the inlined packages' functions
  io.max_nodes = 512;           // as coverage: nested utility graphs multiply
  std::vector<Graph> graphs;
  for (const Graph& g : pp->package->graphs) {
    if (!wanted(g)) {
      graphs.push_back(g);
      continue;
    }
    PrepGraphResult r = inline_sub_graphs(*pp, g, set.loader(), io);
    if (!r.kept) {
      Diagnostic d;
      d.file = path.string();
      d.graph = g.name;
      d.message = r.category + ": " + r.reason;
      throw UserError(d);
    }
    graphs.push_back(std::move(r.graph));
  }
  loaded.package.graphs = std::move(graphs);
  loaded.package.functions = set.functions_with_dependencies(*pp);
}

void pick_graph(LoadedGraph& out, const std::string& name, const std::string& file) {
  const auto& graphs = out.package.graphs;
  if (graphs.empty()) fail_file(file, "the file holds no graph");
  std::string names;
  for (const auto& g : graphs) names += (names.empty() ? "" : ", ") + g.name;
  if (name.empty()) {
    if (graphs.size() > 1)
      fail_file(file, "the file holds " + std::to_string(graphs.size()) + " graphs (" + names +
                          "); choose one with --graph NAME");
    return;
  }
  for (size_t i = 0; i < graphs.size(); ++i)
    if (graphs[i].name == name) {
      out.index = i;
      return;
    }
  fail_file(file, "no graph '" + name + "' in the file (it has: " + names + ")");
}

ResourceLoader make_resource_loader(const std::filesystem::path& graph_file, const Package& pkg) {
  std::filesystem::path base = graph_file.parent_path();
  if (base.empty()) base = ".";
  const std::string file = graph_file.string();
  return [base, file, resources = pkg.resources](const std::string& ref) -> ImagePtr {
    std::string path = ref;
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
                            "' is embedded in the package; only linked files "
                            "can be read");
      path = found->path;
    }
    std::filesystem::path resolved;
    try {
      resolved = resolve_inside(base, path);
    } catch (const UserError& e) {
      rethrow_with(e, file);
    }
    return std::make_shared<const Image>(read_image(resolved));
  };
}

bool progress_enabled(bool quiet) {
  return !quiet && ::isatty(STDERR_FILENO);
}

void progress(bool enabled, const std::string& line) {
  if (enabled) std::fprintf(stderr, "multimat: %s\n", line.c_str());
}

}  // namespace mm::cli
