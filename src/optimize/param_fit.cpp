#include "optimize/param_fit.h"

#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>

#include "core/diagnostic.h"
#include "core/hash.h"
#include "eval/texture_distance.h"
#include "render/pbr.h"

namespace mm {

namespace {

using Clock = std::chrono::steady_clock;

// What an evaluation that fails costs: worse than any distance.
constexpr double kFailed = 1e3;

double get_component(const Value& v, int k) {
  if (const bool* b = std::get_if<bool>(&v)) return *b ? 1.0 : 0.0;
  return component(v, k);
}

// `v` with component k set to x (rounded for integer types), keeping the type.
Value with_component(const Value& v, int k, double x) {
  const ValueType t = type_of(v);
  if (t == ValueType::Bool) return Value{x >= 0.5};
  const int n = component_count(t);
  if (is_int_type(t)) {
    Int4 out{};
    for (int i = 0; i < n; ++i)
      out[i] = static_cast<int32_t>(std::lround(i == k ? x : component(v, i)));
    return n == 1 ? Value{out[0]} : convert_value(out, t).value_or(v);
  }
  Float4 out{};
  for (int i = 0; i < n; ++i) out[i] = static_cast<float>(i == k ? x : component(v, i));
  return n == 1 ? Value{out[0]} : convert_value(out, t).value_or(v);
}

bool is_color_alpha(const ParamDef& pd, int k) {
  // The alpha of a colour parameter: not a look a photograph shows.
  return pd.type == ValueType::Float4 && k == 3 && pd.max && *pd.max <= 1.0;
}

std::pair<double, double> bounds_of(const ParamDef* pd, double value, bool integer) {
  double lo, hi;
  if (pd && pd->min && pd->max) {
    lo = *pd->min;
    hi = *pd->max;
  } else if (pd && pd->hard_min && pd->hard_max) {
    lo = *pd->hard_min;
    hi = *pd->hard_max;
  } else {
    const double span = std::max(1.0, std::abs(value));
    lo = value - span;
    hi = value + span;
    if (pd && pd->hard_min) lo = std::max(lo, *pd->hard_min);
    if (pd && pd->hard_max) hi = std::min(hi, *pd->hard_max);
  }
  lo = std::min(lo, value);
  hi = std::max(hi, value);
  if (integer) {
    lo = std::floor(lo);
    hi = std::ceil(hi);
  }
  if (hi <= lo) hi = lo + (integer ? 1 : 1e-3);
  return {lo, hi};
}

}  // namespace

std::string FitDimension::label() const {
  std::string s = node.empty() ? name : node + "." + name;
  return kind == Kind::Continuous || kind == Kind::Integer
             ? s + "[" + std::to_string(component) + "]"
             : s;
}

std::vector<FitDimension> fit_dimensions(const Graph& g, const Catalog& cat) {
  std::vector<FitDimension> out;
  for (const Node& n : g.nodes) {
    const NodeDef* def = node_def(n, cat);
    if (!def || n.custom_def || def->kind == NodeKind::Output || def->kind == NodeKind::Input)
      continue;
    for (const ParamDef& pd : def->params) {
      const auto it = n.params.find(pd.name);
      if (it != n.params.end() && (it->second.function || it->second.inherit)) continue;
      const Value& v = it != n.params.end() ? it->second.value : pd.default_value;
      if (pd.common) {
        if (pd.name == "randomseed" && type_of(v) == ValueType::Int) {
          FitDimension d;
          d.node = n.id;
          d.name = pd.name;
          d.kind = FitDimension::Kind::Seed;
          d.lo = 0;
          d.hi = 1 << 30;
          out.push_back(d);
        }
        continue;
      }
      const ValueType t = type_of(v);
      if (pd.is_enum()) {
        FitDimension d;
        d.node = n.id;
        d.name = pd.name;
        d.kind = FitDimension::Kind::Choice;
        for (const auto& label : pd.enum_labels)
          if (auto sv = pd.enum_value(label)) d.choices.push_back(*sv);
        if (d.choices.size() > 1) out.push_back(d);
        continue;
      }
      if (t == ValueType::Bool) {
        FitDimension d;
        d.node = n.id;
        d.name = pd.name;
        d.kind = FitDimension::Kind::Choice;
        d.choices = {0, 1};
        out.push_back(d);
        continue;
      }
      const int count = component_count(t);
      if (count == 0) continue;
      for (int k = 0; k < count; ++k) {
        if (is_color_alpha(pd, k)) continue;
        FitDimension d;
        d.node = n.id;
        d.name = pd.name;
        d.component = k;
        d.kind = is_int_type(t) ? FitDimension::Kind::Integer : FitDimension::Kind::Continuous;
        std::tie(d.lo, d.hi) = bounds_of(&pd, component(v, k), is_int_type(t));
        out.push_back(d);
      }
    }
  }
  for (const GraphParam& p : g.params) {
    const int count = component_count(p.type);
    if (count == 0 || p.type == ValueType::Bool) continue;
    for (int k = 0; k < count; ++k) {
      FitDimension d;
      d.name = p.id;
      d.component = k;
      d.kind = is_int_type(p.type) ? FitDimension::Kind::Integer : FitDimension::Kind::Continuous;
      ParamDef shape;
      shape.type = p.type;
      shape.min = p.min;
      shape.max = p.max;
      std::tie(d.lo, d.hi) = bounds_of(p.min && p.max ? &shape : nullptr,
                                       component(p.default_value, k), is_int_type(p.type));
      if (p.type == ValueType::Float4 && k == 3 && p.max && *p.max <= 1.0) continue;
      out.push_back(d);
    }
  }
  return out;
}

Graph fitted_graph(const OptimizeResult& r) {
  Graph g = r.graph;
  for (auto& p : g.params)
    if (auto it = r.exposed.find(p.id); it != r.exposed.end()) p.default_value = it->second;
  return g;
}

Image capture_render(const Graph& g, const EvalResult& r, int size, ThreadPool* pool) {
  const MaterialMaps maps = maps_from_outputs(g, r);
  if (!maps.base_color && !maps.normal && !maps.roughness && !maps.metallic && !maps.height)
    throw UserError("", "",
                    "graph '" + g.name +
                        "' has no output a material render can use (baseColor, normal, "
                        "roughness, metallic, height, by usage or by name)");
  RenderOptions ro;
  ro.scene = Scene::Capture;
  ro.size = size;
  ro.supersample = 1;
  ro.pool = pool;
  return render_material(maps, ro);
}

namespace {

// The state of one optimization: the working graph, the engine, the dimensions and the best.
struct Fit {
  const Catalog& cat;
  const Image& target_image;
  EvalOptions eo;
  OptimizeOptions o;
  Engine engine;
  Graph work;
  std::map<std::string, Value> exposed;  // fitted exposed values
  std::vector<FitDimension> dims;
  std::vector<double> x;       // current values, in parameter units, per dimension
  std::vector<double> best_x;  // best at the current stage
  double best = kFailed;
  int size = 64;
  TextureTarget target;
  int evaluations = 0;
  Clock::time_point start = Clock::now(), deadline;
  int stage = 0;
  int max_evaluations = 0;  // 0: no bound

  Fit(const Catalog& c, const Graph& g, const Image& t, const EvalOptions& base,
      const OptimizeOptions& opts)
      : cat(c), target_image(t), eo(base), o(opts), engine(c), work(g) {}

  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start).count(); }
  bool out_of_time() const {
    return Clock::now() >= deadline || (max_evaluations > 0 && evaluations >= max_evaluations);
  }

  Value current(const FitDimension& d) const {
    if (d.node.empty()) {
      if (auto it = exposed.find(d.name); it != exposed.end()) return it->second;
      return work.find_param(d.name)->default_value;
    }
    const Node* n = work.find(d.node);
    const NodeDef* def = node_def(*n, cat);
    return *param_value(*n, *def, d.name);
  }

  void apply(const FitDimension& d, double v) {
    if (d.node.empty()) {
      exposed[d.name] = with_component(current(d), d.component, v);
      eo.params[d.name] = exposed[d.name];
      return;
    }
    // The value before the parameter is set (an unset one reads its catalog default).
    const Value cur = current(d);
    Node* n = nullptr;
    for (Node& m : work.nodes)
      if (m.id == d.node) n = &m;
    Param& p = n->params[d.name];
    if (d.kind == FitDimension::Kind::Choice || d.kind == FitDimension::Kind::Seed)
      p.value = type_of(cur) == ValueType::Bool ? Value{v >= 0.5}
                                                : Value{static_cast<int32_t>(std::lround(v))};
    else
      p.value = with_component(cur, d.component, v);
  }

  double read(const FitDimension& d) const { return get_component(current(d), d.component); }

  // The distance of the working graph at the current size.
  double measure() {
    ++evaluations;
    EvalResult r = engine.evaluate(work, eo);
    double dist = kFailed;
    if (r.ok()) {
      try {
        const Image cap = capture_render(work, r, size, eo.pool);
        dist = texture_distance(target, texture_features(cap, size)).total;
      } catch (const UserError&) {
        dist = kFailed;
      }
    }
    if (o.progress) {
      OptimizeProgress p;
      p.stage = stage;
      p.stages = static_cast<int>(o.sizes.size());
      p.size = size;
      p.evaluations = evaluations;
      p.best = std::min(best, dist);
      p.seconds = elapsed();
      p.time_limit = o.time_limit;
      o.progress(p);
    }
    return dist;
  }

  double evaluate_at(const std::vector<double>& values) {
    for (size_t i = 0; i < dims.size(); ++i) apply(dims[i], values[i]);
    const double d = measure();
    if (d < best) {
      best = d;
      best_x = values;
    }
    return d;
  }

  void set_stage_size(int s) {
    size = s;
    int log2 = 0;
    while ((1 << log2) < s) ++log2;
    eo.size_log2 = Int2{log2, log2};
    target = texture_target(target_image, s);
  }
};

struct NloptContext {
  Fit* fit;
  const std::vector<int>* continuous;
  nlopt_opt opt;
};

double nlopt_objective(unsigned n, const double* u, double* grad, void* data) {
  (void)grad;
  auto* ctx = static_cast<NloptContext*>(data);
  Fit& f = *ctx->fit;
  if (f.out_of_time()) {
    nlopt_force_stop(ctx->opt);
    return f.best;
  }
  std::vector<double> values = f.best_x;
  for (unsigned i = 0; i < n; ++i) {
    const FitDimension& d = f.dims[(*ctx->continuous)[i]];
    values[(*ctx->continuous)[i]] = d.lo + u[i] * (d.hi - d.lo);
  }
  return f.evaluate_at(values);
}

// The continuous dimensions: BOBYQA in [0, 1] per dimension, from the current best, for
// `share` of the stage's time left.
void continuous_pass(Fit& f, const std::vector<int>& continuous, double share) {
  if (continuous.empty() || f.out_of_time()) return;
  const unsigned n = static_cast<unsigned>(continuous.size());
  nlopt_opt opt = nlopt_create(NLOPT_LN_BOBYQA, n);
  std::vector<double> lb(n, 0.0), ub(n, 1.0), u(n), step(n, 0.08);
  for (unsigned i = 0; i < n; ++i) {
    const FitDimension& d = f.dims[continuous[i]];
    u[i] = std::clamp((f.x[continuous[i]] - d.lo) / (d.hi - d.lo), 0.0, 1.0);
  }
  nlopt_set_lower_bounds(opt, lb.data());
  nlopt_set_upper_bounds(opt, ub.data());
  nlopt_set_initial_step(opt, step.data());
  NloptContext ctx{&f, &continuous, opt};
  nlopt_set_min_objective(opt, nlopt_objective, &ctx);
  nlopt_set_xtol_rel(opt, 1e-3);
  const double seconds = std::chrono::duration<double>(f.deadline - Clock::now()).count();
  nlopt_set_maxtime(opt, std::max(0.01, seconds * share));
  double minf = 0;
  nlopt_optimize(opt, u.data(), &minf);  // the best point is tracked by the objective
  nlopt_destroy(opt);
  f.x = f.best_x;
}

// The discrete dimensions, one after the other: every other choice, four new seeds, or steps
// of one and of an eighth of the range for integers, as long as a step improves.
void discrete_pass(Fit& f, const std::vector<int>& discrete, uint64_t seed, int pass) {
  for (int i : discrete) {
    const FitDimension& d = f.dims[i];
    for (int walk = 0; walk < 16 && !f.out_of_time(); ++walk) {
      std::vector<double> candidates;
      if (d.kind == FitDimension::Kind::Choice) {
        for (int c : d.choices)
          if (c != std::lround(f.x[i]) && candidates.size() < 12) candidates.push_back(c);
      } else if (d.kind == FitDimension::Kind::Seed) {
        for (int k = 0; k < 4; ++k)
          candidates.push_back(static_cast<double>(
              Hasher(seed).add_u64(i).add_u64(k + 1).add_u64(pass).add_u64(walk).value() %
              (1u << 30)));
      } else {
        const double big = std::max(1.0, std::round((d.hi - d.lo) / 8));
        for (double delta : {-big, -1.0, 1.0, big}) {
          const double v = f.x[i] + delta;
          if (v >= d.lo && v <= d.hi) candidates.push_back(v);
        }
      }
      const double before = f.best;
      for (double c : candidates) {
        if (f.out_of_time()) break;
        std::vector<double> probe = f.x;
        probe[i] = c;
        f.evaluate_at(probe);
      }
      f.x = f.best_x;
      // Choices and seeds were all tried; integers walk on while they improve.
      if (d.kind != FitDimension::Kind::Integer || f.best >= before) break;
    }
  }
}

}  // namespace

OptimizeResult optimize_graph(const Graph& g, const Image& target, const EvalOptions& base,
                              const OptimizeOptions& options, const Catalog& cat) {
  if (target.empty()) throw UserError("", "--target", "the target image is empty");
  if (options.sizes.empty()) throw UserError("", "", "no optimization sizes");
  Fit f(cat, g, target, base, options);
  f.max_evaluations = options.max_evaluations;
  f.deadline = f.start + std::chrono::milliseconds(static_cast<int64_t>(options.time_limit * 1000));

  // The dimensions: those asked for, or every one the graph offers (screened below).
  std::vector<FitDimension> all = fit_dimensions(g, cat);
  if (!options.only.empty()) {
    std::vector<FitDimension> chosen;
    for (const auto& d : all) {
      const std::string name = d.node.empty() ? d.name : d.node + "." + d.name;
      if (std::find(options.only.begin(), options.only.end(), name) != options.only.end() ||
          std::find(options.only.begin(), options.only.end(), d.label()) != options.only.end())
        chosen.push_back(d);
    }
    for (const auto& want : options.only) {
      bool found = false;
      for (const auto& d : chosen)
        found |= want == d.label() || want == (d.node.empty() ? d.name : d.node + "." + d.name);
      if (!found)
        throw UserError("", "--params",
                        "'" + want +
                            "' is not a parameter the graph lets optimize (node.param "
                            "of a constant numeric parameter, or an exposed parameter)");
    }
    all = std::move(chosen);
  }
  if (!options.discrete)
    all.erase(std::remove_if(
                  all.begin(), all.end(),
                  [](const FitDimension& d) { return d.kind != FitDimension::Kind::Continuous; }),
              all.end());
  if (all.empty()) throw UserError("", "", "graph '" + g.name + "' has no parameter to optimize");
  f.dims = all;
  f.x.resize(f.dims.size());
  for (size_t i = 0; i < f.dims.size(); ++i) f.x[i] = f.read(f.dims[i]);
  const std::vector<double> original = f.x;

  OptimizeResult result;
  const int stages = static_cast<int>(options.sizes.size());
  std::vector<int> continuous, discrete;
  for (int s = 0; s < stages; ++s) {
    f.stage = s;
    f.set_stage_size(options.sizes[s]);
    // Each stage gets its share of what is left (the last the rest).
    const double left = options.time_limit - f.elapsed();
    const auto stage_deadline =
        Clock::now() + std::chrono::milliseconds(static_cast<int64_t>(std::max(0.0, left) * 1000 /
                                                                      std::max(1, stages - s)));
    f.deadline =
        s + 1 == stages
            ? f.start + std::chrono::milliseconds(static_cast<int64_t>(options.time_limit * 1000))
            : stage_deadline;
    OptimizeStage st;
    st.size = f.size;
    const int evals_before = f.evaluations;
    f.best = kFailed;
    f.best_x = f.x;
    st.before = f.evaluate_at(f.x);
    if (st.before >= kFailed)
      throw UserError(
          "", "", "graph '" + g.name + "' does not evaluate at " + std::to_string(f.size) + " px");
    if (s == 0) {
      // Sensitivity: one probe per dimension; the strongest are fitted.
      std::vector<std::pair<double, int>> effect;
      for (size_t i = 0; i < f.dims.size() && !f.out_of_time(); ++i) {
        const FitDimension& d = f.dims[i];
        std::vector<double> probe = f.x;
        if (d.kind == FitDimension::Kind::Choice) {
          const int cur = static_cast<int>(std::lround(f.x[i]));
          probe[i] = d.choices[0] == cur && d.choices.size() > 1 ? d.choices[1] : d.choices[0];
        } else if (d.kind == FitDimension::Kind::Seed) {
          probe[i] = static_cast<double>(Hasher(options.seed).add_u64(i).value() % (1u << 30));
        } else {
          const double step = 0.15 * (d.hi - d.lo);
          probe[i] = f.x[i] + step <= d.hi ? f.x[i] + step : f.x[i] - step;
          if (d.kind == FitDimension::Kind::Integer) probe[i] = std::round(probe[i]);
        }
        const double v = f.evaluate_at(probe);
        effect.emplace_back(std::abs(v - st.before), static_cast<int>(i));
      }
      std::stable_sort(effect.begin(), effect.end(),
                       [](const auto& a, const auto& b) { return a.first > b.first; });
      for (const auto& [e, i] : effect) {
        if (e <= 1e-9) continue;
        if (f.dims[i].kind == FitDimension::Kind::Continuous) {
          if (static_cast<int>(continuous.size()) < options.max_dimensions) continuous.push_back(i);
        } else if (static_cast<int>(discrete.size()) < std::max(1, options.max_dimensions / 2)) {
          discrete.push_back(i);
        }
      }
      // The probes found better points perhaps: start from the best.
      f.x = f.best_x;
    }
    // Rounds of the continuous fit and the discrete search, each from where the other left
    // the parameters (a noise's scale moves the best colour, and back), until a round gains
    // nothing.
    for (int round = 0; round < 4 && !f.out_of_time(); ++round) {
      const double round_start = f.best;
      continuous_pass(f, continuous, discrete.empty() ? 1.0 : 0.6);
      discrete_pass(f, discrete, options.seed, s * 8 + round);
      if (f.best > round_start - 1e-6) break;
    }
    st.after = f.best;
    st.evaluations = f.evaluations - evals_before;
    result.stages.push_back(st);
    f.x = f.best_x;
  }
  // The original at the last size, for the summary; never worse than where it started.
  const double best_found = f.best;
  for (size_t i = 0; i < f.dims.size(); ++i) f.apply(f.dims[i], original[i]);
  result.before = f.measure();
  if (result.before <= best_found) {
    f.best = result.before;
    f.best_x = original;
  }
  for (size_t i = 0; i < f.dims.size(); ++i) f.apply(f.dims[i], f.best_x[i]);
  result.after = f.best;
  result.evaluations = f.evaluations;
  result.seconds = f.elapsed();
  result.graph = f.work;
  result.exposed = f.exposed;
  result.dimensions = f.dims;
  for (size_t i = 0; i < f.dims.size(); ++i)
    if (f.best_x[i] != original[i]) {
      char buf[96];
      std::snprintf(buf, sizeof buf, ": %g -> %g", original[i], f.best_x[i]);
      result.changes.push_back(f.dims[i].label() + buf);
    }
  return result;
}

Graph perturbed_graph(const Graph& g, uint64_t seed, double amount, const Catalog& cat,
                      std::vector<std::string>* changes) {
  static const Image kNoTarget;
  Fit f(cat, g, kNoTarget, EvalOptions{}, OptimizeOptions{});
  for (const FitDimension& d : fit_dimensions(g, cat)) {
    if (d.kind != FitDimension::Kind::Continuous || d.node.empty()) continue;
    const double x = f.read(d);
    const uint64_t h = Hasher(seed).add_string(d.label()).value();
    const double u = static_cast<double>(h >> 11) / 9007199254740992.0 * 2 - 1;
    const double v = std::clamp(x + u * amount * (d.hi - d.lo), d.lo, d.hi);
    f.apply(d, v);
    if (changes) {
      char buf[96];
      std::snprintf(buf, sizeof buf, ": %g -> %g", x, v);
      changes->push_back(d.label() + buf);
    }
  }
  return f.work;
}

}  // namespace mm
