#include "synth/inverse.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <set>

#include "compact/compact.h"
#include "core/diagnostic.h"
#include "render/pbr.h"
#include "render/preview.h"

namespace mm {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// The indexed graph an entry name stands for: without its scale ("@x4") or variant ("#2").
std::string base_name(const std::string& entry) {
  std::string s = entry;
  if (auto at = s.rfind("@x"); at != std::string::npos) s.resize(at);
  if (auto h = s.rfind('#'); h != std::string::npos && s.starts_with("generator:")) s.resize(h);
  return s;
}

template <class... A>
std::string fmt(const char* f, A... a) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a...);
  return buf;
}

}  // namespace

std::optional<double> score_graph(const Graph& g, const TextureTarget& target, int size,
                                  int exec_size_log2, Engine& engine) {
  EvalOptions eo;
  eo.size_log2 = Int2{exec_size_log2, exec_size_log2};
  EvalResult r;
  try {
    r = engine.evaluate(g, eo);
  } catch (const UserError&) {
    return std::nullopt;
  }
  if (!r.ok()) return std::nullopt;
  const MaterialMaps maps = maps_from_outputs(g, r);
  if (!maps.base_color && !maps.normal && !maps.height) return std::nullopt;
  RenderOptions ro;
  ro.scene = Scene::Capture;
  ro.size = size;
  ro.supersample = 1;
  return texture_distance(target, texture_features(render_material(maps, ro), size)).total;
}

Graph seed_of(const Graph& g) {
  Graph s = g;
  s.nodes.clear();
  for (const Node& n : g.nodes)
    if (n.type != "output") s.nodes.push_back(n);
  return s;
}

InverseResult run_inverse(Model& model, const TextureIndex& index, const Image& target,
                          const InverseOptions& o, Engine* engine_in, const Catalog& cat) {
  if (target.empty()) throw UserError("", "--target", "the target image is empty");
  if (o.time_limit <= 0) throw UserError("", "--time-limit", "the time limit must be positive");
  if (index.entries.empty() && o.retrieved > 0)
    throw UserError("", "index", "the retrieval index is empty (rebuild it: multimat index build)");
  const auto t0 = Clock::now();
  Engine own(cat);
  Engine& engine = engine_in ? *engine_in : own;
  auto say = [&](const std::string& line) {
    if (o.progress) o.progress(line);
  };
  InverseResult res;
  const TextureTarget scoring = texture_target(target, o.score_size);
  auto add = [&](std::string origin, const Graph& g) -> const InverseCandidate* {
    const auto d = score_graph(g, scoring, o.score_size, o.exec_size_log2, engine);
    if (!d) return nullptr;
    res.candidates.push_back({std::move(origin), g, *d});
    return &res.candidates.back();
  };

  // 1. Retrieval: the nearest entries, one per indexed graph.
  const TextureTarget at_index = texture_target(target, index.size);
  std::vector<const IndexEntry*> picked;
  std::set<std::string> bases;
  for (const auto& [e, d] :
       index.nearest(at_index, static_cast<int>(index.entries.size()), retrieval_weights())) {
    if (static_cast<int>(picked.size()) >= o.retrieved) break;
    if (!bases.insert(base_name(e->name)).second) continue;
    picked.push_back(e);
  }
  std::vector<Graph> seeds;
  for (const IndexEntry* e : picked) {
    Graph g;
    try {
      g = read_compact_graph(e->graph, cat, e->name);
    } catch (const UserError&) {
      continue;  // an index of another catalog: the entry is skipped
    }
    if (add("retrieved: " + e->name, g) && static_cast<int>(seeds.size()) < o.seeds)
      seeds.push_back(seed_of(g));
  }
  auto nearest_first = [](const InverseCandidate& a, const InverseCandidate& b) {
    return a.distance < b.distance;
  };
  std::stable_sort(res.candidates.begin(), res.candidates.end(), nearest_first);
  if (!res.candidates.empty()) {
    res.retrieved = res.candidates.front();
    say("retrieved " + std::to_string(res.candidates.size()) + " graphs, nearest " +
        res.retrieved.origin + fmt(" (%.3f)", res.retrieved.distance));
  }
  res.retrieval_seconds = since(t0);

  // 2. The tree search, seeded by the nearest retrieved graphs.
  if (o.search) {
    const auto t = Clock::now();
    SearchOptions so = o.search_options;
    Image target512 = target.channels() == 4 ? target : convert_channels(target, 4);
    if (target512.width() != 512 || target512.height() != 512)
      target512 = box_resize(target512, 512, 512);
    so.target = &target512;
    so.seeds = seeds;
    so.exec_size_log2 = o.exec_size_log2;
    so.max_seconds = std::max(1.0, (o.time_limit - since(t0)) * o.search_share);
    res.search = run_search(model, so, &engine, cat);
    if (res.search.valid)
      if (const InverseCandidate* c = add("search", res.search.graph)) res.searched = *c;
    res.search_seconds = since(t);
    say(res.searched.distance >= 0
            ? fmt("search: %.3f in %.1f s", res.searched.distance, res.search_seconds)
            : "search: no complete graph (" + res.search.failure + ")");
    std::stable_sort(res.candidates.begin(), res.candidates.end(), nearest_first);
  }

  // 3. Optimization of the best candidates.
  if (o.optimize && !res.candidates.empty()) {
    const auto t = Clock::now();
    std::vector<InverseCandidate> chosen;
    for (const auto& c : res.candidates)
      if (static_cast<int>(chosen.size()) < o.optimized) chosen.push_back(c);
    for (size_t i = 0; i < chosen.size(); ++i) {
      const double left = o.time_limit - since(t0);
      if (left < 1) break;
      OptimizeOptions oo = o.optimize_options;
      oo.time_limit = left / static_cast<double>(chosen.size() - i);
      EvalOptions eo;
      try {
        OptimizeResult r = optimize_graph(chosen[i].graph, target, eo, oo, cat);
        // The optimizer's distances are at its last stage; the candidates are compared at the
        // scoring size.
        if (add("optimized: " + chosen[i].origin, fitted_graph(r)))
          say("optimized " + chosen[i].origin +
              fmt(": %.3f -> %.3f", chosen[i].distance, res.candidates.back().distance) +
              fmt(" (%d evaluations, %.1f s)", r.evaluations, r.seconds));
        res.optimized.push_back(std::move(r));
      } catch (const UserError& e) {
        say("optimize " + chosen[i].origin + ": " + e.what());
      }
    }
    res.optimize_seconds = since(t);
    std::stable_sort(res.candidates.begin(), res.candidates.end(), nearest_first);
  }
  if (!res.candidates.empty()) res.best = res.candidates.front();
  res.seconds = since(t0);
  return res;
}

}  // namespace mm
