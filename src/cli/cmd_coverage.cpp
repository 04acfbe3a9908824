// `multimat coverage IN...`: which corpus graphs execute (src/dataset/coverage.h), as a
// Markdown page on standard output.
#include <cstdio>

#include "app/package_open.h"
#include "cli/cli.h"
#include "cli/cli_util.h"
#include "dataset/coverage.h"

namespace mm {
namespace {

int run_coverage_cmd(const CliOptions& o) {
  if (o.positional.empty()) throw UsageError("coverage takes one or more .sbs files or folders");
  CoverageOptions opts;
  for (const auto& p : o.positional) opts.inputs.emplace_back(p);
  for (const auto& p : o.package_paths) opts.package_paths.emplace_back(p);
  const bool show = cli::progress_enabled(o.quiet);
  if (show) opts.progress = [](const std::string& line) { cli::progress(true, line); };
  // Bitmaps load as `render` loads them.
  const app::OpenOptions oo = cli::open_options(o);
  opts.resource_loader = [oo](const std::filesystem::path& file, const Package& package) {
    app::OpenedPackage pkg;
    pkg.file = file;
    pkg.package = package;
    pkg.options = oo;
    return app::resource_loader(pkg);
  };
  CoverageReport r = run_coverage(opts);
  std::string md = coverage_markdown(r, opts);
  std::fwrite(md.data(), 1, md.size(), stdout);
  std::fflush(stdout);
  return kExitOk;
}

Subcommand make_coverage() {
  Subcommand c;
  c.name = "coverage";
  c.summary = "which corpus graphs execute: a Markdown table on standard output";
  c.usage = "IN...";
  c.details =
      "Each input is an .sbs file or a folder searched recursively. Preps the packages in "
      "memory as `multimat prep` does, executes every kept graph and every graph as read at "
      "512 x 512 (each in a child process, at most 30 s and 2 GiB of images per graph), and "
      "prints per file and graph whether it executes completely and otherwise the first "
      "reason, a summary, the missing node types by instances, and how many pixel processors, "
      "value processors and FX-maps execute. The page is deterministic; scripts/coverage.sh "
      "writes it to docs/corpus_execution.md with --package-path set to the corpus root, so "
      "dependencies on compiled packages (X.sbsar) whose source X.sbs is in the corpus "
      "resolve.";
  c.example = "multimat coverage ../shared/corpus/sbs > /tmp/corpus_execution.md";
  c.run = run_coverage_cmd;
  return c;
}

}  // namespace

Subcommand coverage_subcommand() {
  return make_coverage();
}

}  // namespace mm
