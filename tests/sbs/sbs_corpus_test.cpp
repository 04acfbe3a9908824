// Walks the 89 real packages of the corpus: every file reads, every graph round-trips through
// the .sbs writer (and CompactSBS when available) unchanged, and nothing of the source is lost.
#include <gtest/gtest.h>

#include <pugixml.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>

#include "app/package_info.h"
#include "compact/compact.h"
#include "core/file_util.h"
#include "sbs/sbs_reader.h"
#include "sbs/sbs_writer.h"

namespace fs = std::filesystem;
using namespace mm;

namespace {

fs::path corpus_dir() {
  return fs::path(MM_SHARED_DIR) / "corpus" / "sbs";
}

std::vector<fs::path> corpus_files() {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(corpus_dir()))
    if (e.is_regular_file() && e.path().extension() == ".sbs") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// The reader's options for the corpus (the defaults: references are never followed).
SbsReadOptions corpus_options() {
  return {};
}

// Files whose dependency or resource paths leave the package folder (sibling projects, user
// temporary folders), and the kind of reference. They read: references are transcribed.
const std::map<std::string, std::string> kOutsideReferences = {
    {"RedpathN__SDTemplate/Templates/CustomDefault.sbs", "dependency"},
    {"frugbug__sd-nodes-fj/centred_auto_levels/centred_auto_levels.sbs", "dependency"},
    {"frugbug__sd-nodes-fj/highpass_hq/highpass_hq.sbs", "dependency"},
    {"frugbug__sd-nodes-fj/material_blend_custom/material_blend_custom.sbs", "dependency"},
    {"gbtunney__gbt-substance2023/packages/autotransform/src/GBT_Autotransform_v3.sbs",
     "dependency"},
    {"gbtunney__gbt-substance2023/packages/autotransform/tests/Autotransform Tests.sbs",
     "dependency"},
    {"gbtunney__gbt-substance2023/packages/blend-colorize/examples/Examples_Palatte.sbs",
     "dependency"},
    {"gbtunney__gbt-substance2023/packages/blend-colorize/examples/GBT_BlendTools_Examples.sbs",
     "dependency"},
    {"gbtunney__gbt-substance2023/packages/blend-colorize/src/GBT_Palatte.sbs", "dependency"},
    {"gbtunney__gbt-substance2023/packages/blend-colorize/tests/BlendTools.sbs", "dependency"},
    {"gbtunney__gbt-substance2023/packages/blend-colorize/tests/PalatteTest.sbs", "dependency"},
    {"gbtunney__gbt-substance2023/packages/functions/tests/Functions_Test.sbs", "dependency"},
    {"gbtunney__gbt-substance2023/packages/sat-scripts/examples/Example Attributes.sbs",
     "resource icon-flame-gs"},
    {"gbtunney__gbt-substance2023/packages/sd-utilities/src/GBT_Angle_Mask.sbs", "dependency"},
    {"gbtunney__gbt-substance2023/packages/sd-utilities/src/GBT_Hex_Tile_Generator.sbs",
     "dependency"},
    {"gbtunney__gbt-substance2023/packages/sd-utilities/src/GBT_Quantize_Select.sbs", "dependency"},
    {"gbtunney__gbt-substance2023/packages/sd-utilities/src/GBT_Repeater.sbs", "dependency"},
    {"gbtunney__gbt-substance2023/packages/sd-utilities/tests/GBT_Repeater_Tests.sbs",
     "dependency"},
    {"gbtunney__gbt-substance2023/packages/sd-utilities/tests/Rickrack_Tests.sbs", "dependency"},
    {"gbtunney__gbt-substance2023/packages/value-processor-utilities/examples/Examples.sbs",
     "dependency"},
    {"gbtunney__gbt-substance2023/packages/value-processor-utilities/src/"
     "GBT_Value_Processor_Utilities.sbs",
     "dependency"},
    {"gbtunney__gbt-substance2023/packages/wallpaper-groups/src/GBT Compound Mirror.sbs",
     "dependency"},
    {"gbtunney__gbt-substance2023/packages/wallpaper-groups/src/GBT_Radial_Symmetry.sbs",
     "dependency"},
    {"gbtunney__gbt-substance2023/packages/wallpaper-groups/src/Variant_Catalog.sbs",
     "resource Resources/gg"},
    {"gbtunney__gbt-substance2023/packages/wallpaper-groups/src/Wallpaper_Groupsv2.sbs",
     "dependency"},
    {"gbtunney__gbt-substance2023/packages/wallpaper-groups/tests/Contact_Sheet_Examples.sbs",
     "dependency"},
    {"grondag__Hard-Science-Old/textures/drawn/tiles/bars.sbs",
     "resource Resources/noise_moderate_0_0"},
    {"grondag__Hard-Science-Old/textures/procedural/Basalt_multi.sbs",
     "resource Resources/height_1"},
    {"grondag__Hard-Science-Old/textures/procedural/Starfield.sbs", "resource Resources/starfield"},
    {"grondag__Hard-Science-Old/textures/procedural/lava2.sbs", "dependency"},
};

}  // namespace

// A reference that leaves the package folder: `..` above it, or an absolute path.
bool leaves_folder(const std::string& path) {
  if (path.empty() || path == "?himself" || path.find("://") != std::string::npos) return false;
  std::string p = path;
  std::replace(p.begin(), p.end(), '\\', '/');
  if (p[0] == '/' || (p.size() > 1 && p[1] == ':')) return true;
  int level = 0;
  for (const auto& part : fs::path(p)) {
    if (part == "..") {
      if (--level < 0) return true;
    } else if (part != "." && !part.empty()) {
      ++level;
    }
  }
  return false;
}

TEST(SbsCorpus, ReferencesOutsideThePackageAreTranscribed) {
  int outside = 0;
  for (const auto& f : corpus_files()) {
    std::string rel = fs::relative(f, corpus_dir()).generic_string();
    SCOPED_TRACE(rel);
    Package p;
    ASSERT_NO_THROW(p = read_sbs_file(f));
    std::string kind;
    for (const auto& d : p.dependencies)
      if (kind.empty() && leaves_folder(d.path)) kind = "dependency";
    for (const auto& r : p.resources)
      if (kind.empty() && !r.embedded && leaves_folder(r.path)) kind = "resource " + r.identifier;
    auto it = kOutsideReferences.find(rel);
    if (kind.empty()) {
      EXPECT_EQ(it, kOutsideReferences.end()) << "expected a reference outside the folder";
      continue;
    }
    ++outside;
    ASSERT_NE(it, kOutsideReferences.end()) << kind;
    EXPECT_EQ(kind, it->second);
  }
  EXPECT_EQ(outside, static_cast<int>(kOutsideReferences.size()));
}

TEST(SbsCorpus, EveryFileReads) {
  auto files = corpus_files();
  ASSERT_EQ(files.size(), 89u);
  int graphs = 0;
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    try {
      Package p = read_sbs_file(f, corpus_options());
      graphs += static_cast<int>(p.graphs.size());
    } catch (const UserError& e) {
      ADD_FAILURE() << e.diagnostic().to_string();
    }
  }
  EXPECT_EQ(graphs, 233);
}

namespace {

// What the source XML holds per graph, counted independently of the reader.
struct SourceCounts {
  std::string name;
  int nodes = 0, connections = 0, params = 0, functions = 0;
  std::vector<std::set<std::string>> node_params;  // per compNode, in file order
};

std::vector<SourceCounts> count_source(const std::string& xml) {
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_string(xml.c_str()));
  std::vector<SourceCounts> out;
  for (auto x : doc.select_nodes("//graph")) {
    auto g = x.node();
    SourceCounts c;
    c.name = g.child("identifier").attribute("v").value();
    for (auto cn : g.child("compNodes").children("compNode")) {
      ++c.nodes;
      for (auto conns : {cn.child("connections"), cn.child("connexions")})
        for (auto e : conns.children()) (void)e, ++c.connections;
      auto impl = cn.child("compImplementation").first_child();
      // A parameter written twice counts once (the reader keeps the last one).
      std::map<std::string, pugi::xml_node> kept;
      for (auto p : impl.child("parameters").children("parameter"))
        kept[p.child("name").attribute("v").value()] = p;
      for (auto p : impl.child("paramsArrays").children("paramsArray"))
        kept[p.child("name").attribute("v").value()] = p;
      c.params += static_cast<int>(kept.size());
      auto& names = c.node_params.emplace_back();
      for (auto& [name, p] : kept) names.insert(name);
      for (auto& [name, p] : kept)
        c.functions += static_cast<int>(p.select_nodes(".//dynamicValue").size());
      // FX-map data elements (possibly shared by several FX-map nodes).
      c.functions += static_cast<int>(
          impl.child("paramsGraphs").select_nodes(".//paramsGraphData//dynamicValue").size());
    }
    c.functions +=
        static_cast<int>(g.child("baseParameters").select_nodes(".//dynamicValue").size());
    out.push_back(c);
  }
  return out;
}

SourceCounts count_ir(const Graph& g) {
  SourceCounts c;
  c.name = g.name;
  for (const auto& n : g.nodes) {
    ++c.nodes;
    c.connections += static_cast<int>(n.inputs.size());
    for (const auto& [name, p] : n.params) {
      // Output nodes and the interface params of input nodes come from graphoutput/paraminput.
      bool from_interface =
          n.type == "output" ||
          ((n.type == "input_color" || n.type == "input_grayscale" || n.type == kValueInputType) &&
           (name == "identifier" || name == "label" || name == "default"));
      if (!from_interface) ++c.params;
      if (p.function) ++c.functions;
    }
    if (n.fxmap) {
      std::set<const FunctionGraph*> unique;  // FX-map nodes may share their data
      for (const auto& f : n.fxmap->nodes)
        for (const auto& [name, fn] : f.dynamic) unique.insert(fn.get());
      c.functions += static_cast<int>(unique.size());
    }
  }
  for (const auto& [name, p] : g.base_params)
    if (p.function) ++c.functions;
  return c;
}

// First difference between two graphs, for failure messages.
std::string explain_diff(const Graph& a, const Graph& b) {
  if (a.name != b.name) return "name " + a.name + " vs " + b.name;
  if (a.doc != b.doc) return "doc";
  if (a.params != b.params) {
    for (size_t i = 0; i < std::min(a.params.size(), b.params.size()); ++i)
      if (!(a.params[i] == b.params[i])) return "param " + a.params[i].id;
    return "param count";
  }
  if (a.base_params != b.base_params) return "base params";
  if (a.nodes.size() != b.nodes.size()) return "node count";
  for (size_t i = 0; i < a.nodes.size(); ++i) {
    const Node &x = a.nodes[i], &y = b.nodes[i];
    if (x == y) continue;
    std::string s = "node " + x.id + "/" + y.id + " (" + x.type + "/" + y.type + "): ";
    if (x.inputs != y.inputs) return s + "inputs";
    for (const auto& [k, v] : x.params) {
      auto it = y.params.find(k);
      if (it == y.params.end()) return s + "param " + k + " missing";
      if (!(it->second == v))
        return s + "param " + k + " " + describe(v.value) + " vs " + describe(it->second.value) +
               " (inherit " + (v.inherit ? std::to_string(int(*v.inherit)) : "-") + " vs " +
               (it->second.inherit ? std::to_string(int(*it->second.inherit)) : "-") +
               ", function " + (v.function ? "yes" : "no") + " vs " +
               (it->second.function ? "yes" : "no") + ")";
    }
    if (x.params.size() != y.params.size()) return s + "extra params";
    if (x.comment != y.comment) return s + "comment";
    if (static_cast<bool>(x.fxmap) != static_cast<bool>(y.fxmap)) return s + "fxmap presence";
    return s + "custom_def or fxmap";
  }
  return "?";
}

}  // namespace

TEST(SbsCorpus, NothingIsLostAndRoundTripIsIdentity) {
  int graphs = 0, identical = 0;
  for (const auto& f : corpus_files()) {
    SCOPED_TRACE(f.string());
    std::string xml = read_file(f);
    Package p;
    try {
      p = read_sbs_file(f, corpus_options());
    } catch (const UserError& e) {
      ADD_FAILURE() << e.diagnostic().to_string();
      continue;
    }
    auto src = count_source(xml);
    ASSERT_EQ(src.size(), p.graphs.size());
    for (size_t i = 0; i < src.size(); ++i) {
      const Graph& g = p.graphs[i];
      auto ir = count_ir(g);
      SCOPED_TRACE(g.name);
      EXPECT_EQ(ir.nodes, src[i].nodes);
      EXPECT_EQ(ir.connections, src[i].connections);
      // The reader leaves out parameters equal to their default (with the default inheritance):
      // each source parameter is either kept or one the node's definition has (so it is implied).
      int implied = 0;
      ASSERT_EQ(src[i].node_params.size(), g.nodes.size());
      for (size_t k = 0; k < g.nodes.size(); ++k) {
        const NodeDef* def = node_def(g.nodes[k], Catalog::builtin());
        for (const auto& name : src[i].node_params[k])
          if (!g.nodes[k].params.count(name)) {
            // A former name (catalog alias) is kept under its current name.
            const ParamDef* pd = def ? def->find_param_or_alias(name) : nullptr;
            if (pd && pd->name != name && g.nodes[k].params.count(pd->name)) continue;
            EXPECT_TRUE(def && def->find_param(name)) << g.nodes[k].id << ": " << name << " lost";
            ++implied;
          }
      }
      EXPECT_EQ(ir.params + implied, src[i].params);
      EXPECT_EQ(ir.functions, src[i].functions);
    }
    std::string written = write_sbs(p);
    pugi::xml_document doc;
    ASSERT_TRUE(doc.load_string(written.c_str())) << "written XML is not well-formed";
    Package back;
    try {
      back = read_sbs(written, f.string() + " (rewritten)", corpus_options());
    } catch (const UserError& e) {
      ADD_FAILURE() << e.diagnostic().to_string();
      continue;
    }
    ASSERT_EQ(back.graphs.size(), p.graphs.size());
    for (size_t i = 0; i < p.graphs.size(); ++i) {
      ++graphs;
      if (back.graphs[i] == p.graphs[i])
        ++identical;
      else
        ADD_FAILURE() << "graph " << p.graphs[i].name << " changed in the round trip: "
                      << explain_diff(p.graphs[i], back.graphs[i]);
    }
    EXPECT_EQ(back.functions, p.functions);
    EXPECT_EQ(back.resources, p.resources);
    EXPECT_EQ(back.identifier, p.identifier);
    // Dependencies: all of the source's are kept, in order (library nodes may add more).
    ASSERT_GE(back.dependencies.size(), p.dependencies.size());
    for (size_t i = 0; i < p.dependencies.size(); ++i)
      EXPECT_EQ(back.dependencies[i], p.dependencies[i]);
    // Writing is deterministic.
    EXPECT_EQ(write_sbs(p), written);
  }
  EXPECT_EQ(graphs, 233);
  EXPECT_EQ(identical, graphs);
}

// CompactSBS writes nodes in topological order (node order carries no meaning): compare with
// nodes sorted by id. Nothing else is normalised: the reader already gives the canonical form
// (parameters equal to their default with the default inheritance absent, function graphs in
// canonical node order, no constant next to a dynamic value beyond the default).
Graph by_id(Graph g) {
  std::sort(g.nodes.begin(), g.nodes.end(),
            [](const Node& a, const Node& b) { return a.id < b.id; });
  return g;
}

// sbs -> IR -> CompactSBS -> IR is the identity on every corpus graph (up to node order).
TEST(SbsCorpus, CompactRoundTripIsIdentity) {
  int graphs = 0, identical = 0;
  std::vector<std::string> failures;
  for (const auto& f : corpus_files()) {
    Package p = read_sbs_file(f, corpus_options());
    for (const auto& g : p.graphs) {
      ++graphs;
      try {
        Graph back =
            by_id(read_compact_graph(write_compact_graph(g), Catalog::builtin(), f.string()));
        Graph src = by_id(g);
        if (back == src)
          ++identical;
        else
          failures.push_back(f.filename().string() + ": " + g.name + ": " +
                             explain_diff(src, back));
      } catch (const UserError& e) {
        failures.push_back(f.filename().string() + ": " + g.name + ": " +
                           e.diagnostic().to_string());
      }
    }
  }
  std::string list;
  for (const auto& s : failures) list += s + "\n";
  EXPECT_TRUE(failures.empty()) << failures.size() << " graphs differ:\n" << list;
  EXPECT_EQ(graphs, 233);
  EXPECT_EQ(identical, graphs);
  std::cout << "CompactSBS round trip: " << identical << " / " << graphs << " identical\n";
}

// The simple tokenizer of the size statistics: word runs, one token per punctuation character.
TEST(SbsInfo, SimpleTokensAndCompactStatistics) {
  EXPECT_EQ(simple_token_count(""), 0u);
  EXPECT_EQ(simple_token_count("  \n\t "), 0u);
  // a_b : [ 1 , 2 . 5 ]
  EXPECT_EQ(simple_token_count("a_b: [1, 2.5]"), 9u);
  // < name v = " x " / >
  EXPECT_EQ(simple_token_count("<name v=\"x\"/>"), 9u);
  EXPECT_EQ(simple_token_count("caf\xc3\xa9 ok"), 2u);  // non-ASCII bytes belong to words

  fs::path f = corpus_dir() / "RedpathN__SDTemplate" / "GameMaskPacker.sbs";
  SbsFileInfo info = sbs_file_info(f);
  ASSERT_TRUE(info.read_ok) << info.error;
  std::string xml = read_file(f);
  EXPECT_EQ(info.sbs_bytes, xml.size());
  EXPECT_EQ(info.sbs_tokens, simple_token_count(xml));
  ASSERT_EQ(info.graphs.size(), 1u);
  const auto& g = info.graphs[0];
  EXPECT_TRUE(g.compact_round_trip) << g.compact_error;
  Package p = read_sbs_file(f);
  std::string text = write_compact_graph(p.graphs[0]);
  EXPECT_EQ(g.compact_bytes, text.size());
  EXPECT_EQ(g.compact_tokens, simple_token_count(text));
  EXPECT_LT(g.compact_bytes * 10, info.sbs_bytes);
}
