#pragma once
// Helpers shared by the subcommands: reporting diagnostics in the one CLI format, the open
// options of the command line, progress on terminals. Opening packages is a library service
// (app/package_open.h).
#include <filesystem>
#include <string>
#include <vector>

#include "app/package_open.h"
#include "core/diagnostic.h"
#include "graph/graph.h"

namespace mm {
struct CliOptions;
}

namespace mm::cli {

// "multimat: error: FILE: graph G: node N: field F: reason" (and "multimat: warning: ...").
std::string format_diagnostic(const Diagnostic& d);
void print_diagnostic(const Diagnostic& d);
// Prints all; returns the number of errors.
int print_diagnostics(const Diagnostics& ds);

// --package-path and --sandbox as open options.
app::OpenOptions open_options(const CliOptions& o);

// Validates `g` and prints every diagnostic (naming `file` where a diagnostic has none); true
// when there are errors, i.e. the command should stop with kExitBadInput.
bool report_validation_errors(const Graph& g, const std::string& file);

// log2 of a power-of-two size (the smallest k with 2^k >= n).
int log2_ceil(int n);

// Progress lines go to stderr only when it is a terminal (and not --quiet).
bool progress_enabled(bool quiet);
void progress(bool enabled, const std::string& line);

}  // namespace mm::cli
