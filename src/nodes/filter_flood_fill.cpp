// Flood Fill and the nodes that read its map. Flood Fill labels the connected white cells of a
// tile pattern (4-connected, wrapping across the borders) and encodes, per pixel, its position
// inside the cell's bounding box (R, G in [0, 1]) and the box size in UV (B, A); background
// pixels are 0. The "to_*" nodes recover each cell's box from that map (origin = uv - BA x RG)
// and map the cell to a value: random gray or colour keyed by the box centre, the centre
// position, the box size, or a gradient across the box.
#include <cmath>
#include <deque>

#include "core/hash.h"
#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/filter_common.h"

namespace mm {
namespace {

void flood_fill(NodeContext& c) {
  Image zero;
  const Image& in = libf::input_or_black(c, 0, zero, 1);
  const int w = c.width, h = c.height;
  const size_t n = static_cast<size_t>(w) * h;
  std::vector<int32_t> label(n, -1);
  std::vector<int32_t> ux(n), uy(n);  // unwrapped coordinates within the cell's flood
  struct Box {
    int x0, y0, x1, y1;
  };
  std::vector<Box> boxes;
  std::deque<size_t> queue;
  // Sequential flood from each unlabelled cell pixel in row order: deterministic labels.
  for (size_t s = 0; s < n; ++s) {
    if (label[s] >= 0 || !(in.data()[s] >= 0.5f)) continue;
    const int id = static_cast<int>(boxes.size());
    Box b{static_cast<int>(s % w), static_cast<int>(s / w), static_cast<int>(s % w),
          static_cast<int>(s / w)};
    label[s] = id;
    ux[s] = b.x0;
    uy[s] = b.y0;
    queue.push_back(s);
    while (!queue.empty()) {
      const size_t p = queue.front();
      queue.pop_front();
      const int px = static_cast<int>(p % w), py = static_cast<int>(p / w);
      static constexpr int kDx[4] = {1, -1, 0, 0}, kDy[4] = {0, 0, 1, -1};
      for (int k = 0; k < 4; ++k) {
        const int qx = wrap_index(px + kDx[k], w), qy = wrap_index(py + kDy[k], h);
        const size_t q = static_cast<size_t>(qy) * w + qx;
        if (label[q] >= 0 || !(in.data()[q] >= 0.5f)) continue;
        label[q] = id;
        ux[q] = ux[p] + kDx[k];
        uy[q] = uy[p] + kDy[k];
        b.x0 = std::min(b.x0, ux[q]);
        b.x1 = std::max(b.x1, ux[q]);
        b.y0 = std::min(b.y0, uy[q]);
        b.y1 = std::max(b.y1, uy[q]);
        queue.push_back(q);
      }
    }
    // A cell that wraps all the way round spans the whole axis.
    if (b.x1 - b.x0 + 1 > w) b.x1 = b.x0 + w - 1;
    if (b.y1 - b.y0 + 1 > h) b.y1 = b.y0 + h - 1;
    boxes.push_back(b);
  }
  Image& out = c.new_output(0);
  Image& ref = c.new_output(1);
  for (size_t p = 0; p < n; ++p) {
    if (label[p] < 0) continue;
    const Box& b = boxes[label[p]];
    const float bw = static_cast<float>(b.x1 - b.x0 + 1), bh = static_cast<float>(b.y1 - b.y0 + 1);
    float* o = out.data() + 4 * p;
    o[0] = (static_cast<float>(ux[p] - b.x0) + 0.5f) / bw;
    o[1] = (static_cast<float>(uy[p] - b.y0) + 0.5f) / bh;
    o[2] = bw / static_cast<float>(w);
    o[3] = bh / static_cast<float>(h);
    // Reference map: the cell's box centre in UV (wrapped) and full coverage.
    float* r = ref.data() + 4 * p;
    r[0] = libf::clamp01(std::fmod((b.x0 + 0.5f * bw) / w + 1.f, 1.f));
    r[1] = libf::clamp01(std::fmod((b.y0 + 0.5f * bh) / h + 1.f, 1.f));
    r[2] = 0.f;
    r[3] = 1.f;
  }
}

// One cell as read back from a flood-fill map pixel.
struct Cell {
  bool inside;
  float cu, cv;  // box centre in UV, wrapped to [0, 1)
  float bw, bh;  // box size in UV
  float ru, rv;  // position inside the box
  uint64_t key;  // identifies the cell: its centre on the half-pixel grid
};
Cell read_cell(const float* p, int x, int y, int w, int h) {
  Cell c{};
  c.bw = p[2];
  c.bh = p[3];
  c.inside = c.bw > 0.f && c.bh > 0.f;
  if (!c.inside) return c;
  c.ru = p[0];
  c.rv = p[1];
  const float u = (x + 0.5f) / w, v = (y + 0.5f) / h;
  const float ou = u - c.bw * c.ru, ov = v - c.bh * c.rv;
  c.cu = ou + 0.5f * c.bw;
  c.cv = ov + 0.5f * c.bh;
  c.cu -= std::floor(c.cu);
  c.cv -= std::floor(c.cv);
  // Centres are whole or half pixels: round on the half-pixel grid, wrapped.
  const int64_t kx = static_cast<int64_t>(std::lround(c.cu * 2.0 * w)) % (2 * w);
  const int64_t ky = static_cast<int64_t>(std::lround(c.cv * 2.0 * h)) % (2 * h);
  c.key = (static_cast<uint64_t>(ky) << 32) | static_cast<uint64_t>(kx);
  return c;
}

template <class Fn>
void per_cell(NodeContext& c, Fn&& fn) {
  Image zero;
  const Image& in = libf::input_or_black(c, 0, zero, 4);
  Image& out = c.new_output(0);
  const int w = c.width, h = c.height, ch = out.channels();
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < w; ++x) {
        const Cell cell = read_cell(in.at(x, y), x, y, w, h);
        if (cell.inside)
          fn(cell, out.at(x, y));
        else if (ch == 4)
          out.at(x, y)[3] = 1.f;
      }
  });
}

uint64_t cell_stream(const NodeContext& c, uint64_t salt) {
  return hash_u64(0x666c6f6f64ULL ^ c.seed, salt);
}

void to_random_grayscale(NodeContext& c) {
  const uint64_t s = cell_stream(c, 1);
  per_cell(c, [&](const Cell& cell, float* o) { o[0] = hash_float(s, cell.key); });
}

void to_random_color(NodeContext& c) {
  const uint64_t s[3] = {cell_stream(c, 2), cell_stream(c, 3), cell_stream(c, 4)};
  per_cell(c, [&](const Cell& cell, float* o) {
    for (int k = 0; k < 3; ++k) o[k] = hash_float(s[k], cell.key);
    o[3] = 1.f;
  });
}

void to_position(NodeContext& c) {
  per_cell(c, [&](const Cell& cell, float* o) {
    o[0] = cell.cu;
    o[1] = cell.cv;
    o[2] = 0.f;
    o[3] = 1.f;
  });
}

void to_bbox_size(NodeContext& c) {
  const int mode = c.i("output_mode");
  if (mode < 0 || mode > 2) c.fail("params.output_mode", "output_mode must be max, x or y");
  per_cell(c, [&](const Cell& cell, float* o) {
    o[0] = mode == 0 ? std::max(cell.bw, cell.bh) : (mode == 1 ? cell.bw : cell.bh);
  });
}

// A linear ramp across each cell's box, black to white along angle + angle_variation x a
// random turn per cell, spanning the box exactly.
void to_gradient(NodeContext& c) {
  const float angle = libf::finite_param(c, "angle");
  const float var = libf::finite_param(c, "angle_variation");
  const uint64_t s = cell_stream(c, 5);
  per_cell(c, [&](const Cell& cell, float* o) {
    const float a = 2.f * libf::kPi * (angle + var * hash_float(s, cell.key));
    const float ca = std::cos(a), sa = std::sin(a);
    const float span = std::abs(ca) + std::abs(sa);
    o[0] = libf::clamp01(0.5f + ((cell.ru - 0.5f) * ca - (cell.rv - 0.5f) * sa) / span);
  });
}

}  // namespace

void register_filter_flood_fill_nodes(NodeRegistry& r) {
  r.add("flood_fill", flood_fill);
  r.add("flood_fill_to_random_grayscale", to_random_grayscale);
  r.add("flood_fill_to_random_color", to_random_color);
  r.add("flood_fill_to_position", to_position);
  r.add("flood_fill_to_bbox_size", to_bbox_size);
  r.add("flood_fill_to_gradient_2", to_gradient);
}

}  // namespace mm
