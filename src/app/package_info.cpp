#include "app/package_info.h"

#include <algorithm>
#include <cctype>
#include <sstream>

#include "compact/compact.h"
#include "core/file_util.h"
#include "sbs/sbs_reader.h"
#include "sbs/sbs_writer.h"

namespace mm {
namespace {

// First difference between two graphs (GUI layout is not part of Graph equality).
std::string graph_diff(const Graph& a, const Graph& b) {
  if (a.name != b.name) return "name differs";
  if (a.doc != b.doc) return "description differs";
  if (a.params != b.params) return "exposed parameters differ";
  if (a.base_params != b.base_params) return "base parameters differ";
  if (a.nodes.size() != b.nodes.size()) return "node count differs";
  for (size_t i = 0; i < a.nodes.size(); ++i)
    if (!(a.nodes[i] == b.nodes[i])) return "node " + a.nodes[i].id + " differs";
  return "differs";
}

int count_functions(const Graph& g) {
  int n = 0;
  for (const auto& node : g.nodes) {
    for (const auto& [name, p] : node.params) n += p.function ? 1 : 0;
    if (node.fxmap)
      for (const auto& f : node.fxmap->nodes) n += static_cast<int>(f.dynamic.size());
  }
  for (const auto& [name, p] : g.base_params) n += p.function ? 1 : 0;
  return n;
}

// CompactSBS writes nodes in topological order; node order carries no meaning.
Graph nodes_by_id(Graph g) {
  std::sort(g.nodes.begin(), g.nodes.end(),
            [](const Node& a, const Node& b) { return a.id < b.id; });
  return g;
}

void compact_round_trip(const Graph& g, const std::string& file, SbsGraphInfo& gi) {
  try {
    std::string text = write_compact_graph(g);
    gi.compact_bytes = text.size();
    gi.compact_tokens = simple_token_count(text);
    Graph back = nodes_by_id(read_compact_graph(text, Catalog::builtin(), file + " (CompactSBS)"));
    Graph src = nodes_by_id(g);
    if (back == src)
      gi.compact_round_trip = true;
    else
      gi.compact_error = graph_diff(src, back);
  } catch (const UserError& e) {
    gi.compact_error = e.diagnostic().to_string();
  }
}

std::string percent(double x) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(1);
  os << 100.0 * x << "%";
  return os.str();
}

std::string one_line(std::string s) {
  for (auto& c : s)
    if (c == '\n' || c == '|') c = ' ';
  return s;
}

}  // namespace

size_t simple_token_count(std::string_view text) {
  size_t n = 0;
  bool in_word = false;
  for (unsigned char c : text) {
    bool word = std::isalnum(c) || c == '_' || c >= 0x80;
    if (word) {
      n += !in_word;
      in_word = true;
      continue;
    }
    in_word = false;
    n += !std::isspace(c);
  }
  return n;
}

SbsFileInfo sbs_file_info(const std::filesystem::path& file, const std::string& display_name,
                          const PackageSearchPath* search) {
  SbsFileInfo info;
  info.file = display_name.empty() ? file.string() : display_name;
  Package pkg;
  try {
    pkg = read_sbs_file(file);
    info.read_ok = true;
  } catch (const UserError& e) {
    info.error = e.diagnostic().to_string();
    if (!display_name.empty()) {
      auto pos = info.error.find(file.string());
      if (pos != std::string::npos) info.error.replace(pos, file.string().size(), display_name);
    }
    return info;
  }
  info.format_version = pkg.format_version;
  try {
    std::string xml = read_file(file);
    info.sbs_bytes = xml.size();
    info.sbs_tokens = simple_token_count(xml);
  } catch (const UserError&) {
    // Read a moment ago; sizes stay 0 if the file vanished since.
  }
  for (const auto& d : pkg.dependencies) {
    info.dependencies.push_back(d.path);
    if (d.path == "?himself" || d.path.find("://") != std::string::npos) continue;
    // Where it resolves (a look at the file system; the dependency is not read).
    const PackageSearchPath none;
    std::string err;
    std::filesystem::path r;
    try {
      r = (search ? *search : none).resolve(file.parent_path(), d.path, err);
    } catch (const UserError& e) {
      err = e.diagnostic().message;
    }
    info.resolved.emplace_back(d.path, r.empty() ? "not found: " + err : r.string());
  }
  info.functions = static_cast<int>(pkg.functions.size());
  info.resources = static_cast<int>(pkg.resources.size());
  std::string rt_error;
  Package back;
  try {
    back = read_sbs(write_sbs(pkg), info.file + " (rewritten)");
  } catch (const UserError& e) {
    rt_error = e.diagnostic().to_string();
  }
  const Catalog& cat = Catalog::builtin();
  for (size_t i = 0; i < pkg.graphs.size(); ++i) {
    const Graph& g = pkg.graphs[i];
    SbsGraphInfo gi;
    gi.name = g.name;
    gi.nodes = static_cast<int>(g.nodes.size());
    gi.functions = count_functions(g);
    for (const auto& n : g.nodes) {
      const NodeDef* def = node_def(n, cat);
      std::string kind = def ? std::string(node_kind_name(def->kind)) : "unknown";
      if (n.custom_def) {
        kind = "custom " + kind;
        ++gi.unknown[n.type];
      }
      ++gi.by_kind[kind];
      if (n.fxmap) ++gi.fxmaps;
    }
    if (!rt_error.empty()) {
      gi.round_trip_error = rt_error;
    } else if (i >= back.graphs.size()) {
      gi.round_trip_error = "graph missing after the round trip";
    } else if (back.graphs[i] == g) {
      gi.round_trip = true;
    } else {
      gi.round_trip_error = graph_diff(g, back.graphs[i]);
    }
    compact_round_trip(g, info.file, gi);
    info.graphs.push_back(std::move(gi));
  }
  return info;
}

std::string format_sbs_info(const SbsFileInfo& info) {
  std::ostringstream os;
  os << info.file << ": format " << (info.format_version.empty() ? "?" : info.format_version)
     << "\n";
  if (!info.read_ok) {
    os << "  not readable: " << info.error << "\n";
    return os.str();
  }
  os << "  dependencies (" << info.dependencies.size() << "):";
  for (const auto& d : info.dependencies) os << " " << d;
  for (const auto& [d, r] : info.resolved) os << "\n    " << d << " -> " << r;
  os << "\n  functions: " << info.functions << ", resources: " << info.resources << "\n";
  for (const auto& g : info.graphs) {
    os << "  graph " << g.name << ": " << g.nodes << " nodes (";
    bool first = true;
    for (const auto& [k, n] : g.by_kind) {
      os << (first ? "" : ", ") << n << " " << k;
      first = false;
    }
    os << "), " << g.functions << " function graphs, " << g.fxmaps << " FX-maps, round trip "
       << (g.round_trip ? "ok" : "FAILED: " + g.round_trip_error) << ", CompactSBS round trip "
       << (g.compact_round_trip ? "ok" : "FAILED: " + g.compact_error);
    if (g.compact_bytes)
      os << " (" << g.compact_bytes << " bytes, " << g.compact_tokens << " tokens; the .sbs "
         << info.sbs_bytes << " bytes, " << info.sbs_tokens << " tokens)";
    os << "\n";
    if (!g.unknown.empty()) {
      os << "    not in the catalog:";
      for (const auto& [t, n] : g.unknown)
        os << " " << t << (n > 1 ? " x" + std::to_string(n) : "");
      os << "\n";
    }
  }
  return os.str();
}

std::string sbs_corpus_markdown(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".sbs") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::ostringstream os, rows;
  int n_read = 0, n_graphs = 0, n_rt = 0, n_nodes = 0, n_compact = 0;
  // Per-graph means: sizes, and the reduction 1 - CompactSBS / .sbs of the graph's package.
  double sum_sbs_bytes = 0, sum_sbs_tokens = 0, sum_c_bytes = 0, sum_c_tokens = 0;
  double sum_red_bytes = 0, sum_red_tokens = 0;
  int n_sized = 0;
  std::map<std::string, int> kinds, unknown;
  for (const auto& f : files) {
    std::string rel = fs::relative(f, dir).generic_string();
    SbsFileInfo info = sbs_file_info(f, rel);
    n_read += info.read_ok;
    std::string read = info.read_ok ? "ok" : "FAILED: " + one_line(info.error);
    rows << "| `" << rel << "` | " << info.format_version << " | " << read << " | | | | | | |\n";
    for (const auto& g : info.graphs) {
      ++n_graphs;
      n_rt += g.round_trip;
      n_compact += g.compact_round_trip;
      if (g.compact_bytes && info.sbs_bytes && info.sbs_tokens) {
        ++n_sized;
        sum_sbs_bytes += double(info.sbs_bytes);
        sum_sbs_tokens += double(info.sbs_tokens);
        sum_c_bytes += double(g.compact_bytes);
        sum_c_tokens += double(g.compact_tokens);
        sum_red_bytes += 1.0 - double(g.compact_bytes) / double(info.sbs_bytes);
        sum_red_tokens += 1.0 - double(g.compact_tokens) / double(info.sbs_tokens);
      }
      n_nodes += g.nodes;
      std::string k, u;
      for (const auto& [kind, n] : g.by_kind) {
        k += (k.empty() ? "" : ", ") + std::to_string(n) + " " + kind;
        kinds[kind] += n;
      }
      for (const auto& [t, n] : g.unknown) {
        u += (u.empty() ? "" : ", ") + ("`" + t + "`") + (n > 1 ? " ×" + std::to_string(n) : "");
        unknown[t] += n;
      }
      rows << "| | | | " << one_line(g.name) << " | " << g.nodes << " | " << k << " | "
           << (u.empty() ? "—" : one_line(u)) << " | "
           << (g.round_trip ? "ok" : "FAILED: " + one_line(g.round_trip_error)) << " | "
           << (g.compact_round_trip ? "ok" : "FAILED: " + one_line(g.compact_error)) << " |\n";
    }
  }
  os << "# .sbs corpus coverage\n\n"
     << "Generated by `multimat info " << dir.generic_string() << "` over its " << files.size()
     << " packages; do not edit by hand.\n\n"
     << "- files read: " << n_read << " / " << files.size()
     << " (dependencies and bitmaps are references: reading a package never opens them)\n"
     << "- graphs: " << n_graphs << ", nodes: " << n_nodes << "\n"
     << "- graphs identical after IR -> .sbs -> IR: " << n_rt << " / " << n_graphs << "\n"
     << "- graphs identical after IR -> CompactSBS -> IR (node order aside): " << n_compact << " / "
     << n_graphs << "\n";
  if (n_sized) {
    double k = 1.0 / n_sized;
    os << "- CompactSBS size, mean over " << n_sized
       << " graphs: " << static_cast<long long>(sum_c_bytes * k + 0.5) << " bytes and "
       << static_cast<long long>(sum_c_tokens * k + 0.5) << " tokens, against "
       << static_cast<long long>(sum_sbs_bytes * k + 0.5) << " bytes and "
       << static_cast<long long>(sum_sbs_tokens * k + 0.5)
       << " tokens for the .sbs XML of the graph's package; mean reduction "
       << percent(sum_red_bytes * k) << " in bytes, " << percent(sum_red_tokens * k)
       << " in tokens (tokens: runs of letters, digits and '_', and each punctuation "
          "character)\n";
  }
  os << "- nodes by kind:";
  for (const auto& [k, n] : kinds) os << " " << n << " " << k << ";";
  os << "\n- distinct node types not in the catalog (kept as custom nodes): " << unknown.size()
     << "\n\n"
     << "| file | format | read | graph | nodes | nodes by kind | not in the catalog | round trip "
        "| CompactSBS round trip |\n"
     << "|---|---|---|---|---|---|---|---|---|\n"
     << rows.str();
  return os.str();
}

}  // namespace mm
