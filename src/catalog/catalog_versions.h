#pragma once
// Values between the older forms of a library graph and the current entry
// (NodeDef::versions, docs/catalog_versions.md): the reader converts a file's value to current
// names and units, the writer converts back; the two are exact inverses on what they accept.
#include <optional>
#include <string>

#include "catalog/catalog.h"

namespace mm {

// The value `file` of a parameter written in form `m`, in the current parameter's units and type;
// nullopt when it has no exact equivalent (an enum value the form does not map, a scaled integer
// that is not whole).
std::optional<Value> value_from_file(const ParamMapping& m, const ParamDef& current,
                                     const Value& file);

// The value to write in form `m` for the current value `value`, such that value_from_file gives
// `value` back exactly; `kept` is the file's vector a `component` mapping writes a lane of.
// Nullopt when there is none (a label the form lacks, a vector a `splat` cannot hold).
std::optional<Value> value_to_file(const ParamMapping& m, const ParamDef& current,
                                   const Value& value, const Value* kept = nullptr);

// The Markdown page of every library entry's forms (docs/library_versions.md, `multimat catalog
// --versions`): package names and interface versions known, what each renames or converts,
// and the source of each.
std::string versions_markdown(const Catalog& catalog);

}  // namespace mm
