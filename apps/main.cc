#include <unistd.h>

#include <iostream>
#include <string>
#include <vector>

#include "apps/cli.h"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  return blocksim::RunBlocksim(args, std::cout, std::cerr,
                               {.stderr_is_terminal = ::isatty(STDERR_FILENO) == 1});
}
