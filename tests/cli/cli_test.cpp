// Runs the real multimat executable and checks exit codes, messages and written files.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "io/image_io.h"
#include "sbs/sbs_reader.h"
#include "support/run_cli.h"

namespace mm::test {
namespace {

namespace fs = std::filesystem;

::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << part << "' not found in:\n" << text;
}

size_t file_count(const fs::path& dir) {
  if (!fs::exists(dir)) return 0;
  size_t n = 0;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator();
       ++it)
    n += it->is_regular_file();
  return n;
}

// Red over blue at 25% opacity, plus a gray roughness.
const char* kBlendGraph = R"(graph: blended
nodes:
- {id: red, type: uniform, params: {outputcolor: [1, 0, 0, 1]}}
- {id: blue, type: uniform, params: {outputcolor: [0, 0, 1, 1]}}
- {id: mix, type: blend, in: {source: red, destination: blue}, params: {opacitymult: 0.25}}
- {id: rough, type: uniform, params: {colorswitch: false, outputcolor: [0.5, 0, 0, 1]}}
- {id: out_color, type: output, identifier: basecolor, usage: baseColor, in: {inputNodeOutput: mix}}
- {id: out_rough, type: output, identifier: roughness, usage: roughness, in: {inputNodeOutput: rough}}
)";

const char* kInputGraph = R"(graph: with_input
nodes:
- {id: albedo, type: input_color, params: {identifier: albedo, default: [0.2, 0.4, 0.6, 1]}}
- {id: out, type: output, identifier: basecolor, usage: baseColor, in: {inputNodeOutput: albedo}}
)";

TEST(Cli, VersionAndHelp) {
  CliRun v = run_multimat({"--version"});
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_EQ(v.out, std::string("multimat ") + MM_VERSION + "\n");
  CliRun h = run_multimat({"help"});
  EXPECT_EQ(h.exit_code, 0);
  for (const char* cmd : {"render", "validate", "catalog", "diff"})
    EXPECT_TRUE(contains(h.out, cmd));
  CliRun rh = run_multimat({"render", "--help"});
  EXPECT_EQ(rh.exit_code, 0);
  EXPECT_TRUE(contains(rh.out, "usage: multimat render GRAPH"));
  EXPECT_TRUE(contains(rh.out, "--size N"));
  EXPECT_TRUE(contains(rh.out, "--memory-budget MIB"));
  EXPECT_TRUE(contains(rh.out, "example:"));
  EXPECT_FALSE(contains(rh.out, "--fail-fraction"));  // a diff option
  EXPECT_EQ(run_multimat({"help", "diff"}).out, run_multimat({"diff", "--help"}).out);
}

TEST(Cli, UsageErrorsExitTwo) {
  CliRun none = run_multimat({});
  EXPECT_EQ(none.exit_code, 2);
  CliRun unknown = run_multimat({"frobnicate"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_TRUE(contains(unknown.err, "multimat: error: unknown command 'frobnicate'"));
  CliRun bad_opt = run_multimat({"render", "g.yaml", "--bogus"});
  EXPECT_EQ(bad_opt.exit_code, 2);
  EXPECT_TRUE(contains(bad_opt.err, "unknown option '--bogus'"));
  CliRun wrong_cmd = run_multimat({"catalog", "--size", "256"});
  EXPECT_EQ(wrong_cmd.exit_code, 2);
  EXPECT_TRUE(contains(wrong_cmd.err, "option '--size' does not apply to 'catalog'"));
  CliRun no_value = run_multimat({"render", "g.yaml", "-o"});
  EXPECT_EQ(no_value.exit_code, 2);
  EXPECT_TRUE(contains(no_value.err, "needs a value"));
  CliRun no_out = run_multimat({"render", "g.yaml"});
  EXPECT_EQ(no_out.exit_code, 2);
  EXPECT_TRUE(contains(no_out.err, "-o DIR"));
  CliRun not_pow2 = run_multimat({"render", "g.yaml", "-o", "x", "--size", "300"});
  EXPECT_EQ(not_pow2.exit_code, 2);
  EXPECT_TRUE(contains(not_pow2.err, "not a power of two"));
  CliRun bad_fmt = run_multimat({"render", "g.yaml", "-o", "x", "--format=jpeg"});
  EXPECT_EQ(bad_fmt.exit_code, 2);
  EXPECT_TRUE(contains(bad_fmt.err, "'jpeg' is not one of png8, png16, exr"));
}

TEST(Cli, SizeOptionOverLimit) {
  TempDir dir("mm_cli");
  fs::path g = dir.write("g.yaml", kBlendGraph);
  CliRun r = run_multimat({"render", g.string(), "--size", "16384", "-o", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "multimat: error: option --size: 16384 is over the limit of 8192"));
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Cli, NodeOutputSizeOverflow) {
  TempDir dir("mm_cli");
  fs::path g = dir.write("big.yaml", R"(graph: big
nodes:
- {id: u, type: uniform, params: {colorswitch: false, outputsize: {relative_to_parent: [3, 3]}}}
- {id: o, type: output, identifier: height, usage: height, in: {inputNodeOutput: u}}
)");
  CliRun r = run_multimat({"render", g.string(), "--size", "4096", "-o", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(
      r.err, "multimat: error: " + g.string() + ": graph big: node u: field params.outputsize: "));
  EXPECT_TRUE(contains(r.err, "8192"));
  EXPECT_EQ(file_count(dir / "out"), 0u);
  // The same graph at a size where the relative size fits renders fine.
  CliRun ok = run_multimat({"render", g.string(), "--size", "64", "-o", (dir / "out").string()});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(read_image(dir / "out" / "height.png").width(), 512);
}

TEST(Cli, MalformedYaml) {
  TempDir dir("mm_cli");
  fs::path g = dir.write("bad.yaml", "graph: x\nnodes:\n- {id: a, type: uniform\n");
  CliRun r = run_multimat({"render", g.string(), "-o", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "multimat: error: " + g.string()));
  EXPECT_TRUE(contains(r.err, "YAML"));
  EXPECT_FALSE(fs::exists(dir / "out"));
  CliRun v = run_multimat({"validate", g.string()});
  EXPECT_EQ(v.exit_code, 1);
}

TEST(Cli, UnknownNodeType) {
  TempDir dir("mm_cli");
  fs::path g = dir.write("g.yaml", R"(graph: t
nodes:
- {id: n1, type: no_such_node}
- {id: o, type: output, identifier: height, usage: height, in: {inputNodeOutput: n1}}
)");
  CliRun r = run_multimat({"validate", g.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "multimat: error: " + g.string()));
  EXPECT_TRUE(contains(r.err, "node n1: field type: "));
  EXPECT_TRUE(contains(r.err, "no_such_node"));
}

TEST(Cli, CyclesAreRejected) {
  // CompactSBS lists nodes in topological order, so a cycle can only be written as a reference
  // to the node itself or to a later node; both must be refused naming node and field.
  TempDir dir("mm_cli");
  fs::path self = dir.write("self.yaml", R"(graph: c
nodes:
- {id: a, type: passthrough, in: {input: a}}
- {id: o, type: output, identifier: height, usage: height, in: {inputNodeOutput: a}}
)");
  CliRun r = run_multimat({"render", self.string(), "-o", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "graph c: node a: field in.input: "));
  fs::path loop = dir.write("loop.yaml", R"(graph: c
nodes:
- {id: a, type: passthrough, in: {input: b}}
- {id: b, type: passthrough, in: {input: a}}
- {id: o, type: output, identifier: height, usage: height, in: {inputNodeOutput: b}}
)");
  CliRun l = run_multimat({"validate", loop.string()});
  EXPECT_EQ(l.exit_code, 1);
  EXPECT_TRUE(contains(l.err, "node a: field in.input: "));
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Cli, WrongParameterType) {
  TempDir dir("mm_cli");
  fs::path g = dir.write("g.yaml", R"(graph: t
nodes:
- {id: u, type: uniform, params: {outputcolor: red}}
- {id: o, type: output, identifier: height, usage: height, in: {inputNodeOutput: u}}
)");
  CliRun r = run_multimat({"render", g.string(), "-o", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "graph t: node u: field params.outputcolor: "));
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Cli, MissingGraphFile) {
  TempDir dir("mm_cli");
  const std::string missing = (dir / "nope.yaml").string();
  CliRun r = run_multimat({"render", missing, "-o", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "multimat: error: " + missing + ": no such file\n");
  EXPECT_EQ(run_multimat({"validate", missing}).exit_code, 1);
}

TEST(Cli, InputBinding) {
  TempDir dir("mm_cli");
  fs::path g = dir.write("g.yaml", kInputGraph);
  const std::string out = (dir / "out").string();
  // A missing input file is named.
  const std::string missing = (dir / "missing.png").string();
  CliRun m = run_multimat({"render", g.string(), "-o", out, "--input", "albedo=" + missing});
  EXPECT_EQ(m.exit_code, 1);
  EXPECT_TRUE(contains(m.err, "multimat: error: " + missing + ": no such file"));
  EXPECT_EQ(file_count(out), 0u);
  // An input the graph does not have.
  CliRun u = run_multimat({"render", g.string(), "-o", out, "--input", "normal=" + missing});
  EXPECT_EQ(u.exit_code, 1);
  EXPECT_TRUE(
      contains(u.err, "field --input: the graph has no image input 'normal' (its inputs: albedo)"));
  // Unbound: the engine's warning is printed and the default color is used.
  CliRun w = run_multimat({"render", g.string(), "-o", out, "--size", "8"});
  EXPECT_EQ(w.exit_code, 0) << w.err;
  EXPECT_TRUE(contains(w.err, "multimat: warning: "));
  EXPECT_TRUE(contains(w.err, "'albedo' is not bound"));
  Image def = read_image(dir / "out" / "basecolor.png");
  EXPECT_NEAR(def.at(3, 3)[1], 0.4f, 0.5f / 255.f);
  // Bound: the image is used (resized to the node's size).
  Image in(4, 4, 4, 0.f);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      float* p = in.at(x, y);
      p[0] = 0.8f, p[1] = 0.1f, p[2] = 0.3f, p[3] = 1.f;
    }
  write_image(dir / "in.png", in);
  CliRun b = run_multimat({"render", g.string(), "-o", out, "--size", "8", "-i",
                           "albedo=" + (dir / "in.png").string()});
  EXPECT_EQ(b.exit_code, 0) << b.err;
  EXPECT_FALSE(contains(b.err, "warning"));
  Image got = read_image(dir / "out" / "basecolor.png");
  EXPECT_EQ(got.width(), 8);
  EXPECT_NEAR(got.at(5, 2)[0], 0.8f, 1.f / 255.f);
  EXPECT_NEAR(got.at(5, 2)[1], 0.1f, 1.f / 255.f);
}

TEST(Cli, BitmapPathsResolveAsInDesignerAndTheSandboxConfinesThem) {
  TempDir dir("mm_cli");
  Image secret(2, 2, 4, 1.f);
  write_image(dir / "secret.png", secret);
  write_image(dir / "graphs" / "tex" / "ok.png", Image(2, 2, 4, 0.5f));
  const std::string tmpl = R"(graph: bm
nodes:
- {id: bmp, type: bitmap, params: {bitmapresourcepath: "PATH"}}
- {id: u, type: uniform, params: {outputcolor: [0.1, 0.2, 0.3, 1]}}
- {id: o1, type: output, identifier: basecolor, usage: baseColor, in: {inputNodeOutput: u}}
- {id: o2, type: output, identifier: height, usage: height, in: {inputNodeOutput: bmp}}
)";
  auto graph_with = [&](const std::string& path) {
    std::string t = tmpl;
    t.replace(t.find("PATH"), 4, path);
    return dir.write("graphs/g.yaml", t);
  };
  const fs::path out = dir / "out";
  for (const std::string& outside :
       {std::string("../secret.png"), std::string("tex/../../secret.png"),
        (dir / "secret.png").string()}) {
    SCOPED_TRACE(outside);
    fs::path g = graph_with(outside);
    // The user's own files are trusted, as in Designer: paths may leave the graph's folder.
    fs::remove_all(out);
    CliRun r = run_multimat({"render", g.string(), "-o", out.string(), "--size", "4"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NEAR(read_image(out / "height.png").at(1, 1)[0], 1.f, 1.f / 255.f);
    // Under --sandbox the read is refused, naming the path, why, and the flag that allows it;
    // the outputs that do not need it are still written.
    fs::remove_all(out);
    r = run_multimat({"render", g.string(), "-o", out.string(), "--size", "4", "--sandbox",
                      (dir / "graphs").string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "multimat: error: " + g.string() +
                                    ": graph bm: node bmp: field params.bitmapresourcepath: "))
        << r.err;
    EXPECT_TRUE(contains(r.err, "outside the sandbox folder")) << r.err;
    EXPECT_TRUE(contains(r.err, "add --sandbox DIR for its folder to allow it")) << r.err;
    EXPECT_TRUE(fs::exists(out / "basecolor.png"));
    EXPECT_FALSE(fs::exists(out / "height.png"));
    r = run_multimat({"render", g.string(), "-o", (dir / "strict").string(), "--size", "4",
                      "--sandbox", (dir / "graphs").string(), "--strict"});
    EXPECT_EQ(r.exit_code, 1) << r.err;
  }
  // A package outside the sandbox is not opened at all.
  fs::path g = graph_with("tex/ok.png");
  CliRun r = run_multimat({"render", g.string(), "-o", (dir / "o3").string(), "--sandbox",
                           (dir / "graphs" / "tex").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "package '" + g.string() + "' resolves to")) << r.err;
  EXPECT_EQ(file_count(dir / "o3"), 0u);
  fs::remove_all(out);
  CliRun ok = run_multimat({"render", g.string(), "-o", out.string(), "--size", "4"});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NEAR(read_image(out / "height.png").at(1, 1)[0], 0.5f, 1.f / 255.f);
  // Relative to the graph's folder, not to the working directory.
  CliRun cwd = run_multimat({"render", "graphs/g.yaml", "-o", "out2", "--size", "4"}, dir.path());
  EXPECT_EQ(cwd.exit_code, 0) << cwd.err;
  EXPECT_TRUE(fs::exists(dir / "out2" / "height.png"));
  // A bitmap that is nowhere renders as the missing-resource image, with a warning.
  g = graph_with("C:/Users/someone/textures/gone.png");
  fs::remove_all(out);
  r = run_multimat({"render", g.string(), "-o", out.string(), "--size", "16", "--render", "none"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "multimat: warning: " + g.string() +
                                  ": graph bm: node bmp: field params.bitmapresourcepath: bitmap "
                                  "'C:/Users/someone/textures/gone.png' not found"))
      << r.err;
  Image missing = read_image(out / "height.png");
  EXPECT_NEAR(missing.at(0, 0)[0], 1.f, 1e-3f);  // squares of 2 px: white, black, ...
  EXPECT_NEAR(missing.at(2, 0)[0], 0.f, 1e-3f);
  // Saved on another machine: found by its file name under the package folder.
  write_image(dir / "graphs" / "tex" / "wood.png", Image(2, 2, 4, 0.25f));
  g = graph_with(R"(F:\\TEMP_CACHE\\tex\\wood.png)");  // YAML escapes: F:\TEMP_CACHE\...
  fs::remove_all(out);
  r = run_multimat({"render", g.string(), "-o", out.string(), "--size", "4", "--render", "none"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(contains(r.err, "warning")) << r.err;
  EXPECT_NEAR(read_image(out / "height.png").at(1, 1)[0], 0.25f, 1.f / 255.f);
}

TEST(Cli, RenderWritesOneFilePerOutput) {
  TempDir dir("mm_cli");
  fs::path g = dir.write("g.yaml", kBlendGraph);
  const fs::path out = dir / "maps";
  CliRun r = run_multimat({"render", g.string(), "--size", "16", "--seed", "7", "-j", "2",
                           "--render", "none", "-o", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // quiet in pipes
  EXPECT_EQ(file_count(out), 2u);
  Image color = read_image(out / "basecolor.png");
  ASSERT_EQ(color.channels(), 4);
  EXPECT_EQ(color.width(), 16);
  // copy blend at 25%: 0.25 * red + 0.75 * blue.
  const float* p = color.at(9, 4);
  EXPECT_NEAR(p[0], 0.25f, 1.f / 255.f);
  EXPECT_NEAR(p[1], 0.f, 1.f / 255.f);
  EXPECT_NEAR(p[2], 0.75f, 1.f / 255.f);
  EXPECT_NEAR(p[3], 1.f, 1.f / 255.f);
  Image rough = read_image(out / "roughness.png");
  ASSERT_EQ(rough.channels(), 1);
  EXPECT_FLOAT_EQ(rough.at(0, 15)[0], 128.f / 255.f);  // 127.5 rounds up

  // EXR keeps floats exactly; png16 within 1/65535.
  CliRun e =
      run_multimat({"render", g.string(), "--size", "4", "--format", "exr", "-o", out.string()});
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_FLOAT_EQ(read_image(out / "roughness.exr").at(1, 1)[0], 0.5f);
  CliRun s = run_multimat({"render", g.string(), "--size", "4", "-f", "png16", "-o", out.string()});
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_NEAR(read_image(out / "roughness.png").at(1, 1)[0], 0.5f, 1.f / 65535.f);
  // No temporary files remain.
  for (auto& f : fs::directory_iterator(out))
    EXPECT_EQ(f.path().string().find(".tmp"), std::string::npos) << f.path();
}

TEST(Cli, MemoryBudget) {
  TempDir dir("mm_cli");
  fs::path g = dir.write("g.yaml", kBlendGraph);
  CliRun r = run_multimat({"render", g.string(), "--size", "4096", "--memory-budget", "16", "-o",
                           (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "memory budget of 16 MiB"));
  EXPECT_EQ(file_count(dir / "out"), 0u);
}

TEST(Cli, DependenciesOutsideThePackageConvertWithoutReadingAndRenderByDefault) {
  // CustomDefault.sbs (in Templates/) instances ../GameMaskPacker.sbs, outside its folder.
  const fs::path root = fs::path(MM_SHARED_DIR) / "corpus/sbs/RedpathN__SDTemplate";
  if (!fs::exists(root / "Templates/CustomDefault.sbs")) GTEST_SKIP() << "corpus not found";
  TempDir dir("mm_cli");
  fs::create_directories(dir / "Templates");
  const fs::path file = dir / "Templates/CustomDefault.sbs";
  fs::copy_file(root / "Templates/CustomDefault.sbs", file);
  // convert never reads dependencies: it works with the dependency absent.
  const std::string yaml = (dir / "c.yaml").string();
  CliRun r = run_multimat({"convert", file.string(), yaml});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_multimat({"convert", file.string(), (dir / "back.sbs").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_sbs_file(dir / "back.sbs").graphs, read_sbs_file(file).graphs);
  // info says where it would resolve, without reading it.
  r = run_multimat({"info", file.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "../GameMaskPacker.sbs -> not found")) << r.out;
  // With the dependency in place, render inlines it by default (no flag), as Designer would.
  fs::copy_file(root / "GameMaskPacker.sbs", dir / "GameMaskPacker.sbs");
  r = run_multimat({"info", file.string()});
  EXPECT_TRUE(contains(r.out, "../GameMaskPacker.sbs -> " +
                                  (dir / "GameMaskPacker.sbs").lexically_normal().string()))
      << r.out;
  const fs::path out = dir / "out";
  r = run_multimat(
      {"render", file.string(), "--size", "32", "--render", "none", "-o", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(file_count(out), 0u);
  EXPECT_FALSE(contains(r.err, "error")) << r.err;
  // Under a sandbox that holds the package but not its dependency: refused, named, and the
  // instance's outputs are not written.
  r = run_multimat({"render", file.string(), "--size", "32", "--render", "none", "-o",
                    (dir / "boxed").string(), "--sandbox", (dir / "Templates").string(),
                    "--strict"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "outside the sandbox folder")) << r.err;
  // A compiled dependency whose source sits in the collection's src/ folder (dist/ -> src/):
  // TestGraph instances GBT_Debug_Map of ../../sd-utilities/dist/GBT_Debug_Utilities.sbsar.
  const fs::path gbt = fs::path(MM_SHARED_DIR) / "corpus/sbs/gbtunney__gbt-substance2023";
  const fs::path sheet = gbt / "packages/wallpaper-groups/tests/Contact_Sheet_Examples.sbs";
  r = run_multimat({"render", sheet.string(), "--graph", "TestGraph", "--size", "32", "--render",
                    "none", "-o", (dir / "gbt").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "gbt" / "basecolor.png"));
}

TEST(Cli, PackagesRenderEveryGraphThatCanAndNameOutputsByIdentifier) {
  // 8bitifier: two graphs, outputs without usage (identifier "output").
  const fs::path bit =
      fs::path(MM_SHARED_DIR) / "corpus/sbs/frugbug__sd-nodes-fj/8bitifier/8bitifier.sbs";
  if (!fs::exists(bit)) GTEST_SKIP() << "corpus not found";
  TempDir dir("mm_cli");
  CliRun r = run_multimat(
      {"render", bit.string(), "--size", "16", "--render", "none", "-o", (dir / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "out/8bitifier_grayscale/output.png"));
  EXPECT_TRUE(fs::exists(dir / "out/8bitifier_color/output.png"));
  EXPECT_TRUE(contains(r.err, "multimat: warning: " + bit.string() +
                                  ": graph 8bitifier_color: node output_1: field params.usage: "
                                  "output node has no usage"))
      << r.err;
  // --list describes each graph and writes nothing.
  r = run_multimat({"render", bit.string(), "--size", "16", "--list"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out,
                       "graph 8bitifier_color: 2 nodes\n  output output (no usage) -> "
                       "output.png\n  input input\n  renders: yes (1 of 1 outputs)\n"))
      << r.out;
  // One graph that cannot render is reported; the others render; exit 0 unless --strict.
  const std::string two = R"(package: two
---
graph: good
nodes:
- {id: u, type: uniform, params: {outputcolor: [0.5, 0.5, 0.5, 1]}}
- {id: o, type: output, identifier: Diffuse, in: {inputNodeOutput: u}}
---
graph: broken
nodes:
- {id: m, type: bitmap}
- {id: o, type: output, identifier: Gloss, in: {inputNodeOutput: m}}
---
graph: open
nodes:
- {id: o, type: output, identifier: AO}
)";
  fs::path pkg = dir.write("two.yaml", two);
  r = run_multimat({"render", pkg.string(), "--size", "8", "-o", (dir / "two").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "two/good/Diffuse.png"));
  EXPECT_TRUE(
      contains(r.err, "multimat: error: " + pkg.string() + ": graph broken: not rendered: "))
      << r.err;
  // An open output renders black, with a warning naming the node and input.
  EXPECT_TRUE(contains(r.err, "multimat: warning: " + pkg.string() +
                                  ": graph open: node o: field inputs.inputNodeOutput: input "
                                  "'inputNodeOutput' is not connected; it renders as black"))
      << r.err;
  Image black = read_image(dir / "two/open/AO.png");
  EXPECT_EQ(black.at(3, 3)[0], 0.f);
  EXPECT_EQ(black.at(3, 3)[3], 1.f);
  EXPECT_TRUE(contains(r.err, ": 2 of 3 graphs rendered, 2 outputs written")) << r.err;
  // The PBR render took the base colour from the output named Diffuse, and says so.
  EXPECT_TRUE(fs::exists(dir / "two/good/render.png"));
  EXPECT_TRUE(contains(r.err,
                       "graph good: render.png takes baseColor from output 'Diffuse' (no "
                       "usage set)"))
      << r.err;
  r = run_multimat(
      {"render", pkg.string(), "--size", "8", "--strict", "-o", (dir / "strict").string()});
  EXPECT_EQ(r.exit_code, 1);
  // Nothing renders: exit 1.
  fs::path none = dir.write("none.yaml",
                            "graph: x\nnodes:\n- {id: m, type: bitmap}\n- {id: o, "
                            "type: output, identifier: x, in: {inputNodeOutput: m}}\n");
  r = run_multimat({"render", none.string(), "-o", (dir / "none").string()});
  EXPECT_EQ(r.exit_code, 1);
}

TEST(Cli, Validate) {
  TempDir dir("mm_cli");
  fs::path g = dir.write("g.yaml", kBlendGraph);
  CliRun ok = run_multimat({"validate", g.string()});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_TRUE(contains(ok.out, "6 nodes, 0 errors"));
  fs::path bad = dir.write("bad.yaml", R"(graph: t
nodes:
- {id: m, type: blend}
)");
  CliRun b = run_multimat({"validate", bad.string()});
  EXPECT_EQ(b.exit_code, 1);
  EXPECT_TRUE(contains(b.err, "multimat: error: " + bad.string()));
}

TEST(Cli, Catalog) {
  CliRun t = run_multimat({"catalog"});
  ASSERT_EQ(t.exit_code, 0);
  EXPECT_EQ(t.out.rfind("NAME", 0), 0u);
  EXPECT_TRUE(contains(t.out, "blend"));
  EXPECT_TRUE(contains(t.out, "source:variant"));
  CliRun j = run_multimat({"catalog", "--json"});
  ASSERT_EQ(j.exit_code, 0);
  auto parsed = nlohmann::json::parse(j.out, nullptr, false);
  EXPECT_FALSE(parsed.is_discarded());
  EXPECT_TRUE(contains(j.out, "\"uniform\""));
}

TEST(Cli, Diff) {
  TempDir dir("mm_cli");
  Image a(8, 8, 1, 0.5f), b = a;
  b.at(2, 6)[0] = 0.6f;
  write_image(dir / "a.exr", a);
  write_image(dir / "b.exr", b);
  CliRun same = run_multimat({"diff", (dir / "a.exr").string(), (dir / "a.exr").string()});
  EXPECT_EQ(same.exit_code, 0);
  EXPECT_TRUE(contains(same.out, "PASS"));
  const std::string diff_png = (dir / "d.png").string();
  CliRun differ =
      run_multimat({"diff", (dir / "a.exr").string(), (dir / "b.exr").string(), "-o", diff_png});
  EXPECT_EQ(differ.exit_code, 1);
  EXPECT_TRUE(contains(differ.out, "FAIL: max diff 0.1 at pixel (2, 6)"));
  ASSERT_TRUE(fs::exists(diff_png));
  EXPECT_FLOAT_EQ(read_image(diff_png).at(2, 6)[0], 1.f);
  // One pixel of 64 is over --fail; allowed by the fraction and under --hard.
  CliRun loose = run_multimat({"diff", (dir / "a.exr").string(), (dir / "b.exr").string(), "--fail",
                               "0.01", "--fail-fraction", "0.02", "--hard", "0.2"});
  EXPECT_EQ(loose.exit_code, 0) << loose.out;
  CliRun missing = run_multimat({"diff", (dir / "a.exr").string(), (dir / "none.png").string()});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_TRUE(contains(missing.err, "none.png: no such file"));
}

}  // namespace
}  // namespace mm::test

namespace mm::test {
namespace {

TEST(Cli, ReadsSbsPackages) {
  const fs::path sbs =
      fs::path(MM_SHARED_DIR) / "corpus/sbs/frugbug__sd-nodes-fj/quick_height/quick_height.sbs";
  if (!fs::exists(sbs)) GTEST_SKIP() << "corpus file not available: " << sbs;
  CliRun r = run_multimat({"validate", sbs.string()});
  EXPECT_TRUE(contains(r.out, sbs.string() + ": 14 nodes")) << r.err;
  // A graph name that the package does not have is an error listing the ones it has.
  CliRun g = run_multimat({"validate", sbs.string(), "--graph", "nope"});
  EXPECT_EQ(g.exit_code, 1);
  EXPECT_TRUE(contains(g.err, "no graph 'nope' in the file (it has: quick_height)"));
}

}  // namespace
}  // namespace mm::test

namespace mm {
namespace {

// A package of two graphs rendered without --graph writes each graph into DIR/<graph name>/;
// with --graph only the one chosen.
TEST(Cli, RenderPackageWritesEveryGraph) {
  test::TempDir dir("mm_cli_pkg");
  const std::string graph =
      "nodes:\n"
      "- {id: u, type: uniform, params: {colorswitch: false, outputcolor: [0.5, 0.5, 0.5, 1]}}\n"
      "- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: u}}\n";
  std::filesystem::path p = dir.write(
      "pkg.yaml", "package: two\n---\ngraph: first\n" + graph + "---\ngraph: second\n" + graph);
  const std::filesystem::path out = dir / "maps";
  test::CliRun r = test::run_multimat(
      {"render", p.string(), "--size", "8", "--render", "none", "-o", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(out / "first" / "height.png"));
  EXPECT_TRUE(std::filesystem::exists(out / "second" / "height.png"));
  const std::filesystem::path one = dir / "one";
  r = test::run_multimat({"render", p.string(), "--graph", "second", "--size", "8", "--render",
                          "none", "-o", one.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(one / "height.png"));
  EXPECT_FALSE(std::filesystem::exists(one / "first"));
}

}  // namespace
}  // namespace mm
