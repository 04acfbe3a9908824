#pragma once
// Internal to the .sbs reader: binding a node of the file to the catalog, in the current form of
// its entry or (instances of library graphs) in one of the older forms the catalog describes
// (catalog/catalog_versions.h), and reading the node's parameters, input slots and output names
// into the current form: names through the form's mapping or the catalog's former names, values
// converted, functions wrapped.
#include <string>
#include <vector>

#include "sbs/sbs_read_values.h"

namespace mm::sbs_read {

// Does the file's interface of a node (element cn, its implementation impl, its output names)
// fit the catalog definition in form `v` (null: the current form, former names of `aliases`
// included)? Names the form lacks go to `unknown`.
bool fits(const NodeDef& def, const NodeVersion* v, pugi::xml_node cn,
          const std::vector<std::string>& out_names, pugi::xml_node impl,
          std::vector<std::string>* unknown = nullptr);

// The catalog entry, and its form (null: the current one), that a node is read into.
struct FormBinding {
  const NodeDef* def = nullptr;  // null: none fits, the node keeps the file's interface
  const NodeVersion* version = nullptr;
  std::string no_form;  // why no form fits, when the catalog knows forms of the graph
};

// The form of an instance of graph `graph_path` of the library package `dep_path` (sbs://):
// the forms of its own package first (the current form, then the versions in catalog order),
// then the current form of any entry of that graph; the first that fits.
FormBinding bind_library_form(const Catalog& cat, const std::string& graph_path,
                              const std::string& dep_path, pugi::xml_node cn,
                              const std::vector<std::string>& out_names, pugi::xml_node impl);

// The <parameter>s and <paramsArray>s of implementation `impl` into node.params under the names
// of `def` (null: the file's names) in form `version`, then the form's defaults where the file
// leaves a parameter unset.
void read_node_params(const ReadContext& cx, pugi::xml_node impl, const NodeDef* def,
                      const NodeVersion* version, const std::string& where, Node& node);

// The current name of output `k` (compOutput uid `ouid` of element cn) of a node of several
// outputs: the instance's bridging name through the node's form or the catalog's former names,
// else the name of the k-th output. "" for a node of one output or without a definition.
std::string current_output_name(const Catalog& cat, const Node& node, pugi::xml_node cn,
                                const std::string& ouid, int k);

// An input slot as the file names it, under its current name: through the node's form, or the
// catalog's former names (`aliases`). Value slots and custom nodes keep the file's names.
std::string current_input_slot(const Catalog& cat, const Node& node, std::string slot);

}  // namespace mm::sbs_read
