// Library cellular noises: cells_1 and crystal_1. Our own Worley-type constructions: one
// feature point per lattice cell, distances to the nearest two points (F1, F2), on a lattice
// with an integer period so the result tiles.
#include <cmath>

#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/lib_common.h"

namespace mm {
namespace {

using lib::kTau;

enum class Metric { Euclidean, Octagonal };

// Nearest and second-nearest feature distances (in cell units) at UV (u, v). A cell's point
// sits inside a disc of radius 0.45 around the cell centre, at a random angle turned by
// `disorder` turns, so animating disorder moves the points on closed loops.
struct Worley {
  int n = 4;
  uint64_t s_angle = 0, s_radius = 0;
  float disorder = 0.f;
  Metric metric = Metric::Euclidean;

  void eval(float u, float v, float& f1, float& f2) const {
    f1 = f2 = 1e9f;
    lib::for_cells(u, v, n, n, 1.5f, [&](int i, int j, float lx, float ly) {
      const float a = kTau * (lib::rnd(s_angle, i, j) + disorder);
      const float rho = 0.45f * std::sqrt(lib::rnd(s_radius, i, j));
      const float dx = lx - 0.5f - rho * std::cos(a), dy = ly - 0.5f - rho * std::sin(a);
      float d;
      if (metric == Metric::Euclidean) {
        d = std::sqrt(dx * dx + dy * dy);
      } else {
        // Regular octagon: the max of the square and the 45-degree square norms.
        const float ax = std::abs(dx), ay = std::abs(dy);
        d = std::max(std::max(ax, ay), (ax + ay) * 0.70710678f);
      }
      if (d < f1) {
        f2 = f1;
        f1 = d;
      } else if (d < f2) {
        f2 = d;
      }
    });
  }
};

// Cells 1: walled cells, bright inside and falling to dark walls where two cells meet
// (F2 - F1 is 0 on a wall and grows towards the feature point).
void cells_1(NodeContext& c) {
  Worley w;
  w.n = lib::grid_param(c, "scale", 1, 256);
  w.disorder = c.f("disorder");
  w.s_angle = lib::stream(c.seed, 31);
  w.s_radius = lib::stream(c.seed, 32);
  lib::generate(c, [&](float u, float v) {
    float f1, f2;
    w.eval(u, v, f1, f2);
    return lib::clamp01(std::sqrt(lib::clamp01((f2 - f1) * 1.6f)));
  });
}

// Crystal 1: Worley F1 under an octagonal metric, bright at the feature points and falling off
// in angular facets towards the cell borders.
void crystal_1(NodeContext& c) {
  Worley w;
  w.n = lib::grid_param(c, "scale", 1, 256);
  w.disorder = c.f("disorder");
  w.metric = Metric::Octagonal;
  w.s_angle = lib::stream(c.seed, 41);
  w.s_radius = lib::stream(c.seed, 42);
  lib::generate(c, [&](float u, float v) {
    float f1, f2;
    w.eval(u, v, f1, f2);
    return lib::clamp01(1.f - f1 / std::max(f2, 1e-6f));
  });
}

}  // namespace

void register_noise_cells_nodes(NodeRegistry& r) {
  r.add("cells_1", cells_1);
  r.add("crystal_1", crystal_1);
}

}  // namespace mm
