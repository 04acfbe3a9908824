#include "synth/node_reader.h"

#include <string>

#include <yaml-cpp/yaml.h>

#include "compact/compact.h"

namespace mm {

namespace {

// Whether the reader refused a parameter (its field is exactly "params.NAME").
bool refused_param(const UserError& e) {
  return e.diagnostic().field.rfind("params.", 0) == 0;
}

// One read: the node, or the refused parameter's error (kept in `refusal`), or the final error.
bool read_once(std::string_view text, const Catalog& catalog, ModelNode& out,
               std::optional<UserError>& refusal) {
  try {
    out.node = read_compact_node(text, catalog);
    return true;
  } catch (const UserError& e) {
    if (refused_param(e))
      refusal = e;
    else
      out.error = e.diagnostic();
    return false;
  }
}

}  // namespace

// Built on the public reader (compact/compact.h), which stops at the first problem: the usual
// node reads in one call; a node with refused parameters is parsed as YAML once, and each
// refused parameter is taken out of that tree before the reader sees the rest again (as many
// reads as refused parameters, each with one parameter fewer).
ModelNode read_model_node(std::string_view text, const Catalog& catalog) {
  ModelNode out;
  std::optional<UserError> refusal;
  if (read_once(text, catalog, out, refusal) || out.error) return out;
  YAML::Node item;
  try {
    YAML::Node doc = YAML::Load(std::string(text));
    item = doc.IsSequence() && doc.size() > 0 ? doc[0] : doc;
  } catch (const YAML::Exception&) {
    out.error = refusal->diagnostic();
    return out;
  }
  for (;;) {
    const std::string name = refusal->diagnostic().field.substr(7);
    YAML::Node params = item.IsMap() ? item["params"] : YAML::Node();
    if (!params || !params.IsMap() || !params[name] || !params.remove(name)) {
      out.error = refusal->diagnostic();
      return out;
    }
    if (params.size() == 0) item.remove("params");
    out.refused.push_back(refusal->diagnostic());
    YAML::Emitter rest;
    rest << YAML::Flow << item;
    refusal.reset();
    if (read_once(rest.c_str(), catalog, out, refusal) || out.error) return out;
  }
}

}  // namespace mm
