// Randomized round trips: random graphs over a catalog (every value kind, random values,
// connections, inheritance, dynamic values, FX-maps, custom nodes) must satisfy
//   read(write(g)) == g,  write(read(write(g))) == write(g),  read_node(write_node(n)) == n.
// The generator produces graphs in CompactSBS's canonical form (explicit parameters differ from
// their defaults, inheritance only where it is not the catalog's), which the writer keeps as is.
#include <gtest/gtest.h>

#include <bit>
#include <random>

#include "compact/compact.h"
#include "compact/compact_test_catalog.h"
#include "fn/fn_text.h"

namespace mm {
namespace {

class Gen {
 public:
  Gen(uint32_t seed, const Catalog& cat) : rng_(seed), cat_(cat) {}

  int uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool chance(double p) { return std::bernoulli_distribution(p)(rng_); }

  float real() {
    switch (uniform(0, 5)) {
      case 0:
        return static_cast<float>(uniform(-16, 16)) / 8.f;
      case 1:
        return std::uniform_real_distribution<float>(0.f, 1.f)(rng_);
      case 2: {  // any finite bit pattern, subnormals included
        for (;;) {
          float f = std::bit_cast<float>(static_cast<uint32_t>(rng_()));
          if (std::isfinite(f)) return f;
        }
      }
      case 3:
        return std::numeric_limits<float>::denorm_min() * static_cast<float>(uniform(1, 9));
      case 4:
        return chance(0.5) ? std::numeric_limits<float>::infinity() : -1e38f;
      default:
        return static_cast<float>(uniform(-1000, 1000));
    }
  }
  int32_t integer() {
    switch (uniform(0, 2)) {
      case 0:
        return uniform(-4, 16);
      case 1:
        return static_cast<int32_t>(rng_());
      default:
        return chance(0.5) ? std::numeric_limits<int32_t>::min()
                           : std::numeric_limits<int32_t>::max();
    }
  }
  std::string text() {
    static const char* pieces[] = {"a",    "Z",    " ",  "=",   "==",   "#",    ": ", "\"",
                                   "'",    "\\",   "\n", "\t",  "\x01", "\x7f", "é",  "漢",
                                   "true", "~",    "-",  "1.5", "[",    "{",    "}",  ",",
                                   "@",    "null", "%",  "&x",  "*y",   "!t"};
    std::string s;
    int n = uniform(0, 6);
    for (int i = 0; i < n; ++i) s += pieces[uniform(0, std::size(pieces) - 1)];
    return s;
  }
  std::string ident() {
    static const char* pieces[] = {"n", "blend", "_", "x", "9", "-", "/", "Y", "é"};
    std::string s = chance(0.5) ? "n" : pieces[uniform(0, std::size(pieces) - 1)];
    int n = uniform(0, 3);
    for (int i = 0; i < n; ++i) s += pieces[uniform(0, std::size(pieces) - 1)];
    return s;
  }
  template <class A>
  A floats() {
    A a;
    for (auto& x : a) x = real();
    return a;
  }
  template <class A>
  A ints() {
    A a;
    for (auto& x : a) x = integer();
    return a;
  }

  Value value(ValueType t, const ParamDef* def) {
    switch (t) {
      case ValueType::Bool:
        return chance(0.5);
      case ValueType::Int:
        if (def && def->is_enum() && chance(0.9)) {
          int i = uniform(0, def->enum_labels.size() - 1);
          return int32_t{def->enum_values.empty() ? i : def->enum_values[i]};
        }
        return integer();
      case ValueType::Int2:
        return ints<Int2>();
      case ValueType::Int3:
        return ints<Int3>();
      case ValueType::Int4:
        return ints<Int4>();
      case ValueType::Float:
        return real();
      case ValueType::Float2:
        return floats<Float2>();
      case ValueType::Float3:
        return floats<Float3>();
      case ValueType::Float4:
        return floats<Float4>();
      case ValueType::String:
        return text();
      case ValueType::Gradient: {
        Gradient g(uniform(0, 4));
        for (auto& k : g) {
          k.position = real();
          k.midpoint = chance(0.5) ? 0.f : real();
          float v = real();
          k.color = chance(0.4) ? Float4{v, v, v, 1.f}
                                : Float4{real(), real(), real(), chance(0.5) ? 1.f : real()};
        }
        return g;
      }
      case ValueType::Curve: {
        Curve c(uniform(0, 4));
        for (auto& k : c) {
          k.position = floats<Float2>();
          k.left = k.right = k.position;
          if (chance(0.5)) {
            k.left = floats<Float2>();
            k.right = floats<Float2>();
          }
          k.left_broken = chance(0.3);
          k.right_broken = chance(0.3);
          k.locked = chance(0.7);
        }
        return c;
      }
    }
    return false;
  }

  std::shared_ptr<const FunctionGraph> function() {
    static const char* texts[] = {"mul(get_float1('rust'), 0.5)",
                                  "add(1.0, 2.0)",
                                  "[9, 9]",
                                  "v1 = get_float1('$number'); mul(v1, v1)",
                                  "ifelse(gt(get_float1('x'), 0.5), 1.0, 0.0)",
                                  "true"};
    return std::make_shared<const FunctionGraph>(
        parse_function(texts[uniform(0, std::size(texts) - 1)]));
  }

  // A parameter that differs from its catalog default (else null).
  std::optional<Param> param(const ParamDef& d) {
    Param p;
    if (d.inheritable && chance(0.3)) {
      Inherit m = static_cast<Inherit>(uniform(0, 2));
      if (m != d.default_inherit) p.inherit = m;
    }
    if (d.type != ValueType::Gradient && d.type != ValueType::Curve && chance(0.1)) {
      p.function = function();
      p.value = d.default_value;
      return p;
    }
    p.value = value(d.type, &d);
    if (p.value == d.default_value && !p.inherit) return std::nullopt;
    return p;
  }

  std::shared_ptr<const NodeDef> custom(int k) {
    NodeDef d;
    d.name = "custom_" + std::to_string(k);
    d.kind = chance(0.8) ? NodeKind::Library : NodeKind::Atomic;
    if (d.kind == NodeKind::Atomic) d.sbs_filter = "filter" + std::to_string(k);
    d.sbs_package = chance(0.7) ? "sbs://lib_" + std::to_string(k) + ".sbs" : "";
    d.sbs_graph = "graph " + std::to_string(k);
    for (int i = uniform(0, 3); i > 0; --i)
      d.inputs.push_back({"in" + std::to_string(i), static_cast<PortType>(uniform(0, 2)), false,
                          false, false, ""});
    for (int i = uniform(0, 3); i > 0; --i)
      d.outputs.push_back({"out" + std::to_string(i), static_cast<PortType>(uniform(0, 2)), false,
                           false, false, ""});
    for (int i = uniform(0, 4); i > 0; --i) {
      ParamDef p;
      p.name = "P" + std::to_string(i);
      p.type = static_cast<ValueType>(uniform(0, 11));
      if (p.type == ValueType::Int && chance(0.3)) p.enum_labels = {"one", "two", "three"};
      p.default_value = chance(0.5) ? zero_value(p.type) : value(p.type, &p);
      d.params.push_back(p);
    }
    if (chance(0.7))
      for (const auto& c : cat_.common_params()) d.params.push_back(c);
    return std::make_shared<const NodeDef>(d);
  }

  std::shared_ptr<const FxMap> fxmap() {
    auto m = std::make_shared<FxMap>();
    int n = uniform(0, 6);
    m->nodes.resize(n);
    for (auto& fx : m->nodes) {
      fx.kind = static_cast<FxNodeKind>(uniform(0, 2));
      static const char* quadrant[] = {"opacity",         "patterntype",  "patternsize",
                                       "patternrotation", "blendingmode", "imageindex",
                                       "branchoffset"};
      for (int i = uniform(0, 3); i > 0; --i) {
        std::string name = fx.kind == FxNodeKind::Quadrant ? quadrant[uniform(0, 6)]
                           : fx.kind == FxNodeKind::Switch ? "switch"
                                                           : "numberadded";
        if (chance(0.2)) name = "extra" + std::to_string(i);
        // A function replaces the constant of the same parameter (the writer keeps only it).
        if (chance(0.2)) {
          fx.dynamic[name] = function();
          fx.params.erase(name);
          continue;
        }
        if (fx.dynamic.count(name)) continue;
        ValueType t = static_cast<ValueType>(uniform(0, 11));
        if (name == "patterntype")
          fx.params[name] = int32_t{uniform(0, 20)};
        else
          fx.params[name] = value(t, nullptr);
      }
      int slots = fx.kind == FxNodeKind::Quadrant ? 4 : 2;
      if (chance(0.8))
        for (int s = 0; s < slots; ++s) fx.children.push_back(uniform(-1, n - 1));
    }
    m->root = n ? uniform(-1, n - 1) : -1;
    return m;
  }

  Graph graph() {
    Graph g;
    g.name = chance(0.8) ? ident() : text();
    if (chance(0.3)) g.doc = text();
    for (int i = uniform(0, 3); i > 0; --i) {
      GraphParam p;
      p.id = "p" + std::to_string(i) + ident();
      p.type = static_cast<ValueType>(uniform(0, 11));
      p.default_value = value(p.type, nullptr);
      if (chance(0.5)) p.min = real();
      if (chance(0.5)) p.max = std::uniform_real_distribution<double>(-10, 10)(rng_);
      if (chance(0.3)) p.step = 0.01;
      p.clamp = chance(0.3);
      if (chance(0.5)) p.widget = "slider";
      if (chance(0.3)) p.label = text();
      if (chance(0.3)) p.group = text();
      if (chance(0.3)) p.doc = text();
      if (chance(0.3)) p.enum_items = {{0, text()}, {integer(), ident()}};
      g.params.push_back(p);
    }
    for (const auto& c : cat_.common_params())
      if (chance(0.2)) {
        Param p;
        p.value = value(c.type, &c);
        if (chance(0.4)) p.inherit = static_cast<Inherit>(uniform(0, 2));
        if (p.inherit == c.default_inherit) p.inherit.reset();
        g.base_params[c.name] = p;
      }
    const auto& types = cat_.nodes();
    std::vector<std::shared_ptr<const NodeDef>> customs;
    int n = uniform(0, 14);
    std::set<std::string> ids;
    for (int i = 0; i < n; ++i) {
      Node node;
      do node.id = chance(0.6) ? "n" + std::to_string(i + 1) : ident() + std::to_string(i);
      while (!ids.insert(node.id).second);
      if (chance(0.15)) {
        if (customs.empty() || chance(0.5)) customs.push_back(custom(customs.size()));
        node.custom_def = customs[uniform(0, customs.size() - 1)];
        node.type = node.custom_def->name;
      } else {
        node.type = types[uniform(0, types.size() - 1)]->name;
      }
      const NodeDef& def = node.custom_def ? *node.custom_def : *cat_.find(node.type);
      for (const auto& port : def.inputs) {
        if (i == 0 || !chance(0.6)) continue;
        const Node& src = g.nodes[uniform(0, i - 1)];
        const NodeDef& sd = src.custom_def ? *src.custom_def : *cat_.find(src.type);
        Connection c{src.id, ""};
        if (sd.outputs.size() > 1 && chance(0.7))
          c.output = sd.outputs[uniform(0, sd.outputs.size() - 1)].name;
        node.inputs[port.name] = c;
      }
      for (const auto& pd : def.params)
        if (chance(0.35))
          if (auto p = param(pd)) node.params[pd.name] = *p;
      if (node.type == "fxmaps" || chance(0.05)) node.fxmap = fxmap();
      if (chance(0.2)) node.comment = text();
      g.nodes.push_back(std::move(node));
    }
    return g;
  }

 private:
  std::mt19937 rng_;
  const Catalog& cat_;
};

// Where two graphs differ first (for failure messages).
std::string first_difference(const Graph& a, const Graph& b) {
  if (a.name != b.name) return "name";
  if (a.doc != b.doc) return "doc";
  if (a.params != b.params) return "params";
  if (a.base_params != b.base_params) return "base_params";
  if (a.nodes.size() != b.nodes.size()) return "node count";
  for (size_t i = 0; i < a.nodes.size(); ++i) {
    const Node &x = a.nodes[i], &y = b.nodes[i];
    if (x == y) continue;
    std::string where = "node " + x.id + ": ";
    if (x.inputs != y.inputs) return where + "inputs";
    for (const auto& [k, v] : x.params)
      if (!y.params.count(k) || !(y.params.at(k) == v)) return where + "param " + k;
    if (x.params.size() != y.params.size()) return where + "extra params";
    if (x.comment != y.comment) return where + "comment";
    if (bool(x.fxmap) != bool(y.fxmap) || (x.fxmap && !(*x.fxmap == *y.fxmap)))
      return where + "fxmap";
    return where + "interface";
  }
  return "none";
}

void check_graph(const Graph& g, const Catalog& cat, uint32_t seed) {
  std::string text;
  try {
    text = write_compact_graph(g, cat);
    Graph back = read_compact_graph(text, cat);
    ASSERT_TRUE(back == g) << "seed " << seed << ": " << first_difference(back, g) << "\n" << text;
    ASSERT_EQ(write_compact_graph(back, cat), text) << "seed " << seed;
    for (const auto& n : g.nodes) {
      std::string line = write_compact_node(n, cat);
      ASSERT_EQ(read_compact_node(line, cat), n) << "seed " << seed << "\n" << line;
      ASSERT_EQ(std::count(line.begin(), line.end(), '\n'), 1) << line;
    }
  } catch (const std::exception& e) {
    FAIL() << "seed " << seed << ": " << e.what() << "\n" << text;
  }
}

TEST(CompactProperty, RandomGraphsRoundTripOverTheTestCatalog) {
  const Catalog& cat = test::compact_test_catalog();
  for (uint32_t seed = 1; seed <= 400; ++seed) {
    Gen gen(seed, cat);
    check_graph(gen.graph(), cat, seed);
    if (HasFatalFailure()) return;
  }
}

TEST(CompactProperty, RandomGraphsRoundTripOverTheBuiltinCatalog) {
  const Catalog& cat = Catalog::builtin();
  for (uint32_t seed = 1000; seed < 1200; ++seed) {
    Gen gen(seed, cat);
    check_graph(gen.graph(), cat, seed);
    if (HasFatalFailure()) return;
  }
}

TEST(CompactProperty, RandomPackagesRoundTrip) {
  const Catalog& cat = test::compact_test_catalog();
  for (uint32_t seed = 5000; seed < 5100; ++seed) {
    Gen gen(seed, cat);
    Package p;
    if (gen.chance(0.7)) p.identifier = gen.ident();
    if (gen.chance(0.5)) p.format_version = "1.1.0.202201";
    for (int i = gen.uniform(0, 2); i > 0; --i)
      p.dependencies.push_back({"sbs://" + gen.ident() + ".sbs", gen.chance(0.5) ? "" : "12"});
    for (int i = gen.uniform(0, 3); i > 0; --i) p.graphs.push_back(gen.graph());
    if (gen.chance(0.3)) {
      FunctionDef f;
      f.identifier = gen.ident();
      f.body = *gen.function();
      p.functions.push_back(f);
    }
    std::string text = write_compact_package(p, cat);
    Package back = read_compact_package(text, cat);
    ASSERT_EQ(back.graphs.size(), p.graphs.size());
    for (size_t i = 0; i < p.graphs.size(); ++i)
      ASSERT_TRUE(back.graphs[i] == p.graphs[i])
          << "seed " << seed << ": " << first_difference(back.graphs[i], p.graphs[i]) << "\n"
          << text;
    ASSERT_TRUE(back == p) << "seed " << seed << "\n" << text;
    ASSERT_EQ(write_compact_package(back, cat), text) << "seed " << seed;
  }
}

}  // namespace
}  // namespace mm
