#pragma once
/// \file data_paths.hpp
/// Where the workbench finds gait data (the default population) and its bundled resources.
///
/// Data search order (first existing folder wins), documented in the README:
///   1. the `EXO_DATA_DIR` environment variable;
///   2. the install prefix's data folder (`<prefix>/share/exosuit-workbench/data`), the prefix
///      being the executable's `..` (relocatable) and then the configured CMAKE_INSTALL_PREFIX;
///   3. `../shared/data` relative to the current working directory, then relative to the
///      executable's folder and its parents (a source checkout with `shared/` beside it).
/// Thread contract: pure functions, safe from any thread.

#include <optional>
#include <string>
#include <vector>

namespace exo {

/// The candidate data folders in search order (existing or not), for messages and --help.
std::vector<std::string> dataSearchPath(const std::string& executablePath = {});

/// The first existing data folder of the search path, or nullopt.
std::optional<std::string> findDataDir(const std::string& executablePath = {});

/// The default population folder (`<data>/wbds`), or nullopt when no data folder has it.
std::optional<std::string> findDefaultPopulation(const std::string& executablePath = {});

}  // namespace exo
