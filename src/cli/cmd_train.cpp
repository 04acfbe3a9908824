// `multimat train GRAPHS_OR_DIRS... -o model.json [--exclude-split materials/split.yaml]`:
// trains the embedded model (src/models/embedded.h) and prints what it learned.
#include <cstdio>

#include "cli/cli.h"
#include "core/file_util.h"
#include "models/embedded.h"

namespace mm {
namespace {

int run_train_cmd(const CliOptions& o) {
  if (o.positional.empty())
    throw UsageError("train takes one or more graph files (.yaml, .sbs) or folders");
  if (o.output.empty()) throw UsageError("train needs an output model file: -o model.json");
  TrainOptions opts;
  for (const auto& p : o.positional) opts.inputs.emplace_back(p);
  opts.exclude_split = o.exclude_split;
  TrainReport r = train_embedded_model(opts);
  write_file_atomic(o.output, embedded_stats_to_json(r.stats));
  if (!o.quiet) {
    std::fprintf(stderr, "%s", embedded_stats_summary(r.stats).c_str());
    if (!r.held_out_skipped.empty())
      std::fprintf(stderr, "held-out materials left out: %zu\n", r.held_out_skipped.size());
    for (const auto& s : r.skipped) std::fprintf(stderr, "skipped %s\n", s.c_str());
    std::fprintf(stderr, "model written to %s\n", o.output.c_str());
  }
  return kExitOk;
}

Subcommand make_train() {
  Subcommand c;
  c.name = "train";
  c.summary = "train the embedded model of graphs from CompactSBS and .sbs files";
  c.usage = "GRAPHS_OR_DIRS... -o model.json [--exclude-split materials/split.yaml]";
  c.details =
      "Counts, over the nodes of every graph in CompactSBS order, the next node type given its "
      "context (previous types, outputs so far, open gray/colour ends, size), where each input "
      "connects (source type, recency, channel match), the values of each parameter of each "
      "type, the feeders of each output usage, and the end of the graph "
      "(docs/embedded_model.md). Inputs are .yaml/.yml CompactSBS files, .sbs files (prepared "
      "as `multimat prep` does) or folders searched recursively. With --exclude-split, the "
      "held-out materials listed there are skipped in folders and refused when named. The "
      "model file is JSON; the same inputs give the same bytes.";
  c.example =
      "multimat train examples materials --exclude-split materials/split.yaml -o model.json";
  c.run = run_train_cmd;
  return c;
}

}  // namespace

Subcommand train_subcommand() {
  return make_train();
}

}  // namespace mm
