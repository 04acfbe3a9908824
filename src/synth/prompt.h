#pragma once
// Prompts of node-by-node synthesis as OpenAI-compatible chat messages (docs/prompts.md): one
// builder for the three conditionings (text, mixed, graph), used by the search for the models
// that send prompts (build_model_prompt) and by the dataset export for training, so a
// fine-tuned model sees the layout it was trained on.
// The inverse (parse_prompt) lets `multimat serve` hand a GenerationContext to any Model.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "catalog/catalog.h"
#include "core/image.h"
#include "graph/graph.h"
#include "synth/model.h"
#include "viz/draw.h"

namespace mm {

// Written first in the system message; bump it whenever the layout below changes.
inline constexpr const char* kPromptVersion = "multimat-prompt/2";

struct PromptOptions {
  int graph_max_tokens = kDefaultMaxTokens;  // graph mode: picture budget (28x28-pixel tokens)
};

// The chat messages asking for the next node of ctx.graph: [system, user]. Images are PNG data
// URIs; the target render (when set) comes first in the user message.
nlohmann::json build_prompt_messages(const GenerationContext& ctx,
                                     const Catalog& catalog = Catalog::builtin(),
                                     const PromptOptions& options = {});

// A training example: the same messages followed by the assistant's answer (one node line or
// kEndOfGraph), as the dataset export writes it (one JSON object {"messages": [...]}).
nlohmann::json build_training_example(const GenerationContext& ctx, const std::string& answer,
                                      const Catalog& catalog = Catalog::builtin(),
                                      const PromptOptions& options = {});

// The text-mode prompt as one string for /v1/completions (no images: text mode without a
// target only; UserError otherwise). The answer follows the final "Next node:\n".
std::string build_prompt_text(const GenerationContext& ctx,
                              const Catalog& catalog = Catalog::builtin());

// Fills ctx.prompt with the parts a model asks for (Model::prompt_parts), each built once: the
// chat messages, the completion string (as build_prompt_text), the GBNF of the step's node
// grammar (build_node_grammar of ctx.graph with its defaults). The search calls it at every
// step; a backend sends what it finds there.
void build_model_prompt(GenerationContext& ctx, const PromptParts& parts,
                        const Catalog& catalog = Catalog::builtin(),
                        const PromptOptions& options = {});

// Graph mode's picture of ctx.graph as PNG bytes: node boxes with the NodeStates' previews and
// gray/colour ports, within `max_tokens` vision tokens (drawn at every step of a search).
std::string graph_prompt_picture(const GenerationContext& ctx,
                                 const Catalog& catalog = Catalog::builtin(),
                                 int max_tokens = kDefaultMaxTokens);

// The system message's text for a mode (version line + instructions).
std::string prompt_system_text(PromptMode mode);

// The lines a prompt gives for one node: mixed mode's definition without parameters followed by
// its output types ("- {id: n2, type: blend, in: {...}} # color"), graph mode's list entry with
// its connections and output types ("- n2: blend; in: n0 -> source, n1 -> destination; out:
// color"; output nodes add "; usage: U; identifier: I" after the type).
std::string mixed_node_line(const Node& n, const NodeState& s,
                            const Catalog& catalog = Catalog::builtin());
std::string graph_node_line(const Node& n, const NodeState& s,
                            const Catalog& catalog = Catalog::builtin());

// What a prompt tells a model, recovered from its messages.
struct ParsedPrompt {
  PromptMode mode = PromptMode::Text;
  std::optional<Image> target;         // decoded target render
  Graph graph;                         // text: the full graph; mixed and graph: nodes and
                                       // connections without parameters (outputs keep usage
                                       // and identifier)
  std::vector<NodeState> nodes;        // one per graph node (previews in mixed mode)
  std::optional<Image> graph_picture;  // graph mode
  // A context pointing into this struct (valid while it lives and is not moved).
  GenerationContext context() const;
};

// Throws UserError (field "messages") for messages that are not a multimat prompt of our version.
ParsedPrompt parse_prompt(const nlohmann::json& messages,
                          const Catalog& catalog = Catalog::builtin());
ParsedPrompt parse_prompt_text(const std::string& prompt,
                               const Catalog& catalog = Catalog::builtin());

// PNG data URIs ("data:image/png;base64,...").
std::string png_data_uri(const Image& img);
std::string png_data_uri_from_bytes(const std::string& png_bytes);
Image decode_data_uri(const std::string& uri, const std::string& field_for_errors = "image_url");
std::string base64_encode(const std::string& bytes);
// Throws UserError naming `field_for_errors` for characters outside the alphabet.
std::string base64_decode(const std::string& text, const std::string& field_for_errors = "base64");

}  // namespace mm
