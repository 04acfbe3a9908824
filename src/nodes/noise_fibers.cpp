// Library fibre generators: fur 1-4, fibers 1-2 and wood fibers 1-2. Each is a field of thin
// straight strands rooted in the cells of a periodic lattice (a few per cell, jittered), with a
// direction (a main angle plus a random spread), a length, a width, a brightness and a fade
// from root to tip; strands combine by max. Cells wrap, so every field tiles.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/lib_common.h"

namespace mm {
namespace {

using lib::clamp01;

struct FiberStyle {
  int nx = 32, ny = 32;     // lattice
  int per_cell = 2;         // strands rooted in each cell
  float length = 1.5f;      // strand length, cells
  float length_var = 0.5f;  // random shortening (fraction)
  float width = 0.08f;      // strand half width, cells
  float angle = 0.25f;      // main direction, turns (0: to the right, 0.25: up)
  float spread = 0.5f;      // random deviation, +- turns
  float lum_var = 0.6f;     // random dimming (fraction)
  float taper = 1.f;        // 1: fades from root to tip, 0: uniform
  uint64_t salt = 0;
};

struct Strand {
  float x0, y0;  // root, cells from the cell corner
  float dx, dy;  // unit direction (y down, in cell units)
  float len, lum;
};

void fiber_field(NodeContext& c, const FiberStyle& st) {
  const int nx = st.nx, ny = st.ny, k = st.per_cell;
  const uint64_t s = lib::stream(c.seed, 401 + st.salt * 16);
  std::vector<Strand> strands(static_cast<size_t>(nx) * ny * k);
  parallel_rows(c.pool, ny, [&](int j0, int j1) {
    for (int j = j0; j < j1; ++j)
      for (int i = 0; i < nx; ++i)
        for (int q = 0; q < k; ++q) {
          // One independent stream per strand slot (q) of the cell.
          const uint64_t sq = hash_u64(s, static_cast<uint64_t>(q));
          Strand& d = strands[(static_cast<size_t>(j) * nx + i) * k + q];
          d.x0 = lib::rnd(sq ^ 1, i, j);
          d.y0 = lib::rnd(sq ^ 2, i, j);
          const float a = lib::kTau * (st.angle + st.spread * (2.f * lib::rnd(sq ^ 3, i, j) - 1.f));
          d.dx = std::cos(a);
          d.dy = -std::sin(a);  // angles counter-clockwise with y up
          d.len = st.length * (1.f - st.length_var * lib::rnd(sq ^ 4, i, j));
          d.lum = 1.f - st.lum_var * lib::rnd(sq ^ 5, i, j);
        }
  });
  const float reach = st.length + st.width + 1.f;
  const float inv_w = 1.f / st.width;
  lib::generate(c, [&](float u, float v) {
    float best = 0.f;
    lib::for_cells(u, v, nx, ny, reach, [&](int i, int j, float lx, float ly) {
      const Strand* d = &strands[(static_cast<size_t>(j) * nx + i) * k];
      for (int q = 0; q < k; ++q, ++d) {
        const float px = lx - d->x0, py = ly - d->y0;
        const float t = std::clamp(px * d->dx + py * d->dy, 0.f, d->len);  // along the strand
        const float ex = px - t * d->dx, ey = py - t * d->dy;
        const float across = 1.f - std::sqrt(ex * ex + ey * ey) * inv_w;
        if (across <= 0.f) continue;
        const float fade = 1.f - st.taper * t / std::max(d->len, 1e-6f);
        best = std::max(best, across * fade * d->lum);
      }
    });
    return clamp01(best);
  });
}

// Fur 1: dense short strands in every direction (tangled fur).
void fur_1(NodeContext& c) {
  FiberStyle s;
  s.spread = 0.5f;
  s.salt = 1;
  fiber_field(c, s);
}

// Fur 2: dense short strands combed downward (spread +- 0.06 turn).
void fur_2(NodeContext& c) {
  FiberStyle s;
  s.angle = -0.25f;
  s.spread = 0.06f;
  s.length = 2.f;
  s.salt = 2;
  fiber_field(c, s);
}

// Fur 3: longer, thinner strands, mostly diagonal, three per cell.
void fur_3(NodeContext& c) {
  FiberStyle s;
  s.nx = s.ny = 24;
  s.per_cell = 3;
  s.angle = 0.125f;
  s.spread = 0.1f;
  s.length = 3.f;
  s.width = 0.06f;
  s.salt = 3;
  fiber_field(c, s);
}

// Fur 4: short, thick tufts in every direction, not tapered.
void fur_4(NodeContext& c) {
  FiberStyle s;
  s.nx = s.ny = 16;
  s.per_cell = 3;
  s.length = 1.f;
  s.width = 0.15f;
  s.taper = 0.3f;
  s.salt = 4;
  fiber_field(c, s);
}

// Fibers 1: sparse long thin fibres in random directions (paper, felt).
void fibers_1(NodeContext& c) {
  FiberStyle s;
  s.nx = s.ny = 8;
  s.per_cell = 3;
  s.length = 2.5f;
  s.length_var = 0.4f;
  s.width = 0.03f;
  s.taper = 0.f;
  s.lum_var = 0.5f;
  s.salt = 5;
  fiber_field(c, s);
}

// Fibers 2: dense long fibres, mostly horizontal.
void fibers_2(NodeContext& c) {
  FiberStyle s;
  s.nx = s.ny = 16;
  s.per_cell = 3;
  s.angle = 0.f;
  s.spread = 0.04f;
  s.length = 4.f;
  s.width = 0.05f;
  s.taper = 0.f;
  s.salt = 6;
  fiber_field(c, s);
}

// Wood fibers 1: long vertical streaks of varying brightness (wood grain detail).
void wood_fibers_1(NodeContext& c) {
  FiberStyle s;
  s.nx = 48;
  s.ny = 12;
  s.per_cell = 2;
  s.spread = 0.01f;
  s.length = 2.5f;
  s.width = 0.25f;
  s.taper = 0.2f;
  s.lum_var = 0.8f;
  s.salt = 7;
  fiber_field(c, s);
}

// Wood fibers 2: finer and denser vertical streaks.
void wood_fibers_2(NodeContext& c) {
  FiberStyle s;
  s.nx = 96;
  s.ny = 16;
  s.per_cell = 2;
  s.spread = 0.005f;
  s.length = 3.f;
  s.width = 0.3f;
  s.taper = 0.1f;
  s.lum_var = 0.7f;
  s.salt = 8;
  fiber_field(c, s);
}

}  // namespace

void register_noise_fibers_nodes(NodeRegistry& r) {
  r.add("fur_1", fur_1);
  r.add("fur_2", fur_2);
  r.add("fur_3", fur_3);
  r.add("fur_4", fur_4);
  r.add("fibers_1", fibers_1);
  r.add("fibers_2", fibers_2);
  r.add("wood_fibers_1", wood_fibers_1);
  r.add("wood_fibers_2", wood_fibers_2);
}

}  // namespace mm
