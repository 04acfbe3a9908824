// The one list of built-in subcommands: each lives in src/cli/cmd_<name>.cpp.
#include "cli/cli.h"

namespace mm {

Subcommand catalog_subcommand();
Subcommand compare_subcommand();
Subcommand convert_subcommand();
Subcommand coverage_subcommand();
Subcommand diff_subcommand();
Subcommand generate_subcommand();
Subcommand index_subcommand();
Subcommand info_subcommand();
Subcommand inverse_report_subcommand();
Subcommand optimize_subcommand();
Subcommand prep_subcommand();
Subcommand render_subcommand();
Subcommand report_subcommand();
Subcommand serve_subcommand();
Subcommand trace_subcommand();
Subcommand train_subcommand();
Subcommand validate_subcommand();
Subcommand viz_subcommand();

std::vector<Subcommand> builtin_subcommands() {
  return {
      catalog_subcommand(),  compare_subcommand(),  convert_subcommand(),
      coverage_subcommand(), diff_subcommand(),     generate_subcommand(),
      index_subcommand(),    info_subcommand(),     inverse_report_subcommand(),
      optimize_subcommand(), prep_subcommand(),     render_subcommand(),
      report_subcommand(),   serve_subcommand(),    trace_subcommand(),
      train_subcommand(),    validate_subcommand(), viz_subcommand(),
  };
}

}  // namespace mm
