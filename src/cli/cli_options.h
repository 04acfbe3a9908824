#pragma once
// Options of all multimat subcommands, parsed into one struct from one declarative table
// (cli_options.cpp; see the comment at its top for how to add an option).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/image_diff.h"

namespace mm {

struct CliOptions {
  std::string command;                  // the subcommand name
  std::vector<std::string> positional;  // arguments that are not options
  bool help = false;
  bool version = false;
  bool quiet = false;

  // render, validate
  std::string graph;  // --graph: which graph of a multi-graph file

  // render
  std::string output;       // -o: output directory (render) or file (diff)
  std::optional<int> size;  // pixels a side (power of two)
  uint32_t seed = 0;
  std::vector<std::pair<std::string, std::string>> inputs;  // --input NAME=FILE, in order
  int threads = 0;                                          // 0: all hardware threads
  std::optional<uint64_t> memory_budget_mib;
  std::string format = "png8";  // png8 | png16 | exr
  // render: the PBR render and node previews (src/render/render_cli.h)
  std::string render_scene = "plane";     // --render: plane | sphere | none
  int render_size = 512;                  // --render-size
  std::string env;                        // --env: equirectangular EXR for the sphere
  std::string normal_format = "directx";  // --normal-format: directx | opengl
  std::string previews;                   // --previews: directory of per-node PNGs

  // viz, report: the graph picture (src/viz)
  bool svg = false;          // --svg
  int max_tokens = 6144;     // --max-tokens: vision tokens of 28x28 pixels
  bool no_previews = false;  // --no-previews

  // catalog
  bool json = false;
  bool versions = false;      // --versions
  std::string calibrate;      // compare --calibrate PHOTO_DIR
  std::string contact_sheet;  // --contact-sheet DIR

  // diff
  DiffThresholds diff;

  // prep, coverage, convert, info, render
  std::vector<std::string> package_paths;  // --package-path DIR, repeatable
  // render, validate, viz, report, coverage: folders reads are confined to (--sandbox DIR)
  std::vector<std::string> sandbox;
  bool strict = false;  // render: exit 1 when any graph or output failed (--strict)
  bool list = false;    // render: describe each graph instead of writing files (--list)

  // train
  std::string exclude_split;  // --exclude-split FILE

  // serve: the OpenAI-compatible API (src/models/openai_server.h)
  std::string host = "127.0.0.1";  // --host
  int port = 8080;                 // --port (0: any free port)

  // serve, generate
  std::string model;  // --model: embedded model file (empty: the default model)

  // generate: node-by-node synthesis (src/synth/search.h)
  std::string target;                          // --target: image of the material to reproduce
  std::string server;                          // --server URL of an OpenAI-compatible API
  std::string model_name;                      // --model-name on that server
  std::string server_flavour = "openai";       // --server-flavour: which grammar field it takes
  std::string api_key_env = "OPENAI_API_KEY";  // --api-key-env: variable holding the API key
  bool completions = false;                    // --completions: text mode via /v1/completions
  std::string synth_mode = "mixed";            // --mode: text | mixed | graph
  int num = 1;                                 // --num: samples
  bool no_tree_search = false;                 // --no-tree-search: the whole-graph baseline
  int max_nodes = 128;                         // --max-nodes
  double time_limit = 300;                     // --time-limit: seconds per sample
  bool time_limit_set = false;                 // --time-limit given (optimize's default differs)

  // optimize (src/optimize/param_fit.h)
  int max_evaluations = 0;              // --max-evaluations
  std::vector<std::string> fit_params;  // --params
  bool no_discrete = false;             // --no-discrete
  std::vector<int> optimize_sizes;      // --sizes
  int beam = 3;                         // --beam: partial graphs kept (with --target)
  bool no_optimize = false;             // --no-optimize (generate --target)
  bool no_retrieval = false;            // --no-retrieval (generate --target)
  std::string index;                    // --index: the retrieval index file
  std::string doc;                      // --doc (inverse-report)
  std::vector<std::string> sections;    // --sections (inverse-report)
};

struct CliOption {
  std::vector<std::string> names;     // e.g. {"-o", "--output"}; the first long one is canonical
  std::string value;                  // placeholder of the value ("N", "DIR"); empty: a flag
  std::string help;                   // one line
  std::vector<std::string> commands;  // subcommands it applies to; empty: all
  // Stores the value (empty for flags); throws UsageError for a bad value.
  std::function<void(CliOptions&, const std::string& value)> set;

  bool applies_to(const std::string& command) const;
};

// The table, in help order.
const std::vector<CliOption>& cli_option_table();
const CliOption* find_cli_option(const std::string& name);

// Parses argv[first..argc) for `command` into `out`. Throws UsageError.
void parse_cli_args(const std::string& command, int argc, char** argv, int first, CliOptions& out);

// Value parsers for setters; they name the option in their UsageError.
int64_t parse_int_option(const std::string& option, const std::string& value, int64_t min,
                         int64_t max);
double parse_float_option(const std::string& option, const std::string& value, double min,
                          double max);

}  // namespace mm
