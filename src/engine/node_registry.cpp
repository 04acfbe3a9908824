#include "engine/node_registry.h"

#include "core/diagnostic.h"

namespace mm {

void NodeRegistry::add(std::string_view name, NodeFn fn) {
  auto [it, fresh] = fns_.emplace(std::string(name), fn);
  if (!fresh)
    internal_fail(("node implemented twice: " + std::string(name)).c_str(), __FILE__, __LINE__);
}

NodeFn NodeRegistry::find(std::string_view name) const {
  auto it = fns_.find(name);
  return it == fns_.end() ? nullptr : it->second;
}

std::vector<std::string> NodeRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : fns_) out.push_back(k);
  return out;
}

namespace {
NodeRegistry& registry() {
  static NodeRegistry r = [] {
    NodeRegistry all;
    register_all_nodes(all);
    return all;
  }();
  return r;
}
}  // namespace

const NodeRegistry& node_registry() {
  return registry();
}

bool register_node_impl(std::string_view name, NodeFn fn) {
  registry().add(name, fn);
  return true;
}

NodeFn find_node_impl(std::string_view name) {
  return node_registry().find(name);
}

std::vector<std::string> registered_node_names() {
  return node_registry().names();
}

}  // namespace mm
