#pragma once
// From a graph IR (and, when given, its evaluation) to the picture's model and file: node
// titles from the catalog, ports typed gray/colour by the evaluated images, previews as
// thumbnails. The one place where viz meets the engine.
#include <string>

#include "catalog/catalog.h"
#include "core/thread_pool.h"
#include "viz/draw.h"
#include "viz/layout.h"

namespace mm {

struct Graph;
struct EvalResult;

// The picture model of `g`. With `result` (an evaluation of g), nodes get previews of their
// first output at `preview_size` (0: none) and ports their evaluated gray/colour type; failed
// nodes are marked. Unknown node types get a box titled with the type and the ports used.
VizGraph viz_graph(const Graph& g, const Catalog& catalog, const EvalResult* result,
                   int preview_size = 140, ThreadPool* pool = nullptr);

struct GraphPictureOptions {
  int max_tokens = kDefaultMaxTokens;
  VizFormat format = VizFormat::Png;
  bool previews = true;   // false: boxes without the preview area
  bool fast_png = false;  // VizDrawOptions::fast_png
};

// Lays out and draws `g` (previews from `result`, which may be null).
VizPicture graph_picture(const Graph& g, const Catalog& catalog, const EvalResult* result,
                         const GraphPictureOptions& options = {}, ThreadPool* pool = nullptr);

}  // namespace mm
