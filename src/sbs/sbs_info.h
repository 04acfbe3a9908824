#pragma once
// Summaries of .sbs packages: graphs, node counts by kind, dependencies, node types the catalog
// does not know, and whether each graph survives the IR -> .sbs -> IR round trip. Used by
// `multimat info` and to generate docs/sbs_corpus.md.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "graph/graph.h"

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
};

struct SbsFileInfo {
  std::string file;  // as given (or relative to the corpus folder)
  std::string format_version;
  bool read_ok = false;       // read with the default (strict) options
  std::string strict_error;   // the precise reason when !read_ok
  bool read_relaxed = false;  // read when paths may leave the package folder
  std::vector<std::string> dependencies;
  int functions = 0, resources = 0;
  std::vector<SbsGraphInfo> graphs;
};

// Reads one file (strictly, then with paths allowed to leave the folder if that was the only
// problem) and round-trips every graph. Never throws for bad input.
SbsFileInfo sbs_file_info(const std::filesystem::path& file, const std::string& display_name = {});

// Text summary of one file.
std::string format_sbs_info(const SbsFileInfo& info);

// Every .sbs under `dir`, sorted by path, as a Markdown coverage table with totals.
std::string sbs_corpus_markdown(const std::filesystem::path& dir);

}  // namespace mm
