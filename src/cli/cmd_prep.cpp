// `multimat prep IN... -o DIR`: dataset preprocessing of Substance packages into CompactSBS
// graphs (src/dataset/prep.h), with a JSON and a Markdown report.
#include <cstdio>

#include "cli/cli.h"
#include "dataset/prep.h"

namespace mm {
namespace {

int run_prep_cmd(const CliOptions& o) {
  if (o.positional.empty()) throw UsageError("prep takes one or more .sbs files or folders");
  if (o.output.empty()) throw UsageError("prep needs an output folder: -o DIR");
  PrepOptions opts;
  for (const auto& p : o.positional) opts.inputs.emplace_back(p);
  for (const auto& p : o.package_paths) opts.package_paths.emplace_back(p);
  opts.out_dir = o.output;
  PrepReport r = run_prep(opts);
  if (!o.quiet)
    std::fprintf(stderr, "%d file%s, %zu graphs: %d kept, %d dropped; report in %s/report.md\n",
                 r.files, r.files == 1 ? "" : "s", r.entries.size(), r.kept(), r.dropped(),
                 o.output.c_str());
  return kExitOk;
}

Subcommand make_prep() {
  Subcommand c;
  c.name = "prep";
  c.summary = "preprocess .sbs packages into a CompactSBS dataset";
  c.usage = "IN... -o DIR";
  c.details =
      "Each input is an .sbs file or a folder searched recursively. Per graph: keeps the outputs "
      "with a PBR usage (baseColor, normal, roughness, metallic, height; aliases such as diffuse "
      "are renamed; unconnected outputs are dropped), prunes nodes that do not feed them, inlines "
      "sub-graphs of the same package "
      "and of local .sbs dependencies (binding their exposed parameters), and keeps sbs:// "
      "library instances as references. Graphs with bitmap or SVG nodes, more than 128 nodes, "
      "no PBR output, a missing dependency or validation errors are dropped with their reason. "
      "Writes one .yaml per kept graph, DIR/report.json and DIR/report.md.";
  c.example = "multimat prep ../shared/corpus/sbs -o /tmp/prep && less /tmp/prep/report.md";
  c.run = run_prep_cmd;
  return c;
}

}  // namespace

Subcommand prep_subcommand() {
  return make_prep();
}

}  // namespace mm
