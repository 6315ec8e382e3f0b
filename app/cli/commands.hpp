#pragma once
/// \file commands.hpp
/// Sub-commands of the `exosuit` command-line tool. Each lives in its own cmd_<name>.cpp and
/// returns the process exit code (0 ok, 1 bad input, 2 bad usage).

#include <string>
#include <vector>

namespace exo::cli {

using Args = std::vector<std::string>;

struct Command {
  const char* name;
  const char* summary;
  int (*run)(const Args& args);
};

/// Every sub-command, in the order `exosuit --help` lists them.
const std::vector<Command>& commands();

int cmdInspect(const Args& args);
int cmdKinematics(const Args& args);

}  // namespace exo::cli
