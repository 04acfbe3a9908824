// The option table of every multimat subcommand.
//
// To add an option:
//   1. add a field (with its default) to CliOptions in cli_options.h;
//   2. add one row below: names (short and/or long), the value placeholder ("" for a flag), a
//      one-line help, the subcommands it applies to ({} = all), and a setter that parses the
//      string (use parse_int_option / parse_float_option, or throw UsageError naming the option).
// Help (`multimat <cmd> --help`) and parsing are generated from this table; an option given to
// a subcommand it does not apply to is a usage error.
#include "cli/cli_options.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "cli/cli.h"

namespace mm {

namespace {

const std::vector<CliOption>& build_table() {
  static const std::vector<CliOption> table = {
      {{"-h", "--help"},
       "",
       "show help for the command and exit",
       {},
       [](CliOptions& o, const std::string&) { o.help = true; }},
      {{"--version"},
       "",
       "print the version and exit",
       {},
       [](CliOptions& o, const std::string&) { o.version = true; }},
      {{"-q", "--quiet"},
       "",
       "no progress output, even on a terminal",
       {},
       [](CliOptions& o, const std::string&) { o.quiet = true; }},

      {{"-g", "--graph"},
       "NAME",
       "the graph to use when the file holds several",
       {"render", "validate", "convert", "viz", "report", "optimize"},
       [](CliOptions& o, const std::string& v) { o.graph = v; }},
      {{"-o", "--output"},
       "PATH",
       "render, prep, report, optimize: output directory (created if missing); diff: difference "
       "image "
       "written on failure; viz, trace: the picture file; train: the model file; generate: the "
       "samples' directory",
       {"render", "diff", "prep", "viz", "report", "train", "generate", "trace", "optimize",
        "inverse-report"},
       [](CliOptions& o, const std::string& v) {
         if (v.empty()) throw UsageError("option --output: empty path");
         o.output = v;
       }},
      {{"-s", "--size"},
       "N",
       "output size in pixels, a power of two from 1 to 8192 (default: the graph's, else 512; "
       "viz: 256; compare: the analysis size, 256)",
       {"render", "viz", "report", "generate", "compare", "optimize", "index"},
       [](CliOptions& o, const std::string& v) {
         int64_t n = parse_int_option("--size", v, 1, INT64_MAX);
         if (n > 8192)
           throw UsageError("option --size: " + v + " is over the limit of 8192 pixels");
         if ((n & (n - 1)) != 0)
           throw UsageError("option --size: " + v + " is not a power of two (e.g. 256, 512, 1024)");
         o.size = static_cast<int>(n);
       }},
      {{"--seed"},
       "N",
       "random seed (default 0)",
       {"render", "viz", "report", "generate", "optimize", "index", "inverse-report"},
       [](CliOptions& o, const std::string& v) {
         o.seed = static_cast<uint32_t>(parse_int_option("--seed", v, 0, UINT32_MAX));
       }},
      {{"-i", "--input"},
       "NAME=FILE",
       "bind graph image input NAME to a PNG or EXR file (repeatable)",
       {"render"},
       [](CliOptions& o, const std::string& v) {
         auto eq = v.find('=');
         if (eq == std::string::npos || eq == 0 || eq + 1 == v.size())
           throw UsageError("option --input: expected NAME=FILE, got '" + v + "'");
         std::string name = v.substr(0, eq);
         for (const auto& [n, f] : o.inputs)
           if (n == name) throw UsageError("option --input: input '" + name + "' bound twice");
         o.inputs.emplace_back(name, v.substr(eq + 1));
       }},
      {{"-j", "--threads"},
       "N",
       "worker threads (default: all hardware threads)",
       {"render", "optimize"},
       [](CliOptions& o, const std::string& v) {
         o.threads = static_cast<int>(parse_int_option("--threads", v, 1, 1024));
       }},
      {{"--memory-budget"},
       "MIB",
       "refuse graphs whose images need more than MIB MiB (default 8192)",
       {"render"},
       [](CliOptions& o, const std::string& v) {
         o.memory_budget_mib =
             static_cast<uint64_t>(parse_int_option("--memory-budget", v, 1, int64_t(1) << 30));
       }},
      {{"-f", "--format"},
       "FMT",
       "output file format: png8 (default), png16 or exr",
       {"render"},
       [](CliOptions& o, const std::string& v) {
         if (v != "png8" && v != "png16" && v != "exr")
           throw UsageError("option --format: '" + v + "' is not one of png8, png16, exr");
         o.format = v;
       }},
      {{"--render"},
       "SCENE",
       "render.png next to the maps: plane (default), sphere, capture (the comparison render of "
       "inverse generation) or none",
       {"render"},
       [](CliOptions& o, const std::string& v) {
         if (v != "plane" && v != "sphere" && v != "capture" && v != "none")
           throw UsageError("option --render: '" + v +
                            "' is not one of plane, sphere, capture, none");
         o.render_scene = v;
       }},
      {{"--render-size"},
       "N",
       "render.png width and height in pixels, 1 to 8192 (default 512)",
       {"render"},
       [](CliOptions& o, const std::string& v) {
         o.render_size = static_cast<int>(parse_int_option("--render-size", v, 1, 8192));
       }},
      {{"--env"},
       "FILE",
       "equirectangular EXR lighting the sphere (default: a procedural sky)",
       {"render"},
       [](CliOptions& o, const std::string& v) {
         if (v.empty()) throw UsageError("option --env: empty path");
         o.env = v;
       }},
      {{"--normal-format"},
       "FMT",
       "normal map convention: directx (default, green down) or opengl",
       {"render"},
       [](CliOptions& o, const std::string& v) {
         if (v != "directx" && v != "opengl")
           throw UsageError("option --normal-format: '" + v + "' is not one of directx, opengl");
         o.normal_format = v;
       }},
      {{"--previews"},
       "DIR",
       "write a 140x140 preview PNG of every node to DIR/<node id>.png",
       {"render"},
       [](CliOptions& o, const std::string& v) {
         if (v.empty()) throw UsageError("option --previews: empty path");
         o.previews = v;
       }},

      {{"--svg"},
       "",
       "viz: write SVG instead of PNG",
       {"viz"},
       [](CliOptions& o, const std::string&) { o.svg = true; }},
      {{"--max-tokens"},
       "N",
       "viz, report: picture at most N vision tokens of 28x28 pixels (default 6144)",
       {"viz", "report"},
       [](CliOptions& o, const std::string& v) {
         o.max_tokens = static_cast<int>(parse_int_option("--max-tokens", v, 1, 1 << 20));
       }},
      {{"--no-previews"},
       "",
       "viz: node boxes without preview thumbnails (the graph is not evaluated)",
       {"viz"},
       [](CliOptions& o, const std::string&) { o.no_previews = true; }},

      {{"--json"},
       "",
       "print the catalog as JSON",
       {"catalog"},
       [](CliOptions& o, const std::string&) { o.json = true; }},
      {{"--calibrate"},
       "DIR",
       "calibrate the texture distance on the photographs of DIR (scripts/photos.sh)",
       {"compare"},
       [](CliOptions& o, const std::string& v) {
         if (v.empty()) throw UsageError("option --calibrate: empty path");
         o.calibrate = v;
       }},
      {{"--versions"},
       "",
       "print the older forms (package names, interfaces) each library node answers to, as "
       "Markdown (docs/library_versions.md)",
       {"catalog"},
       [](CliOptions& o, const std::string&) { o.versions = true; }},
      {{"--contact-sheet"},
       "DIR",
       "render every library and atomic node at its defaults: DIR/contact_sheet.md and one PNG "
       "per category",
       {"catalog"},
       [](CliOptions& o, const std::string& v) {
         if (v.empty()) throw UsageError("option --contact-sheet: empty path");
         o.contact_sheet = v;
       }},

      {{"--package-path"},
       "DIR",
       "a folder searched (recursively, by exact file name) for a dependency not found where the "
       "package says: the source X.sbs of a dependency on X.sbsar or a missing X.sbs, and bitmaps "
       "saved on another machine; repeatable",
       {"prep", "coverage", "info", "render", "viz", "report", "optimize"},
       [](CliOptions& o, const std::string& v) {
         if (v.empty()) throw UsageError("option --package-path: empty path");
         o.package_paths.push_back(v);
       }},
      {{"--sandbox"},
       "DIR",
       "confine every file read (the package, its dependencies, bitmaps, fonts) to DIR and the "
       "--package-path folders, for packages you do not trust; repeatable",
       {"render", "validate", "viz", "report", "convert", "info", "optimize"},
       [](CliOptions& o, const std::string& v) {
         if (v.empty()) throw UsageError("option --sandbox: empty path");
         o.sandbox.push_back(v);
       }},
      {{"--strict"},
       "",
       "exit status 1 when any graph or output could not be rendered (default: only when "
       "nothing rendered)",
       {"render"},
       [](CliOptions& o, const std::string&) { o.strict = true; }},
      {{"--list"},
       "",
       "for each graph: its outputs, inputs, the dependencies it uses and whether it renders "
       "(evaluated at --size, nothing written)",
       {"render"},
       [](CliOptions& o, const std::string&) { o.list = true; }},
      {{"--exclude-split"},
       "FILE",
       "a split file (materials/split.yaml) whose held-out materials are never trained on",
       {"train", "index"},
       [](CliOptions& o, const std::string& v) {
         if (v.empty()) throw UsageError("option --exclude-split: empty path");
         o.exclude_split = v;
       }},

      {{"--host"},
       "HOST",
       "serve: address to listen on (default 127.0.0.1)",
       {"serve"},
       [](CliOptions& o, const std::string& v) {
         if (v.empty()) throw UsageError("option --host: empty address");
         o.host = v;
       }},
      {{"--port"},
       "P",
       "serve: TCP port (default 8080; 0: any free port)",
       {"serve"},
       [](CliOptions& o, const std::string& v) {
         o.port = static_cast<int>(parse_int_option("--port", v, 0, 65535));
       }},
      {{"--model"},
       "PATH",
       "serve, generate, inverse-report: embedded model file (default: the model the build "
       "trained; generate also takes 'embedded' for it)",
       {"serve", "generate", "inverse-report"},
       [](CliOptions& o, const std::string& v) {
         if (v.empty()) throw UsageError("option --model: empty path");
         o.model = v;
       }},

      {{"--target"},
       "IMAGE",
       "generate, optimize: PNG or EXR image of the material to reproduce (a render or a "
       "photograph)",
       {"generate", "optimize"},
       [](CliOptions& o, const std::string& v) {
         if (v.empty()) throw UsageError("option --target: empty path");
         o.target = v;
       }},
      {{"--server"},
       "URL",
       "generate: an OpenAI-compatible server (vLLM, SGLang, llama.cpp, Ollama, hosted APIs)",
       {"generate"},
       [](CliOptions& o, const std::string& v) {
         if (v.empty()) throw UsageError("option --server: empty URL");
         o.server = v;
       }},
      {{"--model-name"},
       "NAME",
       "generate: the model's name on --server",
       {"generate"},
       [](CliOptions& o, const std::string& v) {
         if (v.empty()) throw UsageError("option --model-name: empty name");
         o.model_name = v;
       }},
      {{"--server-flavour"},
       "NAME",
       "generate: the server's kind, which decides the grammar field: llamacpp, vllm, sglang or "
       "openai (default: no grammar)",
       {"generate"},
       [](CliOptions& o, const std::string& v) {
         if (v != "llamacpp" && v != "vllm" && v != "sglang" && v != "openai")
           throw UsageError("option --server-flavour: '" + v +
                            "' is not llamacpp, vllm, sglang or openai");
         o.server_flavour = v;
       }},
      {{"--api-key-env"},
       "VAR",
       "generate: environment variable holding the server's API key (default OPENAI_API_KEY)",
       {"generate"},
       [](CliOptions& o, const std::string& v) {
         if (v.empty()) throw UsageError("option --api-key-env: empty name");
         o.api_key_env = v;
       }},
      {{"--completions"},
       "",
       "generate: text mode through /v1/completions (a prompt string) instead of chat",
       {"generate"},
       [](CliOptions& o, const std::string&) { o.completions = true; }},
      {{"--mode"},
       "MODE",
       "generate: how the graph so far is shown to the model: text, mixed (default) or graph",
       {"generate"},
       [](CliOptions& o, const std::string& v) {
         if (v != "text" && v != "mixed" && v != "graph")
           throw UsageError("option --mode: '" + v + "' is not text, mixed or graph");
         o.synth_mode = v;
       }},
      {{"-n", "--num"},
       "N",
       "generate: number of samples (default 1)",
       {"generate", "index"},
       [](CliOptions& o, const std::string& v) {
         o.num = static_cast<int>(parse_int_option("--num", v, 1, 100000));
       }},
      {{"--no-tree-search"},
       "",
       "generate: sample whole graphs without checks and validate at the end (the baseline)",
       {"generate"},
       [](CliOptions& o, const std::string&) { o.no_tree_search = true; }},
      {{"--max-nodes"},
       "N",
       "generate: node limit of a graph (default 128)",
       {"generate"},
       [](CliOptions& o, const std::string& v) {
         o.max_nodes = static_cast<int>(parse_int_option("--max-nodes", v, 1, 100000));
       }},
      {{"--time-limit"},
       "S",
       "generate: wall time limit per sample in seconds (default 300; with --target 60, for "
       "retrieval, search and optimization together); optimize: for the whole fit (default 60)",
       {"generate", "optimize", "inverse-report"},
       [](CliOptions& o, const std::string& v) {
         o.time_limit = parse_float_option("--time-limit", v, 0, 1e9);
         o.time_limit_set = true;
       }},
      {{"--max-evaluations"},
       "N",
       "optimize: at most N evaluations of the graph (reproducible results, whatever the "
       "machine's speed)",
       {"optimize"},
       [](CliOptions& o, const std::string& v) {
         o.max_evaluations = static_cast<int>(parse_int_option("--max-evaluations", v, 1, 1 << 30));
       }},
      {{"--params"},
       "LIST",
       "optimize: the parameters to fit, comma separated (node.param, node.param[k] or an exposed "
       "parameter; default: those that move the distance most)",
       {"optimize"},
       [](CliOptions& o, const std::string& v) {
         size_t start = 0;
         while (start <= v.size()) {
           size_t end = v.find(',', start);
           if (end == std::string::npos) end = v.size();
           if (end > start) o.fit_params.push_back(v.substr(start, end - start));
           start = end + 1;
         }
         if (o.fit_params.empty()) throw UsageError("option --params: empty list");
       }},
      {{"--no-discrete"},
       "",
       "optimize: fit only continuous parameters (not integers, enums, booleans, seeds)",
       {"optimize"},
       [](CliOptions& o, const std::string&) { o.no_discrete = true; }},
      {{"--sizes"},
       "LIST",
       "optimize: the resolution schedule, comma separated powers of two from 16 to 1024 (default "
       "64,128,256)",
       {"optimize"},
       [](CliOptions& o, const std::string& v) {
         size_t start = 0;
         o.optimize_sizes.clear();
         while (start <= v.size()) {
           size_t end = v.find(',', start);
           if (end == std::string::npos) end = v.size();
           const std::string part = v.substr(start, end - start);
           const int n = static_cast<int>(parse_int_option("--sizes", part, 16, 1024));
           if ((n & (n - 1)) != 0)
             throw UsageError("option --sizes: " + part + " is not a power of two");
           o.optimize_sizes.push_back(n);
           start = end + 1;
         }
       }},
      {{"--no-optimize"},
       "",
       "generate --target: leave out the final optimization of the best candidates' parameters",
       {"generate"},
       [](CliOptions& o, const std::string&) { o.no_optimize = true; }},
      {{"--no-retrieval"},
       "",
       "generate --target: no retrieval from the index (the search starts from the empty graph)",
       {"generate"},
       [](CliOptions& o, const std::string&) { o.no_retrieval = true; }},
      {{"--index"},
       "FILE",
       "generate --target, index: the retrieval index file (default $MM_INDEX, else "
       "~/.cache/multimat/texture_index.bin, built when missing or stale; a file named here is "
       "used as it is)",
       {"generate", "index", "inverse-report"},
       [](CliOptions& o, const std::string& v) {
         if (v.empty()) throw UsageError("option --index: empty path");
         o.index = v;
       }},
      {{"--doc"},
       "FILE",
       "inverse-report: the document whose measured sections are replaced (docs/inverse.md)",
       {"inverse-report"},
       [](CliOptions& o, const std::string& v) {
         if (v.empty()) throw UsageError("option --doc: empty path");
         o.doc = v;
       }},
      {{"--sections"},
       "LIST",
       "inverse-report: the sections to regenerate, comma separated (calibration, photos, "
       "held-out; default all)",
       {"inverse-report"},
       [](CliOptions& o, const std::string& v) {
         size_t start = 0;
         while (start <= v.size()) {
           size_t end = v.find(',', start);
           if (end == std::string::npos) end = v.size();
           if (end > start) o.sections.push_back(v.substr(start, end - start));
           start = end + 1;
         }
         if (o.sections.empty()) throw UsageError("option --sections: empty list");
       }},
      {{"--beam"},
       "N",
       "generate --target: partial graphs kept at every step (default 3; 0: no guidance, the "
       "target only scores the result: the unconditional baseline)",
       {"generate"},
       [](CliOptions& o, const std::string& v) {
         o.beam = static_cast<int>(parse_int_option("--beam", v, 0, 64));
       }},

      {{"--fail"},
       "T",
       "per-pixel difference (max over channels) that counts as a failing pixel (default 1/255)",
       {"diff"},
       [](CliOptions& o, const std::string& v) {
         o.diff.fail = static_cast<float>(parse_float_option("--fail", v, 0, 1e30));
       }},
      {{"--fail-fraction"},
       "F",
       "fraction of pixels allowed over --fail (default 0)",
       {"diff"},
       [](CliOptions& o, const std::string& v) {
         o.diff.fail_fraction = static_cast<float>(parse_float_option("--fail-fraction", v, 0, 1));
       }},
      {{"--hard"},
       "H",
       "difference no pixel may exceed (default 4/255)",
       {"diff"},
       [](CliOptions& o, const std::string& v) {
         o.diff.hard = static_cast<float>(parse_float_option("--hard", v, 0, 1e30));
       }},
  };
  return table;
}

}  // namespace

bool CliOption::applies_to(const std::string& command) const {
  return commands.empty() || std::find(commands.begin(), commands.end(), command) != commands.end();
}

const std::vector<CliOption>& cli_option_table() {
  return build_table();
}

const CliOption* find_cli_option(const std::string& name) {
  for (const auto& opt : cli_option_table())
    for (const auto& n : opt.names)
      if (n == name) return &opt;
  return nullptr;
}

int64_t parse_int_option(const std::string& option, const std::string& value, int64_t min,
                         int64_t max) {
  errno = 0;
  char* end = nullptr;
  long long v = std::strtoll(value.c_str(), &end, 10);
  if (value.empty() || *end != '\0' || errno == ERANGE)
    throw UsageError("option " + option + ": '" + value + "' is not an integer");
  if (v < min || v > max)
    throw UsageError("option " + option + ": " + value + " is outside " + std::to_string(min) +
                     ".." + std::to_string(max));
  return v;
}

double parse_float_option(const std::string& option, const std::string& value, double min,
                          double max) {
  char* end = nullptr;
  double v = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0' || !std::isfinite(v))
    throw UsageError("option " + option + ": '" + value + "' is not a number");
  if (v < min || v > max) throw UsageError("option " + option + ": " + value + " is out of range");
  return v;
}

void parse_cli_args(const std::string& command, int argc, char** argv, int first, CliOptions& out) {
  out.command = command;
  bool options_done = false;
  for (int i = first; i < argc; ++i) {
    std::string arg = argv[i];
    if (options_done || arg.size() < 2 || arg[0] != '-') {
      out.positional.push_back(arg);
      continue;
    }
    if (arg == "--") {
      options_done = true;
      continue;
    }
    std::string name = arg, value;
    bool inline_value = false;
    if (arg.rfind("--", 0) == 0) {
      if (auto eq = arg.find('='); eq != std::string::npos) {
        name = arg.substr(0, eq);
        value = arg.substr(eq + 1);
        inline_value = true;
      }
    }
    const CliOption* opt = find_cli_option(name);
    if (!opt)
      throw UsageError("unknown option '" + name + "'" +
                       (command.empty() ? "" : " (see 'multimat " + command + " --help')"));
    if (!opt->applies_to(command))
      throw UsageError("option '" + name + "' does not apply to '" + command + "'");
    if (opt->value.empty()) {
      if (inline_value) throw UsageError("option '" + name + "' takes no value");
    } else if (!inline_value) {
      if (i + 1 >= argc) throw UsageError("option '" + name + "' needs a value " + opt->value);
      value = argv[++i];
    }
    opt->set(out, value);
  }
}

}  // namespace mm
