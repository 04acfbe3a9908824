#pragma once
// Summaries of .sbs packages: graphs, node counts by kind, dependencies, node types the catalog
// does not know, whether each graph survives the IR -> .sbs -> IR and IR -> CompactSBS -> IR
// round trips, and how much smaller its CompactSBS text is than the package's XML. Used by
// `multimat info` and to generate docs/sbs_corpus.md.
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "graph/graph.h"
#include "sbs/sbs_package_path.h"

namespace mm {

struct SbsGraphInfo {
  std::string name;
  int nodes = 0;
  std::map<std::string, int> by_kind;  // atomic, library, input, output, custom atomic, ...
  std::map<std::string, int> unknown;  // custom (not in the catalog) type -> count
  int functions = 0;                   // function graphs (dynamic params, FX-map params)
  int fxmaps = 0;
  bool round_trip = false;
  std::string round_trip_error;  // first difference or error when !round_trip
  // IR -> CompactSBS -> IR (node order aside: CompactSBS writes nodes in topological order).
  bool compact_round_trip = false;
  std::string compact_error;  // first difference or error when !compact_round_trip
  size_t compact_bytes = 0, compact_tokens = 0;  // of write_compact_graph (0 when it failed)
};

struct SbsFileInfo {
  std::string file;  // as given (or relative to the corpus folder)
  std::string format_version;
  bool read_ok = false;
  std::string error;  // the precise reason when !read_ok
  std::vector<std::string> dependencies;
  // Per local dependency (not sbs://, not ?himself), the file it resolves to (beside the
  // package, then through `search`), or why it does not ("not found: ..."). Nothing is read.
  std::vector<std::pair<std::string, std::string>> resolved;
  int functions = 0, resources = 0;
  size_t sbs_bytes = 0, sbs_tokens = 0;  // of the package's XML as read
  std::vector<SbsGraphInfo> graphs;
};

// Tokens of a simple tokenizer: each run of letters, digits, '_' and non-ASCII bytes is one
// token, each other non-space character is one token, whitespace separates.
size_t simple_token_count(std::string_view text);

// Reads one file and round-trips every graph. Never throws for bad input. Dependencies are
// located (beside the package, then through `search`) but not read.
SbsFileInfo sbs_file_info(const std::filesystem::path& file, const std::string& display_name = {},
                          const PackageSearchPath* search = nullptr);

// Text summary of one file.
std::string format_sbs_info(const SbsFileInfo& info);

// Every .sbs under `dir`, sorted by path, as a Markdown coverage table with totals.
std::string sbs_corpus_markdown(const std::filesystem::path& dir);

}  // namespace mm
