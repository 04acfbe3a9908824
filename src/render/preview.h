#pragma once
// Node previews: thumbnails of node outputs for the mixed conditioning (140x140 per node) and
// the graph picture. See docs/render.md.
#include <string>
#include <vector>

#include "core/image.h"
#include "core/thread_pool.h"

namespace mm {

struct Graph;
struct EvalResult;

inline constexpr int kPreviewSize = 140;  // the mixed conditioning's thumbnail size

// Resizes by exact area averaging: every output pixel is the mean of the source area it covers,
// partial source pixels weighted by their covered fraction (also for non-integer ratios and
// for enlarging). Keeps the channel count. Materials are not wrapped here: the area of an
// output pixel never leaves the image.
Image box_resize(const Image& src, int width, int height, ThreadPool* pool = nullptr);

// A size x size RGBA thumbnail of a node output: box-filtered (box_resize; a non-square image
// is stretched to the square), grayscale shown as gray RGB, colour (normal maps included)
// shown as its RGB values. Alpha is dropped (set to 1): the previews are shown to a model as
// RGB, and compositing over a checker would change the colours it should read. Values are
// not clamped (PNG writing clamps). Throws UserError for size < 1 or an empty image.
Image make_preview(const Image& img, int size, ThreadPool* pool = nullptr);

// The images side by side at `size` x `size` each (box_resize; gray shown as gray RGB), a
// 4-pixel white gap between them: target | before | after pictures.
Image side_by_side(const std::vector<const Image*>& images, int size);

struct NodePreview {
  std::string node;  // node id
  Image image;
};

// Previews of the first output of every node that produced one, in node order (failed and
// skipped nodes have none).
std::vector<NodePreview> preview_all(const Graph& g, const EvalResult& result,
                                     int size = kPreviewSize, ThreadPool* pool = nullptr);

}  // namespace mm
