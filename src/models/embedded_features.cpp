#include "models/embedded_features.h"

#include <algorithm>
#include <cmath>

#include "compact/compact.h"
#include "compact/compact_text.h"
#include "core/diagnostic.h"

namespace mm::embedded {

std::vector<SeqNode> make_sequence(const Graph& g, const Catalog& catalog,
                                   const GraphTypes* types) {
  GraphTypes inferred;
  if (!types) {
    inferred = infer_types(g, catalog);
    types = &inferred;
  }
  std::vector<SeqNode> seq;
  seq.reserve(g.nodes.size());
  std::map<std::string, int> index;
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const Node& n = g.nodes[i];
    SeqNode s;
    s.id = n.id;
    s.def = catalog.find(n.type);
    s.type = s.def ? n.type : kUnknownToken;
    s.output = s.def && s.def->kind == NodeKind::Output;
    if (s.output) {
      auto it = n.params.find("usage");
      if (it != n.params.end())
        if (auto u = std::get_if<std::string>(&it->second.value)) s.usage = canonical_usage(*u);
    }
    const NodeDef* d = node_def(n, catalog);
    if (d)
      for (const PortDef& o : d->outputs) s.out_names.push_back(o.name);
    if (i < types->outputs.size())
      for (PortType t : types->outputs[i]) s.color.push_back(t == PortType::Color);
    s.color.resize(s.out_names.size(), false);
    // Reading a source marks it consumed (sources are always earlier in CompactSBS order).
    for (const auto& [slot, c] : n.inputs) {
      auto it = index.find(c.node);
      if (it != index.end()) seq[it->second].consumed = true;
    }
    index.emplace(n.id, static_cast<int>(i));
    seq.push_back(std::move(s));
  }
  return seq;
}

std::string size_bucket(int i) {
  static const int bounds[] = {65, 33, 17, 9, 5, 3, 2, 1, 0};
  for (int b : bounds)
    if (i >= b) return std::to_string(b);
  return "0";
}

std::string distance_bucket(int d) {
  static const int bounds[] = {17, 9, 5, 3, 2, 1};
  for (int b : bounds)
    if (d >= b) return std::to_string(b);
  return "1";
}

std::string port_key(PortType t) {
  return std::string(port_type_name(t));  // the catalog's names: gray, color, variant, any
}

int output_count(const std::vector<SeqNode>& seq) {
  int n = 0;
  for (const SeqNode& s : seq) n += s.output;
  return n;
}

StepKeys step_keys(const std::vector<SeqNode>& seq) {
  const int n = static_cast<int>(seq.size());
  std::string p1 = n >= 1 ? seq[n - 1].type : kStartToken;
  std::string p2 = n >= 2 ? seq[n - 2].type : kStartToken;
  if (n >= 1 && seq[n - 1].output) p1 = kOutputToken;
  if (n >= 2 && seq[n - 2].output) p2 = kOutputToken;
  // (Appended rather than "o" + to_string(): GCC 12 warns falsely about the latter at -O3.)
  std::string o = "o";
  o += std::to_string(std::min(output_count(seq), 5));
  // Open ends: nodes nobody reads yet, by the channel of their first output.
  bool open_gray = false, open_color = false;
  for (const SeqNode& s : seq) {
    if (s.output || s.consumed || s.color.empty()) continue;
    (s.color[0] ? open_color : open_gray) = true;
  }
  std::string open = std::string(open_gray ? "g" : "-") + (open_color ? "c" : "-");
  return {p2 + " " + p1 + " " + o, p1 + " " + o, o + " " + size_bucket(n) + " " + open};
}

std::string usage_key(const std::vector<SeqNode>& seq) {
  std::string k;
  for (const char* u : kPbrUsages) {
    if (!usage_present(seq, u)) continue;
    if (!k.empty()) k += ',';
    k += u;
  }
  return k.empty() ? "-" : k;
}

bool usage_present(const std::vector<SeqNode>& seq, const std::string& usage) {
  for (const SeqNode& s : seq)
    if (s.output && s.usage == usage) return true;
  return false;
}

bool usage_wants_color(const std::string& usage) {
  return usage == "baseColor" || usage == "normal";
}

std::string param_text(const Node& n, const std::string& param, const Catalog& catalog) {
  auto it = n.params.find(param);
  if (it == n.params.end()) return {};
  Node m;
  m.id = "x";
  m.type = n.type;
  m.params.emplace(param, it->second);
  std::string text;
  try {
    text = write_compact_node(m, catalog);
  } catch (const UserError&) {
    return {};
  }
  const std::string prefix = "params: {" + param + ": ";
  size_t pos = text.find(prefix);
  if (pos == std::string::npos || text.size() < pos + prefix.size() + 3) return {};
  if (text.compare(text.size() - 3, 3, "}}\n") != 0) return {};
  size_t start = pos + prefix.size();
  return text.substr(start, text.size() - 3 - start);
}

std::optional<Param> param_from_text(const std::string& type, const std::string& param,
                                     const std::string& text, const Catalog& catalog) {
  // The one-parameter node param_text cut the value from.
  const std::string line = "- {id: x, type: " + compact::quote(type) + ", params: {" +
                           compact::quote(param) + ": " + text + "}}";
  try {
    Node n = read_compact_node(line, catalog);
    auto it = n.params.find(param);
    if (it == n.params.end() || n.params.size() != 1) return std::nullopt;
    return it->second;
  } catch (const UserError&) {
    return std::nullopt;
  }
}

namespace {

double band_energy(const TextureFeatures& f, int from, int to) {
  double e = 0;
  for (int s = from; s < std::min(to, static_cast<int>(f.energy.size())); ++s) e += f.energy[s];
  return e;
}

// How much the spectrum's power concentrates on one orientation: max / mean - 1 over the
// orientation bins (0 for an isotropic texture).
double anisotropy(const TextureFeatures& f) {
  constexpr int kAngular = 8;
  if (f.spectrum.size() % kAngular != 0 || f.spectrum.empty()) return 0;
  double ang[kAngular] = {};
  for (size_t i = 0; i < f.spectrum.size(); ++i) ang[i % kAngular] += std::exp(f.spectrum[i]);
  double mx = 0, mean = 0;
  for (double a : ang) {
    mx = std::max(mx, a);
    mean += a / kAngular;
  }
  return mean > 0 ? mx / mean - 1 : 0;
}

char compare_energy(double target, double preview) {
  const double r = std::log(target + 1e-3) - std::log(preview + 1e-3);
  return r > 0.7 ? 'L' : (r < -0.7 ? 'X' : '=');
}

}  // namespace

std::string look_code(const TextureFeatures& t, const TextureFeatures& p) {
  const int half = t.scales / 2;
  std::string code = "f";
  code += compare_energy(band_energy(t, 0, half), band_energy(p, 0, half));
  code += " c";
  code += compare_energy(band_energy(t, half, t.scales), band_energy(p, half, p.scales));
  const double ct = std::hypot(t.mean_lab[1], t.mean_lab[2]);
  const double cp = std::hypot(p.mean_lab[1], p.mean_lab[2]);
  code += ct > cp + 8 ? " kL" : " k=";
  // An isotropic texture measures about 0.27 (the bins hold unequal numbers of frequencies).
  code += anisotropy(t) > 0.6 && anisotropy(p) < 0.4 ? " dL" : " d=";
  return code;
}

const TextureFeatures& empty_preview_features() {
  static const TextureFeatures f =
      texture_features(Image(kLookSize, kLookSize, 4, 0.5f), kLookSize);
  return f;
}

}  // namespace mm::embedded
