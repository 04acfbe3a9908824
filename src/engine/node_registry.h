#pragma once
// Node implementations, bound to catalog entries by name (the catalog is data; this is code).
#include <string>
#include <string_view>
#include <vector>

namespace mm {

struct NodeContext;
using NodeFn = void (*)(NodeContext&);

// Registers `fn` as the implementation of catalog node `name` (called from static
// initializers through MM_REGISTER_NODE). Registering a name twice is an internal error.
bool register_node_impl(std::string_view name, NodeFn fn);
NodeFn find_node_impl(std::string_view name);
std::vector<std::string> registered_node_names();

}  // namespace mm

#define MM_CONCAT_INNER(a, b) a##b
#define MM_CONCAT(a, b) MM_CONCAT_INNER(a, b)
#define MM_REGISTER_NODE(name, fn) \
  static const bool MM_CONCAT(mm_node_registered_, __LINE__) = ::mm::register_node_impl(name, fn)
