#pragma once
// Function graphs: the typed expression DAGs of Substance used by dynamic parameters, the pixel
// processor, the value processor and FX-map parameters. This is the structure only (what .sbs
// and CompactSBS hold); compilation and evaluation live in src/fn.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/value.h"

namespace mm {

struct FnNode {
  std::string op;  // opcode, e.g. "add", "const_float1", "get_float1", "swizzle2", "instance"
  ValueType type = ValueType::Float;  // output type
  // Operands: slot name -> index of the source node in FunctionGraph::nodes.
  std::map<std::string, int> inputs;
  // Node constants (funcDatas): e.g. const value, variable name, swizzle indices.
  std::map<std::string, Value> data;
  bool operator==(const FnNode&) const = default;
};

// Key of FnNode::data holding the raw `type` number of a function node whose type is not a
// single value type (e.g. 118772, "any", on `instance` nodes in .sbs files); FnNode::type is
// then Float.
inline constexpr const char* kFnRawTypeKey = "#type";

struct FunctionGraph {
  std::vector<FnNode> nodes;
  int root = -1;  // index of the output node
  bool operator==(const FunctionGraph&) const = default;
};

}  // namespace mm

namespace mm {

struct Param;

// FX-map structure (the `paramsGraph` of an fxmaps node): Quadrant, Switch and Iterate nodes
// walked from the root. Parameters may be dynamic (function graphs), as on material nodes.
enum class FxNodeKind : uint8_t { Quadrant, Switch, Iterate };

struct FxNode {
  FxNodeKind kind = FxNodeKind::Quadrant;
  std::map<std::string, std::shared_ptr<const FunctionGraph>> dynamic;  // param -> function
  std::map<std::string, Value> params;                                  // constant params
  std::vector<int> children;  // by output slot (output0..3); -1 where unconnected
  bool operator==(const FxNode& o) const;
};

struct FxMap {
  std::vector<FxNode> nodes;
  int root = -1;
  bool operator==(const FxMap&) const = default;
};

inline bool FxNode::operator==(const FxNode& o) const {
  if (kind != o.kind || params != o.params || children != o.children ||
      dynamic.size() != o.dynamic.size())
    return false;
  for (auto a = dynamic.begin(), b = o.dynamic.begin(); a != dynamic.end(); ++a, ++b)
    if (a->first != b->first || !(*a->second == *b->second)) return false;
  return true;
}

}  // namespace mm
