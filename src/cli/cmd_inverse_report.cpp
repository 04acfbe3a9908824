// `multimat inverse-report PHOTOS_DIR --doc docs/inverse.md`: the measured sections of the
// inverse generation document (src/app/inverse_report.h; scripts/inverse_report.sh).
#include <cstdio>

#include "app/inverse_report.h"
#include "cli/cli.h"
#include "cli/cli_util.h"

namespace mm {
namespace {

int run_inverse_report(const CliOptions& o) {
  if (o.positional.size() != 1)
    throw UsageError("inverse-report takes the photo set's folder (scripts/photos.sh)");
  if (o.doc.empty()) throw UsageError("inverse-report needs the document to update (--doc FILE)");
  app::InverseReportOptions r;
  r.photos = o.positional[0];
  r.doc = o.doc;
  r.sheet = o.output;
  r.index = o.index;
  r.model = o.model == "embedded" ? std::string() : o.model;
  if (!o.sections.empty()) r.sections = {o.sections.begin(), o.sections.end()};
  if (o.time_limit_set) r.time_limit = o.time_limit;
  r.seed = o.seed ? o.seed : 1;
  if (!o.quiet)
    r.progress = [](const std::string& line) {
      std::fprintf(stderr, "multimat: %s\n", line.c_str());
    };
  app::write_inverse_report(r);
  if (!o.quiet) std::fprintf(stderr, "multimat: updated %s\n", o.doc.c_str());
  return kExitOk;
}

}  // namespace

Subcommand inverse_report_subcommand() {
  Subcommand c;
  c.name = "inverse-report";
  c.summary = "measure inverse generation on the photo set and update docs/inverse.md";
  c.usage =
      "PHOTOS_DIR --doc FILE [-o SHEET.png] [--sections LIST] [--time-limit S] [--index FILE]";
  c.details =
      "Replaces the sections 'calibration' (the texture distance and the match judge on the\n"
      "photos), 'photos' (generate --target on every photo: retrieval, search, optimization,\n"
      "distances, seconds, the judge's verdict) and 'held-out' (optimize from perturbed\n"
      "parameters on each held-out material) of FILE, between its <!-- begin: NAME --> and\n"
      "<!-- end: NAME --> markers. The contact sheet (target | retrieved | after search | after\n"
      "optimization per photo) goes to SHEET.png, by default beside the photo set. About 30\n"
      "minutes for the 24 photos of scripts/photos.sh.";
  c.example = "multimat inverse-report ~/.cache/multimat/photos/set --doc docs/inverse.md";
  c.run = run_inverse_report;
  return c;
}

}  // namespace mm
