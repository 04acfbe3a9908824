#pragma once
// Function graphs between the older forms of a library graph and the current entry: a dynamic
// parameter the file computes in its own units (degrees, an older enum's values) is wrapped so
// that it computes the current units (x * scale + offset; a chain of ifelse over the enum's
// values), and unwrapped again by the writer. Exact: unwrap(wrap(f)) == f, and a function that
// is not such a wrapper is never unwrapped.
#include <memory>

#include "catalog/catalog.h"
#include "graph/function_graph.h"

namespace mm {

// `f` (in the file's units of form `m`) computing the current parameter `current`; null when
// the mapping has no function form (a vector lane, a splat, a scaled integer).
std::shared_ptr<const FunctionGraph> function_from_file(const ParamMapping& m,
                                                        const ParamDef& current,
                                                        const FunctionGraph& f);

// The file's function of a wrapped current function `f`; null when `f` is not the wrapper
// function_from_file makes.
std::shared_ptr<const FunctionGraph> function_to_file(const ParamMapping& m,
                                                      const ParamDef& current,
                                                      const FunctionGraph& f);

}  // namespace mm
