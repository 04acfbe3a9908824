#pragma once
// The multimat command line: one executable with subcommands. Each subcommand lives in its own
// file src/cli/cmd_<name>.cpp, exposes `<name>_subcommand()`, and is listed once in
// cli_commands.cpp; options are rows of the shared table in cli_options.cpp.
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/cli_options.h"

namespace mm {

// Runs the multimat command line; returns the process exit code.
int cli_main(int argc, char** argv);

// Exit codes.
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;  // bad input file or data; also "differs" for diff
inline constexpr int kExitUsage = 2;     // bad command line
inline constexpr int kExitInternal = 3;  // a bug in multimat

// Thrown for a bad command line (unknown option, bad option value, missing argument).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Subcommand {
  std::string name;     // `render`
  std::string summary;  // one line for `multimat help`
  std::string usage;    // arguments after the name: "GRAPH -o DIR [options]"
  std::string example;  // one complete example command line
  std::string details;  // optional paragraph(s) shown by `multimat <name> --help`
  // Runs with the parsed options; returns the exit code. Throws UsageError for bad usage and
  // UserError for bad input; cli_main reports both.
  std::function<int(const CliOptions&)> run;
};

// The built-in subcommands (cli_commands.cpp).
std::vector<Subcommand> builtin_subcommands();
// Adds a subcommand of a program's own (before cli_main runs); a name used twice is an
// internal error.
void register_subcommand(Subcommand cmd);
// All registered subcommands, sorted by name.
std::vector<const Subcommand*> subcommands();
const Subcommand* find_subcommand(const std::string& name);

// Help text of one subcommand, generated from its registration and the option table.
std::string subcommand_help(const Subcommand& cmd);
// The overview (`multimat help`).
std::string general_help();

}  // namespace mm

// For programs that add subcommands of their own: registers one from a static initializer.
#define MM_CLI_CONCAT2(a, b) a##b
#define MM_CLI_CONCAT(a, b) MM_CLI_CONCAT2(a, b)
#define MM_REGISTER_SUBCOMMAND(expr)                                          \
  static const bool MM_CLI_CONCAT(mm_subcommand_registered_, __LINE__) = [] { \
    ::mm::register_subcommand(expr);                                          \
    return true;                                                              \
  }()
