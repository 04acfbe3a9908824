#pragma once
// The model interface of node-by-node synthesis (docs/synthesis.md). A model sees the
// conditioning (an optional target render), the graph generated so far and the prompt mode,
// and proposes candidates for the next node: the CompactSBS text of one node definition
// ("- {id: ..., type: ...}"), or the end-of-graph marker. The search (synth/search.h) parses,
// checks, repairs and executes every candidate; a model never needs to be right, only useful.
// A model that sends the prompt elsewhere (a server) asks for its parts (prompt_parts): synth
// builds them once per step and the model only transports them.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/image.h"
#include "graph/graph.h"

namespace mm {

// How the graph so far is shown to the model (DESIGN.md, "Two multimodal conditionings").
enum class PromptMode {
  Text,   // the graph so far as CompactSBS
  Mixed,  // every node's definition without parameters, its output type, and its 140² preview
  Graph,  // one picture of the graph so far, node boxes with previews (<= 6,144 vision tokens)
};
const char* prompt_mode_name(PromptMode m);  // "text", "mixed", "graph"
// Parses "text" / "mixed" / "graph"; throws UserError naming `field_for_errors` otherwise.
PromptMode parse_prompt_mode(const std::string& s, const std::string& field_for_errors = "mode");

// The text a model emits instead of a node when the material is complete.
inline constexpr const char* kEndOfGraph = "END";

// One generated node's state as the model sees it.
struct NodeState {
  std::string id;
  std::string type;         // catalog name
  std::vector<bool> color;  // per output of the node: colour (true) or grayscale (false)
  ImagePtr preview;         // 140² RGBA preview of its first output (null if none)
  // The preview's PNG data URI, encoded once when the node is accepted so that a prompt does
  // not re-encode every preview at every step (null: the prompt encodes `preview` itself).
  std::shared_ptr<const std::string> preview_uri;
};

// The parts of a step's prompt a model sends somewhere (Model::prompt_parts). Synth builds them
// once per step (synth/prompt.h, build_model_prompt); a backend only transports them.
struct PromptParts {
  bool messages = false;    // the chat messages (build_prompt_messages)
  bool completion = false;  // the prompt as one string for /v1/completions (build_prompt_text)
  bool grammar = false;     // the step's node grammar as GBNF (synth/grammar.h)
};

// What synth built of the step's prompt for the model: the parts it asked for.
struct ModelPrompt {
  nlohmann::json messages;   // [system, user] chat messages; null when not asked for
  std::string completion;    // empty when not asked for
  std::string grammar_gbnf;  // the constraint for servers that take one; empty: unconstrained
};

struct GenerationContext {
  PromptMode mode = PromptMode::Text;
  const Image* target = nullptr;  // 512² render of the target material (inverse generation)
  const Graph* graph = nullptr;   // the graph so far: header (name, exposed params) and nodes
  std::vector<NodeState> nodes;   // one per node of *graph, in the same order
  ModelPrompt prompt;             // the parts of the prompt the model asked for
};

struct SampleOptions {
  int n = 1;                 // candidates wanted (a model may return fewer)
  double temperature = 0.8;  // the paper's sampling settings
  double top_p = 0.95;
  uint64_t seed = 0;     // deterministic models: same context + seed -> same candidates
  int max_tokens = 512;  // one node definition
  double timeout_seconds = 60;
};

struct Candidate {
  std::string text;    // one node definition, or kEndOfGraph
  double logprob = 0;  // the model's log probability when it reports one (0: unknown)
  // The node itself when the model built it (in-process models): `text` is then its
  // write_compact_node line (without the newline), and the search takes the node instead of
  // reading the text again.
  std::optional<Node> node;
};

class Model {
 public:
  virtual ~Model() = default;
  // Throws UserError (naming the server/model) when the model cannot answer at all, e.g. a
  // server that keeps failing after its retries; returning garbage text is not an error here.
  virtual std::vector<Candidate> next_nodes(const GenerationContext& ctx,
                                            const SampleOptions& options) = 0;
  virtual std::string name() const = 0;
  // The prompt parts the model sends for `ctx` (filled into ctx.prompt before next_nodes); an
  // in-process model reads the context itself and asks for none.
  virtual PromptParts prompt_parts(const GenerationContext& ctx) const { return {}; }
};

}  // namespace mm
