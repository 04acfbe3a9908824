// `multimat index build|query`: the retrieval index of inverse generation
// (src/app/index_build.h): build it (cached, rebuilt when its inputs change), or list the
// entries nearest to an image.
#include <cstdio>
#include <filesystem>

#include "app/index_build.h"
#include "cli/cli.h"
#include "cli/cli_util.h"
#include "io/image_io.h"

namespace mm {
namespace {

namespace fs = std::filesystem;

app::IndexBuildOptions build_options(const CliOptions& o, size_t first_dir) {
  app::IndexBuildOptions b;
  for (size_t i = first_dir; i < o.positional.size(); ++i)
    b.graph_dirs.emplace_back(o.positional[i]);
  if (b.graph_dirs.empty())
    for (const char* d : {"materials", "data/corpus_prepped"})
      if (fs::is_directory(d)) b.graph_dirs.emplace_back(d);
  b.exclude_split = o.exclude_split.empty() && fs::is_regular_file("materials/split.yaml")
                        ? fs::path("materials/split.yaml")
                        : fs::path(o.exclude_split);
  if (o.size) b.size = *o.size;
  b.seed = o.seed;
  if (cli::progress_enabled(o.quiet))
    b.progress = [](const std::string& line) { cli::progress(true, line); };
  return b;
}

int run_index(const CliOptions& o) {
  if (o.positional.empty()) throw UsageError("index takes an action: build or query");
  const std::string action = o.positional[0];
  const fs::path file = o.output.empty() ? app::default_index_path() : fs::path(o.output);
  if (action == "build") {
    const app::IndexBuildOptions b = build_options(o, 1);
    bool rebuilt = false;
    const TextureIndex index = app::load_or_build_index(b, file, &rebuilt);
    if (!o.quiet)
      std::fprintf(stderr, "multimat: %s: %zu entries at %d px (%s)\n", file.string().c_str(),
                   index.entries.size(), index.size, rebuilt ? "built" : "up to date");
    return kExitOk;
  }
  if (action == "query") {
    if (o.positional.size() != 2) throw UsageError("index query takes one image file");
    const TextureIndex index = load_index(file);
    const Image img = read_image(o.positional[1]);
    const TextureTarget target = texture_target(img, index.size);
    for (const auto& [e, d] : index.nearest(target, o.num > 1 ? o.num : 5, retrieval_weights()))
      std::printf("%.4f  %s\n", d.total, e->name.c_str());
    return kExitOk;
  }
  throw UsageError("index: unknown action '" + action + "' (build or query)");
}

Subcommand make_index() {
  Subcommand c;
  c.name = "index";
  c.summary = "build the retrieval index of inverse generation, or query it with an image";
  c.usage =
      "build [GRAPH_DIRS...] [-o FILE] [--size N] [--exclude-split FILE] | query IMAGE [-o FILE] "
      "[--num K]";
  c.details =
      "build: renders every graph of GRAPH_DIRS (default materials/ and data/corpus_prepped/,\n"
      "the held-out materials of materials/split.yaml left out) and every noise and pattern\n"
      "generator in a small material template with parameter variants, and keeps the texture\n"
      "features of their capture renders (--size, default 128) in FILE (default $MM_INDEX, else\n"
      "~/.cache/multimat/texture_index.bin). An index built from the same inputs is kept as it\n"
      "is. query: the --num nearest entries to IMAGE, with their distances.";
  c.example = "multimat index build && multimat index query photos/brick.png --num 5";
  c.run = run_index;
  return c;
}

}  // namespace

Subcommand index_subcommand() {
  return make_index();
}

}  // namespace mm
