// The FX-map atomic node (`fxmaps`): walks the node's quadtree of Quadrant, Switch and Iterate
// nodes depth-first, evaluating their (possibly dynamic) parameters per element, and draws one
// pattern instance per Quadrant. Semantics: docs/fxmap.md.
//
// The walk is sequential (its order is the drawing order and the random keys follow the path),
// so it only collects pattern instances ("splats"). Splats are drawn in chunks, in parallel over
// fixed row bands: every band draws every splat that touches it in submission order, so each
// pixel sees the same sequence of blends whatever the thread count. A splat touches only the
// pixels of its bounding box (wrapped around the borders), so depth 8 (65,536 quadrants) costs
// about as much as the pixels the patterns cover.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "core/hash.h"
#include "core/sampling.h"
#include "engine/engine.h"
#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "fn/fn_dynamic.h"
#include "fn/fn_program.h"
#include "nodes/fxmap_patterns.h"

namespace mm {
namespace {

using namespace fxmap;

constexpr int64_t kMaxIterations = int64_t(1) << 20;  // per Iterate element
constexpr int64_t kMaxElements = int64_t(1) << 22;    // visited FX-map elements per execution
constexpr int kMaxChain = 1024;                       // longest path of FX-map nodes
constexpr size_t kSplatChunk = size_t(1) << 15;       // splats drawn per parallel pass
constexpr int kImageInputs = 8;
constexpr float kTwoPi = 6.28318530717958647692f;

// The parameters the walk reads; anything else on an FX-map node is kept but ignored.
enum Slot : int {
  kOpacity,
  kBranchOffset,
  kFrameOffset,
  kPatternType,
  kPatternSize,
  kPatternRotation,
  kPatternSuppl,
  kBlendingMode,
  kImageFiltering,
  kImageIndex,
  kSwitch,
  kNumberAdded,
  kSlotCount
};

struct SlotSpec {
  const char* name;
  std::array<float, 4> def;
  int n;
};

const SlotSpec kSlots[kSlotCount] = {
    {"opacity", {1, 1, 1, 1}, 4},        {"branchoffset", {0, 0, 0, 0}, 2},
    {"frameoffset", {0, 0, 0, 0}, 2},    {"patterntype", {0, 0, 0, 0}, 1},
    {"patternsize", {1, 1, 0, 0}, 2},    {"patternrotation", {0, 0, 0, 0}, 1},
    {"patternsuppl", {0, 0, 0, 0}, 1},   {"blendingmode", {0, 0, 0, 0}, 1},
    {"imagefiltering", {0, 0, 0, 0}, 1}, {"imageindex", {0, 0, 0, 0}, 1},
    {"switch", {0, 0, 0, 0}, 1},         {"numberadded", {1, 0, 0, 0}, 1},
};

// The parameters each kind of node reads (others are ignored, with a warning).
bool slot_applies(FxNodeKind kind, int s) {
  switch (kind) {
    case FxNodeKind::Quadrant:
      return s <= kImageIndex;
    case FxNodeKind::Switch:
      return s == kSwitch;
    case FxNodeKind::Iterate:
      return s == kNumberAdded;
  }
  return false;
}

struct SlotValue {
  int prog = -1;  // index into programs, or -1 for a constant
  int n = 0;      // components
  std::array<float, 4> v{};
};

struct PreparedNode {
  FxNodeKind kind = FxNodeKind::Quadrant;
  std::array<SlotValue, kSlotCount> slot;
  std::vector<int> children;
};

enum Blend : uint8_t { kAdd = 0, kMax = 1, kCopy = 2 };

// One pattern instance, in normalised image coordinates.
struct Splat {
  float cx, cy;              // centre in [0, 1)
  float ex, ey;              // half-extent of the bounding box of the rotated pattern square
  float m00, m01, m10, m11;  // image offset (q - c) -> pattern coordinates in [-1, 1]^2
  float variation;
  float opacity;  // depth opacity x global opacity
  std::array<float, 4> color;
  uint8_t type, blend, filter;
  int8_t image;  // input index for the image pattern
  int8_t level;  // mip level of that input
};

// Per-thread buffers of one span of pattern values.
struct SpanBuffers {
  std::vector<float> val;
  std::vector<uint8_t> in;
};

template <int P>
void fill_shape(int n, float ux, float uy, float dux, float duy, float v, float* val, uint8_t* in) {
  for (int i = 0; i < n; ++i) {
    const float x = ux + dux * float(i), y = uy + duy * float(i);
    // Half-open square: neighbouring quadrant cells never both cover a pixel centre.
    const bool inside = x > -1.f && x <= 1.f && y > -1.f && y <= 1.f;
    in[i] = inside;
    val[i] = inside ? shape<P>(x, y, v) : 0.f;
  }
}

void fill_image(int n, float ux, float uy, float dux, float duy, const Image& img, int filter,
                float* val, uint8_t* in) {
  const int ch = img.channels();
  for (int i = 0; i < n; ++i) {
    const float x = ux + dux * float(i), y = uy + duy * float(i);
    const bool inside = x > -1.f && x <= 1.f && y > -1.f && y <= 1.f;
    in[i] = inside;
    float* o = val + size_t(i) * ch;
    if (!inside) {
      std::fill(o, o + ch, 0.f);
      continue;
    }
    const float u = (x + 1.f) * 0.5f, v = (y + 1.f) * 0.5f;
    if (filter == 2) {
      const float* p = sample_nearest(img, u, v);
      std::copy(p, p + ch, o);
    } else {
      sample_bilinear(img, u, v, o);
    }
  }
}

using FillFn = void (*)(int, float, float, float, float, float, float*, uint8_t*);

FillFn shape_filler(int type) {
  switch (type) {
    case kSquare:
      return fill_shape<kSquare>;
    case kDisc:
      return fill_shape<kDisc>;
    case kParaboloid:
      return fill_shape<kParaboloid>;
    case kBell:
      return fill_shape<kBell>;
    case kGaussian:
      return fill_shape<kGaussian>;
    case kThorn:
      return fill_shape<kThorn>;
    case kPyramid:
      return fill_shape<kPyramid>;
    case kBrick:
      return fill_shape<kBrick>;
    case kGradation:
      return fill_shape<kGradation>;
    case kWaves:
      return fill_shape<kWaves>;
    case kHalfBell:
      return fill_shape<kHalfBell>;
    case kRidgedBell:
      return fill_shape<kRidgedBell>;
    case kCrescent:
      return fill_shape<kCrescent>;
    case kCapsule:
      return fill_shape<kCapsule>;
    case kCone:
      return fill_shape<kCone>;
    case kGradationOffset:
      return fill_shape<kGradationOffset>;
    default:
      return nullptr;
  }
}

// Blends pattern values (stride `vs`: 1 = one value for all channels, C = per channel) times
// the pattern colour into C-channel pixels.
template <int C, int B>
void blend_span(float* dst, int n, const float* val, int vs, const uint8_t* in,
                const std::array<float, 4>& col, float o) {
  for (int i = 0; i < n; ++i) {
    if (!in[i]) continue;
    float* d = dst + size_t(i) * C;
    const float* v = val + size_t(i) * vs;
    for (int c = 0; c < C; ++c) {
      const float f = (vs == 1 ? v[0] : v[c]) * col[c];
      if constexpr (B == kAdd)
        d[c] += f * o;
      else if constexpr (B == kMax)
        d[c] += (std::max(d[c], f) - d[c]) * o;
      else
        d[c] += (f - d[c]) * o;
    }
  }
}

template <int C>
void blend_any(int blend, float* dst, int n, const float* val, int vs, const uint8_t* in,
               const std::array<float, 4>& col, float o) {
  if (blend == kMax)
    blend_span<C, kMax>(dst, n, val, vs, in, col, o);
  else if (blend == kCopy)
    blend_span<C, kCopy>(dst, n, val, vs, in, col, o);
  else
    blend_span<C, kAdd>(dst, n, val, vs, in, col, o);
}

class FxMapRun {
 public:
  explicit FxMapRun(NodeContext& c) : c_(c) {}

  void run() {
    Image& out = c_.new_output_uninit(0);
    out_ = &out;
    init_background(out);
    const FxMap* fx = c_.node.fxmap.get();
    if (!fx || fx->root < 0) return;  // an empty FX-map renders its background
    const int n = int(fx->nodes.size());
    if (fx->root >= n)
      c_.fail("fxmap", "root index " + std::to_string(fx->root) + " is outside the " +
                           std::to_string(n) + " FX-map nodes");
    for (int i = 0; i < n; ++i)
      for (int ch : fx->nodes[i].children)
        if (ch < -1 || ch >= n)
          c_.fail(field(i, "out"), "child index " + std::to_string(ch) + " is outside the " +
                                       std::to_string(n) + " FX-map nodes");
    analyse(*fx);
    prepare(*fx);
    for (int k = 0; k < kImageInputs; ++k) {
      const Image* img = k + 1 < int(c_.inputs.size()) ? c_.inputs[k + 1] : nullptr;
      mips_[k].clear();
      if (img) mips_[k].push_back(img);
    }
    // Opacity per quadrant depth: r^d normalised over the depths in the tree.
    const double r = std::max(0.0, double(c_.f("hurst")));
    double sum = 0;
    std::vector<double> w(max_depth_ + 1);
    for (int d = 0; d <= max_depth_; ++d) sum += (w[d] = std::pow(r, d));
    depth_opacity_.resize(max_depth_ + 1);
    for (int d = 0; d <= max_depth_; ++d)
      depth_opacity_[d] = float(sum > 0 ? w[d] / sum : 0.0) * c_.f("opacitymult");
    culling_ = c_.b("culling");

    State root;
    visit(fx->root, root, 0);
    flush();
  }

 private:
  struct State {
    float px = 0.5f, py = 0.5f;            // quadtree cell centre ($pos)
    float bx = 0.5f, by = 0.5f;            // accumulated branch position
    int depth = 0;                         // depth a Quadrant here has
    float number = 0.f;                    // $number of the nearest Iterate
    uint64_t key = 0x6a09e667f3bcc909ull;  // random key of the path
  };

  static std::string field(int i, const std::string& name) {
    return "fxmap[" + std::to_string(i) + "]." + name;
  }

  void init_background(Image& out) {
    const int ch = out.channels();
    if (const Image* bg = c_.input("background")) {
      std::memcpy(out.data(), bg->data(), out.bytes());
      return;
    }
    const Float4 b = c_.f4("background");
    float* p = out.data();
    const size_t np = out.pixel_count();
    if (ch == 1) {
      std::fill(p, p + np, b[0]);
    } else {
      for (size_t i = 0; i < np; ++i)
        for (int k = 0; k < 4; ++k) p[4 * i + k] = b[k];
    }
  }

  // Cycles, chain length and the deepest quadrant level, by a depth-first search.
  void analyse(const FxMap& fx) {
    const int n = int(fx.nodes.size());
    state_.assign(n, 0);
    qdepth_.assign(n, 0);
    chain_.assign(n, 0);
    analyse_node(fx, fx.root, 0);
    max_depth_ = std::max(0, qdepth_[fx.root] - 1);
  }

  void analyse_node(const FxMap& fx, int i, int level) {
    if (state_[i] == 2) return;
    if (state_[i] == 1)
      c_.fail(field(i, "out"),
              "the FX-map has a cycle through node " + std::to_string(i) + " (it must be a tree)");
    if (level >= kMaxChain)
      c_.fail("fxmap", "FX-map paths are longer than " + std::to_string(kMaxChain) + " nodes");
    state_[i] = 1;
    int q = 0, ch = 0;
    for (int k : fx.nodes[i].children) {
      if (k < 0) continue;
      analyse_node(fx, k, level + 1);
      q = std::max(q, qdepth_[k]);
      ch = std::max(ch, chain_[k]);
    }
    qdepth_[i] = q + (fx.nodes[i].kind == FxNodeKind::Quadrant ? 1 : 0);
    chain_[i] = ch + 1;
    if (chain_[i] > kMaxChain)
      c_.fail("fxmap", "FX-map paths are longer than " + std::to_string(kMaxChain) + " nodes");
    state_[i] = 2;
  }

  void prepare(const FxMap& fx) {
    const int n = int(fx.nodes.size());
    nodes_.assign(n, {});
    FnEnv env;
    // Connected value inputs ("#name") first, then the built-ins and the exposed parameters.
    FnLookup rest = builtin_lookup({c_.width_log2, c_.height_log2}, c_.tiling, c_.seed,
                                   exposed_param_lookup(c_.graph, &c_.options.params));
    const std::map<std::string, Value>* values = c_.node_values;
    env.lookup = [values, rest](std::string_view name) -> std::optional<Value> {
      if (values)
        if (auto it = values->find(std::string(name)); it != values->end()) return it->second;
      return rest(name);
    };
    env.lane_vars = {{"$pos", ValueType::Float2},
                     {"$depth", ValueType::Float},
                     {"$depthpow2", ValueType::Float},
                     {"$number", ValueType::Float}};
    for (int k = 1; k < int(c_.inputs.size()); ++k) env.images.push_back(c_.inputs[k]);
    env.functions = c_.options.functions;
    std::set<std::string> ignored;
    std::vector<std::string> undefined;
    env.undefined_vars = &undefined;
    for (int i = 0; i < n; ++i) {
      if (state_[i] != 2) continue;  // not reachable from the root: never evaluated
      const FxNode& src = fx.nodes[i];
      PreparedNode& p = nodes_[i];
      p.kind = src.kind;
      p.children = src.children;
      for (int s = 0; s < kSlotCount; ++s) {
        SlotValue& sv = p.slot[s];
        sv.n = kSlots[s].n;
        sv.v = kSlots[s].def;
      }
      auto slot_of = [&](const std::string& name) {
        for (int s = 0; s < kSlotCount; ++s)
          if (name == kSlots[s].name && slot_applies(src.kind, s)) return s;
        ignored.insert(name);
        return -1;
      };
      for (const auto& [name, v] : src.params) {
        const int s = slot_of(name);
        if (s < 0 || src.dynamic.count(name)) continue;
        const int nc = component_count(type_of(v));
        if (nc == 0)
          c_.fail(field(i, name), std::string("value of type ") +
                                      std::string(type_name(type_of(v))) +
                                      " where a number or vector is expected");
        SlotValue& sv = p.slot[s];
        sv.n = nc;
        for (int k = 0; k < 4; ++k) sv.v[k] = k < nc ? float(component(v, k)) : 0.f;
      }
      for (const auto& [name, fn] : src.dynamic) {
        const int s = slot_of(name);
        if (s < 0 || !fn) continue;
        // A separate random stream per node and parameter.
        env.seed = mix64(uint64_t(c_.seed) ^ mix64(uint64_t(i) * kSlotCount + uint64_t(s) + 1));
        FnProgram prog;
        undefined.clear();
        try {
          prog = compile_function(*fn, env);
        } catch (const UserError& e) {
          c_.fail(field(i, name), e.diagnostic().message);
        }
        for (const std::string& u : std::set<std::string>(undefined.begin(), undefined.end()))
          c_.warn(field(i, name), undefined_variable_warning(u));
        if (prog.components() == 0 || prog.components() > 4)
          c_.fail(field(i, name), "function returns " + std::string(type_name(prog.type())) +
                                      "; expected a number or vector");
        SlotValue& sv = p.slot[s];
        sv.n = prog.components();
        sv.prog = int(programs_.size());
        programs_.push_back(std::move(prog));
        scratch_.emplace_back();
        if (programs_.back().is_constant()) {
          // Folded at compile time: evaluate once and keep it as a constant.
          float out[4];
          eval(p, s, State{}, out);
          sv.v = {out[0], out[1], out[2], out[3]};
          sv.prog = -1;
        }
      }
    }
    for (const auto& name : ignored)
      c_.warn("fxmap", "FX-map parameter '" + name + "' is not used by its node kind; ignored");
  }

  // Evaluates a slot for the element at `s` into out[0..3] (missing components zero).
  void eval(const PreparedNode& p, int slot, const State& s, float out[4]) {
    const SlotValue& sv = p.slot[slot];
    if (sv.prog < 0) {
      for (int k = 0; k < 4; ++k) out[k] = sv.v[k];
      return;
    }
    const float depthpow2 = std::ldexp(1.f, -s.depth);
    const float depth = float(s.depth);
    const float* lanes[5] = {&s.px, &s.py, &depth, &depthpow2, &s.number};
    FnBlock b{1, lanes, &s.key};
    const FnProgram& prog = programs_[sv.prog];
    FnScratch& scratch = scratch_[sv.prog];
    prog.run(b, scratch);
    for (int k = 0; k < 4; ++k) {
      out[k] = 0.f;
      if (k < sv.n) prog.result_floats(scratch, k, &out[k], 1);
    }
  }

  static bool finite(float v) { return std::isfinite(v); }

  static int to_int(float v) {
    if (!finite(v)) return 0;
    return int(std::clamp(std::floor(double(v) + 0.5), -1e9, 1e9));
  }

  // A vector parameter: a scalar function result applies to both axes.
  static void vec2(const float v[4], int n, float& x, float& y) {
    x = v[0];
    y = n >= 2 ? v[1] : v[0];
  }

  void count_element() {
    if (++elements_ > kMaxElements)
      c_.fail("fxmap", "the FX-map expands to more than " + std::to_string(kMaxElements) +
                           " elements (quadrant depth x iterations); reduce them");
  }

  static uint64_t child_key(uint64_t key, uint64_t k) {
    return mix64(key ^ mix64(k + 0x9e3779b97f4a7c15ull));
  }

  void visit(int i, const State& s, int level) {
    count_element();
    const PreparedNode& p = nodes_[i];
    float v[4];
    switch (p.kind) {
      case FxNodeKind::Quadrant: {
        float box, boy;
        eval(p, kBranchOffset, s, v);
        vec2(v, p.slot[kBranchOffset].n, box, boy);
        State b = s;
        b.bx += box;
        b.by += boy;
        eval(p, kPatternType, s, v);
        const int type = to_int(v[0]);
        if (type > kNone && type < kFxMapCount) submit(p, s, b, type);
        const float h = std::ldexp(1.f, -s.depth - 2);
        for (int k = 0; k < int(p.children.size()) && k < 4; ++k) {
          if (p.children[k] < 0) continue;
          const float sx = (k & 1) ? 1.f : -1.f, sy = (k & 2) ? 1.f : -1.f;
          State cs = b;
          cs.px = s.px + sx * h;
          cs.py = s.py + sy * h;
          cs.bx = b.bx + sx * h;
          cs.by = b.by + sy * h;
          cs.depth = s.depth + 1;
          cs.key = child_key(s.key, uint64_t(k));
          visit(p.children[k], cs, level + 1);
        }
        break;
      }
      case FxNodeKind::Switch: {
        eval(p, kSwitch, s, v);
        const int k = v[0] != 0.f ? 1 : 0;
        if (k < int(p.children.size()) && p.children[k] >= 0) visit(p.children[k], s, level + 1);
        break;
      }
      case FxNodeKind::Iterate: {
        eval(p, kNumberAdded, s, v);
        const double nd = finite(v[0]) ? std::floor(double(v[0]) + 0.5) : 0.0;
        if (nd > double(kMaxIterations))
          c_.fail(field(i, "numberadded"),
                  "iteration count " + std::to_string(int64_t(std::min(nd, 9e18))) +
                      " is over the limit of " + std::to_string(kMaxIterations));
        const int64_t count = std::max<int64_t>(0, int64_t(nd));
        if (!p.children.empty() && p.children[0] >= 0) {
          State cs = s;
          cs.number = 0.f;
          cs.key = child_key(s.key, 0);
          visit(p.children[0], cs, level + 1);
        }
        if (p.children.size() > 1 && p.children[1] >= 0)
          for (int64_t it = 0; it < count; ++it) {
            State cs = s;
            cs.number = float(it);
            cs.key = child_key(s.key, uint64_t(it) + 1);
            visit(p.children[1], cs, level + 1);
          }
        break;
      }
    }
  }

  void submit(const PreparedNode& p, const State& s, const State& b, int type) {
    float v[4];
    Splat sp{};
    eval(p, kFrameOffset, s, v);
    float fox, foy;
    vec2(v, p.slot[kFrameOffset].n, fox, foy);
    float cx = b.bx + fox, cy = b.by + foy;
    if (!finite(cx) || !finite(cy)) return;
    if (culling_ && (cx < 0.f || cx > 1.f || cy < 0.f || cy > 1.f)) return;
    cx -= std::floor(cx);
    cy -= std::floor(cy);
    sp.cx = cx >= 1.f ? 0.f : cx;
    sp.cy = cy >= 1.f ? 0.f : cy;

    eval(p, kPatternSize, s, v);
    float szx, szy;
    vec2(v, p.slot[kPatternSize].n, szx, szy);
    const float scale = std::ldexp(1.f, -s.depth);
    szx *= scale;
    szy *= scale;
    if (!finite(szx) || !finite(szy) || std::abs(szx) < 1e-9f || std::abs(szy) < 1e-9f) return;
    eval(p, kPatternRotation, s, v);
    const float angle = v[0] * kTwoPi;
    if (!finite(angle)) return;
    const float cs = std::cos(angle), sn = std::sin(angle);
    // u = diag(2/S) R^T (q - c); rotation is clockwise on screen (y down).
    const float kx = 2.f / szx, ky = 2.f / szy;
    sp.m00 = kx * cs;
    sp.m01 = kx * sn;
    sp.m10 = -ky * sn;
    sp.m11 = ky * cs;
    // Patterns wider than two periods are cut at two periods (bounded cost).
    sp.ex = std::min(0.5f * (std::abs(cs * szx) + std::abs(sn * szy)), 1.f);
    sp.ey = std::min(0.5f * (std::abs(sn * szx) + std::abs(cs * szy)), 1.f);

    eval(p, kPatternSuppl, s, v);
    sp.variation = finite(v[0]) ? v[0] : 0.f;
    eval(p, kOpacity, s, v);
    const int on = p.slot[kOpacity].n;
    if (out_->channels() == 1) {
      sp.color = {v[0], 0.f, 0.f, 0.f};
    } else if (on == 1) {
      sp.color = {v[0], v[0], v[0], 1.f};
    } else {
      sp.color = {v[0], v[1], on > 2 ? v[2] : 0.f, on > 3 ? v[3] : 1.f};
    }
    eval(p, kBlendingMode, s, v);
    const int blend = to_int(v[0]);
    sp.blend = uint8_t(blend == 1 ? kMax : blend == 2 ? kCopy : kAdd);
    sp.opacity = depth_opacity_[std::min(s.depth, max_depth_)];
    if (sp.opacity == 0.f && sp.blend != kCopy) return;
    sp.type = uint8_t(type);
    sp.image = -1;
    if (type == kImage) {
      eval(p, kImageIndex, s, v);
      const int idx = to_int(v[0]);
      if (idx < 0 || idx >= kImageInputs || mips_[idx].empty()) {
        if (!warned_image_) {
          warned_image_ = true;
          c_.warn("fxmap", "image pattern with index " + std::to_string(idx) +
                               " has no connected input; not drawn");
        }
        return;
      }
      eval(p, kImageFiltering, s, v);
      const int filter = std::clamp(to_int(v[0]), 0, 2);
      sp.filter = uint8_t(filter);
      sp.image = int8_t(idx);
      sp.level = 0;
      if (filter == 0) {
        // Mip level: the input's pixels per drawn pixel, as a power of two.
        const Image& img = *mips_[idx][0];
        const double footprint =
            std::min(std::abs(szx) * out_->width(), std::abs(szy) * out_->height());
        const double ratio = std::max(img.width(), img.height()) / std::max(footprint, 1e-9);
        const int level = ratio > 1 ? int(std::floor(std::log2(ratio))) : 0;
        sp.level = int8_t(mip(idx, level));
      }
    }
    splats_.push_back(sp);
    if (splats_.size() >= kSplatChunk) flush();
  }

  // Builds box-filtered levels of input `idx` up to `level` (or its 1-pixel level); returns
  // the level available.
  int mip(int idx, int level) {
    auto& chain = mips_[idx];
    level = std::clamp(level, 0, 14);
    while (int(chain.size()) <= level) {
      const Image& src = *chain.back();
      if (src.width() <= 1 && src.height() <= 1) break;
      const int w = std::max(1, src.width() / 2), h = std::max(1, src.height() / 2);
      const int ch = src.channels();
      auto dst = std::make_shared<Image>(w, h, ch);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const int x0 = std::min(2 * x, src.width() - 1),
                    x1 = std::min(2 * x + 1, src.width() - 1);
          const int y0 = std::min(2 * y, src.height() - 1),
                    y1 = std::min(2 * y + 1, src.height() - 1);
          for (int k = 0; k < ch; ++k)
            dst->at(x, y)[k] = 0.25f * (src.at(x0, y0)[k] + src.at(x1, y0)[k] + src.at(x0, y1)[k] +
                                        src.at(x1, y1)[k]);
        }
      owned_mips_.push_back(dst);
      chain.push_back(dst.get());
    }
    return std::min(level, int(chain.size()) - 1);
  }

  void flush() {
    if (splats_.empty()) return;
    Image& out = *out_;
    const int h = out.height();
    // A few bands per thread balance the load; the band layout does not change the result.
    const int bands = std::min(h, 4 * c_.pool.size());
    c_.pool.parallel_for(
        bands,
        [&](int64_t b0, int64_t b1) {
          SpanBuffers buf;
          for (int64_t b = b0; b < b1; ++b) {
            const int y0 = int(b * h / bands), y1 = int((b + 1) * h / bands);
            for (const Splat& sp : splats_) draw(sp, y0, y1, buf);
          }
        },
        1);
    splats_.clear();
  }

  // Draws the rows [y0, y1) of a splat, with its copies across the borders.
  void draw(const Splat& sp, int y0, int y1, SpanBuffers& buf) {
    Image& out = *out_;
    const int w = out.width(), h = out.height(), ch = out.channels();
    const float fw = float(w), fh = float(h);
    const int ry0 = int(std::floor((sp.cy - sp.ey) * fh - 0.5f));
    const int ry1 = int(std::ceil((sp.cy + sp.ey) * fh - 0.5f));
    // Most splats do not cross the border: reject them by their rows first.
    if (ry0 >= 0 && ry1 < h && (ry1 < y0 || ry0 >= y1)) return;
    const int rx0 = int(std::floor((sp.cx - sp.ex) * fw - 0.5f));
    const int rx1 = int(std::ceil((sp.cx + sp.ex) * fw - 0.5f));
    const Image* img = sp.image >= 0 ? mips_[sp.image][sp.level] : nullptr;
    const int vs = img ? img->channels() : 1;
    FillFn fill = img ? nullptr : shape_filler(sp.type);
    if (!img && !fill) return;
    const size_t span_max = size_t(rx1 - rx0 + 1);
    if (buf.val.size() < span_max * vs) buf.val.resize(span_max * vs);
    if (buf.in.size() < span_max) buf.in.resize(span_max);
    for (int Y = ry0; Y <= ry1; ++Y) {
      const int yy = wrap_index(Y, h);
      if (yy < y0 || yy >= y1) continue;
      const float qy = (float(Y) + 0.5f) / fh - sp.cy;
      float* row = out.row(yy);
      for (int X = rx0; X <= rx1;) {
        const int xx = wrap_index(X, w);
        const int run = std::min(rx1 - X + 1, w - xx);
        const float qx = (float(X) + 0.5f) / fw - sp.cx;
        const float ux = sp.m00 * qx + sp.m01 * qy, uy = sp.m10 * qx + sp.m11 * qy;
        const float dux = sp.m00 / fw, duy = sp.m10 / fw;
        if (img)
          fill_image(run, ux, uy, dux, duy, *img, sp.filter, buf.val.data(), buf.in.data());
        else
          fill(run, ux, uy, dux, duy, sp.variation, buf.val.data(), buf.in.data());
        float* dst = row + size_t(xx) * ch;
        if (ch == 1)
          blend_any<1>(sp.blend, dst, run, buf.val.data(), vs, buf.in.data(), sp.color, sp.opacity);
        else
          blend_any<4>(sp.blend, dst, run, buf.val.data(), vs, buf.in.data(), sp.color, sp.opacity);
        X += run;
      }
    }
  }

  NodeContext& c_;
  Image* out_ = nullptr;
  std::vector<PreparedNode> nodes_;
  std::vector<FnProgram> programs_;
  std::vector<FnScratch> scratch_;
  std::vector<uint8_t> state_;
  std::vector<int> qdepth_, chain_;
  int max_depth_ = 0;
  std::vector<float> depth_opacity_;
  bool culling_ = false;
  bool warned_image_ = false;
  int64_t elements_ = 0;
  std::vector<Splat> splats_;
  std::array<std::vector<const Image*>, kImageInputs> mips_;
  std::vector<std::shared_ptr<Image>> owned_mips_;
};

void fxmaps(NodeContext& c) {
  FxMapRun(c).run();
}

}  // namespace

void register_fxmap_nodes(NodeRegistry& r) {
  r.add("fxmaps", fxmaps);
}

}  // namespace mm
