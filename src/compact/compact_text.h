#pragma once
// Pieces of the CompactSBS syntax shared by the reader and the writer: limits, the spelling of
// inheritance modes, FX-map node kinds and their known parameters, scalar formatting and
// quoting. Internal to src/compact.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "catalog/catalog.h"
#include "core/value.h"
#include "graph/function_graph.h"

namespace mm::compact {

// Input limits: a CompactSBS file is text a person or a model wrote; anything larger or deeper
// than this is not a material graph and is refused before YAML parsing.
inline constexpr size_t kMaxTextBytes = 64u << 20;
inline constexpr int kMaxFlowDepth = 128;  // nesting of [ ] and { }
inline constexpr int kMaxIndent = 256;     // columns of block indentation
// FX-map trees nest one YAML level per tree level; Substance FX-maps are a few levels deep.
inline constexpr int kMaxFxDepth = 48;

// Wrapper keys of a parameter whose inheritance mode is not the catalog default.
std::string_view inherit_key(Inherit m);
std::optional<Inherit> parse_inherit_key(std::string_view s);

std::string_view fx_kind_name(FxNodeKind k);
std::optional<FxNodeKind> parse_fx_kind(std::string_view s);

// Known parameters of FX-map nodes (from the Substance reference): their value type and enum
// labels. A value of another type is written with an explicit type tag.
struct FxParamInfo {
  ValueType type;
  const char* const* labels;  // null unless an enum
  int label_count;
};
const FxParamInfo* fx_param_info(FxNodeKind kind, std::string_view name);

// Shortest exact decimal text of a double (for exposed parameter ranges).
std::string format_double(double d);

// A YAML scalar for a string: plain when that reads back as the same string in every YAML
// reader (no type ambiguity), otherwise double-quoted with escapes.
std::string quote(std::string_view s);
// Whether `s` may be written as a plain YAML key/scalar without changing meaning.
bool is_plain_safe(std::string_view s);

// Node ids: non-empty, no '.', no whitespace or control characters, no quotes (they end up in
// `node.output` references and in grammars).
bool is_valid_node_id(std::string_view id);

}  // namespace mm::compact
