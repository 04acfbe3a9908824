// Prompts of the three modes: layout (version line, target first, parts per mode), images as PNG
// data URIs within the budgets, and parse_prompt recovering what a model needs.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>

#include "compact/compact.h"
#include "core/diagnostic.h"
#include "core/file_util.h"
#include "io/image_io.h"
#include "support/test_images.h"
#include "synth/prompt.h"
#include "synth_client/prompt_fixture.h"
#include "viz/draw.h"
#include "viz/layout.h"

namespace mm {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

using Fixture = test::PromptScene;

// The first 9 nodes of the brick wall, each with a 140² preview and its output type.
Fixture make_fixture() {
  return test::brick_wall_scene(
      9, 64,
      [](int x, int y, int k) {
        return k == 3 ? 1.f : (k == 0 ? x / 63.f : k == 1 ? y / 63.f : 0.5f);
      },
      [](int i, int x, int, int k) { return k == 3 ? 1.f : float((x + 10 * i) % 140) / 139.f; },
      [](int i) { return i == 8; });  // clouds_2 shown as colour to check the flag travels
}

std::vector<std::string> part_types(const json& messages) {
  std::vector<std::string> t;
  for (const auto& p : messages[1]["content"]) t.push_back(p["type"]);
  return t;
}

// 8-bit quantization, as the PNG data URI stores images.
float q8(float v) {
  return std::round(std::clamp(v, 0.f, 1.f) * 255.f) / 255.f;
}

TEST(Prompt, TextModeLayoutAndRoundTrip) {
  const Fixture f = make_fixture();
  const json m = build_prompt_messages(f.ctx(PromptMode::Text, true));
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0]["role"], "system");
  EXPECT_EQ(m[0]["content"].get<std::string>().rfind("multimat-prompt/2 mode=text\n", 0), 0u);
  EXPECT_EQ(part_types(m), (std::vector<std::string>{"text", "image_url", "text", "text"}));
  EXPECT_EQ(m[1]["content"][0]["text"], "Target material (render):");
  const std::string uri = m[1]["content"][1]["image_url"]["url"];
  EXPECT_EQ(uri.rfind("data:image/png;base64,", 0), 0u);
  EXPECT_EQ(m[1]["content"][2]["text"],
            "Graph so far:\n" + write_compact_graph(f.graph, Catalog::builtin()));
  EXPECT_EQ(m[1]["content"][3]["text"], "Next node:");

  const ParsedPrompt p = parse_prompt(m);
  EXPECT_EQ(p.mode, PromptMode::Text);
  EXPECT_EQ(p.graph, f.graph);
  ASSERT_TRUE(p.target);
  ASSERT_EQ(p.target->width(), 64);
  EXPECT_FLOAT_EQ(p.target->at(40, 0)[0], q8(40 / 63.f));
  EXPECT_FLOAT_EQ(p.target->at(0, 20)[1], q8(20 / 63.f));
  ASSERT_EQ(p.nodes.size(), 9u);
  EXPECT_EQ(p.nodes[8].id, "clouds");
  // Text mode carries no output types: they are inferred as validation does, so variant nodes
  // (uniform in gray mode, blends and transforms of gray masks) are gray, as in-process.
  EXPECT_EQ(p.nodes[8].color.size(), Catalog::builtin().find("clouds_2")->outputs.size());
  for (int i : {0, 1, 2, 4, 7})
    EXPECT_EQ(p.nodes[i].color, std::vector<bool>{false}) << p.nodes[i].id;
  const GenerationContext c = p.context();
  EXPECT_EQ(c.graph, &p.graph);
  EXPECT_NE(c.target, nullptr);
}

TEST(Prompt, MixedModeNodesWithoutParamsAndPreviews) {
  const Fixture f = make_fixture();
  const json m = build_prompt_messages(f.ctx(PromptMode::Mixed, false));
  const auto types = part_types(m);
  ASSERT_EQ(types.size(), 1u + 9 * 2 + 1);
  EXPECT_EQ(types[1], "text");
  EXPECT_EQ(types[2], "image_url");
  const std::string line = m[1]["content"][5]["text"];  // node 3: brick_cell
  EXPECT_EQ(line,
            "- {id: brick_cell, type: blend, in: {source: white, destination: black}} # gray");
  EXPECT_EQ(m[1]["content"][17]["text"], "- {id: clouds, type: clouds_2} # color");
  const ParsedPrompt p = parse_prompt(m);
  EXPECT_EQ(p.mode, PromptMode::Mixed);
  EXPECT_FALSE(p.target);
  ASSERT_EQ(p.graph.nodes.size(), 9u);
  EXPECT_EQ(p.graph.name, f.graph.name);
  EXPECT_TRUE(p.graph.nodes[2].params.empty());
  EXPECT_EQ(p.graph.nodes[2].inputs, f.graph.nodes[2].inputs);
  EXPECT_EQ(p.nodes[8].color, std::vector<bool>{true});
  ASSERT_TRUE(p.nodes[3].preview);
  EXPECT_EQ(p.nodes[3].preview->width(), 140);
  EXPECT_FLOAT_EQ(p.nodes[3].preview->at(5, 7)[0], q8(float((5 + 30) % 140) / 139.f));
}

TEST(Prompt, GraphModePictureWithinBudgetAndIdList) {
  const Fixture f = make_fixture();
  const json m = build_prompt_messages(f.ctx(PromptMode::Graph, true));
  EXPECT_EQ(part_types(m),
            (std::vector<std::string>{"text", "image_url", "text", "image_url", "text"}));
  const std::string list = m[1]["content"][2]["text"];
  EXPECT_NE(list.find("\n- brick_cell: blend; in: white -> source, black -> destination; out: "
                      "gray\n"),
            std::string::npos);
  EXPECT_NE(list.find("\n- clouds: clouds_2; out: color"), std::string::npos);
  const ParsedPrompt p = parse_prompt(m);
  EXPECT_EQ(p.mode, PromptMode::Graph);
  ASSERT_TRUE(p.graph_picture);
  EXPECT_LE(int64_t(p.graph_picture->width()) * p.graph_picture->height(),
            int64_t(kDefaultMaxTokens) * kVisionTokenPixels);
  EXPECT_GT(p.graph_picture->width(), 100);
  ASSERT_EQ(p.graph.nodes.size(), 9u);
  EXPECT_EQ(p.graph.nodes[2].type, "blend");
  // Every node's connections and output types come back from the list (parameters do not).
  for (size_t i = 0; i < 9; ++i) {
    EXPECT_EQ(p.graph.nodes[i].id, f.graph.nodes[i].id);
    EXPECT_EQ(p.graph.nodes[i].inputs, f.graph.nodes[i].inputs) << f.graph.nodes[i].id;
    EXPECT_TRUE(p.graph.nodes[i].params.empty());
    EXPECT_EQ(p.nodes[i].color, f.states[i].color);
  }
  // A smaller budget gives a smaller picture.
  PromptOptions small;
  small.graph_max_tokens = 256;
  const ParsedPrompt ps = parse_prompt(
      build_prompt_messages(f.ctx(PromptMode::Graph, false), Catalog::builtin(), small));
  EXPECT_LE(ps.graph_picture->width() * ps.graph_picture->height(), 256 * kVisionTokenPixels);
}

TEST(Prompt, GraphModeListsOutputsUsagesAndNamedSourcesAndRoundTrips) {
  // A whole material: output nodes keep usage and identifier, a connection to a named output of
  // a multi-output node keeps the output's name, a node with no inputs has no "in:" field.
  const Graph g = read_compact_graph(R"(graph: lines
nodes:
- {id: noise, type: perlin_noise}
- {id: col, type: gradient, in: {input1: noise}}
- {id: split, type: rgba_split, in: {RGBA: col}}
- {id: mix, type: blend, in: {source: split.G, destination: noise}}
- {id: o1, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: col}}
)");
  std::vector<NodeState> states;
  for (const Node& n : g.nodes) {
    NodeState s;
    s.id = n.id;
    s.type = n.type;
    const NodeDef* def = Catalog::builtin().find(n.type);
    for (size_t k = 0; k < def->outputs.size(); ++k) s.color.push_back(n.id == "col");
    states.push_back(std::move(s));
  }
  GenerationContext c;
  c.mode = PromptMode::Graph;
  c.graph = &g;
  c.nodes = states;
  const json m = build_prompt_messages(c);
  EXPECT_EQ(m[0]["content"].get<std::string>().rfind("multimat-prompt/2 mode=graph\n", 0), 0u);
  const std::string list = m[1]["content"][0]["text"];
  EXPECT_EQ(list,
            "Graph so far (picture below); nodes as id: type; in: source -> input, ...; out: "
            "output types:\ngraph: lines\n"
            "- noise: perlin_noise; out: gray\n"
            "- col: gradient; in: noise -> input1; out: color\n"
            "- split: rgba_split; in: col -> RGBA; out: R=gray, G=gray, B=gray, A=gray\n"
            "- mix: blend; in: split.G -> source, noise -> destination; out: gray\n"
            "- o1: output; usage: baseColor; identifier: basecolor; in: col -> inputNodeOutput; "
            "out: gray");
  const ParsedPrompt p = parse_prompt(m);
  ASSERT_EQ(p.graph.nodes.size(), g.nodes.size());
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    EXPECT_EQ(p.graph.nodes[i].type, g.nodes[i].type);
    EXPECT_EQ(p.graph.nodes[i].inputs, g.nodes[i].inputs) << g.nodes[i].id;
    EXPECT_EQ(p.nodes[i].color, states[i].color) << g.nodes[i].id;
  }
  EXPECT_EQ(std::get<std::string>(p.graph.nodes[4].params.at("usage").value), "baseColor");
  EXPECT_EQ(std::get<std::string>(p.graph.nodes[4].params.at("identifier").value), "basecolor");
  EXPECT_EQ(p.graph.nodes[4].params.size(), 2u);
  // Malformed or dangling lines are refused.
  for (const std::string bad_line :
       {"- mix: blend; in: ghost -> source; out: gray", "- mix: blend; in: noise source; out: gray",
        "- mix: blend; colour: red; out: gray", "- mix: blend -> gray", "- mix: blend; out: pink",
        "- noise: blend; out: gray"}) {
    json b = m;
    std::string text = b[1]["content"][0]["text"];
    b[1]["content"][0]["text"] = text.substr(0, text.find("\n- o1")) + "\n" + bad_line;
    EXPECT_THROW(parse_prompt(b), UserError) << bad_line;
  }
}

TEST(Prompt, GraphPictureFastPngHasCairosPixels) {
  // The prompt's picture is encoded by encode_png_xrgb32 (fast zlib settings): the same pixels
  // as Cairo's own PNG writer and as the raster drawing.
  const Fixture f = make_fixture();
  VizGraph vg;
  for (size_t i = 0; i < f.states.size(); ++i) {
    VizNode n;
    n.title = f.states[i].type;
    n.subtitle = f.states[i].id;
    n.outputs = {{"output", bool(f.states[i].color[0])}};
    n.preview = f.states[i].preview;
    vg.nodes.push_back(std::move(n));
  }
  // A solid orange first preview shows the channel order.
  vg.nodes[0].preview = std::make_shared<Image>(test::color_image(140, 140, [](int, int, int k) {
    return std::array<float, 4>{0.9f, 0.4f, 0.1f, 1.f}[k];
  }));
  const VizStyle style;
  const VizLayout l = layout_graph(vg, style);
  VizDrawOptions slow, fast;
  fast.fast_png = true;
  const Image a = decode_png(draw_graph(vg, l, style, slow).bytes);
  const Image b = decode_png(draw_graph(vg, l, style, fast).bytes);
  const Image raster = draw_graph_image(vg, l, style);
  ASSERT_EQ(a.width(), b.width());
  ASSERT_EQ(a.height(), b.height());
  ASSERT_EQ(raster.width(), b.width());
  size_t differ_cairo = 0, differ_raster = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      for (int k = 0; k < 4; ++k) {
        differ_cairo += a.at(x, y)[k] != b.at(x, y)[k];
        differ_raster += std::abs(raster.at(x, y)[k] - b.at(x, y)[k]) > 1e-6f;
      }
  EXPECT_EQ(differ_cairo, 0u);
  EXPECT_EQ(differ_raster, 0u);
  const VizBox& box = l.boxes[0];
  const int px = static_cast<int>(box.x + box.w / 2);
  const int py = static_cast<int>(box.y + style.title_height + style.preview_pad + 70);
  EXPECT_NEAR(b.at(px, py)[0], 0.9f, 0.6f / 255);
  EXPECT_NEAR(b.at(px, py)[1], 0.4f, 0.6f / 255);
  EXPECT_NEAR(b.at(px, py)[2], 0.1f, 0.6f / 255);
}

TEST(Prompt, EmptyGraphTrainingExampleAndCompletionString) {
  Graph empty;
  empty.name = "new_material";
  GenerationContext c;
  c.graph = &empty;
  for (PromptMode mode : {PromptMode::Text, PromptMode::Mixed, PromptMode::Graph}) {
    c.mode = mode;
    const ParsedPrompt p = parse_prompt(build_prompt_messages(c));
    EXPECT_EQ(p.mode, mode);
    EXPECT_TRUE(p.graph.nodes.empty());
    EXPECT_EQ(p.graph.name, "new_material");
  }
  c.mode = PromptMode::Text;
  const json ex = build_training_example(c, "- {id: n1, type: uniform}\n");
  ASSERT_EQ(ex["messages"].size(), 3u);
  EXPECT_EQ(ex["messages"][2]["role"], "assistant");
  EXPECT_EQ(ex["messages"][2]["content"], "- {id: n1, type: uniform}");
  EXPECT_EQ(ex["messages"][0], build_prompt_messages(c)[0]);

  const Fixture f = make_fixture();
  const std::string s = build_prompt_text(f.ctx(PromptMode::Text, false));
  EXPECT_EQ(s.rfind("multimat-prompt/2 mode=text\n", 0), 0u);
  EXPECT_EQ(s.substr(s.size() - 11), "Next node:\n");
  EXPECT_EQ(parse_prompt_text(s).graph, f.graph);
  EXPECT_THROW(build_prompt_text(f.ctx(PromptMode::Mixed, false)), UserError);
  EXPECT_THROW(build_prompt_text(f.ctx(PromptMode::Text, true)), UserError);
}

TEST(Prompt, ForeignMessagesAreUserErrors) {
  const Fixture f = make_fixture();
  json m = build_prompt_messages(f.ctx(PromptMode::Text, false));
  json wrong_version = m;
  wrong_version[0]["content"] = "multimat-prompt/0 mode=text\n...";
  EXPECT_THROW(parse_prompt(wrong_version), UserError);
  json no_user = json::array({m[0]});
  EXPECT_THROW(parse_prompt(no_user), UserError);
  json bad_graph = m;
  bad_graph[1]["content"][0]["text"] = "Graph so far:\ngraph: x\nnodes:\n- {id: a, type: nope}\n";
  EXPECT_THROW(parse_prompt(bad_graph), UserError);
  json bad_image = build_prompt_messages(f.ctx(PromptMode::Text, true));
  bad_image[1]["content"][1]["image_url"]["url"] = "data:image/png;base64,@@@";
  EXPECT_THROW(parse_prompt(bad_image), UserError);
  EXPECT_THROW(parse_prompt(json::object()), UserError);
  EXPECT_THROW(parse_prompt_text("hello"), UserError);
}

TEST(Prompt, Base64KnownVectors) {
  EXPECT_EQ(base64_encode(""), "");
  EXPECT_EQ(base64_encode("f"), "Zg==");
  EXPECT_EQ(base64_encode("fo"), "Zm8=");
  EXPECT_EQ(base64_encode("foo"), "Zm9v");
  EXPECT_EQ(base64_encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64_decode("Zm9vYmE="), "fooba");
  std::string all;
  for (int i = 0; i < 256; ++i) all += static_cast<char>(i);
  EXPECT_EQ(base64_decode(base64_encode(all)), all);
  EXPECT_THROW(base64_decode("Zm9v!"), UserError);
}

}  // namespace
}  // namespace mm
