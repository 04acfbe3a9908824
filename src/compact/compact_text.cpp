#include "compact/compact_text.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace mm::compact {

std::string_view inherit_key(Inherit m) {
  switch (m) {
    case Inherit::Absolute:
      return "absolute";
    case Inherit::RelativeToParent:
      return "relative_to_parent";
    case Inherit::RelativeToInput:
      return "relative_to_input";
  }
  return "absolute";
}

std::optional<Inherit> parse_inherit_key(std::string_view s) {
  if (s == "absolute") return Inherit::Absolute;
  if (s == "relative_to_parent") return Inherit::RelativeToParent;
  if (s == "relative_to_input") return Inherit::RelativeToInput;
  return std::nullopt;
}

std::string_view fx_kind_name(FxNodeKind k) {
  switch (k) {
    case FxNodeKind::Quadrant:
      return "quadrant";
    case FxNodeKind::Switch:
      return "switch";
    case FxNodeKind::Iterate:
      return "iterate";
  }
  return "quadrant";
}

std::optional<FxNodeKind> parse_fx_kind(std::string_view s) {
  if (s == "quadrant") return FxNodeKind::Quadrant;
  if (s == "switch") return FxNodeKind::Switch;
  if (s == "iterate") return FxNodeKind::Iterate;
  return std::nullopt;
}

namespace {
// Labels from shared/reference/substance_nodes.yaml (fxmap_nodes.paramset).
constexpr const char* kPatternTypes[] = {
    "none",      "image",       "square",   "disc",    "paraboloid", "bell",
    "gaussian",  "thorn",       "pyramid",  "brick",   "gradation",  "waves",
    "half_bell", "ridged_bell", "crescent", "capsule", "cone",       "gradation_offset"};
constexpr const char* kFxBlending[] = {"add", "max", "copy"};
constexpr const char* kFxFiltering[] = {"bilinear_mipmap", "bilinear", "nearest"};

struct FxParamEntry {
  FxNodeKind kind;
  const char* name;
  FxParamInfo info;
};
constexpr FxParamEntry kFxParams[] = {
    {FxNodeKind::Quadrant, "opacity", {ValueType::Float4, nullptr, 0}},
    {FxNodeKind::Quadrant, "branchoffset", {ValueType::Float2, nullptr, 0}},
    {FxNodeKind::Quadrant, "patterntype", {ValueType::Int, kPatternTypes, 18}},
    {FxNodeKind::Quadrant, "frameoffset", {ValueType::Float2, nullptr, 0}},
    {FxNodeKind::Quadrant, "patternsize", {ValueType::Float2, nullptr, 0}},
    {FxNodeKind::Quadrant, "patternrotation", {ValueType::Float, nullptr, 0}},
    {FxNodeKind::Quadrant, "patternsuppl", {ValueType::Float, nullptr, 0}},
    {FxNodeKind::Quadrant, "blendingmode", {ValueType::Int, kFxBlending, 3}},
    {FxNodeKind::Quadrant, "imagefiltering", {ValueType::Int, kFxFiltering, 3}},
    {FxNodeKind::Quadrant, "imageindex", {ValueType::Int, nullptr, 0}},
    {FxNodeKind::Switch, "switch", {ValueType::Bool, nullptr, 0}},
    {FxNodeKind::Iterate, "numberadded", {ValueType::Int, nullptr, 0}},
};
static_assert(std::size(kPatternTypes) == 18);
}  // namespace

const FxParamInfo* fx_param_info(FxNodeKind kind, std::string_view name) {
  for (const auto& e : kFxParams)
    if (e.kind == kind && name == e.name) return &e.info;
  return nullptr;
}

std::string format_double(double d) {
  if (std::isnan(d)) return ".nan";
  if (std::isinf(d)) return d > 0 ? ".inf" : "-.inf";
  if (d == 0.0) return std::signbit(d) ? "-0" : "0";
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, d);
  return std::string(buf, r.ptr);
}

namespace {
bool ieq(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}
}  // namespace

bool is_plain_safe(std::string_view s) {
  if (s.empty() || s.size() > 200) return false;
  auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  if (!alpha(s[0])) return false;
  for (char c : s)
    if (!alpha(c) && !digit(c) && c != '-' && c != '.' && c != '/') return false;
  // YAML 1.1 readers turn these into booleans or null.
  for (const char* w : {"true", "false", "null", "yes", "no", "on", "off", "y", "n"})
    if (ieq(s, w)) return false;
  return true;
}

std::string quote(std::string_view s) {
  if (is_plain_safe(s)) return std::string(s);
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\x%02x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);  // UTF-8 passes through
        }
    }
  }
  out += '"';
  return out;
}

bool is_valid_node_id(std::string_view id) {
  if (id.empty() || id.size() > 256) return false;
  for (unsigned char c : id)
    if (c <= 0x20 || c == 0x7f || c == '.' || c == '"' || c == '\'' || c == '\\') return false;
  return true;
}

}  // namespace mm::compact
