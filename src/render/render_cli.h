#pragma once
// What `multimat render` writes besides the maps: the PBR render (render.png) and per-node
// previews. Kept here so the CLI stays a thin caller.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/thread_pool.h"

namespace mm {

struct Graph;
struct EvalResult;

struct RenderCliSettings {
  std::string scene = "plane";  // plane | sphere | none
  int size = 512;               // render.png width and height
  std::string env;              // equirectangular EXR for the sphere scene; empty: procedural sky
  std::string normal_format = "directx";  // directx | opengl
  std::string previews_dir;               // empty: no previews
};

// Checks the settings without rendering (scene, normal format, size, that the environment file
// exists and is used by the scene), so a command can fail before it writes anything. Throws
// UserError naming the option.
void check_render_settings(const RenderCliSettings& settings);

// Renders `result`'s maps (picked by output usage) into out_dir/render.png, unless the scene is
// "none" or the graph has none of the five PBR outputs (then reports that through `progress`),
// and writes one 140x140 PNG per node with an image to previews_dir/<node id>.png. Everything
// is computed before anything is written; each file is written atomically. Returns the written
// paths. Throws UserError for a bad setting or an unreadable environment map. Maps taken from
// outputs without usage, by their names, are described in `guessed` (maps_from_outputs).
std::vector<std::filesystem::path> render_outputs(
    const Graph& g, const EvalResult& result, const RenderCliSettings& settings,
    const std::filesystem::path& out_dir, ThreadPool* pool = nullptr,
    const std::function<void(const std::string&)>& progress = {},
    std::vector<std::string>* guessed = nullptr);

}  // namespace mm
