// `multimat info`: what an .sbs package holds (graphs, node counts by kind, dependencies, node
// types the catalog does not know, round trip); for a folder, the Markdown coverage table of
// every package in it (docs/sbs_corpus.md is generated this way).
#include <cstdio>
#include <filesystem>

#include "app/package_info.h"
#include "cli/cli.h"

namespace mm {
namespace {

int run_info(const CliOptions& o) {
  if (o.positional.size() != 1) throw UsageError("info takes one .sbs FILE or a folder");
  std::filesystem::path in = o.positional[0];
  std::error_code ec;
  if (std::filesystem::is_directory(in, ec)) {
    std::fputs(sbs_corpus_markdown(in).c_str(), stdout);
    return kExitOk;
  }
  if (!std::filesystem::exists(in, ec)) {
    Diagnostic d;
    d.file = in.string();
    d.message = "no such file";
    throw UserError(d);
  }
  std::vector<std::filesystem::path> dirs(o.package_paths.begin(), o.package_paths.end());
  const PackageSearchPath search(dirs);
  SbsFileInfo info = sbs_file_info(in, {}, &search);
  std::fputs(format_sbs_info(info).c_str(), stdout);
  return info.read_ok ? kExitOk : kExitBadInput;
}

Subcommand make_info() {
  Subcommand c;
  c.name = "info";
  c.summary = "summarize an .sbs package, or write the coverage table of a folder of packages";
  c.usage = "FILE.sbs [--package-path DIR]... | DIR";
  c.details =
      "For a file: graphs, node counts by kind, dependencies, node types not in the catalog and "
      "whether each graph round-trips through the .sbs writer; exit status 1 when the file does "
      "not read with the default options. With --package-path, dependency paths may lead into "
      "DIR and each local dependency is shown with the file it resolves to. For a folder: a "
      "Markdown table of every .sbs in it.";
  c.example = "multimat info ../shared/corpus/sbs > docs/sbs_corpus.md";
  c.run = run_info;
  return c;
}

}  // namespace

Subcommand info_subcommand() {
  return make_info();
}

}  // namespace mm
