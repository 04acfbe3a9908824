#include "cli/cli.h"

#include <cstdio>
#include <cstring>

namespace mm {
int cli_main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--version") == 0) {
    std::printf("multimat %s\n", MM_VERSION);
    return 0;
  }
  std::fprintf(stderr, "multimat: error: no command\n");
  return 2;
}
}  // namespace mm
