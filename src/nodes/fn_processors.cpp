// Pixel processor and value processor: atomic nodes running a function graph per pixel or once.
#include <algorithm>
#include <set>

#include "engine/engine.h"
#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "fn/fn_dynamic.h"
#include "fn/fn_program.h"
#include "fn/fn_text.h"

namespace mm {
namespace {

// The function of a processor node: the text the dynamic resolver produced (see fn_dynamic.h),
// compiled for this node's size, seed and inputs.
FnProgram compile_node_function(NodeContext& c, const char* param, bool per_pixel) {
  const std::string& text = c.s(param);
  FunctionGraph g;
  try {
    g = parse_function(text);
  } catch (const UserError& e) {
    c.fail(std::string("params.") + param, e.diagnostic().message);
  }
  FnEnv env;
  env.lookup = builtin_lookup({c.width_log2, c.height_log2}, c.tiling, c.seed,
                              exposed_param_lookup(nullptr, &c.options.params));
  if (per_pixel) env.lane_vars = {{"$pos", ValueType::Float2}};
  env.images = c.inputs;
  env.functions = c.options.functions;
  env.seed = c.seed;
  std::vector<std::string> undefined;
  env.undefined_vars = &undefined;
  try {
    FnProgram p = compile_function(g, env);
    for (const std::string& u : std::set<std::string>(undefined.begin(), undefined.end()))
      c.warn(std::string("params.") + param, undefined_variable_warning(u));
    return p;
  } catch (const UserError& e) {
    c.fail(std::string("params.") + param, e.diagnostic().message);
  }
}

bool empty_function(NodeContext& c, const char* param) {
  const std::string& text = c.s(param);
  return std::all_of(text.begin(), text.end(), [](char ch) { return ch == ' '; });
}

void pixelprocessor(NodeContext& c) {
  Image& out = c.new_output_uninit(0);
  const int ch = out.channels();
  if (empty_function(c, "perpixel")) {
    std::fill(out.data(), out.data() + out.size(), 0.f);
    if (ch == 4)
      for (size_t i = 0; i < out.pixel_count(); ++i) out.data()[4 * i + 3] = 1.f;
    c.warn("params.perpixel", "pixel processor has no function; output is black");
    return;
  }
  FnProgram prog = compile_node_function(c, "perpixel", true);
  const int nc = prog.components();
  if (!is_float_type(prog.type()))
    c.fail("params.perpixel", "per-pixel function returns " + std::string(type_name(prog.type())) +
                                  "; expected float (gray) or float4 (color)");
  const int w = c.width, h = c.height;
  const float inv_w = 1.f / float(w), inv_h = 1.f / float(h);
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    FnScratch scratch;  // per band, reused for all its blocks
    float px[kFnLanes], py[kFnLanes];
    uint64_t keys[kFnLanes];
    float res[4][kFnLanes];
    const float* lanes[2] = {px, py};
    for (int y = y0; y < y1; ++y) {
      float* row = out.row(y);
      const float fy = (float(y) + 0.5f) * inv_h;
      for (int x0 = 0; x0 < w; x0 += kFnLanes) {
        const int n = std::min(kFnLanes, w - x0);
        for (int l = 0; l < n; ++l) {
          px[l] = (float(x0 + l) + 0.5f) * inv_w;
          py[l] = fy;
          keys[l] = uint64_t(y) * uint64_t(w) + uint64_t(x0 + l);
        }
        FnBlock b{n, lanes, keys};
        prog.run(b, scratch);
        for (int k = 0; k < nc; ++k) prog.result_floats(scratch, k, res[k], n);
        float* o = row + size_t(x0) * ch;
        if (ch == 1) {
          std::copy_n(res[0], n, o);
        } else if (nc == 1) {
          for (int l = 0; l < n; ++l) {
            o[4 * l] = o[4 * l + 1] = o[4 * l + 2] = res[0][l];
            o[4 * l + 3] = 1.f;
          }
        } else {
          for (int l = 0; l < n; ++l) {
            o[4 * l] = res[0][l];
            o[4 * l + 1] = res[1][l];
            o[4 * l + 2] = nc > 2 ? res[2][l] : 0.f;
            o[4 * l + 3] = nc > 3 ? res[3][l] : 1.f;
          }
        }
      }
    }
  });
}

void valueprocessor(NodeContext& c) {
  auto img = std::make_shared<Image>(1, 1, 4);
  float* p = img->data();
  p[0] = p[1] = p[2] = 0.f;
  p[3] = 1.f;
  if (!empty_function(c, "function")) {
    FnProgram prog = compile_node_function(c, "function", false);
    Value v = prog.evaluate_once();
    int n = component_count(type_of(v));
    if (n == 0)
      c.fail("params.function", "value processor function returns " +
                                    std::string(type_name(type_of(v))) +
                                    "; expected a bool, int or float type");
    if (n == 1) {
      p[0] = p[1] = p[2] = float(component(v, 0));
    } else {
      for (int k = 0; k < n; ++k) p[k] = float(component(v, k));
    }
  }
  c.set_output(0, std::move(img));
}

}  // namespace

void register_fn_processors_nodes(NodeRegistry& r) {
  r.add("pixelprocessor", pixelprocessor);
  r.add("valueprocessor", valueprocessor);
}

}  // namespace mm
