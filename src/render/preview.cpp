#include "render/preview.h"

#include <algorithm>
#include <cmath>

#include "core/diagnostic.h"
#include "engine/engine.h"
#include "graph/graph.h"

namespace mm {
namespace {

// Source taps of one output pixel along one axis: contiguous source indices from `first`
// with their normalized coverage weights.
struct Taps {
  int first = 0;
  std::vector<float> weights;
};

std::vector<Taps> area_taps(int src_n, int dst_n) {
  std::vector<Taps> taps(dst_n);
  const double scale = static_cast<double>(src_n) / dst_n;
  for (int i = 0; i < dst_n; ++i) {
    const double a = i * scale, b = (i + 1) * scale;
    const int j0 = static_cast<int>(std::floor(a));
    const int j1 = std::min(src_n, static_cast<int>(std::ceil(b)));
    Taps& t = taps[i];
    t.first = j0;
    for (int j = j0; j < j1; ++j) {
      const double cover = std::min(b, j + 1.0) - std::max(a, static_cast<double>(j));
      t.weights.push_back(static_cast<float>(cover / scale));
    }
  }
  return taps;
}

}  // namespace

Image box_resize(const Image& src, int width, int height, ThreadPool* pool) {
  if (src.empty()) throw UserError("", "image", "cannot resize an empty image");
  if (width < 1 || height < 1)
    throw UserError("", "size",
                    "resize target must be at least 1x1, got " + std::to_string(width) + "x" +
                        std::to_string(height));
  if (width == src.width() && height == src.height()) return src;
  ThreadPool& tp = pool ? *pool : ThreadPool::global();
  const int c = src.channels();
  const std::vector<Taps> tx = area_taps(src.width(), width);
  const std::vector<Taps> ty = area_taps(src.height(), height);

  // Horizontal pass (source rows, output columns), then vertical pass.
  Image mid = Image::uninitialized(width, src.height(), c);
  parallel_rows(tp, src.height(), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* in = src.row(y);
      float* out = mid.row(y);
      for (int x = 0; x < width; ++x) {
        const Taps& t = tx[x];
        float acc[4] = {0, 0, 0, 0};
        for (size_t k = 0; k < t.weights.size(); ++k) {
          const float* p = in + static_cast<size_t>(t.first + k) * c;
          for (int ch = 0; ch < c; ++ch) acc[ch] += t.weights[k] * p[ch];
        }
        for (int ch = 0; ch < c; ++ch) out[static_cast<size_t>(x) * c + ch] = acc[ch];
      }
    }
  });
  Image dst = Image::uninitialized(width, height, c);
  const size_t row_floats = static_cast<size_t>(width) * c;
  parallel_rows(tp, height, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const Taps& t = ty[y];
      float* out = dst.row(y);
      std::fill(out, out + row_floats, 0.f);
      for (size_t k = 0; k < t.weights.size(); ++k) {
        const float* in = mid.row(t.first + static_cast<int>(k));
        const float w = t.weights[k];
        for (size_t i = 0; i < row_floats; ++i) out[i] += w * in[i];
      }
    }
  });
  return dst;
}

Image make_preview(const Image& img, int size, ThreadPool* pool) {
  if (img.empty()) throw UserError("", "image", "cannot preview an empty image");
  if (size < 1)
    throw UserError("", "size", "preview size must be >= 1, got " + std::to_string(size));
  Image small = box_resize(img, size, size, pool);
  Image out = Image::uninitialized(size, size, 4);
  const size_t n = out.pixel_count();
  const float* s = small.data();
  float* d = out.data();
  if (small.channels() == 1) {
    for (size_t i = 0; i < n; ++i)
      d[4 * i] = d[4 * i + 1] = d[4 * i + 2] = s[i], d[4 * i + 3] = 1.f;
  } else {
    for (size_t i = 0; i < n; ++i) {
      d[4 * i] = s[4 * i];
      d[4 * i + 1] = s[4 * i + 1];
      d[4 * i + 2] = s[4 * i + 2];
      d[4 * i + 3] = 1.f;
    }
  }
  return out;
}

std::vector<NodePreview> preview_all(const Graph& g, const EvalResult& result, int size,
                                     ThreadPool* pool) {
  std::vector<NodePreview> out;
  const size_t n = std::min(g.nodes.size(), result.nodes.size());
  for (size_t i = 0; i < n; ++i) {
    const NodeResult& nr = result.nodes[i];
    if (nr.outputs.empty() || !nr.outputs[0] || nr.outputs[0]->empty()) continue;
    out.push_back({g.nodes[i].id, make_preview(*nr.outputs[0], size, pool)});
  }
  return out;
}

Image side_by_side(const std::vector<const Image*>& images, int size) {
  const int gap = 4;
  const int n = static_cast<int>(images.size());
  Image out(std::max(1, n * size + (n - 1) * gap), size, 4, 1.f);
  for (int i = 0; i < n; ++i) {
    const Image small = make_preview(*images[i], size);
    for (int y = 0; y < size; ++y)
      std::copy(small.row(y), small.row(y) + 4 * size, out.row(y) + 4 * i * (size + gap));
  }
  return out;
}

}  // namespace mm
