#include "dataset/coverage.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <memory>
#include <set>
#include <sstream>
#include <tuple>

#include "catalog/catalog.h"
#include "core/diagnostic.h"
#include "core/thread_pool.h"
#include "dataset/package_set.h"
#include "dataset/prep.h"
#include "engine/engine.h"
#include "engine/node_registry.h"
#include "fn/fn_typecheck.h"
#include "graph/validate.h"
#include "sbs/sbs_reader.h"

namespace mm {
namespace fs = std::filesystem;

namespace {

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  return s;
}

// Short class of a failure message, for the counts.
std::string classify(const std::string& msg) {
  auto has = [&](const char* s) { return msg.find(s) != std::string::npos; };
  if (has("is not in the catalog and cannot be executed") || has("has no implementation"))
    return "missing node type";
  if (has("unknown function")) return "unknown function";
  if (has("unknown variable")) return "unknown variable";
  if (has("memory budget") || has("out of memory")) return "memory budget";
  if (has("timed out")) return "timeout";
  if (has("crashed")) return "crash";
  if (has("gray/color mismatch") || has("function returns") || has(" but the parameter is") ||
      has("expected ") || has(", read as "))
    return "type error";
  if (has("resource") || has("bitmap")) return "resource";
  return "execution error";
}

// What the child process reports back, one "key<TAB>value" line each.
struct Outcome {
  bool executed = false;
  std::string category;  // empty: classified from the reason
  std::string reason;
  KindCount pp, vp, fx, out;
};

std::string serialize(const Outcome& o) {
  std::ostringstream s;
  s << "executed\t" << (o.executed ? 1 : 0) << "\n";
  s << "category\t" << one_line(o.category) << "\n";
  s << "reason\t" << one_line(o.reason) << "\n";
  s << "pp\t" << o.pp.total << "\t" << o.pp.executed << "\n";
  s << "vp\t" << o.vp.total << "\t" << o.vp.executed << "\n";
  s << "fx\t" << o.fx.total << "\t" << o.fx.executed << "\n";
  s << "out\t" << o.out.total << "\t" << o.out.executed << "\n";
  s << "end\n";
  return s.str();
}

bool deserialize(const std::string& text, Outcome& o) {
  std::istringstream in(text);
  std::string line;
  bool end = false;
  while (std::getline(in, line)) {
    auto tab = line.find('\t');
    std::string key = line.substr(0, tab);
    std::string rest = tab == std::string::npos ? "" : line.substr(tab + 1);
    auto counts = [&](KindCount& k) {
      std::istringstream r(rest);
      r >> k.total >> k.executed;
    };
    if (key == "executed")
      o.executed = rest == "1";
    else if (key == "reason")
      o.reason = rest;
    else if (key == "category")
      o.category = rest;
    else if (key == "pp")
      counts(o.pp);
    else if (key == "vp")
      counts(o.vp);
    else if (key == "fx")
      counts(o.fx);
    else if (key == "out")
      counts(o.out);
    else if (key == "end")
      end = true;
  }
  return end;
}

// `own`: ids of the nodes counted by kind (null: all); an inlined graph counts only the nodes of
// the graph as read, not those of its sub-graphs.
Outcome evaluate_here(const Graph& g, const CoverageOptions& opts,
                      const std::vector<FunctionDef>* functions, const std::set<std::string>* own,
                      const ResourceLoader& loader) {
  Outcome o;
  const Catalog& cat = Catalog::builtin();
  ThreadPool pool(opts.threads);
  EvalOptions eo;
  eo.size_log2 = Int2{opts.size_log2, opts.size_log2};
  eo.memory_budget = opts.memory_budget;
  eo.keep_intermediates = false;  // only whether each node ran is read
  eo.pool = &pool;
  eo.functions = functions;  // the package's own function graphs
  eo.load_resource = loader ? loader : [](const std::string& path) -> ImagePtr {
    throw UserError("", "", "resource '" + path + "' is not loaded by the coverage run");
  };
  Engine engine(cat);
  EvalResult r = engine.evaluate(g, eo);
  // A static problem (validation) is named as such; the engine reports those first.
  for (const auto& d : validate(g, cat, nullptr, {false}))
    if (d.severity == Severity::Error) {
      o.category = "invalid graph";
      break;
    }
  for (const auto& d : r.diagnostics)
    if (d.severity == Severity::Error) {
      Diagnostic c = d;
      c.file.clear();
      c.graph.clear();
      o.reason = c.to_string();
      break;
    }
  bool all_ran = true;
  for (size_t i = 0; i < g.nodes.size(); ++i)
    if (g.nodes[i].type != "output" && (i >= r.nodes.size() || !r.nodes[i].ok)) all_ran = false;
  o.executed = o.reason.empty() && all_ran;
  for (size_t i = 0; i < g.nodes.size(); ++i)
    if (g.nodes[i].type == "output") {
      ++o.out.total;
      o.out.executed += i < r.nodes.size() && r.nodes[i].ok;
    }
  if (!o.executed && o.reason.empty()) o.reason = "evaluation failed";
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    if (own && !own->count(g.nodes[i].id)) continue;
    const std::string& t = g.nodes[i].type;
    KindCount* k = t == "pixelprocessor"   ? &o.pp
                   : t == "valueprocessor" ? &o.vp
                   : t == "fxmaps"         ? &o.fx
                                           : nullptr;
    if (!k) continue;
    ++k->total;
    if (i < r.nodes.size() && r.nodes[i].ok) ++k->executed;
  }
  return o;
}

// Runs evaluate_here in a child process: a time limit that can interrupt any node, and a crash
// or an exhausted machine stays a row of the table. The parent never starts a thread pool, so
// forking is safe.
Outcome evaluate_isolated(const Graph& g, const CoverageOptions& opts,
                          const std::vector<FunctionDef>* functions,
                          const std::set<std::string>* own, const ResourceLoader& loader) {
  int fds[2];
  if (pipe(fds) != 0) return evaluate_here(g, opts, functions, own, loader);
  std::fflush(nullptr);
  pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    return evaluate_here(g, opts, functions, own, loader);
  }
  if (pid == 0) {
    close(fds[0]);
    std::string text;
    try {
      text = serialize(evaluate_here(g, opts, functions, own, loader));
    } catch (const std::exception& e) {
      Outcome o;
      o.reason = std::string("internal error: ") + e.what();
      text = serialize(o);
    }
    size_t off = 0;
    while (off < text.size()) {
      ssize_t w = write(fds[1], text.data() + off, text.size() - off);
      if (w <= 0) break;
      off += static_cast<size_t>(w);
    }
    close(fds[1]);
    _exit(0);
  }
  close(fds[1]);
  using clock = std::chrono::steady_clock;
  const auto deadline =
      clock::now() + std::chrono::milliseconds(static_cast<int64_t>(opts.timeout_seconds * 1000));
  std::string text;
  bool timed_out = false;
  char buf[4096];
  for (;;) {
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    pollfd pfd{fds[0], POLLIN, 0};
    int pr = poll(&pfd, 1, static_cast<int>(std::min<int64_t>(left.count(), 1 << 30)));
    if (pr < 0 && errno == EINTR) continue;
    if (pr == 0) {
      timed_out = true;
      break;
    }
    ssize_t n = read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(buf, static_cast<size_t>(n));
  }
  close(fds[0]);
  if (timed_out) kill(pid, SIGKILL);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  Outcome o;
  if (timed_out) {
    char s[64];
    std::snprintf(s, sizeof s, "%g", opts.timeout_seconds);
    o.reason = std::string("timed out after ") + s + " s";
    return o;
  }
  if (!deserialize(text, o)) {
    o = Outcome{};
    o.reason = WIFSIGNALED(status)
                   ? "evaluation crashed (signal " + std::to_string(WTERMSIG(status)) + ")"
                   : "evaluation ended without a result";
  }
  return o;
}

CoverageRow row_of(const std::string& file, const Graph& g, bool prepped, const Outcome& o) {
  CoverageRow r;
  r.file = file;
  r.graph = g.name;
  r.prepped = prepped;
  r.nodes = static_cast<int>(g.nodes.size());
  r.executed = o.executed;
  r.reason = o.executed ? "" : o.reason;
  r.category = o.executed ? "" : (o.category.empty() ? classify(o.reason) : o.category);
  r.pixel_processors = o.pp;
  r.value_processors = o.vp;
  r.fxmaps = o.fx;
  r.outputs = o.out;
  return r;
}

// Node types of `g` that cannot execute (library and atomic types, not local sub-graphs).
void count_missing(const Graph& g, const Catalog& cat,
                   std::map<std::string, std::pair<int, int>>& out) {
  std::set<std::string> seen;
  for (const Node& n : g.nodes) {
    const NodeDef* def = node_def(n, cat);
    std::string name;
    if (!def) {
      name = n.type;
    } else if (n.custom_def) {
      // Custom interfaces of catalog types (an input node with extra parameters) still run.
      const NodeDef& d = *n.custom_def;
      bool library = d.sbs_package.rfind("sbs://", 0) == 0;
      if ((d.kind == NodeKind::Atomic || library || d.kind == NodeKind::Input) &&
          !find_node_impl(d.name))
        name = d.kind == NodeKind::Atomic ? "atomic " + d.sbs_filter : d.name;
    } else if (!find_node_impl(def->name)) {
      name = def->name;
    }
    if (name.empty()) continue;
    auto& [instances, graphs] = out[name];
    ++instances;
    if (seen.insert(name).second) ++graphs;
  }
}

// A local sub-graph instance (same package or a file path), which prep inlines.
bool is_local_sub_graph(const Node& n) {
  if (!n.custom_def || n.custom_def->kind != NodeKind::Library) return false;
  const std::string& p = n.custom_def->sbs_package;
  return p == "?himself" || p.find("://") == std::string::npos;
}

// Counts the processors of `g` (none executed): for a graph that could not run at all.
void count_kinds(const Graph& g, CoverageRow& row) {
  for (const Node& n : g.nodes) {
    if (n.type == "pixelprocessor") ++row.pixel_processors.total;
    if (n.type == "valueprocessor") ++row.value_processors.total;
    if (n.type == "fxmaps") ++row.fxmaps.total;
    if (n.type == "output") ++row.outputs.total;
  }
}

template <class F>
void for_each_fn_node(const Package& pkg, F&& f) {
  auto walk = [&](const FunctionGraph& fn) {
    for (const FnNode& n : fn.nodes) f(n);
  };
  for (const FunctionDef& d : pkg.functions) walk(d.body);
  for (const Graph& g : pkg.graphs)
    for (const Node& n : g.nodes) {
      for (const auto& [name, p] : n.params)
        if (p.function) walk(*p.function);
      if (n.fxmap)
        for (const auto& fx : n.fxmap->nodes)
          for (const auto& [name, fn] : fx.dynamic)
            if (fn) walk(*fn);
    }
}

// Says plainly what a failure needs when that is something the corpus lacks: a compiled
// package without its source, or a function of a package that cannot be found.
void plain_reason(Outcome& o, const Package* pkg, const PackageSearchPath& search) {
  const std::string where = search.empty() ? "no package path set" : "not in the corpus";
  // "compiled dependency, no source found: ../dist/X.sbsar (no X.sbs beside it ...)"
  if (auto at = o.reason.find("compiled dependency, no source found: "); at != std::string::npos) {
    auto end = o.reason.find(" (", at);
    std::string head = o.reason.substr(at, end == std::string::npos ? std::string::npos : end - at);
    o.category = "needs a package";
    o.reason = head + ", " + where;
    return;
  }
  const std::string key = "unknown function '";
  auto at = o.reason.find(key);
  if (at == std::string::npos || !pkg) return;
  auto end = o.reason.find('\'', at + key.size());
  if (end == std::string::npos) return;
  const std::string name = o.reason.substr(at + key.size(), end - at - key.size());
  std::string dep;
  for_each_fn_node(*pkg, [&](const FnNode& n) {
    if (!dep.empty() || n.op != "instance") return;
    auto it = n.data.find("instance");
    auto* path = it == n.data.end() ? nullptr : std::get_if<std::string>(&it->second);
    if (!path || instance_callee_name(*path) != name) return;
    auto q = path->find("?dependency=");
    if (q == std::string::npos) return;
    std::string uid = path->substr(q + 12);
    for (const Dependency& d : pkg->dependencies)
      if (d.uid == uid && d.path != "?himself") dep = d.path;
  });
  if (dep.empty()) return;
  std::string file = fs::path(dep).filename().string();
  o.category = "needs a package";
  o.reason = "needs function '" + name + "' of package " + file + ", " +
             (search.empty() ? where : "not in the corpus (or not readable)") + "; " + o.reason;
}

}  // namespace

CoverageReport run_coverage(const CoverageOptions& opts) {
  CoverageReport report;
  PackageSet set(opts.inputs, opts.package_paths);
  const Catalog& cat = Catalog::builtin();
  PrepLoader loader = set.loader();

  // Prep everything first (cheap), then evaluate, so the progress count is known.
  struct Job {
    std::string file;
    const Graph* graph = nullptr;
    const std::vector<FunctionDef>* functions = nullptr;
    Graph prepared;
    bool prepped = false;
    bool inlined = false;  // raw graph with its local sub-graphs inlined (in `prepared`)
    std::string inline_category, inline_reason;  // why they could not be inlined
    const Package* package = nullptr;
    fs::path path;  // the file, for its bitmaps
  };
  std::vector<Job> jobs;
  for (const CorpusFile& f : set.files()) {
    ++report.files;
    std::string err;
    const PrepPackage* pp = set.load(f.path, err);
    if (!pp) {
      CoverageRow r;
      r.file = f.shown;
      r.category = "unreadable file";
      r.reason = one_line(err);
      report.dropped.push_back(r);
      continue;
    }
    if (pp->package->graphs.empty()) report.without_graphs.push_back(f.shown);
    for (const Graph& g : pp->package->graphs) {
      ++report.graphs;
      count_missing(g, cat, report.missing_types);
      PrepGraphResult pr = prep_graph(*pp, g, loader);
      if (pr.kept) {
        Job j;
        j.file = f.shown;
        j.prepared = std::move(pr.graph);
        j.functions = &pp->package->functions;
        j.prepped = true;
        jobs.push_back(std::move(j));
      } else {
        CoverageRow r;
        r.file = f.shown;
        r.graph = g.name;
        r.nodes = static_cast<int>(g.nodes.size());
        r.category = pr.category;
        r.reason = one_line(pr.reason);
        report.dropped.push_back(r);
      }
      if (opts.raw_graphs) {
        // As read, but with the package's own sub-graphs (and those the package path
        // resolves) inlined, as prep does: an instance of a local graph is not a missing type.
        Job j;
        j.file = f.shown;
        j.graph = &g;
        j.functions = &set.functions_with_dependencies(*pp);
        j.package = pp->package;
        j.path = f.path;
        if (std::any_of(g.nodes.begin(), g.nodes.end(), is_local_sub_graph)) {
          PrepGraphOptions io;
          io.foreign_functions = true;  // evaluated with the dependencies' functions
          // Nested utility graphs multiply: a graph as read may grow past prep's bound (GBT's
          // 64-node Shape_to_RectData test inlines to several thousand nodes); the bound is
          // 8 x max_nodes, and the child's time limit and memory budget still apply.
          io.max_nodes = 4096;
          // As render: an instance that cannot be inlined fails alone, not the whole graph.
          io.keep_uninlinable = true;
          PrepGraphResult ir = inline_sub_graphs(*pp, g, loader, io);
          if (ir.kept) {
            j.prepared = std::move(ir.graph);
            j.inlined = true;
          } else {
            j.inline_category = ir.category;
            j.inline_reason = ir.reason;
          }
        }
        jobs.push_back(std::move(j));
      }
    }
  }
  int k = 0;
  for (Job& j : jobs) {
    const Graph& g = j.prepped || j.inlined ? j.prepared : *j.graph;
    if (opts.progress)
      opts.progress(std::to_string(++k) + "/" + std::to_string(jobs.size()) + " " +
                    (j.prepped ? "prepped " : "as read ") + j.file + ": " + g.name);
    Outcome o;
    if (!j.inline_reason.empty()) {
      o.category = j.inline_category;
      o.reason = one_line(j.inline_reason);
    } else {
      std::set<std::string> own;
      if (j.inlined)
        for (const Node& n : j.graph->nodes) own.insert(n.id);
      ResourceLoader rl;
      if (opts.resource_loader && j.package) rl = opts.resource_loader(j.path, *j.package);
      o = evaluate_isolated(g, opts, j.functions, j.inlined ? &own : nullptr, rl);
    }
    if (!o.executed) plain_reason(o, j.package, set.package_path());
    CoverageRow row = row_of(j.file, g, j.prepped, o);
    // The row describes the graph as read (its node count and processors before inlining).
    if (!j.prepped && j.graph) {
      row.nodes = static_cast<int>(j.graph->nodes.size());
      if (!j.inline_reason.empty()) count_kinds(*j.graph, row);
    }
    (j.prepped ? report.prepped : report.raw).push_back(std::move(row));
  }
  auto by_name = [](const CoverageRow& a, const CoverageRow& b) {
    return std::tie(a.file, a.graph) < std::tie(b.file, b.graph);
  };
  std::stable_sort(report.prepped.begin(), report.prepped.end(), by_name);
  std::stable_sort(report.raw.begin(), report.raw.end(), by_name);
  std::stable_sort(report.dropped.begin(), report.dropped.end(), by_name);
  return report;
}

// ---------------------------------------------------------------------------------------------
// Markdown

namespace {

std::string cell(std::string s, size_t max = 180) {
  s = one_line(std::move(s));
  if (s.size() > max) s = s.substr(0, max - 3) + "...";
  std::string out;
  for (char c : s) {
    if (c == '|')
      out += "\\|";
    else if (c == '`')
      out += "'";
    else
      out += c;
  }
  return out;
}

std::string percent(int a, int b) {
  if (b == 0) return "-";
  char s[32];
  std::snprintf(s, sizeof s, "%.1f%%", 100.0 * a / b);
  return s;
}

int executed_count(const std::vector<CoverageRow>& rows) {
  return static_cast<int>(
      std::count_if(rows.begin(), rows.end(), [](const CoverageRow& r) { return r.executed; }));
}

KindCount sum(const std::vector<CoverageRow>& rows, KindCount CoverageRow::*m) {
  KindCount k;
  for (const auto& r : rows) {
    k.total += (r.*m).total;
    k.executed += (r.*m).executed;
  }
  return k;
}

void reason_table(std::ostringstream& s, const std::vector<CoverageRow>& rows) {
  std::map<std::string, int> by;
  for (const auto& r : rows)
    if (!r.executed) ++by[r.category];
  if (by.empty()) return;
  std::vector<std::pair<std::string, int>> v(by.begin(), by.end());
  std::stable_sort(v.begin(), v.end(), [](auto& a, auto& b) { return a.second > b.second; });
  s << "| first reason | graphs |\n|---|---:|\n";
  for (const auto& [c, n] : v) s << "| " << cell(c) << " | " << n << " |\n";
  s << "\n";
}

// Per file: graphs read, graphs whose outputs all render, output files `render` writes, and
// the reason of each graph that does not render completely.
void file_table(std::ostringstream& s, const CoverageReport& r) {
  struct PerFile {
    int graphs = 0, rendered = 0, outputs = 0, written = 0;
    std::map<std::string, int> by_reason;  // graphs not rendering completely, by first reason
    std::vector<std::string> reasons;
  };
  std::map<std::string, PerFile> files;
  std::set<std::string> categories;
  for (const auto& row : r.raw) {
    PerFile& f = files[row.file];
    ++f.graphs;
    f.outputs += row.outputs.total;
    f.written += row.outputs.executed;
    const bool all = row.outputs.total > 0 && row.outputs.executed == row.outputs.total;
    f.rendered += all;
    if (!all) {
      const std::string category = row.outputs.total == 0 ? "no output node" : row.category;
      ++f.by_reason[category];
      categories.insert(category);
      f.reasons.push_back(row.graph + ": " + (row.outputs.total == 0 ? "no output node; " : "") +
                          row.category + ": " + row.reason);
    }
  }
  for (const auto& d : r.dropped)
    if (d.graph.empty()) files[d.file].reasons.push_back("unreadable: " + d.reason);
  for (const auto& f : r.without_graphs) files[f].reasons.push_back("the file holds no graph");
  int n = 0, some = 0, total_graphs = 0, total_rendered = 0, total_written = 0;
  for (const auto& [name, f] : files) {
    ++n;
    some += f.written > 0;
    total_graphs += f.graphs;
    total_rendered += f.rendered;
    total_written += f.written;
  }
  s << n << " files: " << some << " write output maps (" << total_written << " output files); "
    << total_rendered << " of " << total_graphs << " graphs render every output.\n\n";
  // One column per first reason: how many of the file's graphs it stops.
  s << "| file | graphs | render every output | outputs written |";
  for (const auto& c : categories) s << " " << cell(c) << " |";
  s << " why not |\n|---|---:|---:|---:|";
  for (size_t k = 0; k < categories.size(); ++k) s << "---:|";
  s << "---|\n";
  for (const auto& [name, f] : files) {
    std::string why;
    for (const auto& w : f.reasons) why += (why.empty() ? "" : "; ") + w;
    s << "| " << cell(name, 100) << " | " << f.graphs << " | " << f.rendered << " | " << f.written
      << " / " << f.outputs << " |";
    for (const auto& c : categories) {
      auto it = f.by_reason.find(c);
      s << " " << (it == f.by_reason.end() ? std::string() : std::to_string(it->second)) << " |";
    }
    s << " " << cell(why, 400) << " |\n";
  }
  s << "\n";
}

void graph_table(std::ostringstream& s, const std::vector<CoverageRow>& rows) {
  s << "| file | graph | nodes | executes | first reason |\n|---|---|---:|:---:|---|\n";
  for (const auto& r : rows)
    s << "| " << cell(r.file, 100) << " | " << cell(r.graph, 60) << " | " << r.nodes << " | "
      << (r.executed ? "yes" : "no") << " | "
      << (r.executed ? "" : cell(r.category + ": " + r.reason)) << " |\n";
  s << "\n";
}

}  // namespace

std::string coverage_markdown(const CoverageReport& r, const CoverageOptions& opts) {
  std::ostringstream s;
  const int px = 1 << opts.size_log2;
  const int kept = static_cast<int>(r.prepped.size());
  const int kept_ok = executed_count(r.prepped);
  char limits[160];
  std::snprintf(limits, sizeof limits,
                "%d x %d px, at most %g s and %llu MiB of images alive at once per graph", px, px,
                opts.timeout_seconds, static_cast<unsigned long long>(opts.memory_budget >> 20));
  s << "# Corpus execution\n\n";
  const int unreadable = static_cast<int>(std::count_if(
      r.dropped.begin(), r.dropped.end(), [](const CoverageRow& d) { return d.graph.empty(); }));
  s << "Generated by `scripts/coverage.sh` (`multimat coverage`); do not edit. " << r.files
    << " files";
  if (unreadable) s << " (" << unreadable << " not readable)";
  s << ", " << r.graphs << " graphs. Every graph `multimat prep` keeps is executed (" << limits
    << ")";
  if (opts.raw_graphs) s << ", and so is every graph as read, unprepped";
  s << ". A graph executes when every node runs without an error. Graphs as read have their "
       "local sub-graphs inlined, as `render` does (an instance that cannot be inlined stays, and "
       "fails alone), and load their bitmaps as `render` does.";
  if (opts.package_paths.empty()) {
    s << " No package path is set: dependencies on compiled packages (.sbsar) do not resolve.";
  } else {
    s << " Package path: ";
    for (size_t i = 0; i < opts.package_paths.size(); ++i) {
      // The folder's own name only: the page does not depend on where the corpus lives.
      fs::path p = fs::absolute(opts.package_paths[i]).lexically_normal();
      if (p.filename().empty()) p = p.parent_path();
      s << (i ? ", " : "") << "'" << p.filename().string() << "'";
    }
    std::error_code ec;
    bool root = opts.package_paths.size() == 1 && opts.inputs.size() == 1 &&
                fs::equivalent(opts.package_paths[0], opts.inputs[0], ec);
    if (root) s << " (the corpus root)";
    s << ": a dependency on a compiled X.sbsar, or on a missing X.sbs, resolves to the X.sbs "
         "found there; what still needs a package reads \"needs ... not in the corpus\".";
  }
  s << "\n\n";

  s << "## Summary\n\n| graphs | count | execute | share |\n|---|---:|---:|---:|\n";
  s << "| kept by prep | " << kept << " | " << kept_ok << " | " << percent(kept_ok, kept) << " |\n";
  if (opts.raw_graphs) {
    const int raw = static_cast<int>(r.raw.size()), raw_ok = executed_count(r.raw);
    s << "| all graphs, as read | " << raw << " | " << raw_ok << " | " << percent(raw_ok, raw)
      << " |\n";
  }
  s << "\nPrep keeps " << kept << " of " << r.graphs << " graphs (" << percent(kept, r.graphs)
    << "); " << kept_ok << " of them execute completely (" << percent(kept_ok, kept)
    << " after prep, " << percent(kept_ok, r.graphs) << " of all graphs).\n\n";

  s << "### First reasons, graphs kept by prep\n\n";
  reason_table(s, r.prepped);
  if (opts.raw_graphs) {
    s << "### First reasons, all graphs as read\n\n";
    reason_table(s, r.raw);
  }

  s << "## Function-graph nodes\n\nInstances, and how many of them executed.\n\n";
  s << "| node | kept by prep | all graphs, as read |\n|---|---:|---:|\n";
  auto kinds = [&](const char* name, KindCount CoverageRow::*m) {
    KindCount a = sum(r.prepped, m), b = sum(r.raw, m);
    s << "| " << name << " | " << a.executed << " / " << a.total << " | ";
    if (opts.raw_graphs)
      s << b.executed << " / " << b.total;
    else
      s << "-";
    s << " |\n";
  };
  kinds("pixel processor", &CoverageRow::pixel_processors);
  kinds("value processor", &CoverageRow::value_processors);
  kinds("FX-map", &CoverageRow::fxmaps);
  s << "\n";

  s << "## Missing node types\n\nNode types that cannot execute (not in the catalog, or without "
       "an implementation), by instances over every graph read; instances of a package's own "
       "sub-graphs are not counted (prep inlines them).\n\n";
  if (r.missing_types.empty()) {
    s << "None.\n\n";
  } else {
    std::vector<std::pair<std::string, std::pair<int, int>>> v(r.missing_types.begin(),
                                                               r.missing_types.end());
    std::stable_sort(v.begin(), v.end(),
                     [](auto& a, auto& b) { return a.second.first > b.second.first; });
    s << "| node type | instances | graphs |\n|---|---:|---:|\n";
    for (const auto& [t, c] : v)
      s << "| " << cell(t, 120) << " | " << c.first << " | " << c.second << " |\n";
    s << "\n";
  }

  if (opts.raw_graphs) {
    s << "## Files, as `multimat render` writes them\n\n";
    file_table(s, r);
  }
  s << "## Graphs kept by prep\n\n";
  graph_table(s, r.prepped);
  if (opts.raw_graphs) {
    s << "## All graphs, as read\n\n";
    graph_table(s, r.raw);
  }
  s << "## Dropped by prep\n\n";
  std::map<std::string, int> dropped;
  for (const auto& d : r.dropped) ++dropped[d.category];
  if (dropped.empty()) {
    s << "None.\n\n";
  } else {
    s << "| reason | graphs |\n|---|---:|\n";
    for (const auto& [c, n] : dropped) s << "| " << cell(c) << " | " << n << " |\n";
    s << "\n";
  }
  return s.str();
}

}  // namespace mm
