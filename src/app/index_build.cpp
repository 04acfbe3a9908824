#include "app/index_build.h"

#include <algorithm>
#include <cstdlib>
#include <set>

#include "catalog/catalog.h"
#include "catalog/catalog_data.h"
#include "compact/compact.h"
#include "core/diagnostic.h"
#include "core/file_util.h"
#include "core/hash.h"
#include "engine/engine.h"
#include "models/embedded.h"
#include "optimize/param_fit.h"

namespace mm::app {

namespace fs = std::filesystem;

namespace {

// A graph file of the index and the name its entries get: the path below the folder given,
// under that folder's name ("materials/brick_running.yaml"), the same on every machine.
struct GraphFile {
  fs::path path;
  std::string name;
};

std::vector<GraphFile> graph_files(const std::vector<fs::path>& dirs) {
  std::vector<GraphFile> out;
  for (const auto& d : dirs) {
    std::error_code ec;
    if (fs::is_regular_file(d, ec)) {
      out.push_back({d, d.filename().generic_string()});
      continue;
    }
    for (auto it = fs::recursive_directory_iterator(d, ec); !ec && it != fs::end(it);
         it.increment(ec))
      if (it->is_regular_file(ec) && it->path().extension() == ".yaml" &&
          it->path().filename() != "split.yaml")
        out.push_back(
            {it->path(), (d.filename() / fs::relative(it->path(), d, ec)).generic_string()});
  }
  std::sort(out.begin(), out.end(),
            [](const GraphFile& a, const GraphFile& b) { return a.name < b.name; });
  return out;
}

// The generators of the index: library nodes of the noise and pattern families with an image
// output that need no input.
std::vector<const NodeDef*> generators(const Catalog& cat) {
  std::vector<const NodeDef*> out;
  for (const auto& n : cat.nodes()) {
    if (n->kind != NodeKind::Library || (n->category != "noise" && n->category != "pattern"))
      continue;
    if (n->outputs.empty() || n->outputs[0].value) continue;
    if (std::any_of(n->inputs.begin(), n->inputs.end(),
                    [](const PortDef& p) { return p.required; }))
      continue;
    out.push_back(n.get());
  }
  return out;
}

double unit(uint64_t h) {
  return static_cast<double>(h >> 11) / 9007199254740992.0;
}

// Parameter values of variant `v` of a generator: uniform in the soft range (enums: one of the
// labels), from a hash of (seed, generator, variant, parameter).
std::map<std::string, Value> variant_params(const NodeDef& def, int v, uint64_t seed) {
  std::map<std::string, Value> out;
  if (v == 0) return out;  // the defaults
  for (const ParamDef& p : def.params) {
    if (p.common) continue;
    const uint64_t h = Hasher(seed).add_string(def.name).add_u64(v).add_string(p.name).value();
    if (p.is_enum()) {
      const size_t k = h % p.enum_labels.size();
      if (auto sv = p.enum_value(p.enum_labels[k])) out[p.name] = int32_t{*sv};
      continue;
    }
    if (!p.min || !p.max) continue;
    const int n = component_count(p.type);
    if (n == 0) continue;
    Float4 f{};
    Int4 i{};
    for (int k = 0; k < n; ++k) {
      const double x = *p.min + unit(Hasher(h).add_u64(k).value()) * (*p.max - *p.min);
      f[k] = static_cast<float>(x);
      i[k] = static_cast<int32_t>(std::lround(x));
    }
    if (auto cv = convert_value(is_int_type(p.type) ? Value{i} : Value{f}, p.type))
      out[p.name] = *cv;
  }
  return out;
}

Node make_node(const std::string& id, const std::string& type) {
  Node n;
  n.id = id;
  n.type = type;
  return n;
}

void set(Node& n, const std::string& name, Value v) {
  n.params[name].value = std::move(v);
}

Node output(const std::string& id, const std::string& usage, const std::string& from) {
  Node o = make_node(id, "output");
  set(o, "identifier", id);
  set(o, "usage", usage);
  o.inputs["inputNodeOutput"] = Connection{from, ""};
  return o;
}

}  // namespace

Graph tiled_material(const Graph& g, int tiles) {
  if (tiles <= 1) return g;
  Graph out = g;
  out.nodes.clear();
  std::set<std::string> ids;
  for (const Node& n : g.nodes) ids.insert(n.id);
  for (const Node& n : g.nodes) {
    if (n.type != "output" || !n.inputs.count("inputNodeOutput")) {
      out.nodes.push_back(n);
      continue;
    }
    std::string id = "tile_" + n.id;
    for (int k = 2; ids.count(id); ++k) id = "tile_" + n.id + "_" + std::to_string(k);
    ids.insert(id);
    Node t = make_node(id, "transformation");
    t.inputs["input1"] = n.inputs.at("inputNodeOutput");
    const float k = static_cast<float>(tiles);
    set(t, "matrix22", Float4{k, 0, 0, k});
    out.nodes.push_back(t);
    Node o = n;
    o.inputs["inputNodeOutput"] = Connection{id, ""};
    out.nodes.push_back(o);
  }
  return out;
}

Graph generator_material(const NodeDef& def, const std::map<std::string, Value>& params) {
  Graph g;
  g.name = def.name;
  Node gen = make_node("gen", def.name);
  for (const auto& [k, v] : params) set(gen, k, v);
  const bool gray = def.outputs[0].type != PortType::Color;
  const std::string out = def.outputs.size() > 1 ? def.outputs[0].name : "";
  g.nodes.push_back(gen);
  Node dark = make_node("dark", "uniform");
  set(dark, "outputcolor", Float4{0.18f, 0.16f, 0.14f, 1});
  Node light = make_node("light", "uniform");
  set(light, "outputcolor", Float4{0.72f, 0.68f, 0.62f, 1});
  g.nodes.push_back(dark);
  g.nodes.push_back(light);
  if (gray) {
    Node mix = make_node("mix", "blend");
    mix.inputs["source"] = Connection{"light", ""};
    mix.inputs["destination"] = Connection{"dark", ""};
    mix.inputs["opacity"] = Connection{"gen", out};
    g.nodes.push_back(mix);
  }
  Node height = make_node("height_map", gray ? "passthrough" : "grayscaleconversion");
  height.inputs[gray ? "input" : "input1"] = Connection{"gen", out};
  g.nodes.push_back(height);
  Node normal = make_node("normal_map", "normal");
  normal.inputs["input1"] = Connection{"height_map", ""};
  set(normal, "intensity", 2.f);
  g.nodes.push_back(normal);
  Node rough = make_node("rough", "uniform");
  set(rough, "colorswitch", false);
  set(rough, "outputcolor", Float4{0.7f, 0.7f, 0.7f, 1});
  g.nodes.push_back(rough);
  Node metal = make_node("metal", "uniform");
  set(metal, "colorswitch", false);
  g.nodes.push_back(metal);
  g.nodes.push_back(output("basecolor", "baseColor", gray ? "mix" : "gen"));
  g.nodes.push_back(output("normal", "normal", "normal_map"));
  g.nodes.push_back(output("roughness", "roughness", "rough"));
  g.nodes.push_back(output("metallic", "metallic", "metal"));
  g.nodes.push_back(output("height", "height", "height_map"));
  return g;
}

// Changes with what build_index makes of its inputs (scale variants, templates, ...), so an
// index of an older build is rebuilt.
constexpr uint64_t kBuilderVersion = 3;

uint64_t index_inputs_hash(const IndexBuildOptions& o) {
  Hasher h(0x1de7u);
  h.add_u64(kBuilderVersion);
  for (const auto& f : embedded_catalog_files()) h.add_string(f.name).add_string(f.text);
  h.add_u64(o.generators).add_i64(o.variants).add_i64(o.size).add_u64(o.seed);
  for (const auto& f : graph_files(o.graph_dirs)) {
    h.add_string(f.name);
    h.add_string(read_file(f.path));
  }
  if (!o.exclude_split.empty()) h.add_string(read_file(o.exclude_split));
  return h.value();
}

TextureIndex build_index(const IndexBuildOptions& o) {
  const Catalog& cat = Catalog::builtin();
  TextureIndex index;
  index.size = o.size;
  index.inputs_hash = index_inputs_hash(o);
  std::set<std::string> held_out;
  if (!o.exclude_split.empty())
    for (const auto& n : read_held_out_names(o.exclude_split)) held_out.insert(n);
  int log2 = 0;
  while ((1 << log2) < o.size) ++log2;
  auto add = [&](const std::string& name, const std::string& source, const Graph& g) {
    EvalOptions eo;
    eo.size_log2 = Int2{log2, log2};
    eo.pool = o.pool;
    eo.keep_intermediates = false;
    Engine engine(cat);
    const EvalResult r = engine.evaluate(g, eo);
    if (!r.ok()) return false;
    IndexEntry e;
    e.name = name;
    e.source = source;
    try {
      e.features = texture_features(capture_render(g, r, o.size, o.pool), o.size);
      e.graph = write_compact_graph(g);
    } catch (const UserError&) {
      return false;  // no map to render, or a graph the writer cannot print: not an entry
    }
    index.entries.push_back(std::move(e));
    return true;
  };
  for (const auto& f : graph_files(o.graph_dirs)) {
    if (held_out.count(f.path.stem().string())) continue;
    Graph g;
    try {
      g = read_compact_graph(read_file(f.path), cat, f.path.string());
    } catch (const UserError&) {
      continue;  // several graphs, or not a graph: not an entry
    }
    if (o.progress) o.progress("index: " + f.name);
    const std::string source = f.name.find("corpus") != std::string::npos ? "corpus" : "material";
    // Photographs show a material at any scale: it enters repeated 1, 2, 4 and 8 times.
    for (int tiles : {1, 2, 4, 8})
      add(f.name + (tiles > 1 ? "@x" + std::to_string(tiles) : ""), source,
          tiled_material(g, tiles));
  }
  if (o.generators)
    for (const NodeDef* def : generators(cat))
      for (int v = 0; v <= o.variants; ++v) {
        if (o.progress) o.progress("index: generator " + def->name + " #" + std::to_string(v));
        add("generator:" + def->name + "#" + std::to_string(v), "generator",
            generator_material(*def, variant_params(*def, v, o.seed)));
      }
  return index;
}

TextureIndex load_or_build_index(const IndexBuildOptions& o, const fs::path& file, bool* rebuilt) {
  const uint64_t want = index_inputs_hash(o);
  std::error_code ec;
  if (fs::is_regular_file(file, ec)) {
    try {
      TextureIndex index = load_index(file);
      if (index.inputs_hash == want && index.size == o.size) {
        if (rebuilt) *rebuilt = false;
        return index;
      }
    } catch (const UserError&) {
      // Stale or foreign: built again below.
    }
  }
  TextureIndex index = build_index(o);
  if (file.has_parent_path()) fs::create_directories(file.parent_path(), ec);
  save_index(index, file);
  if (rebuilt) *rebuilt = true;
  return index;
}

IndexBuildOptions default_index_options() {
  IndexBuildOptions o;
  const fs::path root = MM_SOURCE_DIR;
  std::error_code ec;
  for (const char* d : {"materials", "data/corpus_prepped"})
    if (fs::is_directory(root / d, ec)) o.graph_dirs.push_back(root / d);
  if (fs::is_regular_file(root / "materials" / "split.yaml", ec))
    o.exclude_split = root / "materials" / "split.yaml";
  return o;
}

fs::path default_index_path() {
  if (const char* env = std::getenv("MM_INDEX"); env && *env) return env;
  const char* home = std::getenv("HOME");
  return fs::path(home && *home ? home : ".") / ".cache" / "multimat" / "texture_index.bin";
}

}  // namespace mm::app
