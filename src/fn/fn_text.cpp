#include "fn/fn_text.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <set>

#include "core/diagnostic.h"
#include "fn/fn_canonical.h"
#include "fn/fn_ops.h"

// Text form (see docs/function_graphs.md):
//   text    := { name '=' expr ';' } [ expr ]
//   expr    := literal | name | op [':' type] '(' args ')'
//   args    := inputs | inputs ';' data | data (only for leaf opcodes: const_*, get_*, Pi)
//   inputs  := [input {',' input}], input := [slot '='] expr   (positional = canonical slot order)
//   data    := [datum {',' datum}], datum := [key '='] value   (no key = the opcode's name)
// Literals 0.5, 3, true, [0.5, 1.0], [1, 2] stand for the const_* node of that type.
// Nodes used more than once, unreachable nodes and nodes that would nest too deeply get a binding
// (v1, v2, ...), so the text of a DAG never duplicates a node.

namespace mm {

namespace {

constexpr int kMaxNesting = 200;  // parser: bracket nesting limit (stack safety)

bool is_ident_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool is_ident_char(char c) {
  return is_ident_start(c) || (c >= '0' && c <= '9');
}

bool is_plain_ident(std::string_view s) {
  if (s.empty() || !is_ident_start(s[0])) return false;
  for (char c : s)
    if (!is_ident_char(c)) return false;
  return true;
}

bool is_reserved(std::string_view s) {
  return s == "true" || s == "false" || s == "nan" || s == "inf" || s == "gradient" || s == "curve";
}

void append_quoted(std::string& out, std::string_view s) {
  static const char* hex = "0123456789abcdef";
  out += '\'';
  for (unsigned char c : s) {
    if (c == '\'' || c == '\\') {
      out += '\\';
      out += char(c);
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7f) {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += char(c);
    }
  }
  out += '\'';
}

void append_name(std::string& out, std::string_view s) {
  if (is_plain_ident(s) && !is_reserved(s))
    out += s;
  else
    append_quoted(out, s);
}

void append_float(std::string& out, float f) {
  if (std::isnan(f)) {
    out += "nan";
    return;
  }
  if (std::isinf(f)) {
    out += f > 0 ? "inf" : "-inf";
    return;
  }
  std::string s = format_float(f);
  // Keep floats distinguishable from ints: 1 -> 1.0.
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  out += s;
}

template <typename T, size_t N>
void append_array(std::string& out, const std::array<T, N>& a) {
  out += '[';
  for (size_t i = 0; i < N; ++i) {
    if (i) out += ", ";
    if constexpr (std::is_same_v<T, float>)
      append_float(out, a[i]);
    else
      out += std::to_string(a[i]);
  }
  out += ']';
}

void append_value(std::string& out, const Value& v) {
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>) {
          out += x ? "true" : "false";
        } else if constexpr (std::is_same_v<T, int32_t>) {
          out += std::to_string(x);
        } else if constexpr (std::is_same_v<T, float>) {
          append_float(out, x);
        } else if constexpr (std::is_same_v<T, std::string>) {
          append_quoted(out, x);
        } else if constexpr (std::is_same_v<T, Gradient>) {
          out += "gradient[";
          for (size_t i = 0; i < x.size(); ++i) {
            if (i) out += ", ";
            out += '[';
            append_float(out, x[i].position);
            out += ", ";
            append_float(out, x[i].midpoint);
            out += ", ";
            append_array(out, x[i].color);
            out += ']';
          }
          out += ']';
        } else if constexpr (std::is_same_v<T, Curve>) {
          out += "curve[";
          for (size_t i = 0; i < x.size(); ++i) {
            if (i) out += ", ";
            out += '[';
            append_array(out, x[i].position);
            out += ", ";
            append_array(out, x[i].left);
            out += ", ";
            append_array(out, x[i].right);
            out += x[i].left_broken ? ", true" : ", false";
            out += x[i].right_broken ? ", true" : ", false";
            out += x[i].locked ? ", true" : ", false";
            out += ']';
          }
          out += ']';
        } else {
          append_array(out, x);
        }
      },
      v);
}

bool is_literal_node(const FnNode& n) {
  if (!n.inputs.empty() || n.data.size() != 1) return false;
  const auto& [key, v] = *n.data.begin();
  std::string_view op = const_opcode(type_of(v));
  return !op.empty() && n.op == op && key == op && n.type == type_of(v);
}

[[noreturn]] void fail(std::string msg) {
  throw UserError("", "", std::move(msg));
}

class Formatter {
 public:
  explicit Formatter(const FunctionGraph& g) : g_(g), n_(int(g.nodes.size())) {}

  std::string run() {
    // The layout is shared with canonicalize_function: parsing this text gives the canonical
    // node order.
    FnTextLayout layout = fn_text_layout(g_);
    bound_ = std::move(layout.bound);
    names_.assign(n_, {});
    std::string out;
    int next = 1;
    for (int i : layout.order) {
      if (!bound_[i]) continue;
      names_[i] = "v" + std::to_string(next++);
      out += names_[i];
      out += " = ";
      node_text(out, i);
      out += "; ";
    }
    if (g_.root >= 0)
      ref_text(out, g_.root);
    else if (!out.empty())
      out.pop_back();  // trailing space after the last ';'
    return out;
  }

 private:
  void ref_text(std::string& out, int i) {
    if (bound_[i])
      out += names_[i];
    else
      node_text(out, i);
  }

  void node_text(std::string& out, int i) {
    const FnNode& n = g_.nodes[i];
    if (is_literal_node(n)) {
      append_value(out, n.data.begin()->second);
      return;
    }
    append_name(out, n.op);
    std::map<std::string, ValueType> operand_types;
    for (const auto& [slot, src] : n.inputs) operand_types[slot] = g_.nodes[src].type;
    if (implied_result_type(n.op, operand_types) != n.type) {
      out += ':';
      out += type_name(n.type);
    }
    out += '(';
    size_t positional = fn_positional_count(n);
    auto ins = fn_inputs_in_text_order(n);
    for (size_t k = 0; k < ins.size(); ++k) {
      if (k) out += ", ";
      if (k >= positional) {
        append_name(out, ins[k].first);
        out += '=';
      }
      ref_text(out, ins[k].second);
    }
    const FnOpInfo* info = find_fn_op(n.op);
    bool leaf_form = info && info->leaf && n.inputs.empty();
    // Leaf opcodes read a bare argument list as data, so their operands need the ';'.
    if (!leaf_form && (!n.data.empty() || (info && info->leaf))) out += "; ";
    if (!n.data.empty()) {
      bool first = true;
      for (const auto& [key, v] : n.data) {
        if (!first) out += ", ";
        first = false;
        if (key != n.op) {
          append_name(out, key);
          out += '=';
        }
        append_value(out, v);
      }
    }
    out += ')';
  }

  const FunctionGraph& g_;
  int n_;
  std::vector<bool> bound_;
  std::vector<std::string> names_;
};

class Parser {
 public:
  explicit Parser(std::string_view t) : t_(t) {}

  FunctionGraph run() {
    skip_ws();
    while (pos_ < t_.size()) {
      size_t save = pos_;
      std::string name;
      if (is_ident_start(t_[pos_])) {
        name = ident();
        skip_ws();
        if (peek() == '=') {
          if (is_reserved(name))
            error_at(save, "a binding name, not the reserved word '" + name + "'");
          if (bindings_.count(name))
            error_at(save, "a new binding name ('" + name + "' is already defined)");
          ++pos_;
          int idx = expr(0);
          expect(';');
          bindings_[name] = idx;
          skip_ws();
          continue;
        }
      }
      pos_ = save;
      g_.root = expr(0);
      skip_ws();
      if (pos_ < t_.size()) error("the end of the function (after its result expression)");
    }
    return std::move(g_);
  }

 private:
  [[noreturn]] void error_at(size_t at, const std::string& expected) {
    std::string found = at < t_.size() ? "'" + std::string(1, t_[at]) + "'" : "the end";
    fail("column " + std::to_string(at + 1) + ": expected " + expected + ", found " + found);
  }
  [[noreturn]] void error(const std::string& expected) { error_at(pos_, expected); }

  void skip_ws() {
    while (pos_ < t_.size() &&
           (t_[pos_] == ' ' || t_[pos_] == '\t' || t_[pos_] == '\n' || t_[pos_] == '\r'))
      ++pos_;
  }
  char peek() {
    skip_ws();
    return pos_ < t_.size() ? t_[pos_] : '\0';
  }
  void expect(char c) {
    if (peek() != c) error(std::string("'") + c + "'");
    ++pos_;
  }
  std::string ident() {
    size_t s = pos_;
    while (pos_ < t_.size() && is_ident_char(t_[pos_])) ++pos_;
    return std::string(t_.substr(s, pos_ - s));
  }

  std::string quoted() {
    char q = t_[pos_];
    size_t start = pos_++;
    std::string s;
    while (true) {
      if (pos_ >= t_.size()) error_at(start, "a closing quote for the string starting here");
      char c = t_[pos_++];
      if (c == q) break;
      if (c != '\\') {
        s += c;
        continue;
      }
      if (pos_ >= t_.size()) error("an escape character after '\\'");
      char e = t_[pos_++];
      if (e == 'n')
        s += '\n';
      else if (e == 't')
        s += '\t';
      else if (e == '\\' || e == '\'' || e == '"')
        s += e;
      else if (e == 'x') {
        unsigned v = 0;
        for (int k = 0; k < 2; ++k) {
          char h = pos_ < t_.size() ? t_[pos_] : '\0';
          int d = (h >= '0' && h <= '9')   ? h - '0'
                  : (h >= 'a' && h <= 'f') ? h - 'a' + 10
                  : (h >= 'A' && h <= 'F') ? h - 'A' + 10
                                           : -1;
          if (d < 0) error("two hex digits after '\\x'");
          v = v * 16 + unsigned(d);
          ++pos_;
        }
        s += char(v);
      } else {
        error_at(pos_ - 1, "one of the escapes \\n \\t \\\\ \\' \\\" \\xHH");
      }
    }
    return s;
  }

  // A name: identifier or quoted string.
  std::string name() {
    char c = peek();
    if (c == '\'' || c == '"') return quoted();
    if (!is_ident_start(c)) error("a name");
    return ident();
  }

  struct Number {
    bool is_float;
    float f;
    int32_t i;
  };

  bool at_number() {
    char c = peek();
    if (c == '-' || (c >= '0' && c <= '9') || c == '.') return true;
    return t_.substr(pos_, 3) == "inf" || t_.substr(pos_, 3) == "nan";
  }

  Number number() {
    skip_ws();
    size_t s = pos_;
    bool neg = false;
    if (peek() == '-') {
      neg = true;
      ++pos_;
    }
    if (t_.substr(pos_, 3) == "inf" || t_.substr(pos_, 3) == "nan") {
      bool inf = t_[pos_] == 'i';
      pos_ += 3;
      if (pos_ < t_.size() && is_ident_char(t_[pos_])) error_at(s, "a number");
      float f = inf ? INFINITY : NAN;
      return {true, neg ? -f : f, 0};
    }
    bool is_float = false;
    size_t b = pos_;
    while (pos_ < t_.size()) {
      char c = t_[pos_];
      if (c >= '0' && c <= '9') {
        ++pos_;
      } else if (c == '.' || c == 'e' || c == 'E') {
        is_float = true;
        ++pos_;
        if ((c == 'e' || c == 'E') && pos_ < t_.size() && (t_[pos_] == '+' || t_[pos_] == '-'))
          ++pos_;
      } else {
        break;
      }
    }
    if (pos_ == b) error_at(s, "a number");
    if (pos_ < t_.size() && is_ident_char(t_[pos_])) error_at(s, "a number");
    const char* first = t_.data() + s;
    const char* last = t_.data() + pos_;
    if (is_float) {
      float f = 0;
      auto r = std::from_chars(first, last, f);
      if (r.ec == std::errc::result_out_of_range) error_at(s, "a float within the float range");
      if (r.ec != std::errc() || r.ptr != last) error_at(s, "a number");
      return {true, f, 0};
    }
    int32_t v = 0;
    auto r = std::from_chars(first, last, v);
    if (r.ec == std::errc::result_out_of_range) error_at(s, "an integer within 32 bits");
    if (r.ec != std::errc() || r.ptr != last) error_at(s, "a number");
    (void)neg;
    return {false, 0.f, v};
  }

  float float_number() {
    size_t s = pos_;
    Number n = number();
    if (!n.is_float) error_at(s, "a float (with a decimal point, e.g. 1.0)");
    return n.f;
  }
  bool boolean() {
    skip_ws();
    size_t s = pos_;
    if (!is_ident_start(peek())) error("true or false");
    std::string w = ident();
    if (w == "true") return true;
    if (w == "false") return false;
    error_at(s, "true or false");
  }

  template <size_t N>
  std::array<float, N> float_array() {
    std::array<float, N> a{};
    expect('[');
    for (size_t i = 0; i < N; ++i) {
      if (i) expect(',');
      a[i] = float_number();
    }
    expect(']');
    return a;
  }

  // '[' n1, n2 ... ']': IntN when every element is an integer, FloatN otherwise.
  Value vector_value() {
    size_t s = pos_;
    expect('[');
    std::vector<Number> el;
    if (peek() != ']') {
      while (true) {
        if (!at_number()) error("a number in the vector");
        el.push_back(number());
        if (peek() == ',') {
          ++pos_;
          continue;
        }
        break;
      }
    }
    expect(']');
    if (el.size() < 2 || el.size() > 4) error_at(s, "a vector of 2 to 4 numbers");
    bool any_float = false;
    for (auto& e : el) any_float |= e.is_float;
    auto fl = [&](size_t k) { return el[k].is_float ? el[k].f : float(el[k].i); };
    if (any_float) {
      if (el.size() == 2) return Float2{fl(0), fl(1)};
      if (el.size() == 3) return Float3{fl(0), fl(1), fl(2)};
      return Float4{fl(0), fl(1), fl(2), fl(3)};
    }
    if (el.size() == 2) return Int2{el[0].i, el[1].i};
    if (el.size() == 3) return Int3{el[0].i, el[1].i, el[2].i};
    return Int4{el[0].i, el[1].i, el[2].i, el[3].i};
  }

  Value value() {
    char c = peek();
    if (c == '\'' || c == '"') return quoted();
    if (c == '[') return vector_value();
    if (is_ident_start(c) && t_.substr(pos_, 3) != "inf" && t_.substr(pos_, 3) != "nan") {
      size_t s = pos_;
      std::string w = ident();
      if (w == "true") return true;
      if (w == "false") return false;
      if (w == "gradient") return gradient();
      if (w == "curve") return curve();
      error_at(s, "a value (number, [vector], 'string', true, false, gradient[...], curve[...])");
    }
    if (at_number()) {
      Number n = number();
      if (n.is_float) return n.f;
      return n.i;
    }
    error("a value (number, [vector], 'string', true, false, gradient[...], curve[...])");
  }

  Gradient gradient() {
    Gradient g;
    expect('[');
    if (peek() != ']') {
      while (true) {
        GradientKey k;
        expect('[');
        k.position = float_number();
        expect(',');
        k.midpoint = float_number();
        expect(',');
        k.color = float_array<4>();
        expect(']');
        g.push_back(k);
        if (peek() != ',') break;
        ++pos_;
      }
    }
    expect(']');
    return g;
  }

  Curve curve() {
    Curve cv;
    expect('[');
    if (peek() != ']') {
      while (true) {
        CurveKey k;
        expect('[');
        k.position = float_array<2>();
        expect(',');
        k.left = float_array<2>();
        expect(',');
        k.right = float_array<2>();
        expect(',');
        k.left_broken = boolean();
        expect(',');
        k.right_broken = boolean();
        expect(',');
        k.locked = boolean();
        expect(']');
        cv.push_back(k);
        if (peek() != ',') break;
        ++pos_;
      }
    }
    expect(']');
    return cv;
  }

  int add_node(FnNode n) {
    g_.nodes.push_back(std::move(n));
    return int(g_.nodes.size()) - 1;
  }

  int literal_node(Value v) {
    FnNode n;
    n.op = std::string(const_opcode(type_of(v)));
    n.type = type_of(v);
    n.data[n.op] = std::move(v);
    return add_node(std::move(n));
  }

  // Whether the argument list starting after '(' has a ';' at its own nesting level.
  bool has_top_level_semicolon() {
    int depth = 0;
    for (size_t p = pos_; p < t_.size(); ++p) {
      char c = t_[p];
      if (c == '\'' || c == '"') {
        for (++p; p < t_.size() && t_[p] != c; ++p)
          if (t_[p] == '\\') ++p;
      } else if (c == '(' || c == '[') {
        ++depth;
      } else if (c == ')' || c == ']') {
        if (depth == 0) return false;
        --depth;
      } else if (c == ';' && depth == 0) {
        return true;
      }
    }
    return false;
  }

  // key '=' value or a bare value (key = the opcode).
  void datum(FnNode& n) {
    size_t s = pos_;
    std::string key = n.op;
    char c = peek();
    if (c == '\'' || c == '"' || (is_ident_start(c) && !at_number())) {
      size_t save = pos_;
      std::string k = c == '\'' || c == '"' ? quoted() : ident();
      if (peek() == '=') {
        ++pos_;
        key = k;
      } else {
        pos_ = save;
      }
    }
    skip_ws();
    s = pos_;
    Value v = value();
    if (!n.data.emplace(key, std::move(v)).second)
      error_at(s, "a new data key ('" + key + "' is given twice)");
  }

  void input(FnNode& n, size_t& positional, const FnOpInfo* info, int depth) {
    skip_ws();
    size_t s = pos_;
    std::string slot;
    char c = peek();
    // A slot name is an identifier or string followed by '=' (a reference never is).
    if (c == '\'' || c == '"' || is_ident_start(c)) {
      size_t save = pos_;
      std::string k = c == '\'' || c == '"' ? quoted() : ident();
      if (peek() == '=') {
        ++pos_;
        slot = k;
      } else {
        pos_ = save;
      }
    }
    if (slot.empty()) {
      if (!info || n.op == "instance" || positional >= info->slots.size())
        error_at(
            s, "a named operand (slot=expression): '" + n.op + "' has no further positional slot");
      slot = std::string(info->slots[positional++]);
    }
    skip_ws();
    size_t es = pos_;
    int src = expr(depth + 1);
    if (!n.inputs.emplace(slot, src).second)
      error_at(es, "an operand for a new slot ('" + slot + "' is given twice)");
  }

  int expr(int depth) {
    if (depth > kMaxNesting) error("a shallower expression (nesting deeper than 200)");
    char c = peek();
    size_t s = pos_;
    if (c == '\0') error("an expression");
    if (c == '[') return literal_node(vector_value());
    if (at_number()) {
      Number n = number();
      return n.is_float ? literal_node(n.f) : literal_node(n.i);
    }
    std::string op;
    if (c == '\'' || c == '"') {
      op = quoted();
      if (peek() != '(' && peek() != ':') error("'(' after the quoted opcode name");
    } else if (is_ident_start(c)) {
      op = ident();
      if (peek() != '(' && peek() != ':') {
        if (op == "true" || op == "false") return literal_node(op == "true");
        auto it = bindings_.find(op);
        if (it == bindings_.end())
          error_at(s,
                   "an expression ('" + op + "' is not a binding defined earlier; calls need '(')");
        return it->second;
      }
    } else {
      error("an expression");
    }
    FnNode n;
    n.op = op;
    std::optional<ValueType> type;
    if (peek() == ':') {
      ++pos_;
      skip_ws();
      size_t ts = pos_;
      std::string tn = is_ident_start(peek()) ? ident() : std::string();
      type = parse_type_name(tn);
      if (!type) error_at(ts, "a type name (bool, int, int2..4, float, float2..4, string, ...)");
    }
    expect('(');
    const FnOpInfo* info = find_fn_op(op);
    bool general = has_top_level_semicolon();
    bool data_only = !general && info && info->leaf;
    size_t positional = 0;
    if (!data_only && peek() != ';' && peek() != ')') {
      while (true) {
        input(n, positional, info, depth);
        if (peek() != ',') break;
        ++pos_;
      }
    }
    if (general) expect(';');
    if ((general || data_only) && peek() != ')') {
      while (true) {
        datum(n);
        if (peek() != ',') break;
        ++pos_;
      }
    }
    expect(')');
    std::map<std::string, ValueType> operand_types;
    for (const auto& [slot, src] : n.inputs) operand_types[slot] = g_.nodes[src].type;
    if (!type) type = implied_result_type(op, operand_types);
    if (!type)
      error_at(s, "a result type for '" + op + "' (write " + op +
                      ":<type>(...); it is not implied by its operands)");
    n.type = *type;
    return add_node(std::move(n));
  }

  std::string_view t_;
  size_t pos_ = 0;
  FunctionGraph g_;
  std::map<std::string, int> bindings_;
};

}  // namespace

std::string format_function(const FunctionGraph& fn) {
  return Formatter(fn).run();
}

FunctionGraph parse_function(std::string_view text) {
  return Parser(text).run();
}

}  // namespace mm
