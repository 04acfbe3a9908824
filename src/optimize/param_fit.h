#pragma once
// Parameter optimization of a graph against a target image (`multimat optimize`, the
// post-optimization of inverse generation; docs/inverse.md). The graph's capture render
// (render/pbr.h, Scene::Capture) is compared with the target by the texture distance
// (eval/texture_distance.h). Continuous parameters (floats, vector and colour components,
// exposed parameters) are fitted derivative-free (NLopt's BOBYQA on the catalog's ranges, scaled
// to [0, 1]); integers, enums, booleans and random seeds by a discrete search the caller can
// switch off. A resolution schedule (64, 128, 256 px by default) starts coarse and refines; one
// engine serves every evaluation, so a step re-executes only what depends on the parameter
// changed. Deterministic for a seed, bounded by a time limit.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "catalog/catalog.h"
#include "core/image.h"
#include "engine/engine.h"
#include "graph/graph.h"

namespace mm {

// One dimension of the search: a component of a node parameter or of an exposed parameter.
struct FitDimension {
  std::string node;  // empty: an exposed parameter of the graph
  std::string name;  // parameter identifier
  int component = 0;
  double lo = 0, hi = 1;  // bounds, in the parameter's units
  enum class Kind { Continuous, Integer, Choice, Seed } kind = Kind::Continuous;
  std::vector<int> choices;   // Choice: the stored values (enums, booleans)
  std::string label() const;  // "node.param[1]" or "param"
};

struct OptimizeProgress {
  int stage = 0, stages = 0;
  int size = 0;
  int evaluations = 0;
  double best = 0;
  double seconds = 0, time_limit = 0;
};

struct OptimizeOptions {
  double time_limit = 60;   // seconds, over every stage
  int max_evaluations = 0;  // over every stage; 0: the time limit alone bounds it
                            // (a bound on evaluations makes the result reproducible)
  std::vector<int> sizes = {64, 128, 256};
  bool discrete = true;  // integers, enums, booleans and seeds too
  // Only these dimensions (labels "node.param" or an exposed parameter's id; empty: chosen by
  // sensitivity, the `max_dimensions` that move the distance most).
  std::vector<std::string> only;
  int max_dimensions = 24;
  uint64_t seed = 0;  // the seeds tried by the discrete search
  ThreadPool* pool = nullptr;
  std::function<void(const OptimizeProgress&)> progress;
};

struct OptimizeStage {
  int size = 0;
  int evaluations = 0;
  double before = 0, after = 0;
};

struct OptimizeResult {
  Graph graph;                           // the best graph found
  std::map<std::string, Value> exposed;  // exposed parameter values of the best (when fitted)
  double before = 0, after = 0;          // distance at the last stage's size
  int evaluations = 0;
  double seconds = 0;
  std::vector<OptimizeStage> stages;
  std::vector<FitDimension> dimensions;  // what was fitted
  std::vector<std::string> changes;      // "node.param: old -> new", in dimension order
};

// The best graph with the fitted exposed values as its parameters' defaults: the graph that has
// the look found when saved and evaluated on its own.
Graph fitted_graph(const OptimizeResult& r);

// The dimensions a graph offers: every constant numeric parameter of its nodes (common ones
// aside, random seeds as Seed dimensions) and its numeric exposed parameters, with the catalog's
// ranges (soft range, else hard range, else around the value; always containing the value).
std::vector<FitDimension> fit_dimensions(const Graph& g, const Catalog& cat);

// Optimizes `g` towards `target` (a display image, any size). `base` gives the functions,
// resource loader, seed and exposed values of the graph's evaluation (its size is set per
// stage). Throws UserError when the graph has no output the capture render can use, or
// nothing to fit.
OptimizeResult optimize_graph(const Graph& g, const Image& target, const EvalOptions& base,
                              const OptimizeOptions& options,
                              const Catalog& cat = Catalog::builtin());

// `g` with every continuous node parameter moved by up to `amount` of its range (uniformly, from
// a hash of the seed and the dimension; clamped to the range): the starting points of the
// held-out recovery table (docs/inverse.md). `changes` gets "node.param[k]: old -> new".
Graph perturbed_graph(const Graph& g, uint64_t seed, double amount,
                      const Catalog& cat = Catalog::builtin(),
                      std::vector<std::string>* changes = nullptr);

// The capture render of an evaluated graph at `size` (its outputs by usage, then by name).
// Throws UserError when no output gives a map.
Image capture_render(const Graph& g, const EvalResult& r, int size, ThreadPool* pool = nullptr);

}  // namespace mm
