#include "app/inverse_report.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "app/index_build.h"
#include "catalog/catalog.h"
#include "compact/compact.h"
#include "core/diagnostic.h"
#include "core/file_util.h"
#include "engine/engine.h"
#include "eval/texture_calibration.h"
#include "eval/texture_match.h"
#include "io/image_io.h"
#include "models/embedded.h"
#include "optimize/param_fit.h"
#include "render/preview.h"
#include "synth/inverse.h"

namespace mm::app {

namespace fs = std::filesystem;

namespace {

struct Photo {
  std::string name, family;
  Image image;
  MatchFeatures judge;
};

std::vector<Photo> read_photos(const fs::path& dir) {
  std::ifstream in(dir / "index.tsv");
  if (!in)
    throw UserError((dir / "index.tsv").string(), "",
                    "no photo set here (build it with scripts/photos.sh)");
  std::vector<Photo> out;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream f(line);
    Photo p;
    std::getline(f, p.name, '\t');
    std::getline(f, p.family, '\t');
    if (p.name.empty()) continue;
    p.image = read_image(dir / (p.name + ".png"));
    p.judge = match_features(p.image);
    out.push_back(std::move(p));
  }
  if (out.empty()) throw UserError((dir / "index.tsv").string(), "", "the photo set is empty");
  return out;
}

std::string f3(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, v < 0 ? "–" : "%.3f", v);
  return buf;
}

std::string f1(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

// The origin of a candidate as a table cell: the indexed graph's name, "search", "optimized".
std::string short_origin(const std::string& origin) {
  std::string s = origin;
  for (const char* p : {"optimized: ", "retrieved: "})
    if (s.starts_with(p)) s = s.substr(std::string(p).size());
  if (auto slash = s.rfind('/'); slash != std::string::npos) s = s.substr(slash + 1);
  if (auto dot = s.find(".yaml"); dot != std::string::npos) s.erase(dot, 5);
  return s;
}

Image capture_at(const Graph& g, Engine& engine, int size) {
  int log2 = 0;
  while ((1 << log2) < size) ++log2;
  EvalOptions eo;
  eo.size_log2 = Int2{log2, log2};
  const EvalResult r = engine.evaluate(g, eo);
  if (!r.ok()) return Image(size, size, 4, 0.f);
  try {
    return capture_render(g, r, size);
  } catch (const UserError&) {
    return Image(size, size, 4, 0.f);
  }
}

// Replaces the text between the section's markers.
std::string replace_section(const std::string& doc, const std::string& name,
                            const std::string& body, const fs::path& file) {
  const std::string begin = "<!-- begin: " + name + " -->", end = "<!-- end: " + name + " -->";
  const size_t b = doc.find(begin), e = doc.find(end);
  if (b == std::string::npos || e == std::string::npos || e < b)
    throw UserError(
        file.string(), "",
        "the document has no section '" + name + "' (markers " + begin + " and " + end + ")");
  return doc.substr(0, b + begin.size()) + "\n" + body + doc.substr(e);
}

std::string calibration_section(const fs::path& photos) {
  std::string s;
  for (int size : {128, 256}) {
    s += "### At " + std::to_string(size) + " px\n\n";
    s += calibration_markdown(calibrate_texture_distance(photos, size));
    s += "\n";
  }
  return s;
}

std::string photos_section(const InverseReportOptions& o, const std::vector<Photo>& photos) {
  auto say = [&](const std::string& l) {
    if (o.progress) o.progress(l);
  };
  // A named index is used as it is; the default one is built when missing or stale.
  const TextureIndex index =
      o.index.empty() ? load_or_build_index(default_index_options(), default_index_path())
                      : load_index(o.index);
  std::unique_ptr<EmbeddedModel> model = load_embedded_model_file(o.model);
  Engine engine;
  engine.set_cache_budget(1ull << 30);
  std::ostringstream rows;
  int matched = 0;
  double seconds = 0;
  const int cell = 128;
  std::vector<Image> strips;
  for (size_t i = 0; i < photos.size(); ++i) {
    const Photo& p = photos[i];
    say("inverse: " + p.name);
    InverseOptions io;
    io.time_limit = o.time_limit;
    io.search_options.mode = PromptMode::Mixed;  // generate's default
    io.search_options.seed = o.seed;
    io.search_options.graph_name = p.name;
    io.optimize_options.seed = o.seed;
    const InverseResult r = run_inverse(*model, index, p.image, io, &engine);
    seconds += r.seconds;
    const Image none(cell, cell, 4, 0.f);
    const Image ret = r.retrieved.distance >= 0 ? capture_at(r.retrieved.graph, engine, 256) : none;
    const Image sea = r.searched.distance >= 0 ? capture_at(r.searched.graph, engine, 256) : none;
    const Image best = r.best.distance >= 0 ? capture_at(r.best.graph, engine, 512) : none;
    strips.push_back(side_by_side({&p.image, &ret, &sea, &best}, cell));
    MatchVerdict v;
    if (r.best.distance >= 0) {
      std::vector<MatchFeatures> set;
      for (const Photo& q : photos) set.push_back(q.judge);
      v = judge_match(match_features(best), set, i);
    } else {
      v.why = "no result";
    }
    matched += v.matched;
    // The optimization of the nearest candidate, at its own last stage (256 px).
    const std::string optimized =
        r.optimized.empty() ? "–" : f3(r.optimized[0].before) + " → " + f3(r.optimized[0].after);
    rows << "| " << p.name << " | " << p.family << " | " << short_origin(r.retrieved.origin)
         << " | " << f3(r.retrieved.distance) << " | " << f3(r.searched.distance) << " | "
         << optimized << " | " << short_origin(r.best.origin) << " | " << f3(r.best.distance)
         << " | " << f1(r.seconds) << " | " << v.rank << " | " << f3(v.color_gap) << " | "
         << static_cast<int>(100 * v.detail + 0.5) << "% | " << (v.matched ? "yes" : "no: " + v.why)
         << " |\n";
  }
  // The contact sheet: one row per photo, in the table's order.
  const int w = strips.empty() ? 1 : strips[0].width();
  Image sheet(w, static_cast<int>(strips.size()) * (cell + 4), 4, 1.f);
  for (size_t k = 0; k < strips.size(); ++k)
    for (int y = 0; y < cell; ++y)
      std::copy(strips[k].row(y), strips[k].row(y) + 4 * w,
                sheet.row(static_cast<int>(k) * (cell + 4) + y));
  const fs::path sheet_file =
      o.sheet.empty() ? o.photos.parent_path() / "inverse_sheet.png" : o.sheet;
  write_file_atomic(sheet_file, encode_png(sheet));
  say("wrote the contact sheet " + sheet_file.string());

  std::ostringstream s;
  const int n = static_cast<int>(photos.size());
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%d of %d photographs matched (%.0f%%), %.1f s per photo on average "
                "(`generate --target` defaults: %.0f s limit, mixed mode, beam 3, the embedded "
                "model, seed %llu).\n\n",
                matched, n, 100.0 * matched / std::max(1, n), seconds / std::max(1, n),
                o.time_limit, static_cast<unsigned long long>(o.seed));
  s << buf;
  s << "Distances are the texture distance at 256 px; \"optimization\" is the fit of the "
       "nearest candidate (before → after, at the fit's last stage); the result is the nearest "
       "of all candidates. The judge (not the distance optimized): the rank of the photo among "
       "the set's photos nearest to the result, the mean colour gap, the fine detail kept.\n\n";
  s << "| photo | family | retrieved | distance | after search | optimization | result from | "
       "result | seconds | judge rank | colour gap | fine detail | matched |\n"
       "|---|---|---|---:|---:|---|---|---:|---:|---:|---:|---:|---|\n"
    << rows.str();
  return s.str();
}

std::string held_out_section(const InverseReportOptions& o) {
  auto say = [&](const std::string& l) {
    if (o.progress) o.progress(l);
  };
  const fs::path materials =
      o.materials.empty() ? fs::path(MM_SOURCE_DIR) / "materials" : o.materials;
  const std::vector<std::string> names = read_held_out_names(materials / "split.yaml");
  const Catalog& cat = Catalog::builtin();
  std::ostringstream rows;
  int lowered = 0, total = 0;
  for (const std::string& name : names) {
    const fs::path file = materials / (name + ".yaml");
    if (!fs::is_regular_file(file)) continue;  // split.yaml names graphs as well as files
    say("held-out: " + name);
    const Graph g = read_compact_graph(read_file(file), cat, file.string());
    Engine engine;
    const Image target = capture_at(g, engine, 256);
    std::vector<std::string> changes;
    const Graph start = perturbed_graph(g, o.seed, 0.25, cat, &changes);
    OptimizeOptions oo;
    oo.time_limit = o.held_out_time_limit;
    oo.seed = o.seed;
    const OptimizeResult r = optimize_graph(start, target, EvalOptions{}, oo, cat);
    ++total;
    lowered += r.after < r.before;
    rows << "| " << name << " | " << changes.size() << " | " << f3(r.before) << " | " << f3(r.after)
         << " | " << r.evaluations << " | " << f1(r.seconds) << " |\n";
  }
  std::ostringstream s;
  s << "Distance lowered for " << lowered << " of " << total
    << " held-out materials (perturbation: every continuous parameter moved by up to a quarter "
       "of its range, seed "
    << o.seed << "; target: the material's own capture render at 256 px; distances at 256 px; "
    << o.held_out_time_limit << " s per material).\n\n"
    << "| material | parameters perturbed | before | after | evaluations | seconds |\n"
       "|---|---:|---:|---:|---:|---:|\n"
    << rows.str();
  return s.str();
}

}  // namespace

void write_inverse_report(const InverseReportOptions& o) {
  std::string doc = read_file(o.doc);
  for (const auto& s : o.sections)
    if (s != "calibration" && s != "photos" && s != "held-out")
      throw UserError("", "--sections",
                      "unknown section '" + s + "' (calibration, photos, held-out)");
  // Markers are checked before the long work starts.
  for (const auto& s : o.sections) replace_section(doc, s, "", o.doc);
  if (o.sections.count("calibration"))
    doc = replace_section(doc, "calibration", calibration_section(o.photos), o.doc);
  if (o.sections.count("photos"))
    doc = replace_section(doc, "photos", photos_section(o, read_photos(o.photos)), o.doc);
  if (o.sections.count("held-out"))
    doc = replace_section(doc, "held-out", held_out_section(o), o.doc);
  write_file_atomic(o.doc, doc);
}

}  // namespace mm::app
