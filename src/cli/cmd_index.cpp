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
  app::IndexBuildOptions b = app::default_index_options();
  if (o.positional.size() > first_dir) {
    b.graph_dirs.clear();
    for (size_t i = first_dir; i < o.positional.size(); ++i) {
      if (!fs::exists(o.positional[i]))
        throw UserError(o.positional[i], "", "no such file or folder of graphs");
      b.graph_dirs.emplace_back(o.positional[i]);
    }
  }
  if (!o.exclude_split.empty()) b.exclude_split = o.exclude_split;
  if (o.size) b.size = *o.size;
  b.seed = o.seed;
  if (cli::progress_enabled(o.quiet))
    b.progress = [](const std::string& line) { cli::progress(true, line); };
  return b;
}

int run_index(const CliOptions& o) {
  if (o.positional.empty()) throw UsageError("index takes an action: build or query");
  const std::string action = o.positional[0];
  const fs::path file = o.index.empty() ? app::default_index_path() : fs::path(o.index);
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
      "build [GRAPH_DIRS...] [--index FILE] [--size N] [--exclude-split FILE] | query IMAGE "
      "[--index FILE] [--num K]";
  c.details =
      "build: renders every graph of GRAPH_DIRS (default the source tree's materials/ and\n"
      "data/corpus_prepped/, the held-out materials of materials/split.yaml left out) at 1, 2,\n"
      "4 and 8 repeats, and every noise and pattern generator in a small material template\n"
      "with parameter variants, and keeps the texture features of their capture renders\n"
      "(--size, default 128) in FILE (default $MM_INDEX, else\n"
      "~/.cache/multimat/texture_index.bin). An index built from the same inputs is kept as it\n"
      "is. query: the --num nearest entries to IMAGE by the retrieval distance.";
  c.example = "multimat index build && multimat index query photos/brick.png --num 5";
  c.run = run_index;
  return c;
}

}  // namespace

Subcommand index_subcommand() {
  return make_index();
}

}  // namespace mm
