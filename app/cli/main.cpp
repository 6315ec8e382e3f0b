// exosuit: headless command-line front end of Exosuit Workbench (links only exo_engine).
#include "commands.hpp"

#include "exo/error.hpp"

#include <cstdio>
#include <exception>
#include <iostream>

namespace exo::cli {

static std::vector<Command>& registry() {
  static std::vector<Command> list;
  return list;
}

bool registerCommand(Command c) {
  auto& list = registry();
  auto pos = list.begin();
  while (pos != list.end() && pos->order <= c.order) ++pos;
  list.insert(pos, std::move(c));
  return true;
}

const std::vector<Command>& commands() {
  return registry();
}

}  // namespace exo::cli

static void usage(std::ostream& os) {
  os << "usage: exosuit <command> [options]\n\ncommands:\n";
  for (const auto& c : exo::cli::commands())
    os << "  " << c.name << std::string(c.name.size() < 14 ? 14 - c.name.size() : 1, ' ')
       << c.summary << "\n";
  os << "\n`exosuit <command> --help` describes a command's options.\n";
}

int main(int argc, char** argv) {
  if (argc < 2) {
    usage(std::cerr);
    return 2;
  }
  const std::string cmd = argv[1];
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    usage(std::cout);
    return 0;
  }
  if (cmd == "--version") {
    std::cout << "exosuit " << EXO_VERSION << "\n";
    return 0;
  }
  exo::cli::Args args(argv + 2, argv + argc);
  for (const auto& c : exo::cli::commands()) {
    if (cmd != c.name) continue;
    try {
      return c.run(args);
    } catch (const exo::InputError& e) {
      std::cerr << "exosuit " << cmd << ": " << e.what() << "\n";
      return 1;
    } catch (const std::exception& e) {
      std::cerr << "exosuit " << cmd << ": error: " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "exosuit: unknown command '" << cmd << "'\n";
  usage(std::cerr);
  return 2;
}
