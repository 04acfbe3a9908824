// `multimat report`: the page and its files exist, every link resolves inside the folder,
// graph text is escaped.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "app/material_report.h"
#include "io/image_io.h"
#include "support/run_cli.h"

namespace mm::test {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(Report, HtmlEscape) {
  EXPECT_EQ(html_escape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
  EXPECT_EQ(html_escape("plain"), "plain");
}

TEST(Report, PageFilesExistAndLinksResolve) {
  TempDir dir("mm_report");
  // A graph name and doc with markup in them: they must come out escaped.
  const fs::path graph = dir.write("g.yaml", R"(graph: tricky
doc: "colour <b>&</b> height"
nodes:
- {id: red, type: uniform, params: {outputcolor: [0.8, 0.1, 0.1, 1]}}
- {id: bump, type: perlin_noise, params: {scale: 4}}
- {id: nrm, type: normal, in: {input1: bump}}
- {id: out_color, type: output, identifier: basecolor, usage: baseColor, in: {inputNodeOutput: red}}
- {id: out_normal, type: output, identifier: normal, usage: normal, in: {inputNodeOutput: nrm}}
- {id: out_height, type: output, identifier: height, usage: height, in: {inputNodeOutput: bump}}
)");
  const fs::path out = dir / "page";
  CliRun r = run_multimat({"report", graph.string(), "-o", out.string(), "--size", "64"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string html = slurp(out / "index.html");
  ASSERT_FALSE(html.empty());
  EXPECT_NE(html.find("colour &lt;b&gt;&amp;&lt;/b&gt; height"), std::string::npos);
  EXPECT_EQ(html.find("<b>&</b>"), std::string::npos);
  std::set<std::string> links;
  const std::regex attr(R"((?:src|href)=\"([^\"]*)\")");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), attr); it != std::sregex_iterator();
       ++it)
    links.insert((*it)[1]);
  for (const char* f : {"render_plane.png", "render_sphere.png", "basecolor.png", "normal.png",
                        "height.png", "graph.png", "graph.yaml"})
    EXPECT_TRUE(links.count(f)) << f;
  // Relative links only, each to a file of the folder.
  for (const auto& l : links) {
    EXPECT_EQ(l.find(':'), std::string::npos) << l;
    EXPECT_NE(l.front(), '/') << l;
    EXPECT_EQ(l.find(".."), std::string::npos) << l;
    EXPECT_TRUE(fs::is_regular_file(out / l)) << l;
  }
  // Maps the graph does not output are not written.
  EXPECT_FALSE(fs::exists(out / "roughness.png"));
  EXPECT_NE(html.find("not output"), std::string::npos);
  const Image base = read_image(out / "basecolor.png");
  EXPECT_EQ(base.width(), 64);
  EXPECT_NEAR(base.at(10, 10)[0], 0.8f, 1 / 255.f);
  EXPECT_EQ(read_image(out / "render_plane.png").width(), 384);
  EXPECT_NE(slurp(out / "graph.yaml").find("graph: tricky"), std::string::npos);
}

TEST(Report, BadUsageWritesNothing) {
  TempDir dir("mm_report");
  EXPECT_EQ(run_multimat({"report", (dir / "missing.yaml").string(), "-o", (dir / "p").string()})
                .exit_code,
            1);
  EXPECT_FALSE(fs::exists(dir / "p"));
  EXPECT_EQ(run_multimat({"report", (dir / "missing.yaml").string()}).exit_code, 2);
}

}  // namespace
}  // namespace mm::test
