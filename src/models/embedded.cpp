// The embedded model's sampler (docs/embedded_model.md): smoothed counts -> next node.
#include "models/embedded.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <numeric>
#include <regex>
#include <set>
#include <unordered_map>

#include "compact/compact.h"
#include "compact/compact_text.h"
#include "core/diagnostic.h"
#include "core/file_util.h"
#include "core/hash.h"
#include "models/embedded_features.h"

#ifndef MM_DEFAULT_MODEL_PATH
#define MM_DEFAULT_MODEL_PATH ""
#endif

namespace mm {

namespace fs = std::filesystem;
using namespace embedded;

namespace {

// Share of the base distribution spread uniformly over every proposable catalog type, so an
// unseen but valid type keeps a small probability.
constexpr double kUniformShare = 0.02;
// Past this many nodes only outputs (and their feeders) are proposed: the search allows 128.
constexpr int kSoftNodeCap = 96;
// The catalog types the model proposes: atomic and library types whose catalog `generate:` is
// `yes` (docs/constrained_decoding.md); outputs are the output token.
bool proposed_type(const NodeDef& d) {
  return (d.kind == NodeKind::Atomic || d.kind == NodeKind::Library) && d.generate == Generate::Yes;
}

struct Row {
  std::unordered_map<std::string, int64_t> c;
  int64_t total = 0;
  int64_t distinct = 0;
  int64_t get(const std::string& k) const {
    auto it = c.find(k);
    return it == c.end() ? 0 : it->second;
  }
};
using Table = std::unordered_map<std::string, Row>;

// Deterministic stream of uniforms from a counter-based hash (no RNG state shared anywhere).
struct Rng {
  uint64_t seed;
  uint64_t counter = 0;
  double next() { return static_cast<double>(hash_u64(seed, counter++) >> 11) * 0x1.0p-53; }
};

// Picks an index of `p` (non-negative weights): temperature 0 -> the mode (lowest index among
// ties); else weights^(1/T), nucleus of mass top_p, then a draw. Adds the log probability.
int choose(const std::vector<double>& p, double temperature, double top_p, Rng& rng,
           double* logprob) {
  int best = -1;
  for (int i = 0; i < static_cast<int>(p.size()); ++i)
    if (p[i] > 0 && (best < 0 || p[i] > p[best])) best = i;
  if (best < 0) return -1;
  if (temperature <= 0) {
    return best;
  }
  std::vector<std::pair<double, int>> q;
  double lmax = std::log(p[best]);
  for (int i = 0; i < static_cast<int>(p.size()); ++i)
    if (p[i] > 0) q.emplace_back(std::exp((std::log(p[i]) - lmax) / temperature), i);
  std::stable_sort(q.begin(), q.end(), [](auto& a, auto& b) { return a.first > b.first; });
  double total = 0;
  for (auto& e : q) total += e.first;
  double keep = 0;
  size_t n = 0;
  const double nucleus = std::clamp(top_p, 1e-9, 1.0) * total;
  while (n < q.size() && (n == 0 || keep < nucleus)) keep += q[n++].first;
  q.resize(n);
  double u = rng.next() * keep;
  for (auto& e : q) {
    if (u < e.first || &e == &q.back()) {
      if (logprob) *logprob += std::log(e.first / keep);
      return e.second;
    }
    u -= e.first;
  }
  return q.back().second;
}

// Names of graph parameters a function text reads (get_float1('x') ...), '$' builtins aside.
std::vector<std::string> referenced_params(const std::string& text) {
  static const std::regex re(R"(get_[a-z0-9]+\(\s*'([^']*)'\s*\))");
  std::vector<std::string> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
       ++it)
    out.push_back((*it)[1].str());
  return out;
}

float round3(float v) {
  return std::round(std::clamp(v, 0.f, 1.f) * 1000.f) / 1000.f;
}

// A parameter value the table gives as text, and the value the CompactSBS reader makes of it
// (nullopt: it refuses the text).
using ValueTexts = std::map<std::string, std::optional<Param>>;

}  // namespace

struct EmbeddedModel::Impl {
  const Catalog* catalog;
  std::map<std::string, Table> tables;
  std::map<std::string, ValueTexts> values;  // "type|param" -> every `pval` text, read once
  std::vector<std::string> vocab;            // proposable catalog types, then "output", then "END"
  std::vector<const NodeDef*> vocab_def;
  int n_types = 0;  // proposable catalog types in vocab
  // Looks: the next-type counts summed over every code (the marginal the lift divides by).
  Row look_marginal;
  // The look features of the last target seen (a search asks with one target many times).
  mutable std::mutex target_mutex;
  mutable uint64_t target_hash = 0;
  mutable std::shared_ptr<const TextureFeatures> target_features;

  std::shared_ptr<const TextureFeatures> features_of_target(const Image& target) const {
    Hasher h(0x100cu);
    h.add_u64(static_cast<uint64_t>(target.width()) << 32 | static_cast<uint64_t>(target.height()));
    h.add_u64(target.channels());
    h.add_bytes(target.data(), target.pixel_count() * target.channels() * sizeof(float));
    std::lock_guard<std::mutex> lock(target_mutex);
    if (!target_features || target_hash != h.value()) {
      target_features = std::make_shared<TextureFeatures>(texture_features(target, kLookSize));
      target_hash = h.value();
    }
    return target_features;
  }

  const Row* row(const std::string& table, const std::string& ctx) const {
    auto t = tables.find(table);
    if (t == tables.end()) return nullptr;
    auto r = t->second.find(ctx);
    return r == t->second.end() ? nullptr : &r->second;
  }
  // Witten-Bell: mixes the row's relative frequencies with the backoff by the row's novelty.
  static double wb(const Row* r, const std::string& outcome, double base) {
    if (!r || r->total == 0) return base;
    return (static_cast<double>(r->get(outcome)) + r->distinct * base) /
           static_cast<double>(r->total + r->distinct);
  }
  // Base distribution of a node-type outcome table: frequencies plus a uniform share.
  double base(const std::string& table, const std::string& outcome, int vocab_size) const {
    const Row* r = row(table, "");
    double u = 1.0 / std::max(1, vocab_size);
    if (!r || r->total == 0) return u;
    return (1 - kUniformShare) * r->get(outcome) / static_cast<double>(r->total) +
           kUniformShare * u;
  }
  // The value `text` of the `pval` row `key` reads to (nullopt: the reader refuses it).
  std::optional<Param> value(const std::string& key, const std::string& text) const {
    auto row = values.find(key);
    if (row == values.end()) return std::nullopt;
    auto it = row->second.find(text);
    return it == row->second.end() ? std::nullopt : it->second;
  }
  double bucket_prob(const std::string& table, const std::string& outcome, int buckets) const {
    const Row* r = row(table, "");
    int64_t c = r ? r->get(outcome) : 0, n = r ? r->total : 0;
    return (c + 1.0) / (n + static_cast<double>(buckets));
  }
};

// ---- one sampling step ----

namespace {

struct Palette {
  bool valid = false;
  std::array<std::array<float, 3>, 5> keys{};  // colours at luminance quantiles 0.1 .. 0.9
  std::array<float, 3> mean{};
};

Palette target_palette(const Image* target) {
  Palette p;
  if (!target || target->empty()) return p;
  std::vector<std::pair<float, std::array<float, 3>>> px;
  const int step = std::max(1, std::min(target->width(), target->height()) / 48);
  for (int y = 0; y < target->height(); y += step)
    for (int x = 0; x < target->width(); x += step) {
      const float* v = target->at(x, y);
      std::array<float, 3> c = target->channels() == 4 ? std::array<float, 3>{v[0], v[1], v[2]}
                                                       : std::array<float, 3>{v[0], v[0], v[0]};
      px.emplace_back(0.2126f * c[0] + 0.7152f * c[1] + 0.0722f * c[2], c);
    }
  if (px.empty()) return p;
  std::stable_sort(px.begin(), px.end(), [](auto& a, auto& b) { return a.first < b.first; });
  for (auto& e : px)
    for (int k = 0; k < 3; ++k) p.mean[k] += e.second[k] / px.size();
  for (int q = 0; q < 5; ++q) {
    // Mean colour of the pixels within +-5% of the quantile.
    size_t mid = static_cast<size_t>((0.1 + 0.2 * q) * (px.size() - 1));
    size_t half = std::max<size_t>(1, px.size() / 20);
    size_t lo = mid > half ? mid - half : 0, hi = std::min(px.size(), mid + half + 1);
    std::array<float, 3> c{};
    for (size_t i = lo; i < hi; ++i)
      for (int k = 0; k < 3; ++k) c[k] += px[i].second[k] / (hi - lo);
    for (int k = 0; k < 3; ++k) p.keys[q][k] = round3(c[k]);
  }
  for (int k = 0; k < 3; ++k) p.mean[k] = round3(p.mean[k]);
  p.valid = true;
  return p;
}

struct Step {
  const EmbeddedModel::Impl& m;
  const GenerationContext& ctx;
  const SampleOptions& opt;
  std::vector<SeqNode> seq;
  std::set<std::string> ids;
  std::set<std::string> graph_params;
  std::vector<int> sources;  // usable as inputs: non-output nodes
  Palette palette;
  const Row* look = nullptr;  // the look counts of what the preview lacks (null: none)

  int n() const { return static_cast<int>(seq.size()); }

  // How much more often `t` follows this look than it follows any: (count + k) / (expected + k),
  // k = 5 counts of smoothing, clamped to [1/4, 4].
  double look_lift(const std::string& t) const {
    if (!look || m.look_marginal.total == 0) return 1;
    const double marginal =
        static_cast<double>(m.look_marginal.get(t)) / static_cast<double>(m.look_marginal.total);
    const double expected = marginal * static_cast<double>(look->total);
    constexpr double k = 5;
    return std::clamp((static_cast<double>(look->get(t)) + k) / (expected + k), 0.25, 4.0);
  }

  std::string fresh_id(const std::string& stem) const {
    if (!ids.count(stem) && compact::is_valid_node_id(stem)) return stem;
    for (int k = 1;; ++k) {
      std::string id = stem + "_" + std::to_string(k);
      if (!ids.count(id)) return id;
    }
  }

  bool proposable(const NodeDef* d) const {
    if (!d || !proposed_type(*d)) return false;
    if (sources.empty())
      for (const PortDef& p : d->inputs)
        if (p.required) return false;
    return true;
  }

  // The masked next-token distribution over m.vocab (not normalized).
  std::vector<double> type_weights() const {
    const StepKeys k = step_keys(seq);
    const Row* r3 = m.row("type3", k.k3);
    const Row* r2 = m.row("type2", k.k2);
    const Row* r1 = m.row("type1", k.k1);
    bool missing = false;
    for (const char* u : kPbrUsages) missing |= !usage_present(seq, u);
    const int v = static_cast<int>(m.vocab.size());
    std::vector<double> w(v, 0.0);
    for (int i = 0; i < v; ++i) {
      const std::string& t = m.vocab[i];
      bool allowed;
      if (t == kEndOfGraph)
        allowed = !missing;
      else if (t == kOutputToken)
        allowed = missing && !sources.empty();
      else
        allowed = n() < kSoftNodeCap && proposable(m.vocab_def[i]);
      if (!allowed) continue;
      double p = m.base("type0", t, v);
      p = m.wb(r1, t, p);
      p = m.wb(r2, t, p);
      p = m.wb(r3, t, p);
      w[i] = p * look_lift(t);
    }
    return w;
  }

  double src_type_prob(const std::string& dst_type, const PortDef& port,
                       const std::string& src_type) const {
    double p = m.base("src0", src_type, m.n_types);
    p = m.wb(m.row("src2", port_key(port.type)), src_type, p);
    return m.wb(m.row("src3", dst_type + "|" + port.name), src_type, p);
  }
  double feed_prob(const std::string& usage, const std::string& src_type) const {
    return m.wb(m.row("feed", usage), src_type, m.base("src0", src_type, m.n_types));
  }
  double recency(int j, const std::string& pre) const {
    return m.bucket_prob(pre + "dist", distance_bucket(n() - j), 6) *
           m.bucket_prob(pre + "open", seq[j].consumed ? "used" : "open", 2);
  }

  // The source (a node, and its output when it has several) of an input `port` of a new node
  // of type `dst`.
  Connection pick_source(const std::string& dst, const PortDef& port, std::set<int>& used, Rng& rng,
                         double& lp) {
    // Reading a node another slot of this node already reads is rarer than reading a new one.
    const Row* dup = m.row("dup", "");
    const double p_same = dup ? (dup->get("same") + 1.0) / (dup->total + 2.0) : 0.2;
    std::vector<double> w;
    std::vector<int> outs;
    double pmatch = 1;
    if (port.type == PortType::Gray || port.type == PortType::Color) {
      const Row* r = m.row("match", port_key(port.type));
      pmatch = r ? (r->get("match") + 1.0) / (r->total + 2.0) : 0.9;
    }
    for (int j : sources) {
      const SeqNode& s = seq[j];
      int out = 0;
      if (s.out_names.size() > 1) {
        std::vector<double> ow;
        const Row* r = m.row("srcout", s.type);
        for (const std::string& o : s.out_names) ow.push_back(1.0 + (r ? r->get(o) : 0));
        out = std::max(0, choose(ow, opt.temperature, 1.0, rng, nullptr));
      }
      outs.push_back(out);
      double p = src_type_prob(dst, port, s.type) * recency(j, "");
      if (!used.empty()) p *= used.count(j) ? p_same : 1 - p_same;
      if (port.type == PortType::Gray || port.type == PortType::Color) {
        bool have = out < static_cast<int>(s.color.size()) && s.color[out];
        p *= (have == (port.type == PortType::Color)) ? pmatch : 1 - pmatch;
      }
      w.push_back(p);
    }
    int k = choose(w, opt.temperature, opt.top_p, rng, &lp);
    used.insert(sources[k]);
    const SeqNode& s = seq[sources[k]];
    if (outs[k] == 0 || s.out_names.size() <= 1) return Connection{s.id, {}};
    return Connection{s.id, s.out_names[outs[k]]};
  }

  bool value_usable(const std::string& text) const {
    if (text.find('#') != std::string::npos) return false;  // value inputs are not generated
    for (const std::string& p : referenced_params(text))
      if (p.empty() || (p[0] != '$' && !graph_params.count(p))) return false;
    return true;
  }

  // A value drawn for parameter `p` of a new node: unset leaves it at its default; set without
  // a value when the drawn text does not read (the node then keeps every default).
  struct Pick {
    bool set = false;
    std::optional<Param> param;
  };

  // The target palette as values: a gradient of its five colours, its mean colour.
  static Param palette_gradient(const Palette& pal) {
    Gradient g;
    for (int q = 0; q < 5; ++q) {
      GradientKey key;
      key.position = q * 0.25f;
      key.color = {pal.keys[q][0], pal.keys[q][1], pal.keys[q][2], 1.f};
      g.push_back(key);
    }
    Param prm;
    prm.value = std::move(g);
    return prm;
  }
  static Param palette_color(const Palette& pal) {
    Param prm;
    prm.value = Float4{pal.mean[0], pal.mean[1], pal.mean[2], 1.f};
    return prm;
  }

  Pick pick_value(const std::string& type, const ParamDef& p, Rng& rng, double& lp) {
    const std::string key = type + "|" + p.name;
    const Row* set = m.row("pset", key);
    if (!set) return {};
    // The target's palette can replace a colour value: the only conditioning on image content.
    if (palette.valid && rng.next() < 0.5) {
      if (p.type == ValueType::Gradient) return {true, palette_gradient(palette)};
      if (p.type == ValueType::Float4 && p.name.find("color") != std::string::npos &&
          set->get("1") > 0)
        return {true, palette_color(palette)};
    }
    std::vector<double> sw = {set->get("0") + 1.0, static_cast<double>(set->get("1"))};
    if (choose(sw, opt.temperature, 1.0, rng, &lp) != 1) return {};
    const Row* vals = m.row("pval", key);
    if (!vals) return {};
    std::vector<std::string> texts;
    for (const auto& [t, c] : vals->c)
      if (value_usable(t)) texts.push_back(t);
    std::sort(texts.begin(), texts.end());  // unordered_map order is not deterministic
    std::vector<double> w;
    for (auto& t : texts) w.push_back(static_cast<double>(vals->get(t)));
    int k = choose(w, opt.temperature, opt.top_p, rng, &lp);
    if (k < 0) return {};
    return {true, m.value(key, texts[k])};
  }

  // A new node of type `d` in the IR: inputs from the graph so far, drawn parameter values.
  Node build_node(const NodeDef& d, Rng& rng, double& lp) {
    Node n;
    n.id = fresh_id(d.name);
    n.type = d.name;
    std::set<int> used;
    for (const PortDef& p : d.inputs) {
      if (sources.empty()) break;
      bool connect = p.required;
      if (!connect) {
        const Row* r = m.row("slot", d.name + "|" + p.name);
        double prior = p.primary ? 0.7 : 0.3;
        double c1 = r ? r->get("1") : 0, c0 = r ? r->get("0") : 0;
        double p1 = (c1 + 2 * prior) / (c1 + c0 + 2);
        connect = choose({1 - p1, p1}, opt.temperature, 1.0, rng, &lp) == 1;
      }
      if (!connect) continue;
      n.inputs[p.name] = pick_source(d.name, p, used, rng, lp);
    }
    bool readable = true;
    for (const ParamDef& p : d.params) {
      // Common parameters (output size, format, tiling...) change resolution and storage, not
      // the look: generated nodes keep the inherited ones.
      if (p.common) continue;
      Pick v = pick_value(d.name, p, rng, lp);
      if (!v.set) continue;
      if (v.param)
        n.params[p.name] = std::move(*v.param);
      else
        readable = false;
    }
    if (!readable) n.params.clear();  // a drawn value does not read: every default instead
    return n;
  }

  // Channel (colour?) of the first output of `node` appended to the graph.
  std::optional<bool> new_node_color(const Node& node) const {
    Graph g = ctx.graph ? *ctx.graph : Graph{};
    g.nodes.push_back(node);
    GraphTypes t = infer_types(g, *m.catalog);
    if (t.outputs.back().empty()) return std::nullopt;
    return t.outputs.back()[0] == PortType::Color;
  }

  // An output node of a missing PBR usage, or first the node that should feed it.
  std::optional<Node> output_or_feeder(Rng& rng, double& lp) {
    std::vector<std::string> missing;
    for (const char* u : kPbrUsages)
      if (!usage_present(seq, u)) missing.push_back(u);
    std::vector<double> uw;
    const Row* ur = m.row("usage", usage_key(seq));
    const Row* u0 = m.row("usage0", "");
    for (const std::string& u : missing) uw.push_back(m.wb(ur, u, m.wb(u0, u, 0.2)));
    int ui = choose(uw, opt.temperature, opt.top_p, rng, &lp);
    const std::string usage = missing[ui];
    const bool want_color = usage_wants_color(usage);

    // Feeder candidates already in the graph.
    double best_type = 0;
    for (int i = 0; i < m.n_types; ++i)
      best_type = std::max(best_type, feed_prob(usage, m.vocab[i]));
    std::vector<double> fw;
    bool good = false;
    for (int j : sources) {
      const SeqNode& s = seq[j];
      bool match = !s.color.empty() && s.color[0] == want_color;
      double pf = feed_prob(usage, s.type);
      // Sensible: a type seen feeding this usage, and not much rarer there than the best one.
      const Row* fr = m.row("feed", usage);
      bool sensible = match && (!fr || (fr->get(s.type) > 0 && pf >= 0.25 * best_type));
      good |= sensible;
      fw.push_back(sensible ? pf * recency(j, "o") : 0.0);
    }
    if (good) {
      int k = choose(fw, opt.temperature, opt.top_p, rng, &lp);
      std::string stem = usage;
      std::transform(stem.begin(), stem.end(), stem.begin(), ::tolower);
      Node out;
      out.id = fresh_id(stem);
      out.type = "output";
      out.params["usage"].value = usage;
      out.params["identifier"].value = stem;
      out.inputs["inputNodeOutput"] = Connection{seq[sources[k]].id, {}};
      return out;
    }
    // No sensible feeder yet: propose one (e.g. `normal` from a height-like gray node).
    std::vector<double> tw(m.n_types, 0.0);
    for (int i = 0; i < m.n_types; ++i) {
      const NodeDef* d = m.vocab_def[i];
      if (!proposable(d) || d->outputs.empty()) continue;
      PortType t = d->outputs[0].type;
      double c = t == PortType::Variant || t == PortType::Any ? 0.5
                 : (t == PortType::Color) == want_color       ? 1.0
                                                              : 0.01;
      tw[i] = feed_prob(usage, m.vocab[i]) * c;
    }
    std::optional<Node> fallback;
    for (int attempt = 0; attempt < 6; ++attempt) {
      double alp = 0;
      int k = choose(tw, opt.temperature, opt.top_p, rng, &alp);
      if (k < 0) break;
      Node n = build_node(*m.vocab_def[k], rng, alp);
      if (!fallback) fallback = n;
      if (new_node_color(n) == want_color) {
        lp += alp;
        return n;
      }
    }
    return fallback;
  }

  Candidate sample(uint64_t seed) {
    Rng rng{seed};
    Candidate c;
    std::vector<double> w = type_weights();
    int k = choose(w, opt.temperature, opt.top_p, rng, &c.logprob);
    if (k < 0) return c;
    const std::string& tok = m.vocab[k];
    if (tok == kEndOfGraph) {
      c.text = kEndOfGraph;
    } else if (tok == kOutputToken) {
      c.node = output_or_feeder(rng, c.logprob);
    } else {
      c.node = build_node(*m.vocab_def[k], rng, c.logprob);
    }
    if (c.node) {
      // The text the node is proposed as: the writer's line (a node it cannot print is none).
      try {
        c.text = write_compact_node(*c.node, *m.catalog);
        c.text.pop_back();  // the line's newline
      } catch (const UserError&) {
        c.node.reset();
      }
    }
    return c;
  }
};

}  // namespace

EmbeddedModel::EmbeddedModel(EmbeddedStats stats, std::string name, const Catalog& catalog)
    : stats_(std::move(stats)), name_(std::move(name)), catalog_(&catalog) {
  auto impl = std::make_shared<Impl>();
  impl->catalog = &catalog;
  for (const auto& [tname, table] : stats_.tables) {
    Table& t = impl->tables[tname];
    for (const auto& [ctx, row] : table) {
      Row& r = t[ctx];
      for (const auto& [o, c] : row) {
        r.c.emplace(o, c);
        r.total += c;
        r.distinct += c > 0;
      }
    }
  }
  // Every value text, read once into the IR: the sampler builds nodes, the writer prints them.
  if (auto pval = stats_.tables.find("pval"); pval != stats_.tables.end())
    for (const auto& [key, texts] : pval->second) {
      const size_t bar = key.find('|');
      if (bar == std::string::npos) continue;
      ValueTexts& row = impl->values[key];
      for (const auto& [text, count] : texts)
        row.emplace(text, param_from_text(key.substr(0, bar), key.substr(bar + 1), text, catalog));
    }
  std::vector<const NodeDef*> defs;
  for (const auto& d : catalog.nodes())
    if (proposed_type(*d)) defs.push_back(d.get());
  std::sort(defs.begin(), defs.end(), [](auto* a, auto* b) { return a->name < b->name; });
  for (const NodeDef* d : defs) {
    impl->vocab.push_back(d->name);
    impl->vocab_def.push_back(d);
  }
  impl->n_types = static_cast<int>(defs.size());
  if (auto looks = impl->tables.find(kLookTable); looks != impl->tables.end())
    for (const auto& [code, row] : looks->second)
      for (const auto& [t, c] : row.c) {
        impl->look_marginal.c[t] += c;
        impl->look_marginal.total += c;
      }
  impl->vocab.push_back(kOutputToken);
  impl->vocab_def.push_back(nullptr);
  impl->vocab.push_back(kEndOfGraph);
  impl->vocab_def.push_back(nullptr);
  impl_ = std::move(impl);
}

namespace {

Step make_step(const EmbeddedModel::Impl& m, const GenerationContext& ctx,
               const SampleOptions& opt) {
  Step s{m, ctx, opt, {}, {}, {}, {}, {}};
  static const Graph kEmpty;
  const Graph& g = ctx.graph ? *ctx.graph : kEmpty;
  // The search's colours (from execution) when it gives them, else static inference.
  GraphTypes types;
  bool have = ctx.nodes.size() == g.nodes.size();
  for (const NodeState& ns : ctx.nodes) have &= !ns.color.empty();
  if (have && !g.nodes.empty()) {
    types = infer_types(g, *m.catalog);
    for (size_t i = 0; i < ctx.nodes.size(); ++i) {
      types.outputs[i].clear();
      for (bool c : ctx.nodes[i].color)
        types.outputs[i].push_back(c ? PortType::Color : PortType::Gray);
    }
    s.seq = make_sequence(g, *m.catalog, &types);
  } else {
    s.seq = make_sequence(g, *m.catalog);
  }
  for (size_t i = 0; i < s.seq.size(); ++i) {
    s.ids.insert(s.seq[i].id);
    if (!s.seq[i].output && !s.seq[i].out_names.empty()) s.sources.push_back(static_cast<int>(i));
  }
  for (const GraphParam& p : g.params) s.graph_params.insert(p.id);
  s.palette = target_palette(ctx.target);
  // The look: the target against the latest node's preview (prompts without previews, the text
  // mode, give the model no look).
  if (ctx.target && !ctx.target->empty()) {
    const ImagePtr preview = ctx.nodes.empty() ? nullptr : ctx.nodes.back().preview;
    if (ctx.nodes.empty() || preview) {
      const auto target = m.features_of_target(*ctx.target);
      const TextureFeatures pf =
          preview ? texture_features(*preview, kLookSize) : empty_preview_features();
      s.look = m.row(kLookTable, look_code(*target, pf));
    }
  }
  return s;
}

}  // namespace

std::vector<std::pair<std::string, double>> EmbeddedModel::type_distribution(
    const GenerationContext& ctx) const {
  SampleOptions opt;
  Step s = make_step(*impl_, ctx, opt);
  std::vector<double> w = s.type_weights();
  double total = std::accumulate(w.begin(), w.end(), 0.0);
  std::vector<std::pair<std::string, double>> out;
  for (size_t i = 0; i < w.size(); ++i)
    if (w[i] > 0) out.emplace_back(impl_->vocab[i], w[i] / total);
  std::stable_sort(out.begin(), out.end(), [](auto& a, auto& b) { return a.second > b.second; });
  return out;
}

std::vector<Candidate> EmbeddedModel::next_nodes(const GenerationContext& ctx,
                                                 const SampleOptions& options) {
  Step s = make_step(*impl_, ctx, options);
  Hasher h(options.seed);
  h.add_u64(s.seq.size());
  for (const SeqNode& n : s.seq) h.add_string(n.id).add_string(n.type);
  const uint64_t base = h.value();
  const int want = std::max(1, options.n);
  std::vector<Candidate> out;
  std::set<std::string> seen;
  // Distinct candidates; at temperature 0 every draw is the mode, so one is enough.
  const int attempts = options.temperature <= 0 ? 1 : 4 * want;
  for (int a = 0; a < attempts && static_cast<int>(out.size()) < want; ++a) {
    Candidate c = s.sample(hash_u64(base, a));
    if (c.text.empty() || !seen.insert(c.text).second) continue;
    out.push_back(std::move(c));
  }
  return out;
}

// ---- files ----

std::string default_embedded_model_path() {
  if (const char* env = std::getenv("MM_EMBEDDED_MODEL"); env && *env) return env;
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (const fs::path& p :
         {exe.parent_path() / "models" / "default_model.json",
          exe.parent_path().parent_path() / "share" / "multimat" / "default_model.json"})
      if (fs::is_regular_file(p, ec)) return p.string();
  }
  return MM_DEFAULT_MODEL_PATH;
}

std::unique_ptr<EmbeddedModel> load_embedded_model_file(const std::string& path) {
  std::string file = path.empty() ? default_embedded_model_path() : path;
  std::error_code ec;
  if (file.empty() || !fs::is_regular_file(file, ec)) {
    Diagnostic d;
    d.file = file.empty() ? "(default embedded model)" : file;
    d.message = path.empty()
                    ? "the default embedded model was not found (the build trains it: build the "
                      "default_model target, or set MM_EMBEDDED_MODEL)"
                    : "embedded model file not found";
    throw UserError(d);
  }
  EmbeddedStats stats = embedded_stats_from_json(read_file(file, 256ull << 20), file);
  return std::make_unique<EmbeddedModel>(std::move(stats),
                                         "embedded:" + fs::path(file).stem().string());
}

std::unique_ptr<Model> load_embedded_model(const std::string& path) {
  return load_embedded_model_file(path);
}

}  // namespace mm
