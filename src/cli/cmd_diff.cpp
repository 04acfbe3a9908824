// `multimat diff`: compares two images with the thresholds of the golden tests.
#include <cstdio>

#include "cli/cli.h"
#include "io/image_diff.h"
#include "io/image_io.h"

namespace mm {
namespace {

int run_diff(const CliOptions& o) {
  if (o.positional.size() != 2) throw UsageError("diff takes two image files: A B");
  const std::string a_file = o.positional[0], b_file = o.positional[1];
  Image a = read_image(a_file);
  Image b = read_image(b_file);
  DiffResult r = diff_images(a, b, o.diff);
  std::printf("%s vs %s: %s\n", a_file.c_str(), b_file.c_str(), r.summary().c_str());
  if (r.passed) return kExitOk;
  if (!o.output.empty()) {
    write_image(o.output, difference_image(a, b));
    std::printf("difference image (x10): %s\n", o.output.c_str());
  }
  return kExitBadInput;
}

Subcommand make_diff() {
  Subcommand c;
  c.name = "diff";
  c.summary = "compare two images (PNG or EXR); exit 1 when they differ beyond the thresholds";
  c.usage = "A B [--fail T] [--fail-fraction F] [--hard H] [-o diff.png]";
  c.details =
      "A pixel fails when its difference (max over RGBA) exceeds --fail; the images differ when\n"
      "more than --fail-fraction of the pixels fail or any pixel exceeds --hard. Gray compares as\n"
      "RGBA (g, g, g, 1).";
  c.example = "multimat diff out/basecolor.png ref/basecolor.png --fail 0.01 --fail-fraction 0.001";
  c.run = run_diff;
  return c;
}

}  // namespace

Subcommand diff_subcommand() {
  return make_diff();
}

}  // namespace mm
