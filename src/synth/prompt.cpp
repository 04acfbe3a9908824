#include "synth/prompt.h"

#include <algorithm>
#include <array>

#include "compact/compact.h"
#include "core/diagnostic.h"
#include "graph/validate.h"
#include "io/image_io.h"
#include "synth/grammar.h"
#include "viz/graph_picture.h"
#include "viz/layout.h"

namespace mm {

namespace {

using json = nlohmann::json;

constexpr const char* kTargetText = "Target material (render):";
constexpr const char* kGraphText = "Graph so far:";
constexpr const char* kMixedText =
    "Graph so far (parameters omitted; each node is followed by its output types and preview):";
constexpr const char* kGraphModeText =
    "Graph so far (picture below); nodes as id: type; in: source -> input, ...; out: output "
    "types:";
constexpr const char* kNextText = "Next node:";
constexpr const char* kDataUriPrefix = "data:image/png;base64,";

const char* mode_instructions(PromptMode mode) {
  switch (mode) {
    case PromptMode::Text:
      return "The graph so far is given as CompactSBS text.";
    case PromptMode::Mixed:
      return "The graph so far is given node by node: each definition without its parameters, "
             "its output types (gray or color) and a 140x140 preview of its first output.";
    case PromptMode::Graph:
      return "The graph so far is given as one picture of its nodes with previews and their "
             "connections, with the list of node ids, types, connections (source -> input) and "
             "output types.";
  }
  return "";
}

json text_part(const std::string& s) {
  return json{{"type", "text"}, {"text", s}};
}
json image_part(const std::string& uri) {
  return json{{"type", "image_url"}, {"image_url", {{"url", uri}}}};
}

// "gray", or "name=gray, name2=color" for several outputs (names from the catalog).
std::string output_types_text(const Node& n, const NodeState& s, const Catalog& catalog) {
  if (s.color.empty()) return "none";
  const NodeDef* def = node_def(n, catalog);
  if (s.color.size() == 1) return s.color[0] ? "color" : "gray";
  std::string out;
  for (size_t k = 0; k < s.color.size(); ++k) {
    if (k) out += ", ";
    const std::string name =
        def && k < def->outputs.size() ? def->outputs[k].name : "output" + std::to_string(k);
    out += name + "=" + (s.color[k] ? "color" : "gray");
  }
  return out;
}

std::vector<bool> parse_output_types(const std::string& text, const std::string& line) {
  std::vector<bool> colors;
  if (text == "none") return colors;
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t end = text.find(", ", pos);
    std::string item = text.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    const size_t eq = item.find('=');
    if (eq != std::string::npos) item = item.substr(eq + 1);
    if (item == "color")
      colors.push_back(true);
    else if (item == "gray")
      colors.push_back(false);
    else
      throw UserError("", "messages", "bad output types '" + text + "' in line: " + line);
    if (end == std::string::npos) break;
    pos = end + 2;
  }
  return colors;
}

void check_context(const GenerationContext& ctx) {
  if (!ctx.graph) throw InternalError("prompt: GenerationContext without a graph");
  if (ctx.nodes.size() != ctx.graph->nodes.size())
    throw InternalError("prompt: GenerationContext has " + std::to_string(ctx.nodes.size()) +
                        " node states for " + std::to_string(ctx.graph->nodes.size()) + " nodes");
}

std::string graph_header(const Graph& g) {
  return "graph: " + (g.name.empty() ? std::string("material") : g.name);
}

// The part of a text that follows `header` + "\n"; UserError when it does not start so.
std::string after_header(const std::string& text, const std::string& header) {
  if (text.rfind(header + "\n", 0) != 0)
    throw UserError("", "messages", "expected a part starting with '" + header + "'");
  return text.substr(header.size() + 1);
}

std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> lines;
  size_t pos = 0;
  while (pos < s.size()) {
    size_t end = s.find('\n', pos);
    if (end == std::string::npos) end = s.size();
    lines.push_back(s.substr(pos, end - pos));
    pos = end + 1;
  }
  return lines;
}

std::string graph_name_of(const std::string& header_line) {
  if (header_line.rfind("graph: ", 0) != 0)
    throw UserError("", "messages", "expected 'graph: NAME', got: " + header_line);
  return header_line.substr(7);
}

}  // namespace

std::string graph_prompt_picture(const GenerationContext& ctx, const Catalog& catalog,
                                 int max_tokens) {
  check_context(ctx);
  VizGraph vg = viz_graph(*ctx.graph, catalog, nullptr, 0);
  for (size_t i = 0; i < vg.nodes.size(); ++i) {
    const NodeState& s = ctx.nodes[i];
    vg.nodes[i].preview = s.preview;
    for (size_t k = 0; k < vg.nodes[i].outputs.size() && k < s.color.size(); ++k)
      vg.nodes[i].outputs[k].color = s.color[k];
  }
  VizStyle style;
  const VizLayout layout = layout_graph(vg, style);
  VizDrawOptions d;
  d.max_tokens = max_tokens;
  d.format = VizFormat::Png;
  d.fast_png = true;  // drawn at every step of a graph-mode search
  return draw_graph(vg, layout, style, d).bytes;
}

std::string prompt_system_text(PromptMode mode) {
  return std::string(kPromptVersion) + " mode=" + prompt_mode_name(mode) +
         "\nYou design procedural materials as CompactSBS node graphs, one node at a time. " +
         mode_instructions(mode) +
         " Answer with exactly one new node definition on one line, \"- {id: ..., type: ...}\", "
         "whose inputs reference nodes of the graph so far, or with " +
         kEndOfGraph +
         " when the material is complete (outputs with usages baseColor, normal, roughness, "
         "metallic and height).";
}

std::string mixed_node_line(const Node& n, const NodeState& s, const Catalog& catalog) {
  Node bare = n;
  // Output nodes keep usage and identifier: they say which map the node is, not how it looks.
  std::map<std::string, Param> kept;
  for (const char* k : {"usage", "identifier"})
    if (n.type == "output" && n.params.count(k)) kept[k] = n.params.at(k);
  bare.params = std::move(kept);
  bare.fxmap.reset();
  bare.comment.clear();
  std::string line = write_compact_node(bare, catalog);
  if (!line.empty() && line.back() == '\n') line.pop_back();
  return line + " # " + output_types_text(n, s, catalog);
}

std::string graph_node_line(const Node& n, const NodeState& s, const Catalog& catalog) {
  std::string line = "- " + n.id + ": " + n.type;
  // Output nodes say which map they are (as in mixed mode): a model must know which usages
  // exist before it may end the graph.
  if (n.type == "output")
    for (const char* k : {"usage", "identifier"}) {
      auto it = n.params.find(k);
      const std::string* v =
          it == n.params.end() ? nullptr : std::get_if<std::string>(&it->second.value);
      if (v && !v->empty()) line += std::string("; ") + k + ": " + *v;
    }
  // Connections in the definition's input order (then any other slot, by name).
  std::vector<std::string> slots;
  if (const NodeDef* def = node_def(n, catalog))
    for (const auto& port : def->inputs)
      if (n.inputs.count(port.name)) slots.push_back(port.name);
  for (const auto& [slot, c] : n.inputs)
    if (std::find(slots.begin(), slots.end(), slot) == slots.end()) slots.push_back(slot);
  std::string in;
  for (const auto& slot : slots) {
    const Connection& c = n.inputs.at(slot);
    in += (in.empty() ? "" : ", ") + c.node + (c.output.empty() ? "" : "." + c.output) + " -> " +
          slot;
  }
  if (!in.empty()) line += "; in: " + in;
  return line + "; out: " + output_types_text(n, s, catalog);
}

nlohmann::json build_prompt_messages(const GenerationContext& ctx, const Catalog& catalog,
                                     const PromptOptions& options) {
  check_context(ctx);
  const Graph& g = *ctx.graph;
  json content = json::array();
  if (ctx.target) {
    content.push_back(text_part(kTargetText));
    content.push_back(image_part(png_data_uri(*ctx.target)));
  }
  switch (ctx.mode) {
    case PromptMode::Text:
      content.push_back(
          text_part(std::string(kGraphText) + "\n" + write_compact_graph(g, catalog)));
      break;
    case PromptMode::Mixed:
      content.push_back(text_part(std::string(kMixedText) + "\n" + graph_header(g)));
      for (size_t i = 0; i < g.nodes.size(); ++i) {
        content.push_back(text_part(mixed_node_line(g.nodes[i], ctx.nodes[i], catalog)));
        const NodeState& ns = ctx.nodes[i];
        if (ns.preview)
          content.push_back(
              image_part(ns.preview_uri ? *ns.preview_uri : png_data_uri(*ns.preview)));
      }
      break;
    case PromptMode::Graph: {
      std::string list = std::string(kGraphModeText) + "\n" + graph_header(g);
      for (size_t i = 0; i < g.nodes.size(); ++i)
        list += "\n" + graph_node_line(g.nodes[i], ctx.nodes[i], catalog);
      content.push_back(text_part(list));
      if (!g.nodes.empty())
        content.push_back(image_part(
            png_data_uri_from_bytes(graph_prompt_picture(ctx, catalog, options.graph_max_tokens))));
      break;
    }
  }
  content.push_back(text_part(kNextText));
  return json::array({json{{"role", "system"}, {"content", prompt_system_text(ctx.mode)}},
                      json{{"role", "user"}, {"content", std::move(content)}}});
}

nlohmann::json build_training_example(const GenerationContext& ctx, const std::string& answer,
                                      const Catalog& catalog, const PromptOptions& options) {
  json messages = build_prompt_messages(ctx, catalog, options);
  std::string a = answer;
  while (!a.empty() && (a.back() == '\n' || a.back() == ' ')) a.pop_back();
  messages.push_back(json{{"role", "assistant"}, {"content", a}});
  return json{{"messages", std::move(messages)}};
}

std::string build_prompt_text(const GenerationContext& ctx, const Catalog& catalog) {
  check_context(ctx);
  if (ctx.mode != PromptMode::Text || ctx.target)
    throw UserError("", "prompt",
                    "a completion prompt string has no images: only text mode without a target "
                    "can use /v1/completions (use the chat API for mixed, graph or a target)");
  return prompt_system_text(ctx.mode) + "\n\n" + kGraphText + "\n" +
         write_compact_graph(*ctx.graph, catalog) + kNextText + "\n";
}

void build_model_prompt(GenerationContext& ctx, const PromptParts& parts, const Catalog& catalog,
                        const PromptOptions& options) {
  check_context(ctx);
  if (parts.messages) ctx.prompt.messages = build_prompt_messages(ctx, catalog, options);
  if (parts.completion) ctx.prompt.completion = build_prompt_text(ctx, catalog);
  if (parts.grammar) ctx.prompt.grammar_gbnf = build_node_grammar(*ctx.graph, catalog).to_gbnf();
}

GenerationContext ParsedPrompt::context() const {
  GenerationContext ctx;
  ctx.mode = mode;
  ctx.target = target ? &*target : nullptr;
  ctx.graph = &graph;
  ctx.nodes = nodes;
  return ctx;
}

namespace {

PromptMode parse_system(const std::string& sys) {
  const std::string prefix = std::string(kPromptVersion) + " mode=";
  if (sys.rfind(prefix, 0) != 0) {
    const std::string first = sys.substr(0, sys.find('\n'));
    throw UserError(
        "", "messages",
        "the system message does not start with '" + prefix +
            "...' (a multimat prompt of this version); it starts with: " + first.substr(0, 80));
  }
  const size_t end = sys.find('\n');
  return parse_prompt_mode(
      sys.substr(prefix.size(), end == std::string::npos ? std::string::npos : end - prefix.size()),
      "messages");
}

void states_from_graph(ParsedPrompt& p, const Catalog& catalog) {
  // Text mode carries no output types: infer them as validation does (variant nodes follow their
  // inputs), so a served model sees the same gray/colour ends as one called in-process.
  const GraphTypes types = infer_types(p.graph, catalog);
  for (size_t i = 0; i < p.graph.nodes.size(); ++i) {
    const Node& n = p.graph.nodes[i];
    NodeState s;
    s.id = n.id;
    s.type = n.type;
    if (i < types.outputs.size() && !types.outputs[i].empty()) {
      for (PortType t : types.outputs[i]) s.color.push_back(t == PortType::Color);
    } else if (const NodeDef* def = node_def(n, catalog)) {
      for (const auto& o : def->outputs)
        s.color.push_back(o.type == PortType::Color ||
                          (o.type != PortType::Gray && def->variant_default == PortType::Color));
    }
    p.nodes.push_back(std::move(s));
  }
}

// "- id: type[; usage: U][; identifier: I][; in: src[.out] -> slot, ...]; out: types", as
// graph_node_line writes it.
std::pair<Node, NodeState> parse_graph_node_line(const std::string& line) {
  auto bad = [&]() {
    return UserError("", "messages",
                     "bad node line (expected '- id: type; in: source -> input, ...; out: "
                     "types'): " +
                         line);
  };
  const size_t colon = line.find(": ");
  const size_t out = line.rfind("; out: ");
  if (line.rfind("- ", 0) != 0 || colon == std::string::npos || out == std::string::npos ||
      out < colon)
    throw bad();
  Node n;
  NodeState s;
  s.color = parse_output_types(line.substr(out + 7), line);
  // The fields between the type and "; out: ", each introduced by "; key: ".
  std::string rest = line.substr(colon + 2, out - colon - 2);
  size_t cut = rest.find("; ");
  n.id = line.substr(2, colon - 2);
  n.type = rest.substr(0, cut);
  if (n.id.empty() || n.type.empty()) throw bad();
  while (cut != std::string::npos) {
    const size_t start = cut + 2;
    const size_t key_end = rest.find(": ", start);
    if (key_end == std::string::npos) throw bad();
    const std::string key = rest.substr(start, key_end - start);
    // A value runs to the next "; key: " of a known key (identifiers are free text).
    size_t next = std::string::npos;
    for (const char* k : {"; usage: ", "; identifier: ", "; in: "}) {
      const size_t at = rest.find(k, key_end + 2);
      if (at != std::string::npos) next = std::min(next, at);
    }
    const std::string value = rest.substr(
        key_end + 2, next == std::string::npos ? std::string::npos : next - key_end - 2);
    if (key == "usage" || key == "identifier") {
      Param prm;
      prm.value = value;
      n.params[key] = std::move(prm);
    } else if (key == "in") {
      size_t pos = 0;
      while (pos <= value.size()) {
        const size_t end = value.find(", ", pos);
        const std::string item =
            value.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
        const size_t arrow = item.find(" -> ");
        if (arrow == std::string::npos || arrow == 0 || arrow + 4 >= item.size()) throw bad();
        const std::string src = item.substr(0, arrow);
        const std::string slot = item.substr(arrow + 4);
        const size_t dot = src.find('.');
        Connection c;
        c.node = src.substr(0, dot);
        if (dot != std::string::npos) c.output = src.substr(dot + 1);
        if (c.node.empty() || !n.inputs.emplace(slot, c).second) throw bad();
        if (end == std::string::npos) break;
        pos = end + 2;
      }
    } else {
      throw bad();
    }
    cut = next;
  }
  s.id = n.id;
  s.type = n.type;
  return {std::move(n), std::move(s)};
}

}  // namespace

ParsedPrompt parse_prompt(const nlohmann::json& messages, const Catalog& catalog) {
  if (!messages.is_array() || messages.size() < 2)
    throw UserError("", "messages", "expected an array of a system and a user message");
  const json& sys = messages[0];
  if (!sys.is_object() || sys.value("role", "") != "system" || !sys.contains("content") ||
      !sys["content"].is_string())
    throw UserError("", "messages", "the first message must be the system message (a string)");
  ParsedPrompt p;
  p.mode = parse_system(sys["content"].get<std::string>());
  const json& user = messages[1];
  if (!user.is_object() || user.value("role", "") != "user" || !user.contains("content"))
    throw UserError("", "messages", "the second message must be the user message");
  json parts = user["content"];
  if (parts.is_string()) parts = json::array({text_part(parts.get<std::string>())});
  if (!parts.is_array()) throw UserError("", "messages", "the user content must be an array");

  // Flatten to (kind, payload) for a simple cursor.
  struct Part {
    bool image = false;
    std::string s;
  };
  std::vector<Part> ps;
  for (const json& part : parts) {
    const std::string type = part.is_object() ? part.value("type", "") : "";
    if (type == "text" && part.contains("text") && part["text"].is_string())
      ps.push_back({false, part["text"].get<std::string>()});
    else if (type == "image_url" && part.contains("image_url") && part["image_url"].is_object() &&
             part["image_url"].contains("url") && part["image_url"]["url"].is_string())
      ps.push_back({true, part["image_url"]["url"].get<std::string>()});
    else
      throw UserError("", "messages", "unexpected user content part: " + part.dump().substr(0, 80));
  }
  size_t i = 0;
  auto need = [&](bool image) -> const Part& {
    if (i >= ps.size() || ps[i].image != image)
      throw UserError("", "messages",
                      std::string("the user message ends early or misses an expected ") +
                          (image ? "image" : "text") + " part (part " + std::to_string(i) + ")");
    return ps[i++];
  };
  if (i < ps.size() && !ps[i].image && ps[i].s == kTargetText) {
    ++i;
    p.target = decode_data_uri(need(true).s, "target image");
  }
  switch (p.mode) {
    case PromptMode::Text: {
      p.graph = read_compact_graph(after_header(need(false).s, kGraphText), catalog, "prompt");
      states_from_graph(p, catalog);
      break;
    }
    case PromptMode::Mixed: {
      const auto lines = split_lines(after_header(need(false).s, kMixedText));
      if (lines.empty()) throw UserError("", "messages", "mixed prompt without a graph header");
      p.graph.name = graph_name_of(lines[0]);
      while (i < ps.size() && !ps[i].image && ps[i].s != kNextText) {
        const std::string line = ps[i++].s;
        const size_t cut = line.rfind("} # ");
        if (cut == std::string::npos)
          throw UserError("", "messages", "mixed node line without output types: " + line);
        Node n = read_compact_node(line.substr(0, cut + 1), catalog);
        NodeState s;
        s.id = n.id;
        s.type = n.type;
        s.color = parse_output_types(line.substr(cut + 4), line);
        if (i < ps.size() && ps[i].image)
          s.preview = std::make_shared<Image>(decode_data_uri(ps[i++].s, "preview of " + n.id));
        if (p.graph.find(n.id))
          throw UserError(n.id, "messages", "node id '" + n.id + "' appears twice");
        p.graph.nodes.push_back(std::move(n));
        p.nodes.push_back(std::move(s));
      }
      break;
    }
    case PromptMode::Graph: {
      const auto lines = split_lines(after_header(need(false).s, kGraphModeText));
      if (lines.empty()) throw UserError("", "messages", "graph prompt without a graph header");
      p.graph.name = graph_name_of(lines[0]);
      for (size_t k = 1; k < lines.size(); ++k) {
        auto [n, s] = parse_graph_node_line(lines[k]);
        if (p.graph.find(n.id))
          throw UserError(n.id, "messages", "node id '" + n.id + "' appears twice");
        for (const auto& [slot, c] : n.inputs)
          if (!p.graph.find(c.node))
            throw UserError(n.id, "messages",
                            "input '" + slot + "' references '" + c.node +
                                "', which is not an earlier node: " + lines[k]);
        p.graph.nodes.push_back(std::move(n));
        p.nodes.push_back(std::move(s));
      }
      if (!p.graph.nodes.empty()) p.graph_picture = decode_data_uri(need(true).s, "graph picture");
      break;
    }
  }
  const Part& last = need(false);
  if (last.s != kNextText)
    throw UserError("", "messages",
                    std::string("the user message must end with '") + kNextText + "'");
  if (i != ps.size())
    throw UserError("", "messages", "unexpected parts after '" + std::string(kNextText) + "'");
  return p;
}

ParsedPrompt parse_prompt_text(const std::string& prompt, const Catalog& catalog) {
  ParsedPrompt p;
  p.mode = parse_system(prompt);
  if (p.mode != PromptMode::Text)
    throw UserError("", "prompt", "a completion prompt string must be in text mode");
  const std::string head = std::string("\n\n") + kGraphText + "\n";
  const size_t at = prompt.find(head);
  const std::string tail = std::string(kNextText) + "\n";
  if (at == std::string::npos || prompt.size() < tail.size() ||
      prompt.compare(prompt.size() - tail.size(), tail.size(), tail) != 0)
    throw UserError("", "prompt",
                    "expected '" + std::string(kGraphText) + "' and a final '" + kNextText + "'");
  const size_t start = at + head.size();
  p.graph = read_compact_graph(prompt.substr(start, prompt.size() - tail.size() - start), catalog,
                               "prompt");
  states_from_graph(p, catalog);
  return p;
}

std::string base64_encode(const std::string& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const uint32_t v =
        (uint8_t(bytes[i]) << 16) | (uint8_t(bytes[i + 1]) << 8) | uint8_t(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += kAlphabet[(v >> s) & 63];
  }
  if (i + 1 == bytes.size()) {
    const uint32_t v = uint8_t(bytes[i]) << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const uint32_t v = (uint8_t(bytes[i]) << 16) | (uint8_t(bytes[i + 1]) << 8);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

std::string base64_decode(const std::string& text, const std::string& field_for_errors) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::string out;
  uint32_t acc = 0;
  int bits = 0;
  size_t pad = 0;
  for (char c : text) {
    if (c == '=') {
      ++pad;
      continue;
    }
    if (c == '\n' || c == '\r') continue;
    const int v = value(c);
    if (v < 0 || pad)
      throw UserError("", field_for_errors, "not base64 (bad character or data after '=')");
    acc = (acc << 6) | uint32_t(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((acc >> bits) & 0xff);
    }
  }
  if (pad > 2) throw UserError("", field_for_errors, "not base64 (too much padding)");
  return out;
}

std::string png_data_uri_from_bytes(const std::string& png_bytes) {
  return kDataUriPrefix + base64_encode(png_bytes);
}

std::string png_data_uri(const Image& img) {
  return png_data_uri_from_bytes(encode_png(img, PngBits::Eight));
}

Image decode_data_uri(const std::string& uri, const std::string& field_for_errors) {
  const std::string prefix = kDataUriPrefix;
  if (uri.rfind(prefix, 0) != 0)
    throw UserError("", field_for_errors,
                    "expected a PNG data URI (" + prefix + "...), got: " + uri.substr(0, 40));
  return decode_png(base64_decode(uri.substr(prefix.size()), field_for_errors), field_for_errors);
}

}  // namespace mm
