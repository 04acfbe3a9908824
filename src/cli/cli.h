#pragma once

namespace mm {
// Runs the multimat command line; returns the process exit code.
int cli_main(int argc, char** argv);
}  // namespace mm
