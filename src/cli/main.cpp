// multimat command-line tool (thin over the library).
#include "cli/cli.h"

int main(int argc, char** argv) {
  return mm::cli_main(argc, argv);
}
