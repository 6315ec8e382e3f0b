#include "commands.hpp"
#include <iostream>
namespace exo::cli {
int cmdInspect(const Args&) { std::cerr << "inspect: not built yet\n"; return 2; }
int cmdKinematics(const Args&) { std::cerr << "kinematics: not built yet\n"; return 2; }
}
