#include "synth/search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>

#include "compact/compact.h"
#include "core/hash.h"
#include "eval/image_distance.h"
#include "graph/validate.h"
#include "render/pbr.h"
#include "render/preview.h"
#include "synth/prompt.h"
#include "synth/repair.h"

namespace mm {

const std::vector<std::string>& required_pbr_usages() {
  static const std::vector<std::string> u = {"baseColor", "normal", "roughness", "metallic",
                                             "height"};
  return u;
}

namespace {

std::string usage_of(const Node& n) {
  auto it = n.params.find("usage");
  if (it == n.params.end()) return {};
  const auto* s = std::get_if<std::string>(&it->second.value);
  return s ? canonical_usage(*s) : std::string{};
}

}  // namespace

std::vector<std::string> missing_pbr_usages(const Graph& g, const Catalog&) {
  std::set<std::string> have;
  for (const auto& n : g.nodes)
    if (n.type == "output") have.insert(usage_of(n));
  std::vector<std::string> out;
  for (const auto& u : required_pbr_usages())
    if (!have.count(u)) out.push_back(u);
  return out;
}

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string trim(std::string_view s) {
  size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  size_t e = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(b, e - b + 1));
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// One graph prefix the search visits.
struct State {
  int id = 0;
  Graph graph;
  std::vector<NodeState> nodes;  // per graph node
  std::vector<ImagePtr> images;  // first output per graph node
  std::vector<int> group_start;  // graph index where each generated node's group begins
  std::vector<int> chain{0};     // state id after k generated nodes (chain[0] = 0)
  int calls = 0;                 // model calls at this step that yielded nothing
  int bt_i = 0;                  // backtracks since the graph last grew past max_groups
  int max_groups = 0;
  double distance = std::numeric_limits<double>::infinity();

  int groups() const { return static_cast<int>(group_start.size()); }
};

enum class Outcome { Accepted, Rejected, End, EndRejected };

struct Attempt {
  Outcome outcome = Outcome::Rejected;
  std::string error;
  RepairResult repair;
  std::string node_text;
  int executed = -1;
  double seconds = 0;
};

class Search {
 public:
  Search(Model& model, const SearchOptions& o, Engine& engine, const Catalog& cat)
      : model_(model), o_(o), engine_(engine), cat_(cat), t0_(Clock::now()) {
    if (o.max_nodes < 1) throw UserError("", "max_nodes", "the node limit must be at least 1");
    if (o.candidates < 1) throw UserError("", "candidates", "at least one candidate per call");
    if (o.calls_per_step < 1)
      throw UserError("", "calls_per_step", "at least one model call per step");
    if (o.exec_size_log2 < 0 || o.exec_size_log2 > kMaxSizeLog2)
      throw UserError("", "exec_size_log2", "execution size out of range");
    if (o.target) target_ = distance_features(*o.target);
  }

  SearchResult run() {
    log_event("start", [&](LogEntry& e) {
      e.graph_name = o_.graph_name;
      e.mode = prompt_mode_name(o_.mode);
      e.state = 0;
    });
    SearchResult r = o_.tree_search ? tree_search() : whole_graphs();
    stats_.seconds = since(t0_);
    r.stats = stats_;
    log_event("summary", [&](LogEntry& e) {
      e.state = final_state_;
      e.outcome = r.valid ? "valid" : "failed";
      e.error = r.failure;
      e.seconds = stats_.seconds;
      e.distance = r.distance;
      const SearchStats& s = stats_;
      e.stats = {{"generated", s.generated},
                 {"rejected", s.rejected},
                 {"dropped", s.dropped},
                 {"discarded", s.discarded},
                 {"repaired_deletion", s.repaired_deletion},
                 {"repaired_conversion", s.repaired_conversion},
                 {"end_rejected", s.end_rejected},
                 {"samples", s.samples},
                 {"model_calls", s.model_calls},
                 {"model_errors", s.model_errors},
                 {"backtracks", s.backtracks},
                 {"graphs_sampled", s.graphs_sampled},
                 {"executed_nodes", s.executed_nodes},
                 {"model_seconds", s.model_seconds},
                 {"ner", s.ner()},
                 {"repaired_deletion_pct", s.repaired_deletion_pct()},
                 {"repaired_conversion_pct", s.repaired_conversion_pct()}};
      e.nodes = r.graph.nodes.size();
    });
    return r;
  }

 private:
  // Appends one log entry (when logging): `fill` sets the event's fields beyond its name.
  template <class Fill>
  void log_event(const char* event, Fill&& fill) {
    if (!o_.log) return;
    LogEntry e;
    e.event = event;
    fill(e);
    o_.log->add(std::move(e));
  }

  // ---- limits, model calls, progress -------------------------------------------------------
  std::string limit_reached() const {
    if (stats_.samples >= o_.max_samples)
      return "sample limit reached (" + std::to_string(o_.max_samples) + " candidates)";
    if (since(t0_) >= o_.max_seconds)
      return "time limit reached (" + std::to_string(o_.max_seconds) + " s)";
    return {};
  }

  void report(int nodes) {
    if (!o_.progress) return;
    SearchProgress p;
    p.nodes = nodes;
    p.max_nodes = o_.max_nodes;
    p.backtracks = stats_.backtracks;
    p.samples = stats_.samples;
    p.graphs = stats_.graphs_sampled;
    p.seconds = since(t0_);
    p.max_seconds = o_.max_seconds;
    o_.progress(p);
  }

  // Asks the model; on an exception logs it and returns nullopt (error text in `error`).
  std::optional<std::vector<Candidate>> ask(const State& s, int n, bool with_previews,
                                            double& model_seconds, std::string& error) {
    GenerationContext ctx;
    ctx.mode = o_.mode;
    ctx.target = o_.target;
    ctx.graph = &s.graph;
    ctx.nodes = s.nodes;
    if (!with_previews)
      for (auto& ns : ctx.nodes) {
        ns.preview.reset();
        ns.preview_uri.reset();
      }
    SampleOptions so;
    so.n = n;
    so.temperature = o_.temperature;
    so.top_p = o_.top_p;
    so.seed = hash_u64(o_.seed, static_cast<uint64_t>(stats_.model_calls));
    const int step = stats_.model_calls++;
    auto t = Clock::now();
    try {
      build_model_prompt(ctx, model_.prompt_parts(ctx), cat_, o_.prompt);
      auto c = model_.next_nodes(ctx, so);
      model_seconds = since(t);
      stats_.model_seconds += model_seconds;
      model_errors_ = 0;
      if (c.size() > static_cast<size_t>(n)) c.resize(n);
      return c;
    } catch (const std::exception& ex) {
      model_seconds = since(t);
      stats_.model_seconds += model_seconds;
      ++stats_.model_errors;
      ++model_errors_;
      error = ex.what();
      log_event("model_error", [&](LogEntry& e) {
        e.step = step;
        e.parent = s.id;
        e.error = error;
        e.nodes = s.groups();
        e.model_seconds = model_seconds;
      });
      return std::nullopt;
    }
  }

  // ---- one candidate -------------------------------------------------------------------------
  // Parses, checks, repairs and executes `text` appended to `s`; fills `next` when accepted.
  Attempt attempt(const State& s, const std::string& raw, State& next) {
    Attempt a;
    auto t = Clock::now();
    std::string text = trim(raw);
    if (text == kEndOfGraph || text == std::string("- ") + kEndOfGraph) {
      auto missing = missing_pbr_usages(s.graph, cat_);
      if (missing.empty()) {
        a.outcome = Outcome::End;
      } else {
        a.outcome = Outcome::EndRejected;
        a.error = "END before the five PBR outputs exist (missing: " + join(missing) + ")";
      }
      a.seconds = since(t);
      return a;
    }
    std::vector<RepairRecord> dropped;
    auto reject = [&](std::string why) {
      if (a.repair.records.empty()) a.repair.records = dropped;
      a.outcome = Outcome::Rejected;
      a.error = std::move(why);
      a.seconds = since(t);
      return a;
    };
    Node node;
    try {
      node = read_node_repairing(text, dropped, cat_);
    } catch (const std::exception& ex) {
      a.repair.records = dropped;
      return reject(std::string("parse: ") + ex.what());
    }
    if (node.id.empty()) return reject("check: the node has no id");
    if (s.graph.find(node.id)) return reject("check: node id '" + node.id + "' is already used");
    if (!cat_.find(node.type)) return reject("check: unknown node type '" + node.type + "'");
    for (const auto& [slot, c] : node.inputs)
      if (!s.graph.find(c.node))
        return reject("check: input '" + slot + "' references '" + c.node +
                      "', which is not an earlier node");
    if (node.type == "output") {
      std::string u = usage_of(node);
      if (is_pbr_usage(u))
        for (const auto& n : s.graph.nodes)
          if (n.type == "output" && usage_of(n) == u)
            return reject("check: a " + u + " output exists already ('" + n.id + "')");
    }
    GraphTypes types = infer_types(s.graph, cat_);
    a.repair = repair_node(s.graph, types, std::move(node), cat_);
    a.repair.records.insert(a.repair.records.begin(), dropped.begin(), dropped.end());
    const RepairResult& rep = a.repair;
    const int added = static_cast<int>(rep.inserted.size()) + 1;
    if (static_cast<int>(s.graph.nodes.size()) + added > o_.max_nodes)
      return reject("limit: the graph would exceed " + std::to_string(o_.max_nodes) + " nodes");

    Graph trial = s.graph;
    for (const auto& n : rep.inserted) trial.nodes.push_back(n);
    trial.nodes.push_back(rep.node);
    ValidateOptions vo;
    vo.require_outputs = false;
    for (const auto& d : validate(trial, cat_, nullptr, vo))
      if (d.severity == Severity::Error) return reject("check: " + d.to_string());

    EvalOptions eo;
    eo.size_log2 = Int2{o_.exec_size_log2, o_.exec_size_log2};
    eo.seed = o_.engine_seed;
    eo.targets = {rep.node.id};
    EvalResult er;
    try {
      er = engine_.evaluate(trial, eo);
    } catch (const std::exception& ex) {
      return reject(std::string("execution: ") + ex.what());
    }
    a.executed = er.executed;
    stats_.executed_nodes += er.executed;
    const int first_new = static_cast<int>(s.graph.nodes.size());
    for (int i = first_new; i < static_cast<int>(trial.nodes.size()); ++i)
      if (!er.nodes[i].ok || er.nodes[i].outputs.empty()) {
        std::string msg = "node '" + trial.nodes[i].id + "' did not execute";
        for (const auto& d : er.diagnostics)
          if (d.severity == Severity::Error) {
            msg = d.to_string();
            break;
          }
        return reject("execution: " + msg);
      }

    next = s;
    next.graph = std::move(trial);
    next.group_start.push_back(first_new);
    next.calls = 0;
    for (int i = first_new; i < static_cast<int>(next.graph.nodes.size()); ++i) {
      const Node& n = next.graph.nodes[i];
      NodeState ns;
      ns.id = n.id;
      ns.type = n.type;
      for (const auto& img : er.nodes[i].outputs) ns.color.push_back(img && img->channels() == 4);
      // Previews only where the prompt shows them (mixed and graph modes).
      if (o_.mode != PromptMode::Text && er.nodes[i].outputs[0]) {
        ns.preview = std::make_shared<Image>(make_preview(*er.nodes[i].outputs[0], kPreviewSize));
        // Mixed prompts show every preview as a data URI: encode each once, here.
        if (o_.mode == PromptMode::Mixed)
          ns.preview_uri = std::make_shared<const std::string>(png_data_uri(*ns.preview));
      }
      next.nodes.push_back(std::move(ns));
      next.images.push_back(er.nodes[i].outputs[0]);
      a.node_text += write_compact_node(n, cat_);
    }
    a.outcome = Outcome::Accepted;
    a.seconds = since(t);
    return a;
  }

  void log_attempt(const State& from, int step, const std::string& text, const Attempt& a,
                   int new_state, int nodes, double model_seconds, double distance) {
    log_event("attempt", [&](LogEntry& e) {
      e.step = step;
      e.parent = from.id;
      e.state = new_state;
      e.candidate = text;
      e.outcome = a.outcome == Outcome::Accepted   ? "accepted"
                  : a.outcome == Outcome::Rejected ? "rejected"
                  : a.outcome == Outcome::End      ? "end"
                                                   : "end_rejected";
      e.error = a.error;
      for (const auto& r : a.repair.records)
        e.repairs.push_back({repair_kind_name(r.kind), r.field, r.detail, r.inserted_node});
      e.node_text = a.node_text;
      e.nodes = nodes;
      e.executed = a.executed;
      e.seconds = a.seconds;
      e.model_seconds = model_seconds;
      e.distance = distance;
    });
  }

  // ---- backtracking ----------------------------------------------------------------------------
  void backtrack(State& s) {
    ++stats_.backtracks;
    ++s.bt_i;
    const int want = s.bt_i >= 31 ? std::numeric_limits<int>::max() : (1 << (s.bt_i - 1));
    const int drop = std::min(want, s.groups());
    const int from = s.id;
    if (drop > 0) {
      const int keep_groups = s.groups() - drop;
      const int keep_nodes = s.group_start[keep_groups];
      s.graph.nodes.resize(keep_nodes);
      s.nodes.resize(keep_nodes);
      s.images.resize(keep_nodes);
      s.group_start.resize(keep_groups);
      s.chain.resize(keep_groups + 1);
      s.id = s.chain.back();
    }
    stats_.dropped += drop;
    stats_.discarded += drop;
    s.calls = 0;
    if (o_.target) s.distance = score(s);
    log_event("backtrack", [&](LogEntry& e) {
      e.parent = from;
      e.state = s.id;
      e.dropped = drop;
      e.backtrack_index = s.bt_i;
      e.nodes = s.groups();
    });
  }

  // ---- inverse scoring -------------------------------------------------------------------------
  // Distance of the state's current render: the PBR outputs it has, and until it has a base
  // colour output the latest colour node (else the latest node) shown as base colour.
  double score(const State& s) {
    if (!o_.target) return 0;
    MaterialMaps maps;
    ImagePtr latest_color, latest_any;
    for (size_t i = 0; i < s.graph.nodes.size(); ++i) {
      const Node& n = s.graph.nodes[i];
      const ImagePtr& img = s.images[i];
      if (!img) continue;
      latest_any = img;
      if (img->channels() == 4 && n.type != "output") latest_color = img;
      if (n.type != "output") continue;
      std::string u = usage_of(n);
      if (u == "baseColor" && !maps.base_color) maps.base_color = img;
      if (u == "normal" && !maps.normal) maps.normal = img;
      if (u == "roughness" && !maps.roughness) maps.roughness = img;
      if (u == "metallic" && !maps.metallic) maps.metallic = img;
      if (u == "height" && !maps.height) maps.height = img;
    }
    if (!maps.base_color) maps.base_color = latest_color ? latest_color : latest_any;
    RenderOptions ro;
    ro.size = o_.score_size;
    ro.supersample = 1;
    Image render = render_material(maps, ro);
    return image_distance(distance_features(render), target_).total;
  }

  // ---- the tree search (and its beam for inverse generation) ----------------------------------
  SearchResult tree_search() {
    const bool scoring = o_.target != nullptr;
    const int width = scoring ? std::max(1, o_.beam_width) : 1;
    const bool previews = o_.mode != PromptMode::Text;
    State root;
    if (scoring) root.distance = score(root);
    root.graph.name = o_.graph_name;
    std::vector<State> beam{root};
    std::vector<State> finished;
    std::string failure;
    while (!beam.empty()) {
      failure = limit_reached();
      if (!failure.empty()) break;
      std::vector<State> pool;
      std::set<std::string> seen;  // (parent, node text): the same graph twice in the beam
      bool done = false;
      for (State& s : beam) {
        double model_seconds = 0;
        std::string err;
        const int step = stats_.model_calls;
        auto cands = ask(s, o_.candidates, previews, model_seconds, err);
        if (!cands) {
          if (model_errors_ >= o_.max_model_errors) {
            failure =
                "the model failed " + std::to_string(model_errors_) + " times in a row: " + err;
            done = true;
            break;
          }
          pool.push_back(s);
          continue;
        }
        bool any = false;
        for (size_t k = 0; k < cands->size(); ++k) {
          const std::string& text = (*cands)[k].text;
          ++stats_.samples;
          State next;
          Attempt a = attempt(s, text, next);
          const double ms = k == 0 ? model_seconds : 0;
          if (a.outcome == Outcome::End) {
            double d = scoring ? score(s) : -1;
            log_attempt(s, step, text, a, -1, s.groups(), ms, d);
            State f = s;
            f.distance = d;
            finished.push_back(std::move(f));
            any = true;
            if (!scoring) {
              done = true;
              break;
            }
            continue;
          }
          if (a.outcome == Outcome::EndRejected) {
            ++stats_.end_rejected;
            log_attempt(s, step, text, a, -1, s.groups(), ms, -1);
            continue;
          }
          ++stats_.generated;
          if (a.repair.repaired_by_deletion()) ++stats_.repaired_deletion;
          if (a.repair.repaired_by_conversion()) ++stats_.repaired_conversion;
          if (a.outcome == Outcome::Rejected) {
            ++stats_.rejected;
            ++stats_.discarded;
            log_attempt(s, step, text, a, -1, s.groups(), ms, -1);
            continue;
          }
          next.id = ++last_state_;
          next.chain.push_back(next.id);
          if (next.groups() > next.max_groups) {
            next.max_groups = next.groups();
            next.bt_i = 0;
          }
          if (scoring) next.distance = score(next);
          log_attempt(s, step, text, a, next.id, next.groups(), ms, scoring ? next.distance : -1);
          if (!seen.insert(std::to_string(s.id) + "\n" + a.node_text).second) continue;
          any = true;
          pool.push_back(std::move(next));
          if (!scoring) break;  // the tree search takes the first valid candidate
        }
        if (done) break;
        if (!any) {
          if (++s.calls >= o_.calls_per_step) backtrack(s);
          pool.push_back(s);
        }
        report(pool.empty() ? s.groups() : pool.back().groups());
      }
      if (done) break;
      if (scoring) {
        if (static_cast<int>(finished.size()) >= width) break;
        std::stable_sort(pool.begin(), pool.end(),
                         [](const State& a, const State& b) { return a.distance < b.distance; });
      }
      if (static_cast<int>(pool.size()) > width) pool.resize(width);
      beam = std::move(pool);
    }
    SearchResult r;
    if (!finished.empty()) {
      auto best =
          std::min_element(finished.begin(), finished.end(),
                           [](const State& a, const State& b) { return a.distance < b.distance; });
      r.graph = best->graph;
      r.valid = true;
      r.distance = scoring ? best->distance : -1;
      final_state_ = best->id;
    } else {
      r.failure = failure.empty() ? "the search ended without a complete graph" : failure;
      if (!beam.empty()) {
        r.graph = beam.front().graph;
        final_state_ = beam.front().id;
      }
    }
    r.graph.name = o_.graph_name;
    return r;
  }

  // ---- the baseline: whole graphs without checks ----------------------------------------------
  SearchResult whole_graphs() {
    SearchResult r;
    State s;
    s.graph.name = o_.graph_name;
    std::string failure;
    int graph_nodes = 0;  // generated nodes of the graph being sampled
    auto restart = [&](const std::string& why) {
      stats_.discarded += graph_nodes;
      log_event("restart", [&](LogEntry& e) {
        e.parent = s.id;
        e.state = 0;
        e.error = why;
        e.nodes = graph_nodes;
      });
      s = State{};
      s.graph.name = o_.graph_name;
      graph_nodes = 0;
    };
    stats_.graphs_sampled = 1;
    for (;;) {
      failure = limit_reached();
      if (!failure.empty()) break;
      double model_seconds = 0;
      std::string err;
      const int step = stats_.model_calls;
      auto cands = ask(s, 1, false, model_seconds, err);
      report(graph_nodes);
      if (!cands) {
        if (model_errors_ >= o_.max_model_errors) {
          failure = "the model failed " + std::to_string(model_errors_) + " times in a row: " + err;
          break;
        }
        continue;
      }
      if (cands->empty()) continue;
      ++stats_.samples;
      const std::string text = trim((*cands)[0].text);
      const bool end =
          text == kEndOfGraph || static_cast<int>(s.graph.nodes.size()) >= o_.max_nodes;
      Attempt a;
      a.outcome = Outcome::Rejected;
      if (!end) {
        ++stats_.generated;
        ++graph_nodes;
        try {
          Node n = read_compact_node(text, cat_);
          a.node_text = write_compact_node(n, cat_);
          s.graph.nodes.push_back(n);
          NodeState ns;
          ns.id = n.id;
          ns.type = n.type;
          s.nodes.push_back(std::move(ns));
          s.images.push_back(nullptr);
          s.group_start.push_back(static_cast<int>(s.graph.nodes.size()) - 1);
          a.outcome = Outcome::Accepted;
        } catch (const std::exception& ex) {
          a.error = std::string("parse: ") + ex.what();
        }
        // The state id advances with or without a log (the log only records it).
        const int parent = s.id;
        if (a.outcome == Outcome::Accepted) s.id = ++last_state_;
        log_event("attempt", [&](LogEntry& e) {
          e.step = step;
          e.parent = parent;
          e.candidate = text;
          e.outcome = a.outcome == Outcome::Accepted ? "unchecked" : "rejected";
          e.error = a.error;
          e.node_text = a.node_text;
          if (a.outcome == Outcome::Accepted) e.state = s.id;
          e.nodes = graph_nodes;
          e.model_seconds = model_seconds;
        });
        if (a.outcome != Outcome::Accepted) {
          ++stats_.graphs_sampled;
          restart(a.error);
        }
        continue;
      }
      // The end of a whole graph: validate and execute it.
      std::string why;
      auto missing = missing_pbr_usages(s.graph, cat_);
      for (const auto& d : validate(s.graph, cat_))
        if (d.severity == Severity::Error) {
          why = "check: " + d.to_string();
          break;
        }
      if (why.empty() && !missing.empty()) why = "missing outputs: " + join(missing);
      if (why.empty()) {
        EvalOptions eo;
        eo.size_log2 = Int2{o_.exec_size_log2, o_.exec_size_log2};
        eo.seed = o_.engine_seed;
        try {
          EvalResult er = engine_.evaluate(s.graph, eo);
          stats_.executed_nodes += er.executed;
          if (!er.ok()) {
            why = "execution failed";
            for (const auto& d : er.diagnostics)
              if (d.severity == Severity::Error) {
                why = "execution: " + d.to_string();
                break;
              }
          }
        } catch (const std::exception& ex) {
          why = std::string("execution: ") + ex.what();
        }
      }
      log_event("attempt", [&](LogEntry& e) {
        e.step = step;
        e.parent = s.id;
        e.candidate = text;
        e.outcome = why.empty() ? "end" : "end_rejected";
        e.error = why;
        e.nodes = graph_nodes;
        e.model_seconds = model_seconds;
      });
      if (why.empty()) {
        r.graph = s.graph;
        r.valid = true;
        final_state_ = s.id;
        return r;
      }
      ++stats_.end_rejected;
      ++stats_.graphs_sampled;
      restart(why);
    }
    r.failure = failure;
    r.graph = s.graph;
    final_state_ = s.id;
    return r;
  }

  Model& model_;
  const SearchOptions& o_;
  Engine& engine_;
  const Catalog& cat_;
  Clock::time_point t0_;
  SearchStats stats_;
  DistanceFeatures target_;
  int last_state_ = 0;
  int final_state_ = 0;
  int model_errors_ = 0;
};

}  // namespace

SearchResult run_search(Model& model, const SearchOptions& options, Engine* engine,
                        const Catalog& catalog) {
  std::unique_ptr<Engine> own;
  if (!engine) {
    own = std::make_unique<Engine>(catalog);
    own->set_cache_budget(1ull << 30);
    engine = own.get();
  }
  Search s(model, options, *engine, catalog);
  return s.run();
}

}  // namespace mm
