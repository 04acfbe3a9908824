#pragma once
// Node implementations, bound to catalog entries by name (the catalog is data; this is code).
// Each node family file (src/nodes/<family>.cpp) has one `register_<family>_nodes` function;
// src/nodes/node_families.cpp calls them all, once, the first time an implementation is
// looked up. No static initializers: linking the library is enough.
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace mm {

struct NodeContext;
using NodeFn = void (*)(NodeContext&);

class NodeRegistry {
 public:
  // Registering a name twice is an internal error.
  void add(std::string_view name, NodeFn fn);
  NodeFn find(std::string_view name) const;
  std::vector<std::string> names() const;

 private:
  std::map<std::string, NodeFn, std::less<>> fns_;
};

// Every node family's implementations (src/nodes/node_families.cpp).
void register_all_nodes(NodeRegistry& r);

// The registry: every built-in implementation, and those a program adds for node types of its
// own catalog (register_node_impl).
const NodeRegistry& node_registry();
NodeFn find_node_impl(std::string_view name);
std::vector<std::string> registered_node_names();

// Adds an implementation outside the built-in families (a program's own node types, tests).
// Call it before evaluating; a name registered twice is an internal error.
bool register_node_impl(std::string_view name, NodeFn fn);

}  // namespace mm

// For programs that define node types of their own (the library's families do not use it):
// registers `fn` from a static initializer of the program's object file.
#define MM_CONCAT_INNER(a, b) a##b
#define MM_CONCAT(a, b) MM_CONCAT_INNER(a, b)
#define MM_REGISTER_NODE(name, fn) \
  static const bool MM_CONCAT(mm_node_registered_, __LINE__) = ::mm::register_node_impl(name, fn)
