#include "catalog/catalog_versions.h"

#include <cmath>
#include <sstream>

namespace mm {

namespace {

// `v` with every component c replaced by f(c), keeping its type.
template <class F>
std::optional<Value> map_components(const Value& v, F&& f) {
  const ValueType t = type_of(v);
  const int n = component_count(t);
  if (n == 0) return std::nullopt;
  if (is_int_type(t)) {
    Int4 out{};
    for (int k = 0; k < n; ++k) {
      auto x = f(component(v, k));
      if (!x || *x != std::round(*x)) return std::nullopt;
      out[k] = static_cast<int32_t>(*x);
    }
    return convert_value(out, t);
  }
  Float4 out{};
  for (int k = 0; k < n; ++k) {
    auto x = f(component(v, k));
    if (!x) return std::nullopt;
    out[k] = static_cast<float>(*x);
  }
  return convert_value(out, t);
}

std::optional<Value> with_type(const Value& v, ValueType t) {
  if (type_of(v) == t) return v;
  return convert_value(v, t);
}

}  // namespace

std::optional<Value> value_from_file(const ParamMapping& m, const ParamDef& cur,
                                     const Value& file) {
  Value v = file;
  if (m.component >= 0) {
    if (m.component >= component_count(type_of(file))) return std::nullopt;
    v = static_cast<float>(component(file, m.component));
  }
  if (!m.enum_map.empty()) {
    auto n = convert_value(v, ValueType::Int);
    if (!n) return std::nullopt;
    auto it = m.enum_map.find(std::get<int32_t>(*n));
    if (it == m.enum_map.end()) return std::nullopt;
    auto stored = cur.enum_value(it->second);
    if (!stored) return std::nullopt;
    return Value{int32_t{*stored}};
  }
  if (m.scale != 1 || m.offset != 0) {
    // In double, from the value as stored (float or int), rounded once: the writer inverts
    // exactly this arithmetic.
    auto scaled = map_components(v, [&](double x) -> std::optional<double> {
      if (!is_int_type(type_of(v))) x = static_cast<float>(x);
      return x * m.scale + m.offset;
    });
    if (!scaled) return std::nullopt;
    v = *scaled;
  }
  if (m.splat) {
    if (component_count(type_of(v)) != 1) return std::nullopt;
    const double x = component(v, 0);
    if (is_int_type(cur.type)) {
      const int32_t i = static_cast<int32_t>(x);
      return convert_value(Int4{i, i, i, i}, cur.type);
    }
    const float f = static_cast<float>(x);
    return convert_value(Float4{f, f, f, f}, cur.type);
  }
  return with_type(v, cur.type);
}

std::optional<Value> value_to_file(const ParamMapping& m, const ParamDef& cur, const Value& value,
                                   const Value* kept) {
  std::optional<Value> out;
  if (!m.enum_map.empty()) {
    auto n = convert_value(value, ValueType::Int);
    const std::string* label = n ? cur.enum_label(std::get<int32_t>(*n)) : nullptr;
    if (!label) return std::nullopt;
    for (const auto& [fv, l] : m.enum_map)
      if (l == *label) out = Value{int32_t{fv}};
    if (!out) return std::nullopt;
  } else {
    Value v = value;
    if (m.splat) {
      const int n = component_count(type_of(v));
      for (int k = 1; k < n; ++k)
        if (component(v, k) != component(v, 0)) return std::nullopt;
      v = is_int_type(type_of(v)) ? Value{int32_t(component(v, 0))} : Value{float(component(v, 0))};
    }
    if (m.scale != 1 || m.offset != 0) {
      auto back = map_components(
          v, [&](double x) -> std::optional<double> { return (x - m.offset) / m.scale; });
      if (!back) return std::nullopt;
      v = *back;
    }
    out = v;
  }
  if (m.component >= 0) {
    if (!kept || m.component >= component_count(type_of(*kept))) return std::nullopt;
    Float4 lanes{};
    const int n = component_count(type_of(*kept));
    for (int k = 0; k < n; ++k) lanes[k] = static_cast<float>(component(*kept, k));
    lanes[m.component] = static_cast<float>(component(*out, 0));
    out = convert_value(lanes, type_of(*kept));
    if (!out) return std::nullopt;
  }
  // Float rounding may leave the round trip a unit off: step to the neighbour that reads back.
  auto reads_back = [&](const Value& f) {
    auto r = value_from_file(m, cur, f);
    return r && *r == value;
  };
  if (reads_back(*out)) return out;
  if (is_int_type(type_of(*out)) || component_count(type_of(*out)) != 1) return std::nullopt;
  const float base = static_cast<float>(component(*out, 0));
  float up = base, down = base;
  for (int step = 0; step < 64; ++step) {
    up = std::nextafter(up, INFINITY);
    down = std::nextafter(down, -INFINITY);
    if (reads_back(Value{up})) return Value{up};
    if (reads_back(Value{down})) return Value{down};
  }
  return std::nullopt;
}

namespace {
std::string md_cell(std::string s) {
  std::string out;
  for (char c : s) {
    if (c == '\n' || c == '\r') c = ' ';
    if (c == '|')
      out += "\\|";
    else
      out += c;
  }
  return out;
}
}  // namespace

std::string versions_markdown(const Catalog& cat) {
  std::ostringstream s;
  int entries = 0, versions = 0, with = 0;
  for (const auto& n : cat.nodes()) {
    if (n->kind != NodeKind::Library) continue;
    ++entries;
    with += !n->versions.empty();
    versions += static_cast<int>(n->versions.size());
  }
  s << "# Library node versions\n\n"
    << "Generated by `multimat catalog --versions` from the catalog's `versions:` blocks "
       "(docs/catalog_versions.md); do not edit. "
    << with << " of " << entries << " library entries answer to " << versions
    << " older forms besides their current one: other package names, output, input and "
       "parameter names, enum values and units. The `.sbs` reader maps an instance of any of them "
       "onto the one implementation; the writer gives back the file's own form.\n\n"
    << "| node | form | package | graph | renames | conversions | kept as read | source |\n"
    << "|---|---|---|---|---|---|---|---|\n";
  for (const auto& n : cat.nodes()) {
    if (n->kind != NodeKind::Library) continue;
    s << "| `" << n->name << "` | current | `" << n->sbs_package << "` | `" << n->sbs_graph
      << "` | | | | the entry |\n";
    for (const auto& v : n->versions) {
      std::string renames, conversions, kept;
      auto add = [](std::string& to, const std::string& x) { to += (to.empty() ? "" : ", ") + x; };
      for (const auto& [from, to] : v.outputs)
        add(renames, "output " + from + " → " + (to.empty() ? "(none)" : to));
      for (const auto& [from, to] : v.inputs) add(renames, "input " + from + " → " + to);
      for (const auto& m : v.params) {
        if (m.to.empty()) {
          add(kept, m.file_name);
          continue;
        }
        if (m.file_name != m.to) add(renames, m.file_name + " → " + m.to);
        if (!m.enum_map.empty())
          add(conversions, m.to + ": enum of " + std::to_string(m.enum_map.size()) + " values");
        if (m.scale != 1 || m.offset != 0) {
          char buf[96];
          std::snprintf(buf, sizeof buf, "%s = file x %.10g + %.10g", m.to.c_str(), m.scale,
                        m.offset);
          add(conversions, buf);
        }
        if (m.splat) add(conversions, m.to + ": scalar to every component");
        if (m.component >= 0) {
          add(conversions, m.to + " = lane " + std::to_string(m.component) + " of " + m.file_name);
          add(kept, m.file_name + " (other lanes)");
        }
      }
      for (const auto& [name, value] : v.defaults)
        add(conversions, "default " + name + " = " + describe(value));
      if (v.exclusive) add(renames, "(only these names)");
      s << "| `" << n->name << "` | " << v.id << " | `" << v.package << "` | `" << v.graph << "` | "
        << md_cell(renames) << " | " << md_cell(conversions) << " | " << md_cell(kept) << " | "
        << md_cell(v.source) << " |\n";
    }
  }
  return s.str();
}

}  // namespace mm
