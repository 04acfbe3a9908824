#include "synth/search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>

#include "compact/compact.h"
#include "core/hash.h"
#include "eval/texture_distance.h"
#include "graph/validate.h"
#include "render/pbr.h"
#include "render/preview.h"
#include "synth/node_reader.h"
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

bool is_end_marker(const std::string& text) {
  return text == kEndOfGraph || text == std::string("- ") + kEndOfGraph;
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

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::Accepted:
      return "accepted";
    case Outcome::Rejected:
      return "rejected";
    case Outcome::End:
      return "end";
    case Outcome::EndRejected:
      return "end_rejected";
  }
  return "rejected";
}

// What became of one candidate.
struct Attempt {
  Outcome outcome = Outcome::Rejected;
  std::string error;
  RepairResult repair;
  std::string node_text;
  int executed = -1;
  double seconds = 0;
};

// One model call's answer: the candidates, or why there are none.
struct Answer {
  std::optional<std::vector<Candidate>> candidates;  // empty: the model failed (see error)
  std::string error;
  double model_seconds = 0;
  int step = 0;  // the call's index (the log's `step`)
};

// One round of the tree search: every state of the beam asked once.
struct Round {
  std::vector<State> pool;      // the states the next beam is chosen from
  std::set<std::string> seen;   // (parent, node text): the same graph twice in the pool
  std::vector<State> finished;  // complete graphs (END accepted)
  bool done = false;            // the search ends after this round's current state
  std::string failure;          // why, when it ends without a complete graph
};

// What one candidate did to the state it was tried on.
enum class Taken { Nothing, Grew, Ended };

// A whole graph being sampled by the baseline.
struct WholeGraph {
  State s;
  int nodes = 0;  // generated nodes of the graph being sampled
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
    if (o.target) target_ = texture_target(*o.target, o.score_size);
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
    log_summary(r);
    return r;
  }

 private:
  // ---- the log -------------------------------------------------------------------------------
  // Appends one log entry (when logging): `fill` sets the event's fields beyond its name.
  template <class Fill>
  void log_event(const char* event, Fill&& fill) {
    if (!o_.log) return;
    LogEntry e;
    e.event = event;
    fill(e);
    o_.log->add(std::move(e));
  }

  void log_summary(const SearchResult& r) {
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
  }

  void log_attempt(const State& from, int step, const std::string& text, const Attempt& a,
                   int new_state, int nodes, double model_seconds, double distance) {
    log_event("attempt", [&](LogEntry& e) {
      e.step = step;
      e.parent = from.id;
      e.state = new_state;
      e.candidate = text;
      e.outcome = outcome_name(a.outcome);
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

  // ---- limits and progress -------------------------------------------------------------------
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

  // Whether the model has failed too often in a row; sets `failure` when it has.
  bool model_gave_up(const Answer& ans, std::string& failure) const {
    if (model_errors_ < o_.max_model_errors) return false;
    failure = "the model failed " + std::to_string(model_errors_) + " times in a row: " + ans.error;
    return true;
  }

  // ---- step 1: ask the model -----------------------------------------------------------------
  // What the model sees of `s`: the graph so far and its node states (previews only where the
  // prompt shows them).
  GenerationContext context_of(const State& s, bool with_previews) const {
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
    return ctx;
  }

  // One model call for `n` candidates; the prompt parts the model asks for are built here, once.
  // A UserError (the model cannot answer, its prompt cannot be built) is a model error, logged.
  Answer ask(const State& s, int n, bool with_previews) {
    Answer ans;
    GenerationContext ctx = context_of(s, with_previews);
    SampleOptions so;
    so.n = n;
    so.temperature = o_.temperature;
    so.top_p = o_.top_p;
    so.seed = hash_u64(o_.seed, static_cast<uint64_t>(stats_.model_calls));
    ans.step = stats_.model_calls++;
    auto t = Clock::now();
    try {
      build_model_prompt(ctx, model_.prompt_parts(ctx), cat_, o_.prompt);
      auto c = model_.next_nodes(ctx, so);
      ans.model_seconds = since(t);
      stats_.model_seconds += ans.model_seconds;
      model_errors_ = 0;
      if (c.size() > static_cast<size_t>(n)) c.resize(n);
      ans.candidates = std::move(c);
    } catch (const UserError& ex) {
      ans.model_seconds = since(t);
      stats_.model_seconds += ans.model_seconds;
      ++stats_.model_errors;
      ++model_errors_;
      ans.error = ex.what();
      log_event("model_error", [&](LogEntry& e) {
        e.step = ans.step;
        e.parent = s.id;
        e.error = ans.error;
        e.nodes = s.groups();
        e.model_seconds = ans.model_seconds;
      });
    }
    return ans;
  }

  // ---- step 2: one candidate: read, check, repair, validate, execute, accept ----------------
  // The candidate appended to `s`; fills `next` when accepted. Bad output is a rejection.
  Attempt attempt(const State& s, const Candidate& c, State& next) {
    Attempt a;
    auto t = Clock::now();
    const std::string text = trim(c.text);
    if (is_end_marker(text)) {
      end_of_graph(s, a);
    } else {
      a.outcome = Outcome::Rejected;
      a.error = try_node(s, c, text, next, a);
      if (a.error.empty()) a.outcome = Outcome::Accepted;
    }
    a.seconds = since(t);
    return a;
  }

  // END: accepted once the five PBR outputs exist.
  void end_of_graph(const State& s, Attempt& a) const {
    auto missing = missing_pbr_usages(s.graph, cat_);
    if (missing.empty()) {
      a.outcome = Outcome::End;
    } else {
      a.outcome = Outcome::EndRejected;
      a.error = "END before the five PBR outputs exist (missing: " + join(missing) + ")";
    }
  }

  // The steps of a node candidate; returns why it is rejected, empty when `next` holds it. The
  // parameters refused while reading are recorded even when the candidate is rejected.
  std::string try_node(const State& s, const Candidate& c, const std::string& text, State& next,
                       Attempt& a) {
    ModelNode read = c.node ? ModelNode{*c.node, {}, {}} : read_model_node(text, cat_);
    a.repair.records = refused_param_records(read.refused);
    if (!read.node) return "parse: " + read.error->to_string();
    if (std::string why = check_node(s, *read.node); !why.empty()) return why;
    const std::vector<RepairRecord> refused = std::move(a.repair.records);
    a.repair = repair_node(s.graph, infer_types(s.graph, cat_), std::move(*read.node), cat_);
    a.repair.records.insert(a.repair.records.begin(), refused.begin(), refused.end());
    const int added = static_cast<int>(a.repair.inserted.size()) + 1;
    if (static_cast<int>(s.graph.nodes.size()) + added > o_.max_nodes)
      return "limit: the graph would exceed " + std::to_string(o_.max_nodes) + " nodes";
    Graph trial = s.graph;
    for (const auto& n : a.repair.inserted) trial.nodes.push_back(n);
    trial.nodes.push_back(a.repair.node);
    if (std::string why = validate_trial(trial); !why.empty()) return why;
    EvalResult er;
    if (std::string why = execute_new(trial, s.graph.nodes.size(), a.repair.node.id, er, a);
        !why.empty())
      return why;
    try {
      accept(s, std::move(trial), er, next, a);
    } catch (const UserError& e) {  // a node the writer cannot print
      return std::string("check: ") + e.what();
    }
    return {};
  }

  // The checks against the graph so far that validation does not make on its own.
  std::string check_node(const State& s, const Node& node) const {
    if (node.id.empty()) return "check: the node has no id";
    if (s.graph.find(node.id)) return "check: node id '" + node.id + "' is already used";
    if (!cat_.find(node.type)) return "check: unknown node type '" + node.type + "'";
    for (const auto& [slot, c] : node.inputs)
      if (!s.graph.find(c.node))
        return "check: input '" + slot + "' references '" + c.node +
               "', which is not an earlier node";
    if (node.type == "output") {
      std::string u = usage_of(node);
      if (is_pbr_usage(u))
        for (const auto& n : s.graph.nodes)
          if (n.type == "output" && usage_of(n) == u)
            return "check: a " + u + " output exists already ('" + n.id + "')";
    }
    return {};
  }

  // The first validation error of the graph with the repaired node (outputs not required yet).
  std::string validate_trial(const Graph& trial) const {
    ValidateOptions vo;
    vo.require_outputs = false;
    for (const auto& d : validate(trial, cat_, nullptr, vo))
      if (d.severity == Severity::Error) return "check: " + d.to_string();
    return {};
  }

  // Executes the new nodes of `trial` (from index `first_new`; only they run, the rest comes
  // from the engine's cache); the reason when one of them does not execute.
  std::string execute_new(const Graph& trial, size_t first_new, const std::string& target,
                          EvalResult& er, Attempt& a) {
    EvalOptions eo;
    eo.size_log2 = Int2{o_.exec_size_log2, o_.exec_size_log2};
    eo.seed = o_.engine_seed;
    eo.targets = {target};
    try {
      er = engine_.evaluate(trial, eo);
    } catch (const UserError& ex) {
      return std::string("execution: ") + ex.what();
    }
    a.executed = er.executed;
    stats_.executed_nodes += er.executed;
    for (size_t i = first_new; i < trial.nodes.size(); ++i)
      if (!er.nodes[i].ok || er.nodes[i].outputs.empty()) {
        std::string msg = "node '" + trial.nodes[i].id + "' did not execute";
        for (const auto& d : er.diagnostics)
          if (d.severity == Severity::Error) {
            msg = d.to_string();
            break;
          }
        return "execution: " + msg;
      }
    return {};
  }

  // The state after `s` with the executed trial graph: node states, previews, the node text.
  void accept(const State& s, Graph trial, const EvalResult& er, State& next, Attempt& a) {
    const int first_new = static_cast<int>(s.graph.nodes.size());
    std::string node_text;
    for (int i = first_new; i < static_cast<int>(trial.nodes.size()); ++i)
      node_text += write_compact_node(trial.nodes[i], cat_);
    next = s;
    next.graph = std::move(trial);
    next.group_start.push_back(first_new);
    next.calls = 0;
    for (int i = first_new; i < static_cast<int>(next.graph.nodes.size()); ++i) {
      next.nodes.push_back(node_state(next.graph.nodes[i], er.nodes[i].outputs));
      next.images.push_back(er.nodes[i].outputs[0]);
    }
    a.node_text = std::move(node_text);
  }

  // What the prompts show of an executed node: its output types and, in the modes that show
  // them, its preview (its data URI encoded once, here, for mixed prompts).
  NodeState node_state(const Node& n, const std::vector<ImagePtr>& outputs) const {
    NodeState ns;
    ns.id = n.id;
    ns.type = n.type;
    for (const auto& img : outputs) ns.color.push_back(img && img->channels() == 4);
    if (o_.mode != PromptMode::Text && outputs[0]) {
      ns.preview = std::make_shared<Image>(make_preview(*outputs[0], kPreviewSize));
      if (o_.mode == PromptMode::Mixed)
        ns.preview_uri = std::make_shared<const std::string>(png_data_uri(*ns.preview));
    }
    return ns;
  }

  // ---- step 3: backtracking ------------------------------------------------------------------
  // The i-th backtrack in a row at a step drops the 2^(i-1) most recent generated nodes.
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

  // ---- inverse scoring -----------------------------------------------------------------------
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
    ro.scene = Scene::Capture;
    ro.size = o_.score_size;
    ro.supersample = 1;
    const Image render = render_material(maps, ro);
    return texture_distance(target_, texture_features(render, o_.score_size)).total;
  }

  // ---- seeds ---------------------------------------------------------------------------------
  // A root state holding `seed`'s nodes, executed, each node a generated group (so backtracking
  // may drop them too); none when the seed does not execute or exceeds the node limit.
  std::optional<State> seeded_state(const Graph& seed) {
    State st;
    st.id = ++last_state_;
    // Every prefix of the seed maps to the seed's state (the log knows no other).
    st.chain.assign(seed.nodes.size() + 1, st.id);
    st.chain[0] = 0;
    st.graph = seed;
    st.graph.name = o_.graph_name;
    auto rejected = [&](const std::string& why) {
      log_event("seed_rejected", [&](LogEntry& e) {
        e.state = st.id;
        e.error = why;
        e.nodes = static_cast<int>(seed.nodes.size());
      });
      return std::nullopt;
    };
    if (seed.nodes.empty()) return rejected("the seed has no nodes");
    if (static_cast<int>(seed.nodes.size()) > o_.max_nodes)
      return rejected("the seed exceeds the node limit");
    if (std::string why = validate_trial(st.graph); !why.empty()) return rejected(why);
    EvalOptions eo;
    eo.size_log2 = Int2{o_.exec_size_log2, o_.exec_size_log2};
    eo.seed = o_.engine_seed;
    for (const Node& n : st.graph.nodes) eo.targets.push_back(n.id);
    EvalResult er;
    try {
      er = engine_.evaluate(st.graph, eo);
    } catch (const UserError& ex) {
      return rejected(std::string("execution: ") + ex.what());
    }
    stats_.executed_nodes += er.executed;
    for (size_t i = 0; i < st.graph.nodes.size(); ++i) {
      if (!er.nodes[i].ok || er.nodes[i].outputs.empty())
        return rejected("node '" + st.graph.nodes[i].id + "' did not execute");
      st.group_start.push_back(static_cast<int>(i));
      st.nodes.push_back(node_state(st.graph.nodes[i], er.nodes[i].outputs));
      st.images.push_back(er.nodes[i].outputs[0]);
    }
    st.max_groups = st.groups();
    if (scoring()) st.distance = score(st);
    // The seed's nodes as the log records them (a seed the writer cannot print is no seed).
    std::string text;
    try {
      for (const Node& n : st.graph.nodes) text += write_compact_node(n, cat_);
    } catch (const UserError& ex) {
      return rejected(std::string("check: ") + ex.what());
    }
    log_event("seed", [&](LogEntry& e) {
      e.parent = 0;
      e.state = st.id;
      e.node_text = text;
      e.nodes = st.groups();
      e.distance = scoring() ? st.distance : -1;
    });
    return st;
  }

  // ---- the tree search (and its beam for inverse generation) ---------------------------------
  bool scoring() const { return o_.target != nullptr; }
  int beam_width() const { return scoring() ? std::max(1, o_.beam_width) : 1; }

  SearchResult tree_search() {
    State root;
    if (scoring()) root.distance = score(root);
    root.graph.name = o_.graph_name;
    std::vector<State> beam{root};
    // Seeds (inverse generation: prefixes of retrieved graphs) join the first beam, the nearest
    // first.
    std::vector<State> seeded;
    for (const Graph& g : o_.seeds)
      if (auto st = seeded_state(g)) seeded.push_back(std::move(*st));
    std::stable_sort(seeded.begin(), seeded.end(),
                     [](const State& a, const State& b) { return a.distance < b.distance; });
    if (static_cast<int>(seeded.size()) > beam_width()) seeded.resize(beam_width());
    if (!scoring() && !seeded.empty()) beam.clear();
    for (State& st : seeded) beam.push_back(std::move(st));
    std::vector<State> finished;
    std::string failure;
    while (!beam.empty()) {
      failure = limit_reached();
      if (!failure.empty()) break;
      Round round;
      for (State& s : beam) {
        expand(s, round);
        if (round.done) break;
      }
      for (State& f : round.finished) finished.push_back(std::move(f));
      failure = round.failure;
      if (round.done) break;
      if (scoring() && static_cast<int>(finished.size()) >= beam_width()) break;
      beam = next_beam(std::move(round.pool));
    }
    return tree_result(finished, beam, failure);
  }

  // One step from `s`: a model call and its candidates in order; without a target the first
  // new state ends the step. A call that yields nothing counts towards backtracking.
  void expand(State& s, Round& round) {
    const Answer ans = ask(s, o_.candidates, o_.mode != PromptMode::Text);
    if (!ans.candidates) {
      round.done = model_gave_up(ans, round.failure);
      if (!round.done) round.pool.push_back(s);
      return;
    }
    bool any = false;
    for (size_t k = 0; k < ans.candidates->size(); ++k) {
      const Taken t =
          take(s, (*ans.candidates)[k], ans.step, k == 0 ? ans.model_seconds : 0, round);
      any |= t != Taken::Nothing;
      if (t == Taken::Ended && !scoring()) {
        round.done = true;
        return;
      }
      if (t == Taken::Grew && !scoring()) break;  // the tree search takes the first valid one
    }
    if (!any) {
      if (++s.calls >= o_.calls_per_step) backtrack(s);
      round.pool.push_back(s);
    }
    report(round.pool.empty() ? s.groups() : round.pool.back().groups());
  }

  // One candidate tried on `s` and booked: statistics, the log, and the new state into the
  // round's pool (once per distinct graph) or the finished graph.
  Taken take(const State& s, const Candidate& c, int step, double model_seconds, Round& round) {
    ++stats_.samples;
    State next;
    Attempt a = attempt(s, c, next);
    if (a.outcome == Outcome::End) {
      const double d = scoring() ? score(s) : -1;
      log_attempt(s, step, c.text, a, -1, s.groups(), model_seconds, d);
      State f = s;
      f.distance = d;
      round.finished.push_back(std::move(f));
      return Taken::Ended;
    }
    if (a.outcome == Outcome::EndRejected) {
      ++stats_.end_rejected;
      log_attempt(s, step, c.text, a, -1, s.groups(), model_seconds, -1);
      return Taken::Nothing;
    }
    ++stats_.generated;
    if (a.repair.repaired_by_deletion()) ++stats_.repaired_deletion;
    if (a.repair.repaired_by_conversion()) ++stats_.repaired_conversion;
    if (a.outcome == Outcome::Rejected) {
      ++stats_.rejected;
      ++stats_.discarded;
      log_attempt(s, step, c.text, a, -1, s.groups(), model_seconds, -1);
      return Taken::Nothing;
    }
    next.id = ++last_state_;
    next.chain.push_back(next.id);
    if (next.groups() > next.max_groups) {
      next.max_groups = next.groups();
      next.bt_i = 0;
    }
    if (scoring()) next.distance = score(next);
    log_attempt(s, step, c.text, a, next.id, next.groups(), model_seconds,
                scoring() ? next.distance : -1);
    if (!round.seen.insert(std::to_string(s.id) + "\n" + a.node_text).second) return Taken::Nothing;
    round.pool.push_back(std::move(next));
    return Taken::Grew;
  }

  // The next beam: with a target the closest states first; at most the beam width.
  std::vector<State> next_beam(std::vector<State> pool) const {
    if (scoring())
      std::stable_sort(pool.begin(), pool.end(),
                       [](const State& a, const State& b) { return a.distance < b.distance; });
    if (static_cast<int>(pool.size()) > beam_width()) pool.resize(beam_width());
    return pool;
  }

  // The closest finished graph, or the best partial one with the reason.
  SearchResult tree_result(const std::vector<State>& finished, const std::vector<State>& beam,
                           const std::string& failure) {
    SearchResult r;
    if (!finished.empty()) {
      auto best =
          std::min_element(finished.begin(), finished.end(),
                           [](const State& a, const State& b) { return a.distance < b.distance; });
      r.graph = best->graph;
      r.valid = true;
      r.distance = scoring() ? best->distance : -1;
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

  // ---- the baseline: whole graphs without checks ---------------------------------------------
  SearchResult whole_graphs() {
    SearchResult r;
    WholeGraph w;
    w.s.graph.name = o_.graph_name;
    std::string failure;
    stats_.graphs_sampled = 1;
    for (;;) {
      failure = limit_reached();
      if (!failure.empty()) break;
      const Answer ans = ask(w.s, 1, false);
      report(w.nodes);
      if (!ans.candidates) {
        if (model_gave_up(ans, failure)) break;
        continue;
      }
      if (ans.candidates->empty()) continue;
      ++stats_.samples;
      const Candidate& c = (*ans.candidates)[0];
      const std::string text = trim(c.text);
      if (text != kEndOfGraph && static_cast<int>(w.s.graph.nodes.size()) < o_.max_nodes) {
        append_unchecked(w, c, text, ans);
        continue;
      }
      // The end of a whole graph: validate and execute it.
      const std::string why = check_whole_graph(w.s.graph);
      log_event("attempt", [&](LogEntry& e) {
        e.step = ans.step;
        e.parent = w.s.id;
        e.candidate = text;
        e.outcome = why.empty() ? "end" : "end_rejected";
        e.error = why;
        e.nodes = w.nodes;
        e.model_seconds = ans.model_seconds;
      });
      if (why.empty()) {
        r.graph = w.s.graph;
        r.valid = true;
        final_state_ = w.s.id;
        return r;
      }
      ++stats_.end_rejected;
      ++stats_.graphs_sampled;
      restart(w, why);
    }
    r.failure = failure;
    r.graph = w.s.graph;
    final_state_ = w.s.id;
    return r;
  }

  // A node appended as read (no checks, no repair); one that does not read restarts the graph.
  void append_unchecked(WholeGraph& w, const Candidate& c, const std::string& text,
                        const Answer& ans) {
    ++stats_.generated;
    ++w.nodes;
    Attempt a;
    a.outcome = Outcome::Rejected;
    try {
      Node n = c.node ? *c.node : read_compact_node(text, cat_);
      a.node_text = write_compact_node(n, cat_);
      NodeState ns;
      ns.id = n.id;
      ns.type = n.type;
      w.s.graph.nodes.push_back(std::move(n));
      w.s.nodes.push_back(std::move(ns));
      w.s.images.push_back(nullptr);
      w.s.group_start.push_back(static_cast<int>(w.s.graph.nodes.size()) - 1);
      a.outcome = Outcome::Accepted;
    } catch (const UserError& ex) {
      a.error = std::string("parse: ") + ex.what();
    }
    // The state id advances with or without a log (the log only records it).
    const int parent = w.s.id;
    if (a.outcome == Outcome::Accepted) w.s.id = ++last_state_;
    log_event("attempt", [&](LogEntry& e) {
      e.step = ans.step;
      e.parent = parent;
      e.candidate = text;
      e.outcome = a.outcome == Outcome::Accepted ? "unchecked" : "rejected";
      e.error = a.error;
      e.node_text = a.node_text;
      if (a.outcome == Outcome::Accepted) e.state = w.s.id;
      e.nodes = w.nodes;
      e.model_seconds = ans.model_seconds;
    });
    if (a.outcome != Outcome::Accepted) {
      ++stats_.graphs_sampled;
      restart(w, a.error);
    }
  }

  // Why a whole graph is no material (validation, missing outputs, execution), empty if it is.
  std::string check_whole_graph(const Graph& g) {
    for (const auto& d : validate(g, cat_))
      if (d.severity == Severity::Error) return "check: " + d.to_string();
    auto missing = missing_pbr_usages(g, cat_);
    if (!missing.empty()) return "missing outputs: " + join(missing);
    EvalOptions eo;
    eo.size_log2 = Int2{o_.exec_size_log2, o_.exec_size_log2};
    eo.seed = o_.engine_seed;
    try {
      EvalResult er = engine_.evaluate(g, eo);
      stats_.executed_nodes += er.executed;
      if (er.ok()) return {};
      for (const auto& d : er.diagnostics)
        if (d.severity == Severity::Error) return "execution: " + d.to_string();
      return "execution failed";
    } catch (const UserError& ex) {
      return std::string("execution: ") + ex.what();
    }
  }

  // Discards the graph being sampled and starts a new one.
  void restart(WholeGraph& w, const std::string& why) {
    stats_.discarded += w.nodes;
    log_event("restart", [&](LogEntry& e) {
      e.parent = w.s.id;
      e.state = 0;
      e.error = why;
      e.nodes = w.nodes;
    });
    w = WholeGraph{};
    w.s.graph.name = o_.graph_name;
  }

  Model& model_;
  const SearchOptions& o_;
  Engine& engine_;
  const Catalog& cat_;
  Clock::time_point t0_;
  SearchStats stats_;
  TextureTarget target_;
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
