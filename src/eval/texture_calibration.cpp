#include "eval/texture_calibration.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/diagnostic.h"
#include "io/image_io.h"

namespace mm {

namespace {

Image shifted(const Image& img, int dx, int dy) {
  Image out(img.width(), img.height(), img.channels());
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const float* s = img.at((x + dx) % img.width(), (y + dy) % img.height());
      std::copy(s, s + img.channels(), out.at(x, y));
    }
  return out;
}

Image turned(const Image& img) {
  const int w = img.width(), h = img.height(), c = img.channels();
  Image out(h, w, c);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) std::copy(img.at(x, y), img.at(x, y) + c, out.at(y, w - 1 - x));
  return out;
}

Image flat_of(const Image& img) {
  Image rgb = img.channels() == 4 ? img : convert_channels(img, 4);
  double m[3] = {0, 0, 0};
  for (size_t i = 0; i < rgb.pixel_count(); ++i)
    for (int k = 0; k < 3; ++k) m[k] += rgb.data()[4 * i + k];
  Image out(64, 64, 4);
  for (size_t i = 0; i < out.pixel_count(); ++i) {
    for (int k = 0; k < 3; ++k)
      out.data()[4 * i + k] = static_cast<float>(m[k] / static_cast<double>(rgb.pixel_count()));
    out.data()[4 * i + 3] = 1.f;
  }
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

CalibrationReport calibrate_texture_distance(const std::filesystem::path& dir, int size) {
  std::ifstream in(dir / "index.tsv");
  if (!in)
    throw UserError((dir / "index.tsv").string(), "", "no photo index (run scripts/photos.sh)");
  std::string line;
  std::getline(in, line);  // header
  struct Photo {
    std::string name, family;
    TextureTarget a;
    TextureFeatures b;
    TextureTarget tiled;
    Image tiled_image;
    MatchFeatures judge_a, judge_b, judge_flat;
  };
  std::vector<Photo> photos;
  while (std::getline(in, line)) {
    std::istringstream f(line);
    Photo p;
    std::getline(f, p.name, '\t');
    std::getline(f, p.family, '\t');
    if (p.name.empty()) continue;
    p.a = texture_target(read_image(dir / (p.name + "_crop_a.png")), size);
    p.b = texture_features(read_image(dir / (p.name + "_crop_b.png")), size);
    p.tiled_image = read_image(dir / (p.name + ".png"));
    p.tiled = texture_target(p.tiled_image, size);
    p.judge_a = match_features(read_image(dir / (p.name + "_crop_a.png")));
    p.judge_b = match_features(read_image(dir / (p.name + "_crop_b.png")));
    p.judge_flat = match_features(flat_of(p.tiled_image));
    photos.push_back(std::move(p));
  }
  CalibrationReport r;
  r.size = size;
  std::vector<MatchFeatures> judged;
  for (const Photo& p : photos) judged.push_back(p.judge_a);
  std::vector<double> comp[6];
  for (size_t i = 0; i < photos.size(); ++i) {
    const Photo& p = photos[i];
    CalibrationRow row;
    row.name = p.name;
    row.family = p.family;
    row.same = texture_distance(p.a, p.b).total;
    row.nearest_other = 1e9;
    row.rank = 1;
    row.other_tiled = 1e9;
    for (size_t j = 0; j < photos.size(); ++j) {
      if (j == i) continue;
      const TextureDistance d = texture_distance(p.a, photos[j].b);
      if (d.total < row.same) ++row.rank;
      if (d.total < row.nearest_other) {
        row.nearest_other = d.total;
        row.nearest_name = photos[j].name;
      }
      comp[0].push_back(d.structure);
      comp[1].push_back(d.detail);
      comp[2].push_back(d.marginals);
      comp[3].push_back(d.spectrum);
      comp[4].push_back(d.color);
      comp[5].push_back(d.total);
      const TextureFeatures other = texture_features(photos[j].tiled_image, size);
      row.other_tiled = std::min(row.other_tiled, texture_distance(p.tiled, other).total);
    }
    row.flat = texture_distance(p.tiled, texture_features(flat_of(p.tiled_image), size)).total;
    row.shifted =
        texture_distance(p.tiled, texture_features(shifted(p.tiled_image, 137, 59), size)).total;
    row.turned = texture_distance(p.tiled, texture_features(turned(p.tiled_image), size)).total;
    const MatchVerdict v = judge_match(p.judge_b, judged, i);
    row.judge_rank = v.rank;
    row.judge_matched = v.matched;
    row.flat_matched = judge_match(p.judge_flat, judged, i).matched;
    r.rows.push_back(row);
  }
  r.median_different.structure = median(comp[0]);
  r.median_different.detail = median(comp[1]);
  r.median_different.marginals = median(comp[2]);
  r.median_different.spectrum = median(comp[3]);
  r.median_different.color = median(comp[4]);
  r.median_different.total = median(comp[5]);
  return r;
}

std::string calibration_markdown(const CalibrationReport& r) {
  std::ostringstream s;
  char buf[512];
  int self_nearest = 0, flat_far = 0, shift_near = 0, turn_near = 0;
  int judge_first = 0, judge_matched = 0, flat_matched = 0;
  for (const auto& row : r.rows) {
    judge_first += row.judge_rank == 1;
    judge_matched += row.judge_matched;
    flat_matched += row.flat_matched;
    self_nearest += row.rank == 1;
    flat_far += row.flat > row.other_tiled;
    shift_near += row.shifted < row.other_tiled;
    turn_near += row.turned < row.other_tiled;
  }
  const int n = static_cast<int>(r.rows.size());
  std::snprintf(buf, sizeof buf,
                "Analysis size %d x %d, %d photographs. Two disjoint crops of the same photo are "
                "nearer than any crop of another photo for %d of %d; a flat patch of the photo's "
                "mean colour is farther from the photo than the nearest other photo for %d of %d; "
                "the photo shifted (137, 59) pixels stays nearer than the nearest other photo for "
                "%d of %d, turned by a quarter turn for %d of %d.\n\n",
                r.size, r.size, n, self_nearest, n, flat_far, n, shift_near, n, turn_near, n);
  s << buf;
  std::snprintf(buf, sizeof buf,
                "The match judge (its own filter bank and spectrum, 256 px), with crop b of each "
                "photo as the result and the crops a of all photos as the set: its own photo is "
                "the nearest for %d of %d, and crop b counts as matched for %d of %d; a flat "
                "patch of the photo's mean colour counts as matched for %d of %d.\n\n",
                judge_first, n, judge_matched, n, flat_matched, n);
  s << buf;
  std::snprintf(buf, sizeof buf,
                "Medians over pairs of different photos (what the weights balance): structure "
                "%.3f, detail %.3f, marginals %.3f, spectrum %.3f, colour %.3f, total %.3f.\n\n",
                r.median_different.structure, r.median_different.detail,
                r.median_different.marginals, r.median_different.spectrum, r.median_different.color,
                r.median_different.total);
  s << buf;
  s << "| photo | family | crop to crop | nearest other (which) | rank of its own crop | flat "
       "patch | shifted | quarter turn | nearest other, tiled | judge: rank, matched |\n"
       "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& row : r.rows) {
    std::snprintf(buf, sizeof buf,
                  "| %s | %s | %.3f | %.3f (%s) | %d | %.3f | %.3f | %.3f | %.3f | %d, %s |\n",
                  row.name.c_str(), row.family.c_str(), row.same, row.nearest_other,
                  row.nearest_name.c_str(), row.rank, row.flat, row.shifted, row.turned,
                  row.other_tiled, row.judge_rank, row.judge_matched ? "yes" : "no");
    s << buf;
  }
  return s.str();
}

}  // namespace mm
