// The starter material library (materials/*.yaml), file by file and as a whole.
//
// Per file (parameterised by file name): the header comment, validation, exactly the five PBR
// outputs, 10..128 nodes, at least two exposed parameters that each change the output, the
// canonical CompactSBS text, the round trip CompactSBS -> .sbs -> CompactSBS, tiling; execution
// at 512² (Heavy*, not under the sanitizers) and 2048² (Slow*, not in CI).
// The library: uses function graphs, pixel processors and FX-maps; no two materials are
// near-duplicates by graph or by render.
//
// Documented thresholds (also in materials/README.md):
// - Tiling: the step across a map's border (last to first column or row, mean absolute
//   difference) is at most 1.25 times the largest step between neighbouring columns or rows
//   inside it (plus 1e-3).
// - kParamEffect: an exposed parameter is "meaningful" when setting it to its minimum and to its
//   maximum (others at their defaults, 128²) changes some output by at least this mean absolute
//   difference (values in [0, 1]; RGB channels of colour maps).
// - kGraphSimilarityMax: graph similarity of two materials is 2 LCS(a, b) / (|a| + |b|) over
//   their node-type sequences in file (topological) order, output nodes left out; above this
//   they are near-duplicates.
// - kRenderDistanceMin: render distance is the mean absolute RGB difference of their 128² plane
//   renders at default parameters; below this they are near-duplicates.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "compact/compact.h"
#include "core/file_util.h"
#include "engine/engine.h"
#include "graph/validate.h"
#include "render/pbr.h"
#include "sbs/sbs_reader.h"
#include "sbs/sbs_writer.h"

namespace mm {
namespace {

namespace fs = std::filesystem;

constexpr double kParamEffect = 0.01;
constexpr double kGraphSimilarityMax = 0.9;
constexpr double kRenderDistanceMin = 0.03;
constexpr int kMinNodes = 10, kMaxNodes = 128;

const char* const kPbrUsages[] = {"baseColor", "normal", "roughness", "metallic", "height"};

fs::path materials_dir() {
  return fs::path(MM_SOURCE_DIR) / "materials";
}

std::vector<std::string> material_names() {
  std::vector<std::string> out;
  if (!fs::is_directory(materials_dir())) return out;
  for (const auto& e : fs::directory_iterator(materials_dir()))
    if (e.path().extension() == ".yaml" && e.path().stem() != "split")
      out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

fs::path material_path(const std::string& name) {
  return materials_dir() / (name + ".yaml");
}

// The leading comment lines of a file ("# ..."), and the rest.
struct SplitText {
  std::vector<std::string> header;
  std::string body;
};

SplitText split_header(const std::string& text) {
  SplitText s;
  size_t pos = 0;
  while (pos < text.size() && text[pos] == '#') {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    s.header.push_back(text.substr(pos, end - pos));
    pos = end + 1;
  }
  s.body = pos < text.size() ? text.substr(pos) : std::string();
  return s;
}

Graph load(const std::string& name) {
  fs::path p = material_path(name);
  return read_compact_graph(read_file(p), Catalog::builtin(), p.string());
}

// The ids the .sbs reader gives the nodes (.sbs files have no node names): <type>_<k> in node
// order, k counting per type. Connections follow the renaming.
Graph with_reader_ids(Graph g) {
  std::map<std::string, std::string> rename;
  std::map<std::string, int> counters;
  std::set<std::string> used;
  for (Node& n : g.nodes) {
    std::string id;
    do {
      id = n.type + "_" + std::to_string(++counters[n.type]);
    } while (used.count(id));
    used.insert(id);
    rename[n.id] = id;
    n.id = id;
  }
  for (Node& n : g.nodes)
    for (auto& [slot, c] : n.inputs) c.node = rename.at(c.node);
  return g;
}

// Mean absolute difference, RGB only for colour images.
double map_difference(const Image& a, const Image& b) {
  if (a.width() != b.width() || a.height() != b.height() || a.channels() != b.channels())
    return 1.0;
  const int c = a.channels(), used = c == 4 ? 3 : c;
  double s = 0;
  for (size_t p = 0; p < a.pixel_count(); ++p)
    for (int k = 0; k < used; ++k) s += std::abs(a.data()[p * c + k] - b.data()[p * c + k]);
  return s / (static_cast<double>(a.pixel_count()) * used);
}

double stddev(const Image& img) {
  double s = 0, s2 = 0;
  for (size_t i = 0; i < img.size(); ++i) {
    s += img.data()[i];
    s2 += double(img.data()[i]) * img.data()[i];
  }
  const double m = s / img.size();
  return std::sqrt(std::max(0.0, s2 / img.size() - m * m));
}

std::string usage_of(const Node& o) {
  auto it = o.params.find("usage");
  if (it == o.params.end()) return "";
  const auto* s = std::get_if<std::string>(&it->second.value);
  return s ? canonical_usage(*s) : "";
}

// The two ends of an exposed parameter's range as values of its type; false when the type has
// no range (string, gradient, curve) or the range is not set.
bool range_ends(const GraphParam& p, Value& lo, Value& hi) {
  const float a = static_cast<float>(p.min.value_or(0)), b = static_cast<float>(p.max.value_or(0));
  const int ia = static_cast<int>(p.min.value_or(0)), ib = static_cast<int>(p.max.value_or(0));
  switch (p.type) {
    case ValueType::Bool:
      lo = false, hi = true;
      return true;
    case ValueType::Int:
      if (!p.enum_items.empty()) {
        lo = int32_t(p.enum_items.front().first), hi = int32_t(p.enum_items.back().first);
        return true;
      }
      if (!p.min || !p.max) return false;
      lo = int32_t(ia), hi = int32_t(ib);
      return true;
    case ValueType::Int2:
      if (!p.min || !p.max) return false;
      lo = Int2{ia, ia}, hi = Int2{ib, ib};
      return true;
    case ValueType::Float:
      if (!p.min || !p.max) return false;
      lo = a, hi = b;
      return true;
    case ValueType::Float2:
      if (!p.min || !p.max) return false;
      lo = Float2{a, a}, hi = Float2{b, b};
      return true;
    case ValueType::Float3:
      if (!p.min || !p.max) return false;
      lo = Float3{a, a, a}, hi = Float3{b, b, b};
      return true;
    case ValueType::Float4:
      if (!p.min || !p.max) return false;
      lo = Float4{a, a, a, 1}, hi = Float4{b, b, b, 1};
      return true;
    default:
      return false;
  }
}

EvalResult evaluate(Engine& engine, const Graph& g, int size_log2,
                    const std::map<std::string, Value>& params = {}) {
  EvalOptions opts;
  opts.size_log2 = Int2{size_log2, size_log2};
  opts.params = params;
  return engine.evaluate(g, opts);
}

class MaterialFile : public ::testing::TestWithParam<std::string> {};
class HeavyMaterialFile : public ::testing::TestWithParam<std::string> {};
class SlowMaterialFile : public ::testing::TestWithParam<std::string> {};

// Reading, header, validation, outputs, size, parameters, canonical text, .sbs round trip.
TEST_P(MaterialFile, Structure) {
  const std::string text = read_file(material_path(GetParam()));
  Graph g = load(GetParam());
  EXPECT_EQ(g.name, GetParam()) << "the graph is named after its file";

  SplitText st = split_header(text);
  ASSERT_GE(st.header.size(), 2u) << "a header comment of at least two lines: what the material "
                                     "is and which exposed parameters matter";
  std::string header;
  for (const auto& l : st.header) header += l + "\n";
  for (const GraphParam& p : g.params)
    EXPECT_NE(header.find("`" + p.id + "`"), std::string::npos)
        << "the header names exposed parameter `" << p.id << "`";

  Diagnostics diags = validate(g, Catalog::builtin());
  EXPECT_FALSE(has_errors(diags)) << to_string(diags);

  std::multiset<std::string> usages;
  for (const Node* o : g.outputs()) usages.insert(usage_of(*o));
  EXPECT_EQ(usages.size(), 5u) << "exactly five outputs";
  for (const char* u : kPbrUsages) EXPECT_EQ(usages.count(u), 1u) << "output " << u;

  EXPECT_GE(static_cast<int>(g.nodes.size()), kMinNodes);
  EXPECT_LE(static_cast<int>(g.nodes.size()), kMaxNodes);

  int ranged = 0;
  for (const GraphParam& p : g.params) {
    Value lo, hi;
    if (range_ends(p, lo, hi)) ++ranged;
    EXPECT_FALSE(p.label.empty()) << "parameter " << p.id << " has a label";
  }
  EXPECT_GE(ranged, 2) << "at least two exposed parameters with a range";

  // The file is in canonical form: its text after the header is what the writer emits.
  EXPECT_EQ(st.body, write_compact_graph(g))
      << "not canonical: rewrite it with scripts/format_material.sh";

  // CompactSBS -> .sbs -> CompactSBS: the same graph (node ids aside, which .sbs does not
  // store) and the same bytes.
  Package pkg = read_sbs(write_sbs(g), GetParam() + ".sbs");
  ASSERT_EQ(pkg.graphs.size(), 1u);
  Graph back = pkg.graphs[0];
  for (Node& n : back.nodes) n.gui_pos.reset();
  Graph expected = with_reader_ids(g);
  EXPECT_EQ(write_compact_graph(back), write_compact_graph(expected));
  EXPECT_TRUE(back == expected) << "the graph IR differs after the .sbs round trip";
}

// Mean absolute difference between column x and column x + 1 (wrapping), or between rows.
double line_step(const Image& img, int i, bool columns) {
  const int w = img.width(), h = img.height(), c = img.channels();
  const int n = columns ? h : w, used = c == 4 ? 3 : c;
  double s = 0;
  for (int t = 0; t < n; ++t) {
    const float* a = columns ? img.at(i, t) : img.at(t, i);
    const float* b = columns ? img.at((i + 1) % w, t) : img.at(t, (i + 1) % h);
    for (int k = 0; k < used; ++k) s += std::abs(a[k] - b[k]);
  }
  return s / (static_cast<double>(n) * used);
}

// A map tiles when the step across its border (last to first column or row) is no larger than
// the largest step between neighbouring columns or rows inside it: a seam of a graph that does
// not tile stands out against smooth content, while the edges of a pattern (tile gaps) are
// allowed at the border as anywhere else.
void expect_tiles(const Image& img) {
  for (bool columns : {true, false}) {
    const int n = columns ? img.width() : img.height();
    double inside = 0;
    for (int i = 0; i + 1 < n; ++i) inside = std::max(inside, line_step(img, i, columns));
    EXPECT_LE(line_step(img, n - 1, columns), 1.25 * inside + 1e-3)
        << "seam across the " << (columns ? "vertical" : "horizontal") << " border";
  }
}

// Every exposed parameter with a range changes the output (minimum vs maximum); the default
// evaluation tiles and its base colour, normal and height are not flat.
TEST_P(MaterialFile, ParametersChangeTheLookAndMapsTile) {
  Graph g = load(GetParam());
  Engine engine;
  EvalResult base = evaluate(engine, g, 7);
  ASSERT_TRUE(base.ok()) << to_string(base.diagnostics);
  for (const Node* o : g.outputs()) {
    SCOPED_TRACE(o->id);
    ImagePtr img = base.image(g, o->id);
    ASSERT_TRUE(img);
    EXPECT_EQ(img->width(), 128);
    const std::string u = usage_of(*o);
    if (u == "baseColor" || u == "normal" || u == "height")
      EXPECT_GT(stddev(*img), 0.005) << "flat map";
    expect_tiles(*img);
  }
  for (const GraphParam& p : g.params) {
    Value lo, hi;
    if (!range_ends(p, lo, hi)) continue;
    SCOPED_TRACE("parameter " + p.id);
    EvalResult rlo = evaluate(engine, g, 7, {{p.id, lo}});
    ASSERT_TRUE(rlo.ok()) << to_string(rlo.diagnostics);
    std::map<std::string, ImagePtr> lo_maps;
    for (const Node* o : g.outputs()) lo_maps[o->id] = rlo.image(g, o->id);
    EvalResult rhi = evaluate(engine, g, 7, {{p.id, hi}});
    ASSERT_TRUE(rhi.ok()) << to_string(rhi.diagnostics);
    double best = 0;
    std::string where;
    for (const Node* o : g.outputs()) {
      double d = map_difference(*lo_maps[o->id], *rhi.image(g, o->id));
      if (d > best) best = d, where = o->id;
    }
    EXPECT_GE(best, kParamEffect) << "minimum and maximum look alike (largest change " << best
                                  << " on " << where << ")";
  }
}

void execute_at(const std::string& name, int size_log2) {
  Graph g = load(name);
  Engine engine;
  auto t0 = std::chrono::steady_clock::now();
  EvalResult r = evaluate(engine, g, size_log2);
  double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(r.ok()) << to_string(r.diagnostics);
  for (const Node* o : g.outputs()) {
    ImagePtr img = r.image(g, o->id);
    ASSERT_TRUE(img) << o->id;
    EXPECT_EQ(img->width(), 1 << size_log2);
    EXPECT_EQ(img->height(), 1 << size_log2);
    bool finite = true;
    for (size_t i = 0; i < img->size() && finite; ++i) finite = std::isfinite(img->data()[i]);
    EXPECT_TRUE(finite) << o->id << " holds NaN or infinity";
    const std::string u = usage_of(*o);
    if (u == "baseColor" || u == "normal" || u == "height")
      EXPECT_GT(stddev(*img), 0.005) << o->id << " is flat";
  }
  std::printf("[ time ] %s at %d²: %.3f s\n", name.c_str(), 1 << size_log2, s);
  ::testing::Test::RecordProperty("seconds", std::to_string(s));
}

TEST_P(HeavyMaterialFile, Execute512) {
  execute_at(GetParam(), 9);
}
TEST_P(SlowMaterialFile, Execute2048) {
  execute_at(GetParam(), 11);
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Materials, MaterialFile, ::testing::ValuesIn(material_names()), test_name);
INSTANTIATE_TEST_SUITE_P(Materials, HeavyMaterialFile, ::testing::ValuesIn(material_names()),
                         test_name);
INSTANTIATE_TEST_SUITE_P(Materials, SlowMaterialFile, ::testing::ValuesIn(material_names()),
                         test_name);

TEST(MaterialLibrary, HasMaterials) {
  EXPECT_FALSE(material_names().empty());
}

// Artists reach for function graphs (parameters driven by exposed parameters), pixel processors
// and FX-maps; the library uses all three.
TEST(MaterialLibrary, UsesFunctionGraphsPixelProcessorsAndFxMaps) {
  int with_functions = 0, with_pixel = 0, with_fxmap = 0;
  const auto names = material_names();
  for (const auto& name : names) {
    Graph g = load(name);
    bool fn = false, px = false, fx = false;
    for (const Node& n : g.nodes) {
      for (const auto& [k, p] : n.params) fn = fn || p.function != nullptr;
      px = px || n.type == "pixelprocessor";
      fx = fx || n.type == "fxmaps";
    }
    with_functions += fn, with_pixel += px, with_fxmap += fx;
  }
  std::printf(
      "[ info ] %zu materials: %d with function graphs, %d with pixel processors, %d "
      "with FX-maps\n",
      names.size(), with_functions, with_pixel, with_fxmap);
  // Exposed parameters reach nodes only through functions: every material has them.
  EXPECT_EQ(with_functions, static_cast<int>(names.size()));
  EXPECT_GE(with_pixel * 10, static_cast<int>(names.size())) << "pixel processors in >= 10%";
  EXPECT_GE(with_fxmap * 10, static_cast<int>(names.size())) << "FX-maps in >= 10%";
}

std::vector<std::string> type_sequence(const Graph& g) {
  std::vector<std::string> s;
  for (const Node& n : g.nodes)
    if (n.type != "output") s.push_back(n.type);
  return s;
}

double graph_similarity(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  if (a.empty() && b.empty()) return 1.0;
  std::vector<int> prev(b.size() + 1, 0), cur(b.size() + 1, 0);
  for (size_t i = 1; i <= a.size(); ++i) {
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = a[i - 1] == b[j - 1] ? prev[j - 1] + 1 : std::max(prev[j], cur[j - 1]);
    std::swap(prev, cur);
  }
  return 2.0 * prev[b.size()] / static_cast<double>(a.size() + b.size());
}

TEST(MaterialLibrary, GraphSimilarityOfKnownSequences) {
  using V = std::vector<std::string>;
  EXPECT_DOUBLE_EQ(graph_similarity(V{"a", "b", "c"}, V{"a", "b", "c"}), 1.0);
  EXPECT_DOUBLE_EQ(graph_similarity(V{"a", "b", "c", "d"}, V{"a", "x", "c", "y"}), 0.5);
  EXPECT_DOUBLE_EQ(graph_similarity(V{"a", "b"}, V{"c"}), 0.0);
  EXPECT_DOUBLE_EQ(graph_similarity(V{"a", "b", "c"}, V{"c", "a", "b", "x", "y"}), 0.5);
}

// No two materials are near-duplicates: every pair differs by graph and by render.
TEST(MaterialLibrary, NoNearDuplicates) {
  const auto names = material_names();
  std::vector<std::vector<std::string>> seqs;
  std::vector<Image> renders;
  RenderOptions ro;
  ro.size = 128;
  ro.supersample = 1;
  for (const auto& name : names) {
    Graph g = load(name);
    seqs.push_back(type_sequence(g));
    Engine engine;
    EvalResult r = evaluate(engine, g, 7);
    ASSERT_TRUE(r.ok()) << name << ": " << to_string(r.diagnostics);
    renders.push_back(render_material(maps_from_outputs(g, r), ro));
  }
  double max_sim = 0, min_dist = 1;
  for (size_t i = 0; i < names.size(); ++i)
    for (size_t j = i + 1; j < names.size(); ++j) {
      const double sim = graph_similarity(seqs[i], seqs[j]);
      const double dist = map_difference(renders[i], renders[j]);
      max_sim = std::max(max_sim, sim), min_dist = std::min(min_dist, dist);
      EXPECT_LE(sim, kGraphSimilarityMax) << names[i] << " and " << names[j] << ": graphs alike";
      EXPECT_GE(dist, kRenderDistanceMin) << names[i] << " and " << names[j] << ": renders alike";
    }
  std::printf("[ info ] largest graph similarity %.3f, smallest render distance %.3f\n", max_sim,
              min_dist);
}

}  // namespace
}  // namespace mm
