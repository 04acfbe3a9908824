// render.png and previews as written by `multimat render` (src/render/render_cli.h), through the
// library call and through the real executable.
#include <gtest/gtest.h>

#include <filesystem>

#include "compact/compact.h"
#include "core/diagnostic.h"
#include "engine/engine.h"
#include "io/image_io.h"
#include "render/pbr.h"
#include "render/render_cli.h"
#include "support/run_cli.h"

namespace mm {
namespace {

namespace fs = std::filesystem;

// A red base colour and a mid roughness.
const char* kGraph = R"(graph: red
nodes:
- {id: red, type: uniform, params: {outputcolor: [0.8, 0.1, 0.1, 1]}}
- {id: rough, type: uniform, params: {colorswitch: false, outputcolor: [0.5, 0, 0, 1]}}
- {id: out_color, type: output, identifier: basecolor, usage: baseColor, in: {inputNodeOutput: red}}
- {id: out_rough, type: output, identifier: roughness, usage: roughness, in: {inputNodeOutput: rough}}
)";

TEST(RenderCli, WritesRenderAndPreviews) {
  Graph g = read_compact_graph(kGraph);
  EvalOptions eo;
  eo.size_log2 = Int2{4, 4};
  Engine engine;
  EvalResult r = engine.evaluate(g, eo);
  ASSERT_TRUE(r.ok()) << to_string(r.diagnostics);

  test::TempDir dir("mm_render");
  RenderCliSettings s;
  s.size = 40;
  s.previews_dir = (dir / "previews").string();
  auto written = render_outputs(g, r, s, dir / "out");
  ASSERT_EQ(written.size(), 5u);  // render.png + 4 previews
  Image render = read_image(dir / "out" / "render.png");
  EXPECT_EQ(render.width(), 40);
  const float* c = render.at(20, 20);
  EXPECT_GT(c[0], c[1] + 0.3f);  // a red material renders red (under a white highlight)
  Image p = read_image(dir / "previews" / "rough.png");
  EXPECT_EQ(p.width(), 140);
  EXPECT_NEAR(p.at(70, 70)[0], 0.5f, 1.f / 255.f);
  EXPECT_NEAR(p.at(70, 70)[1], 0.5f, 1.f / 255.f);  // gray shown as gray RGB
  EXPECT_TRUE(fs::exists(dir / "previews" / "out_color.png"));

  // The same maps rendered directly agree with the file (8-bit quantized).
  RenderOptions ro;
  ro.size = 40;
  Image direct = render_material(maps_from_outputs(g, r), ro);
  EXPECT_NEAR(direct.at(20, 20)[0], c[0], 0.5f / 255.f + 1e-6f);

  s.scene = "none";
  s.previews_dir.clear();
  EXPECT_TRUE(render_outputs(g, r, s, dir / "none").empty());
  EXPECT_FALSE(fs::exists(dir / "none"));
}

TEST(RenderCli, BadSettingsFailBeforeWriting) {
  test::TempDir dir("mm_render");
  RenderCliSettings s;
  s.env = (dir / "missing.exr").string();
  try {
    s.scene = "sphere";
    check_render_settings(s);
    FAIL() << "expected a UserError";
  } catch (const UserError& e) {
    EXPECT_EQ(e.diagnostic().field, "--env");
    EXPECT_EQ(e.diagnostic().file, s.env);
  }
  s.scene = "plane";  // an environment with the plane is a mistake, not silently ignored
  EXPECT_THROW(check_render_settings(s), UserError);
  s.env.clear();
  s.normal_format = "vulkan";
  EXPECT_THROW(check_render_settings(s), UserError);
}

TEST(RenderCli, CommandLine) {
  test::TempDir dir("mm_render");
  fs::path gfile = dir.write("g.yaml", kGraph);
  // A uniform blue environment: the sphere's background is exactly its colour.
  Image env(32, 16, 4, 0.f);
  for (size_t i = 0; i < env.pixel_count(); ++i)
    env.data()[4 * i + 2] = 0.5f, env.data()[4 * i + 3] = 1;
  write_image(dir / "env.exr", env);
  const fs::path out = dir / "out";
  test::CliRun r =
      test::run_multimat({"render", gfile.string(), "--size", "8", "-o", out.string(), "--render",
                          "sphere", "--render-size", "32", "--env", (dir / "env.exr").string(),
                          "--normal-format", "opengl", "--previews", (dir / "pv").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Image render = read_image(out / "render.png");
  EXPECT_EQ(render.width(), 32);
  EXPECT_NEAR(render.at(0, 0)[2], linear_to_srgb(0.5f), 1.f / 255.f);
  EXPECT_NEAR(render.at(0, 0)[0], 0.f, 1e-6f);
  EXPECT_TRUE(fs::exists(dir / "pv" / "red.png"));
  EXPECT_TRUE(fs::exists(out / "basecolor.png"));

  // Usage errors name the option; a missing environment writes nothing.
  test::CliRun bad =
      test::run_multimat({"render", gfile.string(), "-o", out.string(), "--render", "cube"});
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("--render"), std::string::npos) << bad.err;
  const fs::path out2 = dir / "out2";
  test::CliRun miss = test::run_multimat({"render", gfile.string(), "-o", out2.string(), "--render",
                                          "sphere", "--env", (dir / "nope.exr").string()});
  EXPECT_EQ(miss.exit_code, 1) << miss.err;
  EXPECT_NE(miss.err.find("nope.exr"), std::string::npos) << miss.err;
  EXPECT_FALSE(fs::exists(out2 / "basecolor.png"));
}

}  // namespace
}  // namespace mm
