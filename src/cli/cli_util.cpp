#include "cli/cli_util.h"

#include <unistd.h>

#include <cstdio>

#include "cli/cli_options.h"
#include "graph/validate.h"

namespace mm::cli {

std::string format_diagnostic(const Diagnostic& d) {
  Diagnostic plain = d;
  // The severity goes in front ("multimat: warning: ..."), not after the location.
  plain.severity = Severity::Error;
  const char* kind = d.severity == Severity::Warning ? "warning"
                     : d.severity == Severity::Note  ? "note"
                                                     : "error";
  return std::string("multimat: ") + kind + ": " + plain.to_string();
}

void print_diagnostic(const Diagnostic& d) {
  std::fprintf(stderr, "%s\n", format_diagnostic(d).c_str());
}

int print_diagnostics(const Diagnostics& ds) {
  int errors = 0;
  for (const auto& d : ds) {
    print_diagnostic(d);
    errors += d.severity == Severity::Error;
  }
  return errors;
}

app::OpenOptions open_options(const CliOptions& o) {
  app::OpenOptions oo;
  for (const auto& d : o.package_paths) oo.package_paths.emplace_back(d);
  for (const auto& d : o.sandbox) oo.policy.add_root(d);
  return oo;
}

bool report_validation_errors(const Graph& g, const std::string& file) {
  Diagnostics diags = validate(g, Catalog::builtin());
  for (auto& d : diags)
    if (d.file.empty()) d.file = file;
  return print_diagnostics(diags) > 0;
}

int log2_ceil(int n) {
  int k = 0;
  while ((1 << k) < n) ++k;
  return k;
}

bool progress_enabled(bool quiet) {
  return !quiet && ::isatty(STDERR_FILENO);
}

void progress(bool enabled, const std::string& line) {
  if (enabled) std::fprintf(stderr, "multimat: %s\n", line.c_str());
}

}  // namespace mm::cli
