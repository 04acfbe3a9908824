#pragma once
// Context features of the embedded model, shared by training (counting) and sampling, so that
// the model sees at generation exactly the features it counted (docs/embedded_model.md).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "catalog/catalog.h"
#include "core/image.h"
#include "eval/texture_distance.h"
#include "graph/graph.h"
#include "graph/validate.h"

namespace mm::embedded {

inline constexpr const char* kOutputToken = "output";  // "an output node comes next"
inline constexpr const char* kUnknownToken = "?";      // a type the catalog does not know
inline constexpr const char* kStartToken = "^";        // before the first node
inline constexpr std::array<const char*, 5> kPbrUsages = {"baseColor", "normal", "roughness",
                                                          "metallic", "height"};

// One node of the sequence as the features see it.
struct SeqNode {
  std::string id;
  std::string type;  // catalog name, or kUnknownToken
  const NodeDef* def = nullptr;
  bool output = false;
  std::string usage;                   // canonical usage of an output node
  std::vector<bool> color;             // per output: colour (true) or gray
  std::vector<std::string> out_names;  // output port names
  bool consumed = false;               // some later node (so far) reads it
};

// Builds the sequence of `g` (colours from `types`, or statically inferred when null).
std::vector<SeqNode> make_sequence(const Graph& g, const Catalog& catalog,
                                   const GraphTypes* types = nullptr);

std::string size_bucket(int i);      // "0" "1" "2" "3" "5" "9" "17" "33" "65" (lower bounds)
std::string distance_bucket(int d);  // "1" "2" "3" "5" "9" "17"
std::string port_key(PortType t);    // "gray" "color" "variant" "any"

// Context keys of the next node after seq[0..n).
struct StepKeys {
  std::string k3;  // prev2 prev1 outputs
  std::string k2;  // prev1 outputs
  std::string k1;  // outputs size open-ends
};
StepKeys step_keys(const std::vector<SeqNode>& seq);
// The PBR usages present, in kPbrUsages order, joined by ','.
std::string usage_key(const std::vector<SeqNode>& seq);
int output_count(const std::vector<SeqNode>& seq);
bool usage_present(const std::vector<SeqNode>& seq, const std::string& usage);
// Whether an output of this usage wants a colour image (baseColor, normal) or a gray one.
bool usage_wants_color(const std::string& usage);

// The CompactSBS text of one parameter value of `n` (as write_compact_node writes it), or empty
// when the parameter is at its default (elided) or cannot be written. Training counts values so.
std::string param_text(const Node& n, const std::string& param, const Catalog& catalog);
// The inverse, for sampling: the parameter `param` of a `type` node whose value is the CompactSBS
// text `text` (as param_text gives it), read by the CompactSBS reader; nullopt when it refuses
// the value. The two are the model's only bridge between value texts and the IR (CompactSBS
// reads and writes whole nodes only).
std::optional<Param> param_from_text(const std::string& type, const std::string& param,
                                     const std::string& text, const Catalog& catalog);

// ---- looks (docs/embedded_model.md, "Looks") ----
// What the current preview still lacks of the target, in texture-feature terms, as a short
// code: fine-scale and coarse-scale band energy (L: the target has much more, X: much less, =),
// colour (L: the target is much more saturated), direction (L: the target's spectrum is oriented
// and the preview's is not). Training counts the next node's type per code (the target: the
// graph's own capture render; the preview: the previous node's output); sampling reweights the
// type distribution by the counts' lift over the marginal.
inline constexpr int kLookSize = 64;  // analysis size of targets and previews
inline constexpr const char* kLookTable = "look";
std::string look_code(const TextureFeatures& target, const TextureFeatures& preview);
// The features of what an empty graph shows (a flat mid-grey preview).
const TextureFeatures& empty_preview_features();

}  // namespace mm::embedded
