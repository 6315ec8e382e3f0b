#include "exo/data_paths.hpp"

#include <cstdlib>
#include <filesystem>

namespace exo {
namespace fs = std::filesystem;

std::vector<std::string> dataSearchPath(const std::string& executablePath) {
  std::vector<std::string> out;
  if (const char* env = std::getenv("EXO_DATA_DIR"); env && *env) out.emplace_back(env);
  std::error_code ec;
  if (!executablePath.empty()) {
    // Relocatable install: <prefix>/bin/<exe> next to <prefix>/share/exosuit-workbench/data.
    const fs::path bin = fs::absolute(fs::path(executablePath), ec).parent_path();
    if (!ec)
      out.push_back(
          (bin / ".." / "share" / "exosuit-workbench" / "data").lexically_normal().string());
  }
  out.emplace_back(std::string(EXO_INSTALL_DATADIR) + "/data");
  const fs::path cwd = fs::current_path(ec);
  if (!ec) out.push_back((cwd / ".." / "shared" / "data").lexically_normal().string());
  if (!executablePath.empty()) {
    fs::path dir = fs::absolute(fs::path(executablePath), ec).parent_path();
    for (int up = 0; up < 5 && !dir.empty(); ++up) {
      out.push_back((dir / ".." / "shared" / "data").lexically_normal().string());
      if (dir == dir.parent_path()) break;
      dir = dir.parent_path();
    }
  }
  return out;
}

std::optional<std::string> findDataDir(const std::string& executablePath) {
  std::error_code ec;
  for (const auto& p : dataSearchPath(executablePath))
    if (fs::is_directory(p, ec)) return p;
  return std::nullopt;
}

std::optional<std::string> findDefaultPopulation(const std::string& executablePath) {
  std::error_code ec;
  for (const auto& p : dataSearchPath(executablePath)) {
    const fs::path wbds = fs::path(p) / "wbds";
    if (fs::is_directory(wbds, ec)) return wbds.string();
  }
  return std::nullopt;
}

}  // namespace exo
