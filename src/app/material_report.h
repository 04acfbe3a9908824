#pragma once
// The material page (`multimat report`): one self-contained folder with index.html, the PBR
// renders (plane and sphere), the five maps, the graph picture and the CompactSBS text.
#include <string>
#include <vector>

#include "catalog/catalog.h"
#include "core/thread_pool.h"
#include "viz/draw.h"

namespace mm {

struct Graph;
struct EvalResult;

struct ReportOptions {
  int render_size = 384;  // plane and sphere renders, pixels a side
  int max_tokens = kDefaultMaxTokens;
  std::string source_name;  // shown as the page's source file
};

struct ReportFile {
  std::string name;   // relative path inside the report folder
  std::string bytes;  // file contents
};

// Every file of the page for the evaluated graph `g` (result from Engine::evaluate), index.html
// last. Maps the graph does not output are listed as missing; the renders use defaults for
// them. All links in the HTML are relative and name files of the returned list; text from the
// graph is HTML-escaped.
std::vector<ReportFile> build_report(const Graph& g, const Catalog& catalog,
                                     const EvalResult& result, const ReportOptions& options,
                                     ThreadPool* pool = nullptr);

// HTML escaping of text and attribute values (& < > " ').
std::string html_escape(const std::string& s);

}  // namespace mm
