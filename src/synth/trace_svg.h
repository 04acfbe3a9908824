#pragma once
// The picture of a search log (`multimat trace`): the tree of states the search visited, drawn
// top-down like the tree-search figure of the MultiMat paper. Green discs are accepted nodes
// (labelled with their node type), red crosses rejected candidates (labelled with the kind of
// error), amber discs refused END markers, a green square the accepted END; dashed blue arcs
// are backtracks from the state left to the ancestor returned to; the path to the final graph
// is drawn thicker.
#include <string>
#include <vector>

#include "synth/search_log.h"

namespace mm {

struct TraceStats {
  int states = 0;    // accepted nodes (tree nodes besides the root)
  int rejected = 0;  // rejected candidates (and refused ENDs)
  int backtracks = 0;
  int width = 0, height = 0;  // picture size in points
};

// SVG bytes of the tree. Throws UserError for a log without a start entry.
std::string trace_svg(const std::vector<LogEntry>& entries, TraceStats* stats = nullptr);

}  // namespace mm
