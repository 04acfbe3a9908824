// Text form of function graphs: exact round trip, sharing, errors with columns.
#include <gtest/gtest.h>

#include <random>

#include "core/diagnostic.h"
#include "fn/fn_canonical.h"
#include "fn/fn_ops.h"
#include "fn/fn_text.h"

namespace mm {
namespace {

// Structural equality up to node numbering: walks both graphs from the root and from the
// unreferenced nodes (which the text keeps as bindings, in index order), mapping node to node.
bool isomorphic(const FunctionGraph& a, const FunctionGraph& b, std::string* why) {
  if (a.nodes.size() != b.nodes.size()) {
    *why = "node counts differ";
    return false;
  }
  if ((a.root < 0) != (b.root < 0)) {
    *why = "root presence differs";
    return false;
  }
  std::vector<int> map(a.nodes.size(), -1), rev(b.nodes.size(), -1);
  std::function<bool(int, int)> match = [&](int x, int y) -> bool {
    if (map[x] >= 0 || rev[y] >= 0) return map[x] == y && rev[y] == x;
    const FnNode& p = a.nodes[x];
    const FnNode& q = b.nodes[y];
    if (p.op != q.op || p.type != q.type || p.data != q.data ||
        p.inputs.size() != q.inputs.size()) {
      *why = "node " + std::to_string(x) + " (" + p.op + ") differs from " + std::to_string(y);
      return false;
    }
    map[x] = y;
    rev[y] = x;
    for (auto i = p.inputs.begin(), j = q.inputs.begin(); i != p.inputs.end(); ++i, ++j) {
      if (i->first != j->first) {
        *why = "slot names differ at node " + std::to_string(x);
        return false;
      }
      if (!match(i->second, j->second)) return false;
    }
    return true;
  };
  auto unreferenced = [](const FunctionGraph& g) {
    std::vector<int> refs(g.nodes.size(), 0), r;
    for (const auto& n : g.nodes)
      for (const auto& [s, src] : n.inputs) ++refs[src];
    if (g.root >= 0) ++refs[g.root];
    for (size_t i = 0; i < g.nodes.size(); ++i)
      if (!refs[i]) r.push_back(int(i));
    return r;
  };
  if (a.root >= 0 && !match(a.root, b.root)) return false;
  auto ua = unreferenced(a), ub = unreferenced(b);
  if (ua.size() != ub.size()) {
    *why = "unreferenced node counts differ";
    return false;
  }
  for (size_t i = 0; i < ua.size(); ++i)
    if (!match(ua[i], ub[i])) return false;
  for (int m : map)
    if (m < 0) {
      *why = "unmapped node";
      return false;
    }
  return true;
}

Value random_value(std::mt19937& rng) {
  std::uniform_real_distribution<float> f(-1000.f, 1000.f);
  std::uniform_int_distribution<int32_t> i(-100000, 100000);
  auto fv = [&] {
    switch (rng() % 6) {
      case 0:
        return 0.f;
      case 1:
        return 1.f;
      case 2:
        return -0.5f;
      case 3:
        return 1e30f * (rng() % 2 ? 1.f : -1.f);
      default:
        return f(rng);
    }
  };
  static const char* strings[] = {"contrast",  "$pos",
                                  "#in pivot", "it's",
                                  "a\\b\"c",   "pkg:///Functions/Math/Pi?dependency=12",
                                  "",          "tab\there\n"};
  switch (rng() % 12) {
    case 0:
      return bool(rng() % 2);
    case 1:
      return i(rng);
    case 2:
      return Int2{i(rng), i(rng)};
    case 3:
      return Int3{i(rng), i(rng), i(rng)};
    case 4:
      return Int4{i(rng), i(rng), i(rng), i(rng)};
    case 5:
      return fv();
    case 6:
      return Float2{fv(), fv()};
    case 7:
      return Float3{fv(), fv(), fv()};
    case 8:
      return Float4{fv(), fv(), fv(), fv()};
    case 9:
      return std::string(strings[rng() % 8]);
    case 10: {
      Gradient g(rng() % 3);
      for (auto& k : g) k = GradientKey{fv(), fv(), {fv(), fv(), fv(), fv()}};
      return g;
    }
    default: {
      Curve c(rng() % 3);
      for (auto& k : c)
        k = CurveKey{{fv(), fv()},    {fv(), fv()},    {fv(), fv()},
                     bool(rng() % 2), bool(rng() % 2), bool(rng() % 2)};
      return c;
    }
  }
}

FunctionGraph random_graph(std::mt19937& rng) {
  FunctionGraph g;
  int n = int(rng() % 30);
  const auto& ops = fn_ops();
  static const char* odd_ops[] = {"instance", "weird op", "true", "my_fn", "Discrete_[A,B]"};
  static const char* odd_slots[] = {"a", "b", "x", "Input", "odd slot", "in'q", "value"};
  for (int k = 0; k < n; ++k) {
    FnNode node;
    int kind = int(rng() % 10);
    if (kind < 3) {
      // A literal-shaped constant.
      Value v = random_value(rng);
      ValueType t = type_of(v);
      if (t == ValueType::String || t == ValueType::Gradient || t == ValueType::Curve)
        v = 0.25f, t = ValueType::Float;
      static const char* names[] = {"const_bool",   "const_int1",   "const_int2",
                                    "const_int3",   "const_int4",   "const_float1",
                                    "const_float2", "const_float3", "const_float4"};
      node.op = names[int(t)];
      node.type = t;
      if (rng() % 4) node.data[node.op] = v;
    } else {
      node.op = kind < 8 ? std::string(ops[rng() % ops.size()].name) : odd_ops[rng() % 5];
      node.type = static_cast<ValueType>(rng() % 12);
      const FnOpInfo* info = find_fn_op(node.op);
      if (k > 0) {
        int ninputs = int(rng() % 4);
        for (int s = 0; s < ninputs; ++s) {
          std::string slot = info && !info->slots.empty() && rng() % 3
                                 ? std::string(info->slots[rng() % info->slots.size()])
                                 : odd_slots[rng() % 7];
          node.inputs[slot] = int(rng() % k);
        }
      }
      int ndata = int(rng() % 3);
      for (int d = 0; d < ndata; ++d)
        node.data[d == 0 && rng() % 2 ? node.op : odd_slots[rng() % 7]] = random_value(rng);
    }
    g.nodes.push_back(std::move(node));
  }
  g.root = n == 0 || rng() % 8 == 0 ? -1 : int(rng() % n);
  return g;
}

TEST(FnText, RandomGraphsRoundTrip) {
  std::mt19937 rng(1234);
  for (int it = 0; it < 3000; ++it) {
    FunctionGraph g = random_graph(rng);
    std::string text = format_function(g);
    SCOPED_TRACE(text);
    ASSERT_EQ(text.find('\n'), std::string::npos);
    FunctionGraph h = parse_function(text);
    std::string why;
    ASSERT_TRUE(isomorphic(g, h, &why)) << why;
    EXPECT_EQ(format_function(h), text);
    // Text order is canonical: parsing the canonical text gives the same numbering again.
    EXPECT_EQ(parse_function(format_function(h)), h);
  }
}

// The canonical order is the text's: canonicalising keeps the structure, gives the order that
// parsing the text gives, does not change the text, and is idempotent.
TEST(FnCanonical, RandomGraphsCanonicalOrderIsTheTextOrder) {
  std::mt19937 rng(4321);
  int reordered = 0;
  for (int it = 0; it < 3000; ++it) {
    FunctionGraph g = random_graph(rng);
    std::string text = format_function(g);
    SCOPED_TRACE(text);
    FunctionGraph c = g;
    canonicalize_function(c);
    std::string why;
    ASSERT_TRUE(isomorphic(g, c, &why)) << why;
    EXPECT_TRUE(is_canonical_function(c));
    EXPECT_EQ(format_function(c), text);
    EXPECT_EQ(parse_function(text), c);
    FunctionGraph again = c;
    canonicalize_function(again);
    EXPECT_EQ(again, c);
    if (!(c == g)) {
      ++reordered;
      EXPECT_FALSE(is_canonical_function(g));
    }
  }
  EXPECT_GT(reordered, 1000);  // the random graphs do exercise the renumbering
}

FnNode leaf(std::string op, ValueType t, std::string key, Value v) {
  FnNode n;
  n.op = std::move(op);
  n.type = t;
  n.data[key] = std::move(v);
  return n;
}

TEST(FnText, ReadableForms) {
  FunctionGraph g;
  g.nodes.push_back(leaf("get_float1", ValueType::Float, "get_float1", std::string("contrast")));
  g.nodes.push_back(leaf("const_float1", ValueType::Float, "const_float1", 0.5f));
  FnNode mul;
  mul.op = "mul";
  mul.type = ValueType::Float;
  mul.inputs = {{"a", 0}, {"b", 1}};
  g.nodes.push_back(mul);
  g.root = 2;
  EXPECT_EQ(format_function(g), "mul(get_float1('contrast'), 0.5)");

  // A shared node becomes a binding instead of being written twice.
  FnNode add;
  add.op = "add";
  add.type = ValueType::Float;
  add.inputs = {{"a", 2}, {"b", 2}};
  g.nodes.push_back(add);
  g.root = 3;
  EXPECT_EQ(format_function(g), "v1 = mul(get_float1('contrast'), 0.5); add(v1, v1)");
  EXPECT_EQ(parse_function("v1 = mul(get_float1('contrast'), 0.5); add(v1, v1)"), g);
}

// Hand-worked order: bindings first (shared and unused nodes, in depth-first finishing order from
// node 0), each
// expression's operands in text order (positional slots, then named slots by name) before it.
TEST(FnCanonical, HandWorkedOrder) {
  FunctionGraph g;
  FnNode add;
  add.op = "add";
  add.type = ValueType::Float;
  add.inputs = {{"a", 3}, {"b", 1}};
  g.nodes.push_back(add);                                                                   // 0
  g.nodes.push_back(leaf("const_float1", ValueType::Float, "const_float1", 2.f));           // 1
  g.nodes.push_back(leaf("get_float1", ValueType::Float, "get_float1", std::string("u")));  // 2
  FnNode mul;
  mul.op = "mul";
  mul.type = ValueType::Float;
  mul.inputs = {{"a", 4}, {"b", 4}};
  g.nodes.push_back(mul);                                                                   // 3
  g.nodes.push_back(leaf("get_float1", ValueType::Float, "get_float1", std::string("x")));  // 4
  g.root = 0;
  ASSERT_EQ(format_function(g),
            "v1 = get_float1('x'); v2 = get_float1('u'); add(mul(v1, v1), 2.0)");
  EXPECT_FALSE(is_canonical_function(g));
  FunctionGraph c = g;
  canonicalize_function(c);
  // Old index per new position: x (4), u (2), mul (3), 2.0 (1), add (0).
  ASSERT_EQ(c.nodes.size(), 5u);
  EXPECT_EQ(c.nodes[0], g.nodes[4]);
  EXPECT_EQ(c.nodes[1], g.nodes[2]);
  EXPECT_EQ(c.nodes[2].op, "mul");
  EXPECT_EQ(c.nodes[2].inputs, (std::map<std::string, int>{{"a", 0}, {"b", 0}}));
  EXPECT_EQ(c.nodes[3], g.nodes[1]);
  EXPECT_EQ(c.nodes[4].op, "add");
  EXPECT_EQ(c.nodes[4].inputs, (std::map<std::string, int>{{"a", 2}, {"b", 3}}));
  EXPECT_EQ(c.root, 4);
  EXPECT_TRUE(is_canonical_function(c));

  // A cycle is a UserError, as in the formatter.
  FunctionGraph cyc = g;
  cyc.nodes[3].inputs["a"] = 0;
  EXPECT_THROW(canonicalize_function(cyc), UserError);
}

TEST(FnText, TypesSlotsAndData) {
  EXPECT_EQ(format_function(parse_function("samplelum(get_float2('$pos'); [0, 1])")),
            "samplelum(get_float2('$pos'); [0, 1])");
  FunctionGraph s = parse_function("swizzle1(get_float4('c'); 2)");
  ASSERT_EQ(s.nodes.size(), 2u);
  EXPECT_EQ(s.nodes[1].op, "swizzle1");
  EXPECT_EQ(s.nodes[1].type, ValueType::Float);
  EXPECT_EQ(s.nodes[1].inputs.at("vector"), 0);
  EXPECT_EQ(std::get<int32_t>(s.nodes[1].data.at("swizzle1")), 2);
  // Instance calls name their slots and state their type.
  FunctionGraph i = parse_function("instance:float(Input=1.5; 'pkg:///Functions/Math/oneminus')");
  EXPECT_EQ(i.nodes[1].type, ValueType::Float);
  EXPECT_EQ(i.nodes[1].inputs.at("Input"), 0);
  // An explicit type overrides the implied one and is kept.
  FunctionGraph t = parse_function("add:float2([1.0, 2.0], [3.0, 4.0])");
  EXPECT_EQ(t.nodes[2].type, ValueType::Float2);
  FunctionGraph t2 = parse_function("add:float4([1.0, 2.0], [3.0, 4.0])");
  EXPECT_EQ(t2.nodes[2].type, ValueType::Float4);
  EXPECT_EQ(format_function(t2), "add:float4([1.0, 2.0], [3.0, 4.0])");
  // Literals: float vs int vs bool.
  FunctionGraph l = parse_function("ifelse(true, 1, 2.0)");
  EXPECT_EQ(l.nodes[0].op, "const_bool");
  EXPECT_EQ(l.nodes[1].op, "const_int1");
  EXPECT_EQ(l.nodes[2].op, "const_float1");
  EXPECT_EQ(l.nodes[3].type, ValueType::Int);  // ifelse takes the ifpath type
  // Named and positional operands mix; the canonical text uses positions where it can.
  EXPECT_EQ(format_function(parse_function("lerp(x=0.5, a=1.0, b=2.0)")), "lerp(1.0, 2.0, 0.5)");
  EXPECT_EQ(format_function(parse_function("lerp(1.0, x=0.5)")), "lerp(1.0, x=0.5)");
  // Double-quoted strings are accepted as well.
  EXPECT_EQ(format_function(parse_function("get_float1(\"contrast\")")), "get_float1('contrast')");
}

std::string parse_error(const std::string& text) {
  try {
    parse_function(text);
  } catch (const UserError& e) {
    return e.diagnostic().message;
  }
  return "no error";
}

TEST(FnText, ErrorsNameColumnAndExpectation) {
  EXPECT_EQ(parse_error("add(1.0, 2.0"), "column 13: expected ')', found the end");
  EXPECT_EQ(parse_error("add(1.0, x1)"),
            "column 10: expected an expression ('x1' is not a binding defined earlier; calls "
            "need '('), found 'x'");
  EXPECT_EQ(parse_error("add(1.0, 2.0, 3.0)"),
            "column 15: expected a named operand (slot=expression): 'add' has no further "
            "positional slot, found '3'");
  EXPECT_EQ(parse_error("instance(x=1.0; 'p')").substr(0, 10), "column 1: ");
  EXPECT_NE(parse_error("add:float9(1.0, 2.0)").find("column 5: expected a type name"),
            std::string::npos);
  EXPECT_NE(parse_error("v1 = 1.0; v1 = 2.0; v1").find("already defined"), std::string::npos);
  EXPECT_NE(parse_error("add(1.0, a=2.0)").find("'a' is given twice"), std::string::npos);
  EXPECT_NE(parse_error("1.0 2.0").find("column 5: expected the end"), std::string::npos);
  EXPECT_NE(parse_error("get_float1('abc)").find("closing quote"), std::string::npos);
  EXPECT_NE(parse_error("[1.0]").find("vector of 2 to 4"), std::string::npos);
  EXPECT_NE(parse_error("99999999999").find("32 bits"), std::string::npos);
  std::string deep;
  for (int i = 0; i < 300; ++i) deep += "neg(";
  deep += "1.0";
  for (int i = 0; i < 300; ++i) deep += ")";
  EXPECT_NE(parse_error(deep).find("nesting"), std::string::npos);
}

TEST(FnText, FormatRejectsBrokenStructure) {
  FunctionGraph g;
  FnNode a;
  a.op = "neg";
  a.inputs = {{"a", 1}};
  FnNode b;
  b.op = "neg";
  b.inputs = {{"a", 0}};
  g.nodes = {a, b};
  g.root = 0;
  EXPECT_THROW(format_function(g), UserError);
  g.nodes[1].inputs = {{"a", 7}};
  EXPECT_THROW(format_function(g), UserError);
}

TEST(FnText, LongChainsStayParseable) {
  FunctionGraph g;
  g.nodes.push_back(leaf("const_float1", ValueType::Float, "const_float1", 1.f));
  for (int i = 1; i < 5000; ++i) {
    FnNode n;
    n.op = "neg";
    n.type = ValueType::Float;
    n.inputs = {{"a", i - 1}};
    g.nodes.push_back(n);
  }
  g.root = 4999;
  std::string text = format_function(g);
  FunctionGraph h = parse_function(text);
  EXPECT_EQ(h, g);
  EXPECT_EQ(format_function(h), text);
}

}  // namespace
}  // namespace mm
