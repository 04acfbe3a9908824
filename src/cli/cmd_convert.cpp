// `multimat convert IN OUT`: between .sbs and CompactSBS (.yaml), direction by extension; the
// whole package, or one graph with --graph.
#include <cstdio>
#include <filesystem>

#include "cli/cli.h"
#include "cli/cli_util.h"
#include "compact/compact.h"
#include "core/file_util.h"
#include "sbs/sbs_reader.h"
#include "sbs/sbs_writer.h"

namespace mm {
namespace {

enum class Format { Sbs, Compact };

Format format_of(const std::string& path) {
  auto ext = std::filesystem::path(path).extension().string();
  if (ext == ".sbs") return Format::Sbs;
  if (ext == ".yaml" || ext == ".yml") return Format::Compact;
  throw UsageError("convert: '" + path + "' is neither .sbs nor .yaml");
}

int run_convert(const CliOptions& o) {
  if (o.positional.size() != 2) throw UsageError("convert takes IN and OUT files");
  const std::string& in = o.positional[0];
  const std::string& out = o.positional[1];
  Format fin = format_of(in), fout = format_of(out);
  Package pkg;
  if (fin == Format::Sbs) {
    // References to dependencies and bitmaps are transcribed, never followed.
    if (!o.sandbox.empty()) cli::open_options(o).policy.check(in, "package");
    pkg = read_sbs_file(in);
  } else {
    pkg = read_compact_package(read_file(in), Catalog::builtin(), in);
  }
  if (!o.graph.empty()) {
    const Graph* g = pkg.find_graph(o.graph);
    if (!g) {
      Diagnostic d;
      d.file = in;
      d.graph = o.graph;
      d.message = "no such graph in the package";
      throw UserError(d);
    }
    Graph keep = *g;
    pkg.graphs = {keep};
  }
  std::string text;
  if (fout == Format::Sbs)
    text = write_sbs(pkg);
  else
    text = pkg.graphs.size() == 1 && !o.graph.empty() ? write_compact_graph(pkg.graphs[0])
                                                      : write_compact_package(pkg);
  write_file_atomic(out, text);
  if (!o.quiet)
    std::fprintf(stderr, "%s: %zu graph%s written\n", out.c_str(), pkg.graphs.size(),
                 pkg.graphs.size() == 1 ? "" : "s");
  return kExitOk;
}

Subcommand make_convert() {
  Subcommand c;
  c.name = "convert";
  c.summary = "convert between .sbs and CompactSBS (.yaml)";
  c.usage = "IN OUT [--graph NAME]";
  c.details =
      "The direction follows the extensions (.sbs, .yaml); .sbs to .sbs rewrites a package in "
      "the current format. Without --graph the whole package is converted. Dependencies and "
      "bitmaps are\ncopied as references: they are never read.";
  c.example = "multimat convert material.sbs material.yaml";
  c.run = run_convert;
  return c;
}

}  // namespace

Subcommand convert_subcommand() {
  return make_convert();
}

}  // namespace mm
