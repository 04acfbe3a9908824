// Bitmap: an image resource loaded by the host (EvalOptions::load_resource) and stretched to
// the node's size.
#include <cmath>

#include "engine/engine.h"
#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/spatial_common.h"

namespace mm {
namespace {

struct Tap {
  int index;
  float weight;
};

// Source taps of each output sample when stretching n samples to m. Nearest: the sample under
// the output centre. Smooth: the exact area average of the covered source interval when
// shrinking, wrapped linear interpolation when enlarging.
std::vector<std::vector<Tap>> stretch_taps(int n, int m, bool nearest) {
  std::vector<std::vector<Tap>> taps(m);
  const double scale = static_cast<double>(n) / m;
  for (int i = 0; i < m; ++i) {
    auto& t = taps[i];
    if (nearest) {
      int j = static_cast<int>(std::floor((i + 0.5) * scale));
      t.push_back({std::clamp(j, 0, n - 1), 1.f});
    } else if (n > m) {
      const double a = i * scale, b = (i + 1) * scale;
      for (int j = static_cast<int>(std::floor(a)); j < static_cast<int>(std::ceil(b)); ++j) {
        const double cover = std::min<double>(b, j + 1) - std::max<double>(a, j);
        if (cover > 0) t.push_back({std::min(j, n - 1), static_cast<float>(cover / scale)});
      }
    } else {
      const double f = (i + 0.5) * scale - 0.5;
      const double fl = std::floor(f);
      const float frac = static_cast<float>(f - fl);
      const int j = static_cast<int>(fl);
      t.push_back({wrap_index(j, n), 1.f - frac});
      t.push_back({wrap_index(j + 1, n), frac});
    }
  }
  return taps;
}

Image stretch(const Image& src, int w, int h, bool nearest, ThreadPool& pool) {
  const int c = src.channels();
  const auto tx = stretch_taps(src.width(), w, nearest);
  const auto ty = stretch_taps(src.height(), h, nearest);
  Image rows = Image::uninitialized(w, src.height(), c);
  parallel_rows(pool, src.height(), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* s = src.row(y);
      float* o = rows.row(y);
      for (int x = 0; x < w; ++x)
        for (int k = 0; k < c; ++k) {
          float acc = 0.f;
          for (const Tap& t : tx[x]) acc += t.weight * s[t.index * c + k];
          o[x * c + k] = acc;
        }
    }
  });
  Image out(w, h, c);
  const size_t row_floats = static_cast<size_t>(w) * c;
  parallel_rows(pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* o = out.row(y);
      for (const Tap& t : ty[y]) {
        const float* s = rows.row(t.index);
        for (size_t i = 0; i < row_floats; ++i) o[i] += t.weight * s[i];
      }
    }
  });
  return out;
}

}  // namespace

Image missing_resource_image(int width, int height, int channels) {
  // Magenta and black squares, 8 per side whatever the size: unmistakable in any map, and the
  // convention of real-time engines for a missing texture. What Designer itself draws for a
  // missing bitmap is not documented [uncertain].
  Image out(width, height, channels);
  for (int y = 0; y < height; ++y) {
    float* o = out.row(y);
    for (int x = 0; x < width; ++x) {
      const bool on = ((x * 8 / std::max(width, 1)) + (y * 8 / std::max(height, 1))) % 2 == 0;
      if (channels == 1) {
        o[x] = on ? 1.f : 0.f;
      } else {
        o[4 * x] = on ? 1.f : 0.f;
        o[4 * x + 1] = 0.f;
        o[4 * x + 2] = on ? 1.f : 0.f;
        o[4 * x + 3] = 1.f;
      }
    }
  }
  return out;
}

namespace {

void bitmap(NodeContext& c) {
  const std::string& path = c.s("bitmapresourcepath");
  const std::string field = "params.bitmapresourcepath";
  if (path.empty()) c.fail(field, "no bitmap resource is set");
  const int method = c.i("resizemethod");
  if (method < 0 || method > 1)
    c.fail("params.resizemethod", "unknown resize method " + std::to_string(method) +
                                      " (0 smooth_stretch, 1 nearest_stretch)");
  if (!c.options.load_resource)
    c.fail(field,
           "cannot load bitmap '" + path +
               "': no resource loader is available (the graph was evaluated without its package)");
  ImagePtr img;
  try {
    img = c.options.load_resource(path);
  } catch (const UserError& e) {
    Diagnostic d = e.diagnostic();
    if (d.node.empty()) d.node = c.node.id;
    if (d.field.empty()) d.field = field;
    d.message = "cannot load bitmap '" + path + "': " + d.message;
    throw UserError(d);
  }
  const int ch = c.output_channels[0];
  if (!img) {
    c.warn(field, "bitmap '" + path +
                      "' not found (beside the package, nor by its file name under the package "
                      "folder or the package path); drawn as the missing-resource image");
    c.set_output(0, std::make_shared<Image>(missing_resource_image(c.width, c.height, ch)));
    return;
  }
  if (img->empty()) c.fail(field, "cannot load bitmap '" + path + "': the image is empty");
  Image res = (img->width() == c.width && img->height() == c.height)
                  ? *img
                  : stretch(*img, c.width, c.height, method == 1, c.pool);
  if (res.channels() != ch) res = convert_channels(res, ch);
  c.set_output(0, std::make_shared<Image>(std::move(res)));
}

}  // namespace

void register_spatial_bitmap_nodes(NodeRegistry& r) {
  r.add("bitmap", bitmap);
}

}  // namespace mm
