#include "render/render_cli.h"

#include <map>
#include <memory>
#include <set>

#include "core/diagnostic.h"
#include "engine/engine.h"
#include "graph/graph.h"
#include "io/image_io.h"
#include "render/pbr.h"
#include "render/preview.h"

namespace mm {
namespace {

namespace fs = std::filesystem;

// Node ids come from the graph file: keep file names to safe characters.
std::string file_stem(const std::string& id) {
  std::string out;
  for (char c : id) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    out += ok ? c : '_';
  }
  if (out.empty() || out[0] == '.') out.insert(out.begin(), '_');
  return out;
}

[[noreturn]] void path_error(const fs::path& path, const std::string& field,
                             const std::string& msg) {
  Diagnostic d;
  d.file = path.string();
  d.field = field;
  d.message = msg;
  throw UserError(d);
}

void make_dir(const fs::path& dir, const std::string& field) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    path_error(dir, field, "path exists and is not a directory");
  fs::create_directories(dir, ec);
  if (ec) path_error(dir, field, "cannot create directory: " + ec.message());
}

}  // namespace

void check_render_settings(const RenderCliSettings& s) {
  if (s.scene != "none") parse_scene(s.scene, "--render");
  parse_normal_convention(s.normal_format, "--normal-format");
  if (s.size < 1 || s.size > 8192)
    throw UserError("", "--render-size",
                    "render size must be in [1, 8192], got " + std::to_string(s.size));
  if (!s.env.empty()) {
    if (s.scene != "sphere")
      throw UserError("", "--env", "an environment map is only used by --render sphere");
    std::error_code ec;
    if (!fs::is_regular_file(s.env, ec)) path_error(s.env, "--env", "environment map not found");
  }
}

std::vector<fs::path> render_outputs(const Graph& g, const EvalResult& result,
                                     const RenderCliSettings& s, const fs::path& out_dir,
                                     ThreadPool* pool,
                                     const std::function<void(const std::string&)>& progress,
                                     std::vector<std::string>* guessed) {
  auto note = [&](const std::string& m) {
    if (progress) progress(m);
  };
  std::vector<std::pair<fs::path, Image>> pending;
  bool has_render = false;

  check_render_settings(s);
  if (s.scene != "none") {
    RenderOptions ro;
    ro.scene = parse_scene(s.scene, "--render");
    ro.normal = parse_normal_convention(s.normal_format, "--normal-format");
    ro.size = s.size;
    ro.pool = pool;
    if (!s.env.empty()) {
      ro.environment = std::make_shared<const Image>(read_image(s.env));
    }
    const MaterialMaps maps = maps_from_outputs(g, result, guessed);
    if (!maps.base_color && !maps.normal && !maps.roughness && !maps.metallic && !maps.height) {
      note("no baseColor, normal, roughness, metallic or height output: render.png skipped");
    } else {
      pending.emplace_back(out_dir / "render.png", render_material(maps, ro));
      has_render = true;
      make_dir(out_dir, "--output");
    }
  }

  if (!s.previews_dir.empty()) {
    std::set<std::string> used;
    for (NodePreview& p : preview_all(g, result, kPreviewSize, pool)) {
      std::string stem = file_stem(p.node);
      for (int k = 2; used.count(stem); ++k) stem = file_stem(p.node) + "_" + std::to_string(k);
      used.insert(stem);
      pending.emplace_back(fs::path(s.previews_dir) / (stem + ".png"), std::move(p.image));
    }
    make_dir(s.previews_dir, "--previews");
  }

  std::vector<fs::path> written;
  for (const auto& [path, img] : pending) {
    write_image(path, img);
    written.push_back(path);
  }
  if (has_render) note("wrote " + written.front().string());
  if (!s.previews_dir.empty())
    note("wrote " + std::to_string(written.size() - has_render) + " previews to " + s.previews_dir);
  return written;
}

}  // namespace mm
