#pragma once
// Internal to the .sbs reader (sbs_reader.cpp): what every part of the reading shares (the file,
// the graph being read, the catalog, how errors and notes are reported), the small helpers of
// the XML syntax, and the reading of values: constants, parameters (constant or a function
// graph), parameter arrays (gradients and curves), FX-maps, graph parameters. The packages,
// graphs and nodes are read in sbs_reader.cpp, the older forms of library graphs bound in
// sbs_read_forms.cpp.
#include <pugixml.hpp>

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "catalog/catalog.h"
#include "core/diagnostic.h"
#include "graph/graph.h"
#include "sbs/sbs_reader.h"

namespace mm::sbs_read {

// ---- The XML syntax ----

// The `v` attribute of an element, or of its <value> child (the old syntax); "" when neither.
std::string_view vtext(pugi::xml_node e);
bool has_v(pugi::xml_node e);
std::string child_v(pugi::xml_node e, const char* name);
std::vector<std::string_view> split_ws(std::string_view s);
// Numbers as the files write them: an optional '+', integers possibly written as floats
// ("1.0"), unsigned integers >= 2^31 wrapping to int32.
std::optional<float> parse_float(std::string_view s);
std::optional<int32_t> parse_int(std::string_view s);
bool starts_with(std::string_view s, std::string_view p);
// The constantValue*/dynamicValue child of a wrapper (paramValue, defaultValue, constantValue).
pugi::xml_node value_child(pugi::xml_node wrapper);
// Whether a value child is a function graph (a dynamicValue, not a constant).
bool is_dynamic_value(pugi::xml_node value);

// ---- What the reading shares ----

// The file, and the graph being read, which every error and note names; the options and the
// catalog.
class ReadContext {
 public:
  ReadContext(const std::string& file, const SbsReadOptions& opt);

  const std::string& file() const { return file_; }
  const SbsReadOptions& options() const { return opt_; }
  const Catalog& catalog() const { return cat_; }

  // The graph (or function) being read; cleared between graphs.
  void set_graph(const std::string& name) { graph_ = name; }

  // A parameter every node has (the catalog's common parameters).
  bool is_common(const std::string& name) const { return common_names_.count(name) > 0; }
  const ParamDef* common_def(const std::string& name) const;

  // A UserError naming the file, the graph, the node and the field.
  [[noreturn]] void fail(const std::string& node, const std::string& field,
                         const std::string& msg) const;
  // A Note in SbsReadOptions::notes (when given).
  void note(const std::string& node, const std::string& msg) const;
  // A Note that an element is not kept in the IR, once for each kind of element.
  void skipped(const std::string& what);

 private:
  const std::string file_;
  const SbsReadOptions& opt_;
  const Catalog& cat_;
  std::set<std::string> common_names_;
  std::set<std::string> noted_;
  std::string graph_;
};

// ---- Values ----
// `node` and `field` name where the value is, for the errors.

// A constantValue* element.
Value read_constant(const ReadContext& cx, pugi::xml_node cv, const std::string& node,
                    const std::string& field);

// A substance type number (`type` elements).
long parse_type_number(const ReadContext& cx, pugi::xml_node e, const std::string& node,
                       const std::string& field);

// A dynamicValue: the function graph, in the canonical node order of the IR.
FunctionGraph read_function_graph(const ReadContext& cx, pugi::xml_node dyn,
                                  const std::string& node, const std::string& field);

// A <parameter>: name and Param (constant, converted to the type of `def` when given, or
// dynamic); the inheritance of a common parameter when it is not the catalog's default.
std::pair<std::string, Param> read_parameter(const ReadContext& cx, pugi::xml_node p,
                                             const ParamDef* def, const std::string& node);

// A <paramsArray>: a gradient (named gradient*) or a curve.
Value read_params_array(const ReadContext& cx, pugi::xml_node a, const std::string& node);

// A <paramsGraph>: the FX-map of an FX-map node.
std::shared_ptr<FxMap> read_fxmap(const ReadContext& cx, pugi::xml_node pg,
                                  const std::string& node);

// A <paraminput> of a graph or function, of value type `type`: identifier, label, default,
// widget and its options.
GraphParam read_graph_param(const ReadContext& cx, pugi::xml_node pi, ValueType type);

}  // namespace mm::sbs_read
