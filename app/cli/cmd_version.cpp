// `exosuit version`: the program and engine version.
#include "commands.hpp"

#include <iostream>

namespace exo::cli {
namespace {

int run(const Args& /*args*/) {
  std::cout << "exosuit " << EXO_VERSION << "\n";
  return 0;
}

const bool registered = registerCommand({"version", "print the version", &run, 1000});

}  // namespace
}  // namespace exo::cli
