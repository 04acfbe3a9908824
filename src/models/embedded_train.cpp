// Training of the embedded model: counting features of graphs (docs/embedded_model.md), the
// model file, and reading the training inputs.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "compact/compact.h"
#include "core/diagnostic.h"
#include "core/file_util.h"
#include "dataset/prep.h"
#include "engine/engine.h"
#include "models/embedded.h"
#include "models/embedded_features.h"
#include "render/pbr.h"

namespace mm {

namespace fs = std::filesystem;
using namespace embedded;

int64_t EmbeddedStats::count(const std::string& table, const std::string& context,
                             const std::string& outcome) const {
  const auto* r = row(table, context);
  if (!r) return 0;
  auto it = r->find(outcome);
  return it == r->end() ? 0 : it->second;
}

const std::map<std::string, int64_t>* EmbeddedStats::row(const std::string& table,
                                                         const std::string& context) const {
  auto t = tables.find(table);
  if (t == tables.end()) return nullptr;
  auto r = t->second.find(context);
  return r == t->second.end() ? nullptr : &r->second;
}

namespace {

void add(EmbeddedStats& s, const std::string& table, const std::string& ctx,
         const std::string& outcome) {
  ++s.tables[table][ctx][outcome];
}

// Records the context features of connecting source `j` (sequence so far `seq`, new node at
// index `i`) into the tables prefixed `pre` ("" for node inputs, "o" for output feeders).
void add_connection(EmbeddedStats& s, const std::vector<SeqNode>& seq, int i, int j,
                    const std::string& pre) {
  add(s, pre + "dist", "", distance_bucket(i - j));
  add(s, pre + "open", "", seq[j].consumed ? "used" : "open");
}

}  // namespace

void train_on_graph(EmbeddedStats& stats, const Graph& g, const std::string& source,
                    const Catalog& catalog) {
  GraphTypes types = infer_types(g, catalog);
  std::vector<SeqNode> full = make_sequence(g, catalog, &types);
  std::vector<SeqNode> seq;
  std::map<std::string, int> index;
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const Node& n = g.nodes[i];
    SeqNode cur = full[i];
    cur.consumed = false;
    StepKeys k = step_keys(seq);
    std::string tok = cur.output ? kOutputToken : cur.type;
    add(stats, "type3", k.k3, tok);
    add(stats, "type2", k.k2, tok);
    add(stats, "type1", k.k1, tok);
    add(stats, "type0", "", tok);
    auto source_of = [&](const Connection& c, int& j, int& out) {
      auto it = index.find(c.node);
      if (it == index.end()) return false;
      j = it->second;
      out = 0;
      if (!c.output.empty()) {
        auto& names = seq[j].out_names;
        auto o = std::find(names.begin(), names.end(), c.output);
        out = o == names.end() ? 0 : static_cast<int>(o - names.begin());
      }
      return true;
    };
    if (cur.output) {
      if (!cur.usage.empty()) {
        add(stats, "usage", usage_key(seq), cur.usage);
        add(stats, "usage0", "", cur.usage);
      }
      auto in = n.inputs.find("inputNodeOutput");
      int j = 0, out = 0;
      if (in != n.inputs.end() && source_of(in->second, j, out)) {
        add(stats, "feed", cur.usage.empty() ? "-" : cur.usage, seq[j].type);
        add_connection(stats, seq, static_cast<int>(i), j, "o");
        ++stats.connections;
      }
    } else if (cur.def) {
      const NodeDef& d = *cur.def;
      std::set<int> used;
      for (const PortDef& p : d.inputs) {
        const std::string slot_ctx = cur.type + "|" + p.name;
        auto in = n.inputs.find(p.name);
        int j = 0, out = 0;
        bool connected = in != n.inputs.end() && source_of(in->second, j, out);
        add(stats, "slot", slot_ctx, connected ? "1" : "0");
        if (!connected) continue;
        ++stats.connections;
        if (!used.empty()) add(stats, "dup", "", used.count(j) ? "same" : "other");
        used.insert(j);
        add(stats, "src3", slot_ctx, seq[j].type);
        add(stats, "src2", port_key(p.type), seq[j].type);
        add(stats, "src0", "", seq[j].type);
        add_connection(stats, seq, static_cast<int>(i), j, "");
        if (p.type == PortType::Gray || p.type == PortType::Color) {
          bool want = p.type == PortType::Color;
          bool have = out < static_cast<int>(seq[j].color.size()) && seq[j].color[out];
          add(stats, "match", port_key(p.type), want == have ? "match" : "mismatch");
        }
        if (seq[j].out_names.size() > 1) add(stats, "srcout", seq[j].type, seq[j].out_names[out]);
      }
      for (const ParamDef& p : d.params) {
        const std::string ctx = cur.type + "|" + p.name;
        std::string text = param_text(n, p.name, catalog);
        add(stats, "pset", ctx, text.empty() ? "0" : "1");
        if (text.empty()) continue;
        add(stats, "pval", ctx, text);
        ++stats.params;
      }
    }
    for (const auto& [slot, c] : n.inputs) {
      auto it = index.find(c.node);
      if (it != index.end()) seq[it->second].consumed = true;
    }
    index.emplace(n.id, static_cast<int>(i));
    seq.push_back(std::move(cur));
    ++stats.nodes;
  }
  StepKeys k = step_keys(seq);
  add(stats, "type3", k.k3, kEndOfGraph);
  add(stats, "type2", k.k2, kEndOfGraph);
  add(stats, "type1", k.k1, kEndOfGraph);
  add(stats, "type0", "", kEndOfGraph);
  ++stats.graphs;
  stats.sources.push_back(source);
  std::sort(stats.sources.begin(), stats.sources.end());
}

void train_looks(EmbeddedStats& stats, const Graph& g, const Catalog& catalog) {
  EvalOptions eo;
  eo.size_log2 = Int2{6, 6};  // kLookSize
  static_assert(kLookSize == 64);
  Engine engine(catalog);
  EvalResult r;
  try {
    r = engine.evaluate(g, eo);
  } catch (const UserError&) {
    return;  // a graph that does not execute teaches no looks
  }
  const MaterialMaps maps = maps_from_outputs(g, r);
  if (!maps.base_color) return;
  RenderOptions ro;
  ro.scene = Scene::Capture;
  ro.size = kLookSize;
  ro.supersample = 1;
  const TextureFeatures target = texture_features(render_material(maps, ro), kLookSize);
  // The preview before node i: the previous node's first output (an empty graph: flat grey).
  const TextureFeatures* preview = &empty_preview_features();
  TextureFeatures last;
  for (size_t i = 0; i <= g.nodes.size(); ++i) {
    std::string tok;
    if (i == g.nodes.size()) {
      tok = kEndOfGraph;
    } else {
      const NodeDef* d = catalog.find(g.nodes[i].type);
      tok = d && d->kind == NodeKind::Output ? kOutputToken : (d ? g.nodes[i].type : kUnknownToken);
    }
    add(stats, kLookTable, look_code(target, *preview), tok);
    if (i < g.nodes.size() && i < r.nodes.size() && r.nodes[i].ok && !r.nodes[i].outputs.empty() &&
        r.nodes[i].outputs[0]) {
      last = texture_features(*r.nodes[i].outputs[0], kLookSize);
      preview = &last;
    }
  }
}

// ---- model file ----

static constexpr const char* kFormatName = "multimat-embedded-model";

std::string embedded_stats_to_json(const EmbeddedStats& s) {
  nlohmann::ordered_json j;
  j["format"] = kFormatName;
  j["version"] = EmbeddedStats::kFormatVersion;
  j["totals"] = {{"graphs", s.graphs},
                 {"nodes", s.nodes},
                 {"connections", s.connections},
                 {"params", s.params}};
  j["sources"] = s.sources;
  nlohmann::ordered_json tables = nlohmann::ordered_json::object();
  for (const auto& [name, table] : s.tables) {
    nlohmann::ordered_json t = nlohmann::ordered_json::object();
    for (const auto& [ctx, row] : table) {
      nlohmann::ordered_json r = nlohmann::ordered_json::object();
      for (const auto& [outcome, c] : row) r[outcome] = c;
      t[ctx] = std::move(r);
    }
    tables[name] = std::move(t);
  }
  j["tables"] = std::move(tables);
  return j.dump() + "\n";
}

EmbeddedStats embedded_stats_from_json(std::string_view text, const std::string& file) {
  auto fail = [&](const std::string& msg) -> UserError {
    Diagnostic d;
    d.file = file;
    d.message = "not a usable embedded model file: " + msg;
    return UserError(d);
  };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw fail(std::string("invalid JSON (") + e.what() + ")");
  }
  if (!j.is_object() || j.value("format", std::string()) != kFormatName)
    throw fail(std::string("missing \"format\": \"") + kFormatName + "\"");
  if (!j.contains("version") || !j["version"].is_number_integer() ||
      j["version"].get<int>() != EmbeddedStats::kFormatVersion)
    throw fail("unsupported version (this multimat reads version " +
               std::to_string(EmbeddedStats::kFormatVersion) + ")");
  EmbeddedStats s;
  try {
    const auto& t = j.at("totals");
    s.graphs = t.at("graphs").get<int64_t>();
    s.nodes = t.at("nodes").get<int64_t>();
    s.connections = t.at("connections").get<int64_t>();
    s.params = t.at("params").get<int64_t>();
    s.sources = j.at("sources").get<std::vector<std::string>>();
    for (const auto& [name, table] : j.at("tables").items()) {
      if (!table.is_object()) throw fail("table '" + name + "' is not an object");
      CountTable& ct = s.tables[name];
      for (const auto& [ctx, row] : table.items()) {
        if (!row.is_object()) throw fail("table '" + name + "' row '" + ctx + "' is not an object");
        auto& r = ct[ctx];
        for (const auto& [outcome, c] : row.items()) {
          if (!c.is_number_integer() || c.get<int64_t>() < 0)
            throw fail("table '" + name + "' row '" + ctx + "': count of '" + outcome +
                       "' is not a non-negative integer");
          r[outcome] = c.get<int64_t>();
        }
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw fail(std::string("bad structure (") + e.what() + ")");
  }
  for (const char* need : {"type0", "type1", "type2", "type3"})
    if (!s.tables.count(need)) throw fail(std::string("table '") + need + "' is missing");
  return s;
}

// ---- training inputs ----

std::vector<std::string> read_held_out_names(const fs::path& split_file) {
  std::string text = read_file(split_file);
  YAML::Node y;
  try {
    y = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    Diagnostic d;
    d.file = split_file.string();
    d.message = std::string("cannot read the split file: ") + e.what();
    throw UserError(d);
  }
  // Accepts {held_out: [...]} (also "heldout", "test", "held-out"), entries as names, paths or
  // maps with a name/file/graph field.
  std::vector<std::string> names;
  auto add_entry = [&](const YAML::Node& e) {
    auto add_name = [&](const std::string& s) {
      if (s.empty()) return;
      names.push_back(s);
      fs::path p(s);
      if (p.has_stem() && p.stem().string() != s) names.push_back(p.stem().string());
    };
    if (e.IsScalar()) add_name(e.as<std::string>());
    if (e.IsMap())
      for (const char* k : {"name", "file", "graph", "material"})
        if (e[k] && e[k].IsScalar()) add_name(e[k].as<std::string>());
  };
  bool found = false;
  if (y.IsMap()) {
    for (const char* key : {"held_out", "heldout", "held-out", "test", "holdout"}) {
      YAML::Node list = y[key];
      if (!list) continue;
      found = true;
      if (list.IsSequence())
        for (const auto& e : list) add_entry(e);
      else if (list.IsMap())
        for (const auto& kv : list) names.push_back(kv.first.as<std::string>());
    }
  }
  if (!found) {
    Diagnostic d;
    d.file = split_file.string();
    d.message = "the split file lists no held-out materials (expected a key 'held_out')";
    throw UserError(d);
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

namespace {

bool is_graph_file(const fs::path& p) {
  std::string e = p.extension().string();
  return e == ".yaml" || e == ".yml" || e == ".sbs";
}

bool is_held_out(const fs::path& file, const std::string& graph_name,
                 const std::set<std::string>& held) {
  return held.count(file.stem().string()) || held.count(file.filename().string()) ||
         (!graph_name.empty() && held.count(graph_name));
}

}  // namespace

TrainReport train_embedded_model(const TrainOptions& opts, const Catalog& catalog) {
  TrainReport report;
  std::set<std::string> held;
  if (!opts.exclude_split.empty()) {
    if (!fs::is_regular_file(opts.exclude_split)) {
      Diagnostic d;
      d.file = opts.exclude_split.string();
      d.message = "split file not found";
      throw UserError(d);
    }
    for (auto& n : read_held_out_names(opts.exclude_split)) held.insert(n);
  }
  // Files in a deterministic order: inputs as given, folders sorted recursively.
  std::vector<std::pair<fs::path, bool>> files;  // (file, named explicitly)
  for (const fs::path& in : opts.inputs) {
    std::error_code ec;
    if (fs::is_directory(in, ec)) {
      std::vector<fs::path> found;
      for (auto it = fs::recursive_directory_iterator(in, ec);
           !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
        if (it->is_regular_file() && is_graph_file(it->path())) found.push_back(it->path());
      std::sort(found.begin(), found.end());
      for (auto& f : found) files.emplace_back(f, false);
    } else if (fs::is_regular_file(in, ec)) {
      files.emplace_back(in, true);
    } else {
      Diagnostic d;
      d.file = in.string();
      d.message = "training input not found";
      throw UserError(d);
    }
  }
  auto train_graph = [&](const fs::path& file, const Graph& g, bool explicit_file) {
    std::string source = file.filename().string() + "#" + g.name;
    if (is_held_out(file, g.name, held)) {
      if (explicit_file) {
        Diagnostic d;
        d.file = file.string();
        d.graph = g.name;
        d.message = "is a held-out material (listed in " + opts.exclude_split.string() +
                    "); it must not be used for training";
        throw UserError(d);
      }
      report.held_out_skipped.push_back(source);
      return;
    }
    int outputs = 0;
    for (const Node& n : g.nodes) outputs += n.type == "output";
    if (outputs == 0) {
      report.skipped.push_back(file.string() + ": graph " + g.name + ": no output node");
      return;
    }
    train_on_graph(report.stats, g, source, catalog);
    if (opts.looks) train_looks(report.stats, g, catalog);
  };
  for (const auto& [file, explicit_file] : files) {
    if (is_held_out(file, "", held) && explicit_file) train_graph(file, Graph{}, true);
    std::string ext = file.extension().string();
    if (ext == ".sbs") {
      // Prepared exactly as `multimat prep` does (PBR outputs kept, sub-graphs inlined).
      fs::path tmp = fs::temp_directory_path() /
                     ("mm_train_" + std::to_string(std::hash<std::string>{}(file.string())) + "_" +
                      std::to_string(reinterpret_cast<uintptr_t>(&report)));
      PrepOptions po;
      po.inputs = {file};
      po.out_dir = tmp;
      po.graph.catalog = &catalog;
      try {
        PrepReport pr = run_prep(po);
        for (const PrepEntry& e : pr.entries) {
          if (!e.kept) {
            report.skipped.push_back(file.string() + ": " +
                                     (e.graph.empty() ? "" : e.graph + ": ") + e.category);
            continue;
          }
          Graph g = read_compact_graph(read_file(tmp / e.output_file), catalog,
                                       (tmp / e.output_file).string());
          train_graph(file, g, explicit_file);
        }
      } catch (const UserError& e) {
        std::error_code ec;
        fs::remove_all(tmp, ec);
        if (explicit_file) throw;
        report.skipped.push_back(file.string() + ": " + e.what());
        continue;
      }
      std::error_code ec;
      fs::remove_all(tmp, ec);
      continue;
    }
    std::string text = read_file(file);
    // YAML files in the data folders that are not graphs (split lists, reports) are skipped.
    if (text.find("graph:") == std::string::npos) {
      if (explicit_file) {
        Diagnostic d;
        d.file = file.string();
        d.message = "not a CompactSBS graph (no 'graph:' key)";
        throw UserError(d);
      }
      report.skipped.push_back(file.string() + ": not a graph");
      continue;
    }
    try {
      Package p = read_compact_package(text, catalog, file.string());
      for (const Graph& g : p.graphs) train_graph(file, g, explicit_file);
    } catch (const UserError& e) {
      if (explicit_file) throw;
      report.skipped.push_back(file.string() + ": " + e.what());
    }
  }
  if (report.stats.graphs == 0) {
    Diagnostic d;
    d.message = "no training graph found in the inputs";
    throw UserError(d);
  }
  return report;
}

std::string embedded_stats_summary(const EmbeddedStats& s) {
  std::ostringstream o;
  o << "graphs " << s.graphs << ", nodes " << s.nodes << ", connections " << s.connections
    << ", parameter values " << s.params << "\n";
  auto top = [&](const std::string& table, const std::string& ctx, int k) {
    const auto* r = s.row(table, ctx);
    std::vector<std::pair<int64_t, std::string>> v;
    if (r)
      for (const auto& [name, c] : *r) v.emplace_back(-c, name);
    std::sort(v.begin(), v.end());
    std::string out;
    for (int i = 0; i < k && i < static_cast<int>(v.size()); ++i)
      out += (i ? ", " : "") + v[i].second + " " + std::to_string(-v[i].first);
    return out;
  };
  const auto* types = s.row("type0", "");
  o << "node types seen: " << (types ? types->size() : 0)
    << " (most frequent: " << top("type0", "", 8) << ")\n";
  for (const char* u : kPbrUsages) o << "feeders of " << u << ": " << top("feed", u, 4) << "\n";
  int64_t rows = 0, cells = 0;
  for (const auto& [name, t] : s.tables) {
    rows += t.size();
    for (const auto& [c, r] : t) cells += r.size();
  }
  o << "tables " << s.tables.size() << ", contexts " << rows << ", counts " << cells << "\n";
  return o.str();
}

}  // namespace mm
