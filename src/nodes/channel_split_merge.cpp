// Channel and PBR utility library nodes: RGBA and RGB/alpha split and merge, PBR Metal
// Reflectance, PBR Base Material, the metallic/roughness to specular/glossiness converter and
// the Height Map Frequencies Mapper.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/lib_common.h"
#include "nodes/spatial_common.h"
#include "nodes/tone_common.h"

namespace mm {
namespace {

using tone::clamp01;

// ---------------------------------------------------------------------------------------------
// Split and merge

void rgba_split(NodeContext& c) {
  const Image* in = c.inputs[0];
  Image* outs[4];
  for (int k = 0; k < 4; ++k) outs[k] = &c.new_output_uninit(k);
  const size_t n = static_cast<size_t>(c.width);
  const std::vector<float> zeros = tone::const_row(!in, 4 * n, 0.f);
  parallel_rows(c.pool, c.height, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* s = in ? in->row(y) : zeros.data();
      float* d[4] = {outs[0]->row(y), outs[1]->row(y), outs[2]->row(y), outs[3]->row(y)};
      for (size_t x = 0; x < n; ++x)
        for (int k = 0; k < 4; ++k) d[k][x] = s[4 * x + k];
    }
  });
}

// Four gray channels packed into one colour image; an unconnected channel is 0, an unconnected
// alpha 1 (opaque).
void rgba_merge(NodeContext& c) {
  const Image* in[4] = {c.inputs[0], c.inputs[1], c.inputs[2], c.inputs[3]};
  Image& out = c.new_output_uninit(0);
  const size_t n = static_cast<size_t>(c.width);
  const std::vector<float> zeros(n, 0.f), ones(n, 1.f);
  parallel_rows(c.pool, c.height, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* s[4];
      for (int k = 0; k < 4; ++k)
        s[k] = in[k] ? in[k]->row(y) : (k == 3 ? ones.data() : zeros.data());
      float* d = out.row(y);
      for (size_t x = 0; x < n; ++x)
        for (int k = 0; k < 4; ++k) d[4 * x + k] = s[k][x];
    }
  });
}

// The RGB part (made opaque) and the alpha as gray.
void rgb_a_split(NodeContext& c) {
  const Image* in = c.inputs[0];
  Image& rgb = c.new_output_uninit(0);
  Image& a = c.new_output_uninit(1);
  const size_t n = static_cast<size_t>(c.width);
  const std::vector<float> zeros = tone::const_row(!in, 4 * n, 0.f);
  parallel_rows(c.pool, c.height, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* s = in ? in->row(y) : zeros.data();
      float* d = rgb.row(y);
      float* da = a.row(y);
      for (size_t x = 0; x < n; ++x) {
        for (int k = 0; k < 3; ++k) d[4 * x + k] = s[4 * x + k];
        d[4 * x + 3] = 1.f;
        da[x] = s[4 * x + 3];
      }
    }
  });
}

// RGB of the colour input with the gray A as its alpha (unconnected A: opaque).
void rgb_a_merge(NodeContext& c) {
  const Image* rgb = c.inputs[0];
  const Image* a = c.inputs[1];
  Image& out = c.new_output_uninit(0);
  const size_t n = static_cast<size_t>(c.width);
  const std::vector<float> zeros = tone::const_row(!rgb, 4 * n, 0.f);
  const std::vector<float> ones = tone::const_row(!a, n, 1.f);
  parallel_rows(c.pool, c.height, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* s = rgb ? rgb->row(y) : zeros.data();
      const float* sa = a ? a->row(y) : ones.data();
      float* d = out.row(y);
      for (size_t x = 0; x < n; ++x) {
        for (int k = 0; k < 3; ++k) d[4 * x + k] = s[4 * x + k];
        d[4 * x + 3] = sa[x];
      }
    }
  });
}

// ---------------------------------------------------------------------------------------------
// Metals

// Linear reflectance (F0) of pure metals, the widely published measured values (Lagarde's
// chart); written to the outputs in sRGB like any base colour.
constexpr int kMetalCount = 9;
constexpr std::array<Float3, kMetalCount> kMetalF0 = {{
    {1.000f, 0.766f, 0.336f},  // gold
    {0.972f, 0.960f, 0.915f},  // silver
    {0.913f, 0.921f, 0.925f},  // aluminium
    {0.560f, 0.570f, 0.580f},  // iron
    {0.955f, 0.637f, 0.538f},  // copper
    {0.542f, 0.497f, 0.449f},  // titanium
    {0.660f, 0.609f, 0.526f},  // nickel
    {0.662f, 0.655f, 0.634f},  // cobalt
    {0.672f, 0.637f, 0.585f},  // platinum
}};

Float3 metal_srgb(int i) {
  Float3 v;
  for (int k = 0; k < 3; ++k) v[k] = tone::linear_to_srgb(kMetalF0[i][k]);
  return v;
}

void fill_color(NodeContext& c, int index, const Float4& v) {
  Image& out = c.new_output_uninit(index);
  float* p = out.data();
  for (size_t i = 0, n = out.pixel_count(); i < n; ++i)
    for (int k = 0; k < 4; ++k) p[4 * i + k] = v[k];
}

void pbr_metal_reflectance(NodeContext& c) {
  const int m = c.i("metal_color");
  if (m < 0 || m >= kMetalCount)
    c.fail("params.metal_color", "unknown metal " + std::to_string(m) + " (0..8)");
  const Float3 v = metal_srgb(m);
  fill_color(c, 0, {v[0], v[1], v[2], 1.f});
}

// ---------------------------------------------------------------------------------------------
// PBR Base Material

// Smooth periodic value noise of `cells` cells per side with two octaves: the stand-in grunge
// when no custom grunge map is given.
float grunge_noise(uint64_t s, int cells, float u, float v) {
  float sum = 0.f, amp = 0.65f;
  for (int o = 0; o < 2; ++o, cells *= 4, amp = 0.35f) {
    const float fx = u * static_cast<float>(cells), fy = v * static_cast<float>(cells);
    const int ix = static_cast<int>(std::floor(fx)), iy = static_cast<int>(std::floor(fy));
    const float tx = lib::smoothstep01(fx - static_cast<float>(ix));
    const float ty = lib::smoothstep01(fy - static_cast<float>(iy));
    auto r = [&](int i, int j) {
      return lib::rnd(s + o, lib::wrap(i, cells), lib::wrap(j, cells));
    };
    const float a = r(ix, iy) + (r(ix + 1, iy) - r(ix, iy)) * tx;
    const float b = r(ix, iy + 1) + (r(ix + 1, iy + 1) - r(ix, iy + 1)) * tx;
    sum += amp * (a + (b - a) * ty);
  }
  return sum;
}

void pbr_base_material(NodeContext& c) {
  const int workflow = c.i("pbr_workflow");
  const int preset = c.i("material_preset");
  if (workflow < 0 || workflow > 1)
    c.fail("params.pbr_workflow", "unknown workflow " + std::to_string(workflow) + " (0..1)");
  if (preset < 0 || preset > kMetalCount + 1)
    c.fail("params.material_preset", "unknown preset " + std::to_string(preset) + " (0..10)");
  const int tiling = c.i("grunge_tiling");
  if (tiling < 1 || tiling > 64)
    c.fail("params.grunge_tiling",
           "grunge_tiling must be between 1 and 64, got " + std::to_string(tiling));
  const bool spec_gloss = workflow == 1;
  Float3 base = c.f3("basecolor");
  float metallic = c.f("metallic");
  if (preset == 1) metallic = 0.f;  // dielectric
  if (preset >= 2) {
    base = metal_srgb(preset - 2);
    metallic = 1.f;
  }
  const Float3 diffuse_color = c.f3("diffuse_color"), specular_color = c.f3("specular");
  const float roughness = c.f("roughness"), glossiness = c.f("glossiness");
  const float grunge_amt =
      clamp01(spec_gloss ? c.f("glossiness_grunge_amount") : c.f("roughness_grunge_amount"));
  const bool custom_grunge = c.b("grunge_custom_input");
  const float nh = c.f("normal_from_height_intensity");
  const float hpos = c.f("height_position"), hrange = c.f("height_range");
  auto user = [&](const char* flag, const char* slot) {
    return c.b(flag) ? c.input(slot) : nullptr;
  };
  const Image* u_base = user("user_basecolor", "basecolor_input");
  const Image* u_diff = user("user_diffuse", "diffuse_input");
  const Image* u_spec = user("user_specular", "specular_input");
  const Image* u_metal = user("user_metallic", "metallic_input");
  const Image* u_rough = user("user_roughness", "roughness_input");
  const Image* u_gloss = user("user_glossiness", "glossiness_input");
  const Image* u_normal = user("user_normal", "normal_input");
  const Image* u_height = user("user_height", "height_input");
  const Image* u_ao = user("user_ao", "ambientOcclusion_input");
  const Image* grunge_in = custom_grunge ? c.input("grunge_input") : nullptr;

  const int o_diff = c.def.output_index("diffuse"), o_base = c.def.output_index("basecolor");
  const int o_norm = c.def.output_index("normal"), o_spec = c.def.output_index("specular");
  const int o_gloss = c.def.output_index("glossiness"), o_rough = c.def.output_index("roughness");
  const int o_metal = c.def.output_index("metallic"), o_ao = c.def.output_index("ambientOcclusion");
  const int o_h = c.def.output_index("height");
  Image& diff = c.new_output_uninit(o_diff);
  Image& basec = c.new_output_uninit(o_base);
  Image& norm = c.new_output_uninit(o_norm);
  Image& spec = c.new_output_uninit(o_spec);
  Image& gloss = c.new_output_uninit(o_gloss);
  Image& rough = c.new_output_uninit(o_rough);
  Image& metal = c.new_output_uninit(o_metal);
  Image& ao = c.new_output_uninit(o_ao);
  Image& height = c.new_output_uninit(o_h);
  const int w = c.width, h = c.height;
  const uint64_t gs = lib::stream(c.seed, 0x6772756e6765ULL);
  // Height gradient to normal: slope per UV, scaled like the atomic normal (pixels at 256 px).
  const float nk = nh * static_cast<float>(w) / 256.f;
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(h);
      for (int x = 0; x < w; ++x) {
        const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(w);
        float g = 0.5f;
        if (grunge_amt > 0.f) {
          if (grunge_in) {
            const int gx = lib::wrap(static_cast<int>(std::floor(u * tiling * w)), w);
            const int gy = lib::wrap(static_cast<int>(std::floor(v * tiling * h)), h);
            g = *grunge_in->at(gx, gy);
          } else {
            g = grunge_noise(gs, 4 * tiling, u, v);
          }
        }
        float b3[3], d3[3], s3[3], m, r, gl;
        if (!spec_gloss) {
          for (int k = 0; k < 3; ++k) b3[k] = u_base ? u_base->at(x, y)[k] : base[k];
          m = clamp01(u_metal ? *u_metal->at(x, y) : metallic);
          r = u_rough ? *u_rough->at(x, y) : roughness;
          r = clamp01(r + (g - r) * grunge_amt);
          gl = 1.f - r;
          for (int k = 0; k < 3; ++k) {
            const float lin = tone::srgb_to_linear(b3[k]);
            d3[k] = tone::linear_to_srgb(lin * (1.f - m));
            s3[k] = tone::linear_to_srgb(0.04f + (lin - 0.04f) * m);
          }
        } else {
          for (int k = 0; k < 3; ++k) {
            d3[k] = u_diff ? u_diff->at(x, y)[k] : diffuse_color[k];
            s3[k] = u_spec ? u_spec->at(x, y)[k] : specular_color[k];
            b3[k] = d3[k];
          }
          gl = u_gloss ? *u_gloss->at(x, y) : glossiness;
          gl = clamp01(gl + (g - gl) * grunge_amt);
          r = 1.f - gl;
          m = 0.f;
        }
        float* pd = diff.at(x, y);
        float* pb = basec.at(x, y);
        float* ps = spec.at(x, y);
        for (int k = 0; k < 3; ++k) {
          pd[k] = d3[k];
          pb[k] = b3[k];
          ps[k] = s3[k];
        }
        pd[3] = pb[3] = ps[3] = 1.f;
        *gloss.at(x, y) = gl;
        *rough.at(x, y) = r;
        *metal.at(x, y) = m;
        *ao.at(x, y) = u_ao ? *u_ao->at(x, y) : 1.f;
        *height.at(x, y) = u_height ? clamp01(hpos + (*u_height->at(x, y) - 0.5f) * hrange) : hpos;
        float* pn = norm.at(x, y);
        if (u_normal) {
          for (int k = 0; k < 4; ++k) pn[k] = u_normal->at(x, y)[k];
        } else if (u_height && nk != 0.f) {
          const float dx = 0.5f * (*u_height->at_wrap(x + 1, y) - *u_height->at_wrap(x - 1, y));
          const float dy = 0.5f * (*u_height->at_wrap(x, y + 1) - *u_height->at_wrap(x, y - 1));
          // OpenGL convention: green up, so a height rising downwards tilts the normal up.
          float nx = -dx * nk, ny = dy * nk, nz = 1.f;
          const float inv = 1.f / std::sqrt(nx * nx + ny * ny + nz * nz);
          pn[0] = 0.5f + 0.5f * nx * inv;
          pn[1] = 0.5f + 0.5f * ny * inv;
          pn[2] = 0.5f + 0.5f * nz * inv;
          pn[3] = 1.f;
        } else {
          pn[0] = pn[1] = 0.5f;
          pn[2] = pn[3] = 1.f;
        }
      }
    }
  });
}

// ---------------------------------------------------------------------------------------------
// Metallic/roughness to diffuse/specular/glossiness

void basecolor_metallic_roughness_to_dsg(NodeContext& c) {
  const Image* base = c.inputs[0];
  const Image* metal = c.inputs[1];
  const Image* rough = c.inputs[2];
  Image& diff = c.new_output_uninit(0);
  Image& spec = c.new_output_uninit(1);
  Image& gloss = c.new_output_uninit(2);
  const size_t n = static_cast<size_t>(c.width);
  const std::vector<float> zeros4 = tone::const_row(!base, 4 * n, 0.f);
  const std::vector<float> zeros = tone::const_row(!metal || !rough, n, 0.f);
  parallel_rows(c.pool, c.height, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* b = base ? base->row(y) : zeros4.data();
      const float* m = metal ? metal->row(y) : zeros.data();
      const float* r = rough ? rough->row(y) : zeros.data();
      float* d = diff.row(y);
      float* s = spec.row(y);
      float* g = gloss.row(y);
      for (size_t x = 0; x < n; ++x) {
        const float mm = clamp01(m[x]);
        for (int k = 0; k < 3; ++k) {
          // The mix happens on linear reflectances; 0.04 is the dielectric F0.
          const float lin = tone::srgb_to_linear(b[4 * x + k]);
          d[4 * x + k] = tone::linear_to_srgb(lin * (1.f - mm));
          s[4 * x + k] = tone::linear_to_srgb(0.04f + (lin - 0.04f) * mm);
        }
        d[4 * x + 3] = s[4 * x + 3] = 1.f;
        g[x] = 1.f - clamp01(r[x]);
      }
    }
  });
}

// ---------------------------------------------------------------------------------------------
// Height Map Frequencies Mapper: Displacement keeps the large-scale shape (a blur of
// about Relief pixels at 256 px: three box passes, close to a Gaussian), Relief_Parallax the
// small-scale detail around mid-gray (height minus that blur).

void height_map_frequencies_mapper(NodeContext& c) {
  const float relief = c.f("Relief");
  if (!(relief >= 0.f))
    c.fail("params.Relief", "Relief must be 0 or more, got " + std::to_string(relief));
  Image zero;
  const Image& in = spatial::input_or_zero(c, 0, zero, 1);
  Image& disp = c.new_output_uninit(0);
  Image& detail = c.new_output_uninit(1);
  // Three boxes of half-width r have the variance of one of half-width r sqrt(3).
  const double r = relief * spatial::pixel_scale(c) / std::sqrt(3.0);
  if (r < 0.5) {
    std::copy(in.data(), in.data() + in.size(), disp.data());
  } else {
    Image tmp = Image::uninitialized(in.width(), in.height(), 1);
    spatial::box_rows(in, tmp, r, c.pool);
    spatial::box_rows(tmp, disp, r, c.pool);
    spatial::box_rows(disp, tmp, r, c.pool);
    spatial::box_columns_inplace(tmp, r, c.pool);
    spatial::box_columns_inplace(tmp, r, c.pool);
    spatial::box_columns_inplace(tmp, r, c.pool);
    std::copy(tmp.data(), tmp.data() + tmp.size(), disp.data());
  }
  const float* s = in.data();
  const float* d = disp.data();
  float* o = detail.data();
  for (size_t i = 0, n = in.size(); i < n; ++i) o[i] = clamp01(s[i] - d[i] + 0.5f);
}

}  // namespace

void register_channel_split_merge_nodes(NodeRegistry& r) {
  r.add("rgba_split", rgba_split);
  r.add("rgba_merge", rgba_merge);
  r.add("rgb_a_split", rgb_a_split);
  r.add("rgb_a_merge", rgb_a_merge);
  r.add("pbr_metal_reflectance", pbr_metal_reflectance);
  r.add("pbr_base_material", pbr_base_material);
  r.add("basecolor_metallic_roughness_to_diffuse_specular_glossiness",
        basecolor_metallic_roughness_to_dsg);
  r.add("height_map_frequencies_mapper", height_map_frequencies_mapper);
}

}  // namespace mm
