#pragma once
// The embedded default model (docs/embedded_model.md): a smoothed count-based model of CompactSBS
// graphs learned from the repository's materials and the prepped corpus. It needs no server and
// no outside weights. It proposes the next node of a graph (type given context, where each input
// connects, parameter values given the type) or the end-of-graph marker, and only proposes what
// the constraint grammar allows: catalog types, their parameters with values of the right shape,
// inputs that reference nodes already in the graph.
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "catalog/catalog.h"
#include "graph/graph.h"
#include "synth/model.h"

namespace mm {

// context key -> outcome -> count
using CountTable = std::map<std::string, std::map<std::string, int64_t>>;

// Everything the model learned: integer counts only, so a model file is deterministic.
struct EmbeddedStats {
  static constexpr int kFormatVersion = 1;
  std::vector<std::string> sources;  // "file#graph" of every graph trained on, sorted
  int64_t graphs = 0, nodes = 0, connections = 0, params = 0;
  std::map<std::string, CountTable> tables;  // named tables (docs/embedded_model.md)

  int64_t count(const std::string& table, const std::string& context,
                const std::string& outcome) const;
  const std::map<std::string, int64_t>* row(const std::string& table,
                                            const std::string& context) const;
};

// Adds the counts of one graph (nodes in CompactSBS order, which is topological).
void train_on_graph(EmbeddedStats& stats, const Graph& g, const std::string& source,
                    const Catalog& catalog = Catalog::builtin());
// Adds the look counts of one graph (embedded_features.h, look_code): the graph evaluated at
// 64 px, its capture render the target, each node's type counted under the code of what the
// previous node's output still lacks of it. A graph that does not execute adds none.
void train_looks(EmbeddedStats& stats, const Graph& g, const Catalog& catalog = Catalog::builtin());

// The model file: versioned JSON with sorted keys; same stats -> same bytes.
std::string embedded_stats_to_json(const EmbeddedStats& stats);
// Throws UserError naming `file_for_errors` for anything that is not a model file of our version.
EmbeddedStats embedded_stats_from_json(std::string_view text, const std::string& file_for_errors);

// Training inputs: .yaml/.yml CompactSBS files, .sbs files (read and prepared as `multimat prep`
// does) and folders of them (searched recursively, in sorted order).
struct TrainOptions {
  std::vector<std::filesystem::path> inputs;
  std::filesystem::path exclude_split;  // materials/split.yaml: its held-out materials are refused
  bool looks = true;                    // also count looks (renders of every graph; train_looks)
  // Folder inputs silently skip held-out materials; a held-out file named explicitly is refused.
};
struct TrainReport {
  EmbeddedStats stats;
  std::vector<std::string> skipped;  // "file: reason" for files/graphs not used
  std::vector<std::string> held_out_skipped;
};
// Throws UserError for a missing input, an unreadable split file or a held-out material named
// explicitly.
TrainReport train_embedded_model(const TrainOptions& opts,
                                 const Catalog& catalog = Catalog::builtin());
// Held-out material names (file stems and graph names) listed by a split file.
std::vector<std::string> read_held_out_names(const std::filesystem::path& split_file);
// A human summary of what was learned (printed by `multimat train`).
std::string embedded_stats_summary(const EmbeddedStats& stats);

class EmbeddedModel : public Model {
 public:
  EmbeddedModel(EmbeddedStats stats, std::string name, const Catalog& catalog = Catalog::builtin());
  std::vector<Candidate> next_nodes(const GenerationContext& ctx,
                                    const SampleOptions& options) override;
  std::string name() const override { return name_; }
  const EmbeddedStats& stats() const { return stats_; }

  // The smoothed distribution over the next node type ("END" included) in `ctx`, before
  // temperature and top-p; sorted by decreasing probability (ties by name). For tests and docs.
  std::vector<std::pair<std::string, double>> type_distribution(const GenerationContext& ctx) const;

  struct Impl;  // the sampler's tables (embedded.cpp)

 private:
  EmbeddedStats stats_;
  std::string name_;
  const Catalog* catalog_;
  std::shared_ptr<Impl> impl_;
};

// Loads a model file (`path` empty: the default model the build trained). Throws UserError
// naming the file when it is missing or corrupt.
std::unique_ptr<Model> load_embedded_model(const std::string& path = {});
std::unique_ptr<EmbeddedModel> load_embedded_model_file(const std::string& path = {});
// Where the build put the default model: $MM_EMBEDDED_MODEL when set, else the build tree's
// models/default_model.json next to the executable (or the build tree this library was built in).
std::string default_embedded_model_path();

}  // namespace mm
