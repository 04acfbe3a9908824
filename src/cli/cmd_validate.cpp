// `multimat validate`: static checks of a graph against the catalog.
#include <cstdio>

#include "cli/cli.h"
#include "cli/cli_util.h"
#include "graph/validate.h"

namespace mm {
namespace {

int run_validate(const CliOptions& o) {
  if (o.positional.size() != 1) throw UsageError("validate takes one GRAPH file");
  const std::string file = o.positional[0];
  const app::OpenedPackage pkg = app::open_package(file, cli::open_options(o));
  const Graph& g = pkg.package.graphs[pkg.pick(o.graph)];
  Diagnostics diags = validate(g, Catalog::builtin());
  for (auto& d : diags)
    if (d.file.empty()) d.file = file;
  int errors = cli::print_diagnostics(diags);
  int warnings = static_cast<int>(diags.size()) - errors;
  std::printf("%s: %zu nodes, %d error%s, %d warning%s\n", file.c_str(), g.nodes.size(), errors,
              errors == 1 ? "" : "s", warnings, warnings == 1 ? "" : "s");
  return errors > 0 ? kExitBadInput : kExitOk;
}

Subcommand make_validate() {
  Subcommand c;
  c.name = "validate";
  c.summary = "check a CompactSBS graph and print every problem found";
  c.usage = "GRAPH [--graph NAME]";
  c.details = "Exit status 0 when there are no errors (warnings allowed), 1 otherwise.";
  c.example = "multimat validate examples/brick_wall.yaml";
  c.run = run_validate;
  return c;
}

}  // namespace

Subcommand validate_subcommand() {
  return make_validate();
}

}  // namespace mm
