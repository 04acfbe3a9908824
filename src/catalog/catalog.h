#pragma once
// The node catalog: every node type as data (loaded from the YAML files under catalog/, which
// are compiled into the binary). One source of truth for the readers and writers, validation,
// repair, grammars, docs and the engine's implementation registry.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "core/value.h"

namespace mm {

// Type of an image port. Variant ports are gray or color depending on the node's mode. Any
// (inputs only) takes either, independently of the mode: the input arrives with its source's
// channel count (Designer's processor and channel-shuffle inputs).
enum class PortType : uint8_t { Gray, Color, Variant, Any };
std::string_view port_type_name(PortType t);

enum class NodeKind : uint8_t {
  Atomic,   // a Substance atomic filter (compFilter)
  Library,  // an sbs:// library graph instance (compInstance)
  Input,    // a graph image input (compInputBridge)
  Output,   // a graph output (compOutputBridge)
};
std::string_view node_kind_name(NodeKind k);

// Whether a model may generate nodes of a type: the entry's `generate:` field, the one source of
// the generable node set for the constraint grammar (synth/grammar.h), the embedded model
// (models/embedded.h), the prompts and their tests (docs/constrained_decoding.md, "Which types").
// The rule: a type is generated unless one node definition line cannot make a useful node of it.
enum class Generate : uint8_t {
  // `generate: yes` (the default): the grammar offers it and the embedded model proposes it.
  Yes,
  // `generate: allowed`: the grammar offers it (a served model may write it and the search
  // checks and executes it), but the embedded model never proposes it: its output only matters
  // through value connections, or it needs text the prior cannot sensibly pick (`text`,
  // `valueprocessor`).
  Allowed,
  // `generate: no`: never generated, not in the grammar: the node is not one line (`fxmaps`: its
  // quadtree), needs a resource file (`bitmap`, `svg`), or is a graph input (every `kind: input`
  // entry says so; the loader checks it). Outputs are generated in their fixed form
  // (`output, usage: U, identifier: I, in: {...}`), whatever the field says.
  No,
};
std::string_view generate_name(Generate g);  // "yes", "allowed", "no"

// How inheritable common parameters are resolved (Substance's relativeTo).
enum class Inherit : uint8_t { Absolute = 0, RelativeToParent = 1, RelativeToInput = 2 };

struct PortDef {
  std::string name;  // slot identifier as in .sbs
  PortType type = PortType::Variant;
  bool primary = false;   // decides size inheritance ("relative to input")
  bool required = false;  // validation fails when unconnected
  // Output only: carries a value (a 1x1 image of its components) for value connections, not an
  // image: exempt from the 8/16-bit clamp and from gray/colour mode inference.
  bool value = false;
  std::string doc;
  // Former names (older packages of a library graph); readers map them to `name`.
  std::vector<std::string> aliases;
};

struct ParamDef {
  std::string name;  // identifier as in .sbs
  ValueType type = ValueType::Float;
  Value default_value = 0.f;
  // Type in gray mode of a parameter whose value type follows the node's colour mode (Designer's
  // "any" parameters: float in gray, float4 in colour). Values are stored as `type`; a gray-mode
  // function of this type is widened to `type` (the node reads component 0).
  std::optional<ValueType> gray_type;
  // Soft range (slider range; values outside are allowed but warned about) and hard range
  // (values outside are an error), per component.
  std::optional<double> min, max;
  std::optional<double> hard_min, hard_max;
  std::vector<std::string> enum_labels;         // for enums (type Int): label of index i
  std::vector<int> enum_values;                 // stored index of label i when not 0..n-1 (sparse)
  bool common = false;                          // one of the common (base) parameters
  Inherit default_inherit = Inherit::Absolute;  // for common inheritable parameters
  bool inheritable = false;
  std::string doc;
  // Former identifiers (older packages of a library graph); readers map them to `name`.
  std::vector<std::string> aliases;

  bool is_enum() const { return !enum_labels.empty(); }
  // Index of `label`, or nullopt.
  std::optional<int> enum_value(std::string_view label) const;
  // Label of stored value v, or nullopt.
  const std::string* enum_label(int v) const;
};

struct NodeDef;

// How one parameter of an older form of a library graph maps to the current entry
// (docs/catalog_versions.md).
struct ParamMapping {
  std::string file_name;  // identifier in files of that form
  std::string to;         // current parameter; empty: kept under file_name (`ignored`)
  std::map<int, std::string> enum_map;  // file's stored value -> current label (empty: same)
  double scale = 1, offset = 0;         // current = file * scale + offset, per component
  bool splat = false;                   // a scalar in the file, every component now
  int component = -1;  // the current parameter takes this lane of the file's vector; the file's
                       // value is kept under file_name for the other lanes
  // Kept parameters (ignored, or the carrier of `component`): type and default in the file.
  ValueType type = ValueType::Float;
  Value default_value = 0.f;
  std::string ignored;  // why it has no effect here (ignored parameters)

  bool kept() const { return to.empty() || component >= 0; }
  bool identity() const {
    return enum_map.empty() && scale == 1 && offset == 0 && !splat && component < 0;
  }
};

// An older form of a library graph that the entry answers to: another package or graph
// identifier, other output, input and parameter names, other enum values and units.
struct NodeVersion {
  std::string id;          // recorded on the nodes read in this form (Node::version)
  std::string package;     // dependency path of instances in this form
  std::string graph;       // graph identifier in that package
  std::string source;      // where the facts come from
  bool exclusive = false;  // only the listed names exist (current names do not pass through)
  std::map<std::string, std::string> outputs;  // file name -> current; "" = not implemented
  std::map<std::string, std::string> inputs;   // file slot -> current
  std::vector<ParamMapping> params;
  std::map<std::string, Value> defaults;  // current names and units

  const ParamMapping* from_file(std::string_view file_name) const;
  // The mapping whose current parameter is `name` (not kept-only ones), or null.
  const ParamMapping* to_current(std::string_view name) const;
  // Current output/input name of a file name, and back; nullopt when the form has no such
  // name (pass-through names of a non-exclusive form are returned unchanged when `def` has them).
  std::optional<std::string> output_from_file(std::string_view file_name, const NodeDef& def) const;
  std::string output_to_file(std::string_view current) const;
  std::optional<std::string> input_from_file(std::string_view file_slot, const NodeDef& def) const;
  std::string input_to_file(std::string_view current) const;
};

struct NodeDef {
  std::string name;  // catalog name used in CompactSBS (`blend`, `perlin_noise`)
  NodeKind kind = NodeKind::Atomic;
  std::string label;  // Designer's display name
  std::string doc;    // one line
  std::string category;
  // Substance identity.
  std::string sbs_filter;   // atomic: compFilter `filter`
  std::string sbs_package;  // library: sbs://package.sbs
  std::string sbs_graph;    // library: graph identifier inside the package
  std::vector<PortDef> inputs;
  std::vector<PortDef> outputs;
  std::vector<ParamDef> params;  // node params followed by the common params
  // Variant ports resolve from this bool parameter (true = color) when set, otherwise from the
  // connected variant inputs, otherwise `variant_default`.
  std::string mode_param;
  PortType variant_default = PortType::Color;
  std::string implementation_note;  // where our algorithm departs from or guesses Substance's
  // Custom interfaces only: why nodes of this type cannot execute (an instance whose package
  // could not be found, an interface that fits no catalog version); the engine reports it.
  std::string unavailable;
  // Older forms of a library graph (docs/catalog_versions.md).
  std::vector<NodeVersion> versions;
  Generate generate = Generate::Yes;  // `generate:` (see Generate)
  const NodeVersion* find_version(std::string_view id) const;

  const ParamDef* find_param(std::string_view name) const;
  const PortDef* find_input(std::string_view name) const;
  const PortDef* find_output(std::string_view name) const;
  // Same, also matching a former name (`aliases`); for readers of older files.
  const ParamDef* find_param_or_alias(std::string_view name) const;
  const PortDef* find_output_or_alias(std::string_view name) const;
  const PortDef* find_input_or_alias(std::string_view name) const;
  int input_index(std::string_view name) const;   // -1 if absent
  int output_index(std::string_view name) const;  // -1 if absent
  const PortDef* primary_input() const;
};

class Catalog {
 public:
  // The built-in catalog (parsed once from the embedded YAML).
  static const Catalog& builtin();

  // Parses catalog YAML documents (one node or a list per document). Collects every problem
  // instead of stopping at the first; throws UserError listing them if any.
  static Catalog from_yaml(const std::vector<std::pair<std::string, std::string>>& files);

  const NodeDef* find(std::string_view name) const;
  // Lookup by Substance identity.
  const NodeDef* find_atomic(std::string_view filter) const;
  const NodeDef* find_library(std::string_view graph_identifier) const;

  const std::vector<std::shared_ptr<const NodeDef>>& nodes() const { return nodes_; }
  const std::vector<ParamDef>& common_params() const { return common_; }

  void add(NodeDef def);  // replaces an entry of the same name

 private:
  std::vector<std::shared_ptr<const NodeDef>> nodes_;
  std::map<std::string, size_t, std::less<>> by_name_;
  std::vector<ParamDef> common_;
};

// JSON listing of the catalog (`multimat catalog --json`).
std::string catalog_to_json(const Catalog& c);

}  // namespace mm
