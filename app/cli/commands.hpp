#pragma once
/// \file commands.hpp
/// Sub-commands of the `exosuit` command-line tool. Each lives in its own cmd_<name>.cpp, which
/// registers itself with a file-scope `const bool registered = registerCommand({...});`, and
/// returns the process exit code (0 ok, 1 bad input, 2 bad usage).

#include <string>
#include <vector>

namespace exo::cli {

using Args = std::vector<std::string>;

struct Command {
  std::string name;
  std::string summary;
  int (*run)(const Args& args);
  int order = 100;  ///< position in `exosuit --help` (smaller first)
};

/// Adds a command to the registry; returns true (for static registration).
bool registerCommand(Command c);
/// Every registered sub-command, in help order.
const std::vector<Command>& commands();

}  // namespace exo::cli
