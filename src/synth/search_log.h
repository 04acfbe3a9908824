#pragma once
// The search log: one JSON object per line for every model call's candidates, backtrack and
// restart of a synthesis run (docs/synthesis.md, "Search log"). States are the graph prefixes
// the search visited: state 0 is the empty graph, every accepted node makes a new state whose
// parent is the state it was generated from, a backtrack returns to an ancestor. `multimat
// trace` draws the tree; replay_search_log rebuilds the final graph from it.
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "catalog/catalog.h"
#include "graph/graph.h"

namespace mm {

struct LogRepair {
  std::string kind;  // repair_kind_name()
  std::string field;
  std::string detail;
  std::string inserted;  // id of an inserted conversion node
};

struct LogEntry {
  // "start", "attempt", "backtrack", "restart" (no-tree-search: a new whole graph),
  // "model_error", "seed" (a starting graph: its nodes as node_text, parent 0),
  // "seed_rejected", "summary".
  std::string event;
  int step = 0;     // model call index (attempt, model_error)
  int parent = -1;  // state the attempt was made from; backtrack: the state left
  int state = -1;   // accepted: the new state; backtrack: the ancestor returned to; summary: final
  std::string candidate;  // the model's text (attempt)
  // attempt: "accepted", "rejected", "end" (END accepted), "end_rejected", "unchecked"
  // (no-tree-search); summary: "valid" or "failed".
  std::string outcome;
  std::string error;  // why it was rejected / failed
  std::vector<LogRepair> repairs;
  std::string node_text;     // accepted: the CompactSBS lines appended (conversions, then the node)
  int nodes = 0;             // generated nodes in the graph after the event
  int executed = -1;         // attempt: nodes the engine ran for it (incremental: the new ones)
  int dropped = 0;           // backtrack: generated nodes dropped
  int backtrack_index = 0;   // backtrack: i of "drop 2^(i-1)"
  double seconds = 0;        // attempt: check + repair + execution; summary: wall time
  double model_seconds = 0;  // attempt: the model call that produced it (first candidate only)
  double distance = -1;      // inverse search: image distance of the state's render
  std::string graph_name;    // start
  std::string mode;          // start: prompt mode
  std::map<std::string, double> stats;  // summary: SearchStats by name
};

std::string log_entry_to_json(const LogEntry& e);  // one line, no newline

class SearchLog {
 public:
  void add(LogEntry e) { entries_.push_back(std::move(e)); }
  const std::vector<LogEntry>& entries() const { return entries_; }
  std::string jsonl() const;  // every entry, one per line

 private:
  std::vector<LogEntry> entries_;
};

// Parses a JSONL log; throws UserError naming `file_for_errors` and the line of a bad entry.
std::vector<LogEntry> parse_search_log(std::string_view text,
                                       const std::string& file_for_errors = {});

// The graph of the state the summary names (or of the last accepted state without a summary),
// rebuilt from the accepted node texts along its path from state 0. Throws UserError when the
// log's states do not chain.
Graph replay_search_log(const std::vector<LogEntry>& entries,
                        const Catalog& catalog = Catalog::builtin());

}  // namespace mm
