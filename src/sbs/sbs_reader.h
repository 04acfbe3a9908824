#pragma once
// Reader of Substance Designer packages (.sbs XML) into the graph IR. Reads every format version
// of the test corpus (1.1.0.15151 .. 1.1.0.202502): old nested `<value>` syntax, `connexions`,
// `pkg://` and `pkg:///` paths, `?himself` and relative dependencies, `<group>` folders,
// `<function>` graphs, pixel/value processors and FX-maps.
//
// Node types come from the catalog; whatever the catalog does not know (or knows with another
// interface) becomes a node with a `custom_def` built from the file, so nothing is lost.
// Elements the IR has no place for (GUI frames and comments, presets, graph attributes other
// than the description, MDL graphs, root output formats) are skipped; each kind is reported once
// as a Note in `SbsReadOptions::notes`. Structural errors (malformed XML, dangling uids, unknown
// implementation kinds, unreadable values, paths escaping the package folder) throw UserError
// naming the file, graph, node and field.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "catalog/catalog.h"
#include "core/diagnostic.h"
#include "graph/graph.h"

namespace mm {

struct SbsReadOptions {
  const Catalog* catalog = nullptr;   // null: Catalog::builtin()
  uint64_t max_bytes = 256ull << 20;  // larger inputs are refused
  int max_depth = 128;                // deeper XML element nesting is refused
  // Dependency and resource paths are transcribed as references, never followed: the reader
  // opens no file but the package (app/package_open.h resolves what a graph uses).
  Diagnostics* notes = nullptr;  // receives notes: custom node types, skipped elements
};

Package read_sbs(const std::string& xml, const std::string& file_for_errors,
                 const SbsReadOptions& options = {});
Package read_sbs_file(const std::filesystem::path& path, const SbsReadOptions& options = {});

// Substance value-type numbers (paraminput and function-node `type`, `comptype`).
int sbs_type_number(ValueType t);  // 0 for types without a number (gradient, curve)
std::optional<ValueType> sbs_value_type(long number);

// Node type (custom, kind Input) of the input node of a connectable value parameter.
inline constexpr const char* kValueInputType = "input_value";

}  // namespace mm
