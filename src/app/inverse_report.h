#pragma once
// The measured sections of docs/inverse.md (`multimat inverse-report`, scripts/inverse_report.sh):
//  - calibration: the texture distance and the match judge on the photo development set
//    (eval/texture_calibration.h);
//  - photos: inverse generation (synth/inverse.h, the settings of `generate --target`) for every
//    photo of the set, with the distance and seconds after retrieval, search and optimization,
//    and the judge's verdict (eval/texture_match.h); the contact sheet of target | retrieved |
//    after search | after optimization rows is written beside the set, not into the docs (the
//    photos are not the project's to publish);
//  - held-out: `optimize` on each held-out material from parameters perturbed by a fixed seed,
//    towards the capture render of the material itself (before, after, seconds).
// Each section replaces the text between "<!-- begin: NAME -->" and "<!-- end: NAME -->" of the
// document, which is written atomically.
#include <filesystem>
#include <functional>
#include <set>
#include <string>

namespace mm::app {

struct InverseReportOptions {
  std::filesystem::path photos;     // the set of scripts/photos.sh (index.tsv and the images)
  std::filesystem::path doc;        // the document whose sections are replaced
  std::filesystem::path sheet;      // the contact sheet (PNG); empty: PHOTOS/../inverse_sheet.png
  std::filesystem::path index;      // the retrieval index file (empty: the default one)
  std::filesystem::path materials;  // the held-out materials' folder (split.yaml in it)
  std::string model;                // the embedded model file (empty: the default)
  std::set<std::string> sections = {"calibration", "photos", "held-out"};
  double time_limit = 60;           // per photo, as generate --target
  double held_out_time_limit = 30;  // per held-out optimization
  uint64_t seed = 1;
  std::function<void(const std::string&)> progress;
};

// Runs the sections and rewrites the document. Throws UserError naming the file for a missing
// set, document or section marker.
void write_inverse_report(const InverseReportOptions& options);

}  // namespace mm::app
