#pragma once
// The graph IR: a material graph with exposed parameters, nodes and outputs. Free of any file
// format; the .sbs and CompactSBS readers/writers convert to and from it.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "catalog/catalog.h"
#include "core/value.h"
#include "graph/function_graph.h"

namespace mm {

// A reference to one output of a node. `output` is empty for the node's first (or only) output.
struct Connection {
  std::string node;
  std::string output;
  bool operator==(const Connection&) const = default;
};

// A parameter as set on a node: a constant, optionally a function graph computing it (dynamic
// value), and for inheritable common parameters the inheritance mode.
struct Param {
  Value value;
  std::shared_ptr<const FunctionGraph> function;  // dynamic value when set
  std::optional<Inherit> inherit;                 // unset: the catalog's default

  bool operator==(const Param& o) const;
};

struct Node {
  std::string id;
  std::string type;                          // catalog name
  std::map<std::string, Connection> inputs;  // slot name -> source
  std::map<std::string, Param> params;       // explicitly set parameters only
  std::optional<Float2> gui_pos;             // layout from a source file; not semantic
  std::string comment;
  // Interface of a node type the catalog does not know (a library or sub-graph instance read
  // from a file): kept so nothing is lost. Null for catalog types.
  std::shared_ptr<const NodeDef> custom_def;
  // The quadtree of an FX-map node (type "fxmaps"); null for other nodes.
  std::shared_ptr<const FxMap> fxmap;
  // Declared value inputs ("#name" -> value type; Substance's inputValues). An `inputs` slot of
  // the same name connects a value output (value processor, value input...) to it; the node's
  // parameter functions read it as the variable "#name".
  std::map<std::string, ValueType> value_inputs;
  // The older form of a library graph this node was read in (NodeDef::versions; empty: the
  // current form). Parameters are in current names and units; the writer gives back the form's.
  std::string version;

  bool operator==(const Node& o) const;
};

// An exposed graph parameter (Substance paraminput of a value type).
struct GraphParam {
  std::string id;
  ValueType type = ValueType::Float;
  Value default_value = 0.f;
  std::optional<double> min, max, step;
  bool clamp = false;
  std::string widget;  // slider, color, togglebutton, combobox, ...
  std::string label;
  std::string group;
  std::string doc;
  std::vector<std::pair<int, std::string>> enum_items;  // combobox items
  bool operator==(const GraphParam&) const = default;
};

struct Graph {
  std::string name;
  std::string doc;
  std::vector<GraphParam> params;
  std::vector<Node> nodes;
  // Graph-level base parameters (outputsize, format, ...), as on a node.
  std::map<std::string, Param> base_params;

  const Node* find(std::string_view id) const;
  Node* find(std::string_view id);
  int index_of(std::string_view id) const;  // -1 if absent
  const GraphParam* find_param(std::string_view id) const;

  // Output nodes (type "output"), in node order.
  std::vector<const Node*> outputs() const;

  bool operator==(const Graph& o) const;
};

// A package: what one .sbs file (or one multi-graph CompactSBS file) holds.
struct Dependency {
  std::string path;  // "sbs://name.sbs", a relative path, or "?himself"
  std::string uid;   // as found in the source file (kept for round trips)
  bool operator==(const Dependency&) const = default;
};

struct Resource {
  std::string identifier;
  std::string kind;  // "bitmap", "svg", "font", ...
  std::string path;  // linked file path, relative to the package; empty when embedded
  bool embedded = false;
  bool operator==(const Resource&) const = default;
};

// A user function graph defined in a package (<function>), callable by `instance` nodes.
struct FunctionDef {
  std::string identifier;
  std::vector<GraphParam> inputs;
  ValueType type = ValueType::Float;
  FunctionGraph body;
  bool operator==(const FunctionDef&) const = default;
};

struct Package {
  std::string identifier;
  std::string format_version;
  std::vector<Dependency> dependencies;
  std::vector<Graph> graphs;
  std::vector<FunctionDef> functions;
  std::vector<Resource> resources;
  const Graph* find_graph(std::string_view name) const;
  bool operator==(const Package&) const = default;
};

// A value-input slot ("#name"): a value connection, not an image port of the node type.
inline bool is_value_slot(std::string_view slot) {
  return !slot.empty() && slot.front() == '#';
}

// The node definition of a node: its catalog entry or its custom interface; null if unknown.
const NodeDef* node_def(const Node& n, const Catalog& catalog);

// Value of parameter `name` on `n`: the explicit constant, else the catalog default; null if
// the node type has no such parameter.
const Value* param_value(const Node& n, const NodeDef& def, std::string_view name);

// Topological order of the node indices. Returns nullopt when there is a cycle (and fills
// `cycle` with the ids on it) or a dangling reference (ignored for the order).
std::optional<std::vector<int>> topological_order(const Graph& g,
                                                  std::vector<std::string>* cycle = nullptr);

// Stable string helpers for output usages.
bool is_pbr_usage(std::string_view usage);
// Canonical usage for common aliases (diffuse/albedo -> baseColor, ...); unchanged otherwise.
std::string canonical_usage(std::string_view usage);
// File stem for an output: basecolor, normal, roughness, metallic, height, else the identifier.
std::string output_file_stem(const Node& output_node);

// The usage an output without one most likely has, from its identifier or label: the table of
// docs/render.md (basecolor/diffuse/albedo/color, normal, roughness, glossiness (inverted),
// metallic/metalness, height/displacement, ambientocclusion/ao, opacity, emissive), matched on
// the name's words ("Base_Color_1", "roughnessMap", "AO"). `usage` is empty when none matches.
struct UsageGuess {
  std::string usage;
  bool inverted = false;  // glossiness: roughness = 1 - value
};
UsageGuess guess_usage(std::string_view name);

}  // namespace mm
