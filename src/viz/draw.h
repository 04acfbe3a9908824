#pragma once
// Drawing a laid-out graph picture with Cairo: node boxes (type as title, id or output usage
// under it, preview thumbnail, named ports), Bézier edges from output to input ports. Knows
// nothing of the engine: the synthesis loop can draw a graph-so-far from previews it holds.
#include <string>

#include "core/image.h"
#include "viz/layout.h"

namespace mm {

inline constexpr int kVisionTokenPixels = 28 * 28;  // one vision token covers 28x28 pixels
inline constexpr int kDefaultMaxTokens = 6144;      // the graph conditioning's budget

enum class VizFormat { Png, Svg };

struct VizDrawOptions {
  int max_tokens = kDefaultMaxTokens;  // width * height <= max_tokens * 784 after downscaling
  VizFormat format = VizFormat::Png;
  // PNG only: zlib level 1 without row filters (encode_png_xrgb32), for pictures drawn once
  // per synthesis step; false: Cairo's own writer (smaller files).
  bool fast_png = false;
};

struct VizPicture {
  std::string bytes;  // the PNG or SVG file
  int width = 0, height = 0;
  double scale = 1;  // picture pixels per layout unit (<= 1)
};

// Size of the picture of a layout under a token budget: the layout's size, scaled down (never
// up) so that width * height <= max_tokens * 784. Throws UserError for max_tokens < 1.
VizPicture picture_size(const VizLayout& layout, int max_tokens);

// Draws `g` at the positions of `layout` (from layout_graph(g, style) with the same style).
VizPicture draw_graph(const VizGraph& g, const VizLayout& layout, const VizStyle& style,
                      const VizDrawOptions& options = {});

// The same picture as an RGBA float image (for tests and for embedding without a file).
Image draw_graph_image(const VizGraph& g, const VizLayout& layout, const VizStyle& style,
                       int max_tokens = kDefaultMaxTokens);

}  // namespace mm
