// A program that uses the library without the command line: it links mm_app alone, opens a
// package the way `multimat render` does, renders every graph's outputs and writes them as PNG.
// Usage: render_package FILE.sbs OUT_DIR [SIZE]; exit 0 when at least one output was written.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "app/package_open.h"
#include "catalog/catalog.h"
#include "engine/engine.h"
#include "io/image_io.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: render_package FILE.sbs OUT_DIR [SIZE]\n");
    return 2;
  }
  namespace fs = std::filesystem;
  const int size = argc > 3 ? std::atoi(argv[3]) : 64;
  int log2 = 0;
  while ((1 << log2) < size) ++log2;
  int written = 0;
  try {
    const mm::app::OpenedPackage pkg = mm::app::open_package(argv[1]);
    for (size_t i = 0; i < pkg.package.graphs.size(); ++i) {
      const mm::app::RunnableGraph rg = mm::app::runnable_graph(pkg, i);
      mm::EvalOptions eo;
      eo.size_log2 = mm::Int2{log2, log2};
      mm::app::bind_sources(eo, pkg, rg);
      mm::Engine engine(mm::Catalog::builtin());
      const mm::EvalResult r = engine.evaluate(rg.graph, eo);
      for (const mm::Node* out : rg.graph.outputs()) {
        mm::ImagePtr img = r.image(rg.graph, out->id);
        if (!img) continue;
        const fs::path file = fs::path(argv[2]) / (rg.graph.name + "_" + out->id + ".png");
        fs::create_directories(file.parent_path());
        mm::write_image(file, *img);
        std::printf("%s\n", file.string().c_str());
        ++written;
      }
    }
  } catch (const mm::UserError& e) {
    std::fprintf(stderr, "render_package: %s\n", e.what());
    return 1;
  }
  return written > 0 ? 0 : 1;
}
