// `multimat compare A B`: the texture distance of inverse generation between two images, with
// its components (src/eval/texture_distance.h, docs/inverse.md).
#include <cstdio>

#include "cli/cli.h"
#include "eval/texture_calibration.h"
#include "eval/texture_distance.h"
#include "io/image_io.h"

namespace mm {
namespace {

int run_compare(const CliOptions& o) {
  if (!o.calibrate.empty()) {
    if (!o.positional.empty()) throw UsageError("compare --calibrate takes no image files");
    const std::string md =
        calibration_markdown(calibrate_texture_distance(o.calibrate, o.size.value_or(128)));
    std::fwrite(md.data(), 1, md.size(), stdout);
    return kExitOk;
  }
  if (o.positional.size() != 2) throw UsageError("compare takes two image files A and B");
  const Image a = read_image(o.positional[0]);
  const Image b = read_image(o.positional[1]);
  const int size = o.size.value_or(256);
  const TextureDistance d = texture_distance(a, b, size);
  std::printf(
      "structure  %.4f\ndetail     %.4f\nmarginals  %.4f\nspectrum   %.4f\n"
      "color      %.4f\ntotal      %.4f%s\n",
      d.structure, d.detail, d.marginals, d.spectrum, d.color, d.total,
      d.quarter_turn ? "  (B matches A turned by a quarter turn)" : "");
  return kExitOk;
}

Subcommand make_compare() {
  Subcommand c;
  c.name = "compare";
  c.summary = "the texture distance between two images, with its components";
  c.usage = "A B [--size N] | --calibrate PHOTO_DIR [--size N]";
  c.details =
      "Both images are analysed at N x N (default 256; a power of two from 16 to 1024): structure\n"
      "(Gram matrices of a filter bank on a Laplacian pyramid of the luminance), detail (energy\n"
      "per scale), marginals (skewness, kurtosis), spectrum (radial x orientation power) and\n"
      "colour (sliced Wasserstein distance in CIELAB), weighted into the total that inverse\n"
      "generation and `optimize` minimize (docs/inverse.md). A copy turned by a quarter turn\n"
      "counts as the same texture. --calibrate DIR prints the calibration table of "
      "docs/inverse.md\n"
      "from the photographs scripts/photos.sh writes (analysis size 128 by default).";
  c.example = "multimat compare out/brick/render.png photos/brick.png";
  c.run = run_compare;
  return c;
}

}  // namespace

Subcommand compare_subcommand() {
  return make_compare();
}

}  // namespace mm
