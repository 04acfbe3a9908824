// Blend and switch library nodes: Switch and Multi Switch (pass-through selections), the legacy
// blend-mode graphs (Difference, Color Burn, Color Dodge, Linear Burn, Luminosity, Color),
// Dissolve and Height Blend.
#include <algorithm>
#include <cmath>
#include <string>

#include "core/hash.h"
#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/lib_common.h"
#include "nodes/tone_common.h"

namespace mm {
namespace {

using tone::clamp01;

// ---------------------------------------------------------------------------------------------
// Switches: the chosen input unchanged (shared, no copy); an unconnected one is transparent
// black.

void select_input(NodeContext& c, int index) {
  if (ImagePtr ref = c.input_ref(index)) {
    c.set_output(0, std::move(ref));
    return;
  }
  c.new_output(0);
}

void switch_node(NodeContext& c) {
  select_input(c, c.b("switch") ? 0 : 1);
}

void multi_switch(NodeContext& c) {
  const int count = c.i("input_number");
  if (count < 1 || count > 20)
    c.fail("params.input_number",
           "input_number must be between 1 and 20, got " + std::to_string(count));
  // The selection is often computed by a function; out-of-range values pick the nearest slot.
  const int sel = std::clamp(c.i("input_selection"), 1, count);
  select_input(c, sel - 1);
}

// ---------------------------------------------------------------------------------------------
// Separable blend modes (per RGB channel of foreground f over background b)

template <float (*Mode)(float, float)>
void blend_mode(NodeContext& c) {
  tone::blend_color(c, c.def.input_index("Foreground"), c.def.input_index("Background"),
                    c.def.input_index("Mask"), c.f("Opacity"), c.b("Alpha_Blending"),
                    [](const float* f, const float* b, float* r) {
                      for (int k = 0; k < 3; ++k) r[k] = Mode(f[k], b[k]);
                    });
}

float difference_mode(float f, float b) {
  return std::abs(f - b);
}
float color_burn_mode(float f, float b) {
  if (b >= 1.f) return 1.f;
  if (f <= 0.f) return 0.f;
  return 1.f - std::min(1.f, (1.f - b) / f);
}
float color_dodge_mode(float f, float b) {
  if (b <= 0.f) return 0.f;
  if (f >= 1.f) return 1.f;
  return std::min(1.f, b / (1.f - f));
}
float linear_burn_mode(float f, float b) {
  return std::max(0.f, f + b - 1.f);
}

// ---------------------------------------------------------------------------------------------
// Non-separable modes (W3C compositing definitions: Lum, ClipColor, SetLum)

inline float lum(const float* c) {
  return 0.3f * c[0] + 0.59f * c[1] + 0.11f * c[2];
}

// Colour c with its luminance set to l, brought back into [0, 1] along the grey axis.
inline void set_lum(const float* c, float l, float* out) {
  const float d = l - lum(c);
  float r[3] = {c[0] + d, c[1] + d, c[2] + d};
  const float L = lum(r);
  const float n = std::min(r[0], std::min(r[1], r[2])), x = std::max(r[0], std::max(r[1], r[2]));
  for (int k = 0; k < 3; ++k) {
    float v = r[k];
    if (n < 0.f) v = L + (v - L) * L / std::max(L - n, 1e-7f);
    if (x > 1.f) v = L + (v - L) * (1.f - L) / std::max(x - L, 1e-7f);
    out[k] = v;
  }
}

void luminosity_blend(NodeContext& c) {
  tone::blend_color(c, c.def.input_index("Foreground"), c.def.input_index("Background"),
                    c.def.input_index("Mask"), c.f("Opacity"), c.b("Alpha_Blending"),
                    [](const float* f, const float* b, float* r) { set_lum(b, lum(f), r); });
}

void color_blend(NodeContext& c) {
  tone::blend_color(c, c.def.input_index("Foreground"), c.def.input_index("Background"),
                    c.def.input_index("Mask"), c.f("Opacity"), c.b("Alpha_Blending"),
                    [](const float* f, const float* b, float* r) { set_lum(f, lum(b), r); });
}

// ---------------------------------------------------------------------------------------------
// Dissolve: every pixel is either the foreground or the background, the foreground where a
// per-pixel random draw falls below the opacity (x mask, x foreground alpha with alpha
// blending). The draws are keyed by the pixel's UV cell, so they depend on the seed only.

void dissolve_impl(NodeContext& c, const char* fg_slot, const char* bg_slot, const char* mask_slot,
                   const char* opacity_name, const char* alpha_name) {
  const Image* fg = c.inputs[c.def.input_index(fg_slot)];
  const Image* bg = c.inputs[c.def.input_index(bg_slot)];
  const Image* mk = c.inputs[c.def.input_index(mask_slot)];
  const float op = clamp01(c.f(opacity_name));
  const bool alpha = c.b(alpha_name);
  Image& out = c.new_output_uninit(0);
  const size_t n = static_cast<size_t>(c.width);
  const std::vector<float> zeros = tone::const_row(!fg || !bg, 4 * n, 0.f);
  const std::vector<float> ones = tone::const_row(!mk, n, 1.f);
  const uint64_t s = lib::stream(c.seed, 0x646973736f6c7665ULL);
  parallel_rows(c.pool, c.height, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* f = fg ? fg->row(y) : zeros.data();
      const float* b = bg ? bg->row(y) : zeros.data();
      const float* m = mk ? mk->row(y) : ones.data();
      float* o = out.row(y);
      for (size_t x = 0; x < n; ++x) {
        float w = clamp01(op * m[x]);
        if (alpha) w *= clamp01(f[4 * x + 3]);
        const bool take = lib::rnd(s, static_cast<int>(x), y) < w;
        const float* src = take ? f + 4 * x : b + 4 * x;
        for (int k = 0; k < 4; ++k) o[4 * x + k] = src[k];
      }
    }
  });
}

void dissolve(NodeContext& c) {
  dissolve_impl(c, "Foreground", "Background", "Mask", "Opacity", "alpha_blending");
}
void dissolve_2(NodeContext& c) {
  dissolve_impl(c, "foreground", "background", "mask", "opacity", "Alpha_Blending");
}

// ---------------------------------------------------------------------------------------------
// Height Blend: the top height shows where it rises above the bottom one. The top is offset by
// height_position (balanced: around mid-gray; bottom: relative to the bottom's own level), the
// transition between them is 1 - contrast wide in height, and mask x opacity limits where the
// top can show. Outputs the blended height and the top's coverage mask.

void height_blend(NodeContext& c) {
  const Image* top = c.input("height_top");
  const Image* bot = c.input("height_bottom");
  const Image* mk = c.input("mask");
  const float pos = clamp01(c.f("height_position"));
  const float contrast = clamp01(c.f("contrast"));
  const int mode = c.i("mode");
  if (mode < 0 || mode > 1)
    c.fail("params.mode", "unknown mode " + std::to_string(mode) + " (0 balanced, 1 bottom)");
  const float op = clamp01(c.f("opacity"));
  const float width = std::max(1.f - contrast, 1e-3f);
  Image& hout = c.new_output_uninit(0);
  Image& mout = c.new_output_uninit(1);
  const size_t n = static_cast<size_t>(c.width);
  const std::vector<float> zeros = tone::const_row(!top || !bot, n, 0.f);
  const std::vector<float> ones = tone::const_row(!mk, n, 1.f);
  parallel_rows(c.pool, c.height, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* t = top ? top->row(y) : zeros.data();
      const float* b = bot ? bot->row(y) : zeros.data();
      const float* m = mk ? mk->row(y) : ones.data();
      float* ho = hout.row(y);
      float* mo = mout.row(y);
      for (size_t x = 0; x < n; ++x) {
        // balanced: top shifted by 2 (pos - 0.5), so 0.5 compares the heights as they are;
        // bottom: the top sits on the bottom, pos lifting it from fully below to fully above.
        const float lifted = mode == 0 ? t[x] + 2.f * (pos - 0.5f) : b[x] + t[x] + 2.f * pos - 1.f;
        const float cover = clamp01((lifted - b[x]) / width + 0.5f) * clamp01(op * m[x]);
        mo[x] = cover;
        ho[x] = b[x] + (t[x] - b[x]) * cover;
      }
    }
  });
}

}  // namespace

void register_blend_modes_nodes(NodeRegistry& r) {
  r.add("switch", switch_node);
  r.add("switch_grayscale", switch_node);
  r.add("multi_switch", multi_switch);
  r.add("multi_switch_grayscale", multi_switch);
  r.add("luminosity", luminosity_blend);
  r.add("color", color_blend);
  r.add("dissolve", dissolve);
  r.add("dissolve_2", dissolve_2);
  r.add("height_blend", height_blend);
  r.add("difference", blend_mode<difference_mode>);
  r.add("color_burn", blend_mode<color_burn_mode>);
  r.add("color_dodge", blend_mode<color_dodge_mode>);
  r.add("linear_burn", blend_mode<linear_burn_mode>);
}

}  // namespace mm
