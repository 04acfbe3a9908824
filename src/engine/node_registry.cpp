#include "engine/node_registry.h"

#include <map>
#include <mutex>

#include "core/diagnostic.h"

namespace mm {

namespace {
std::map<std::string, NodeFn, std::less<>>& registry() {
  static std::map<std::string, NodeFn, std::less<>> r;
  return r;
}
}  // namespace

bool register_node_impl(std::string_view name, NodeFn fn) {
  auto [it, fresh] = registry().emplace(std::string(name), fn);
  if (!fresh)
    internal_fail(("node implemented twice: " + std::string(name)).c_str(), __FILE__, __LINE__);
  return true;
}

NodeFn find_node_impl(std::string_view name) {
  auto it = registry().find(name);
  return it == registry().end() ? nullptr : it->second;
}

std::vector<std::string> registered_node_names() {
  std::vector<std::string> out;
  for (const auto& [k, v] : registry()) out.push_back(k);
  return out;
}

}  // namespace mm
