// `multimat trace`: draws the search tree of a generation run from its search.jsonl.
#include <cstdio>
#include <filesystem>

#include "cli/cli.h"
#include "core/file_util.h"
#include "synth/search_log.h"
#include "synth/trace_svg.h"

namespace mm {
namespace {

int run_trace(const CliOptions& o) {
  if (o.positional.size() != 1)
    throw UsageError(o.positional.empty() ? "trace needs a LOG file (search.jsonl)"
                                          : "trace takes one LOG file");
  if (o.output.empty()) throw UsageError("trace needs an output file (-o tree.svg)");
  const std::string file = o.positional[0];
  std::string text;
  try {
    text = read_file(file);
  } catch (const UserError& e) {
    rethrow_with(e, file);
  }
  std::vector<LogEntry> entries;
  TraceStats st;
  std::string svg;
  try {
    entries = parse_search_log(text, file);
    svg = trace_svg(entries, &st);
  } catch (const UserError& e) {
    rethrow_with(e, file);
  }
  write_file_atomic(o.output, svg);
  if (!o.quiet)
    std::printf("%s: %d accepted nodes, %d rejected candidates, %d backtracks -> %s\n",
                file.c_str(), st.states, st.rejected, st.backtracks, o.output.c_str());
  return kExitOk;
}

Subcommand make_cmd() {
  Subcommand c;
  c.name = "trace";
  c.summary = "draw the search tree of a generation run (valid and invalid nodes, backtracks)";
  c.usage = "LOG -o tree.svg";
  c.example = "multimat trace out/sample_000/search.jsonl -o tree.svg";
  c.details =
      "Green discs: accepted nodes, labelled with their type; red crosses: rejected candidates, "
      "labelled parse/check/execution/limit; amber: END refused before the five PBR outputs; "
      "green square: the accepted END; dashed blue arcs: backtracks. The path to the final graph "
      "is drawn thicker.";
  c.run = run_trace;
  return c;
}

}  // namespace

Subcommand trace_subcommand() {
  return make_cmd();
}

}  // namespace mm
