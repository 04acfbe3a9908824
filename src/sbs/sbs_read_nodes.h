#pragma once
// Internal to the .sbs reader: the nodes of a graph (<compNode>), by the kind of their
// implementation: bridges to the graph's outputs and inputs (image inputs, connectable value
// parameters), atomic filters and instances of graphs, bound to the catalog (sbs_read_forms.h)
// or kept with the file's interface as a custom definition.
#include <map>
#include <set>
#include <string>

#include "sbs/sbs_read_values.h"

namespace mm::sbs_read {

// The package's dependencies: uid -> path.
using Dependencies = std::map<std::string, std::string>;

// A graph's interface as its nodes refer to it, by uid: the image inputs, the value inputs and
// the outputs; and those that a bridge node uses.
struct GraphInterface {
  std::map<std::string, pugi::xml_node> image_inputs, value_inputs, outputs;
  std::set<std::string> bridged_inputs, bridged_outputs;
};

// A <compNode> (`where` names it in errors; its id is left to the caller), by the kind of its
// implementation: a bridge to a graph output or input (marked as used in `iface`), or a node
// that computes (an atomic filter or an instance of a graph).
Node read_node(const ReadContext& cx, const Dependencies& deps, pugi::xml_node cn,
               const std::string& where, GraphInterface& iface);

}  // namespace mm::sbs_read
