#include "exo/data_paths.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;

TEST(DataPaths, EnvironmentVariableComesFirst) {
  ::setenv("EXO_DATA_DIR", EXO_SHARED_DATA, 1);
  const auto path = exo::dataSearchPath();
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.front(), EXO_SHARED_DATA);
  const auto found = exo::findDataDir();
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(*found, EXO_SHARED_DATA);
  const auto pop = exo::findDefaultPopulation();
  ASSERT_TRUE(pop.has_value());
  EXPECT_TRUE(fs::exists(fs::path(*pop) / "subjects.csv"));
  ::unsetenv("EXO_DATA_DIR");
}

TEST(DataPaths, InstallPrefixBeforeCheckout) {
  ::unsetenv("EXO_DATA_DIR");
  const auto path = exo::dataSearchPath("/opt/exo/bin/exosuit");
  ASSERT_GE(path.size(), 3u);
  EXPECT_EQ(path[0], "/opt/exo/share/exosuit-workbench/data");
  EXPECT_NE(path[1].find("share/exosuit-workbench/data"), std::string::npos);
}

TEST(DataPaths, FindsCheckoutBesideExecutable) {
  ::unsetenv("EXO_DATA_DIR");
  // A fake executable two levels below the source tree finds ../shared/data of the checkout.
  const fs::path exe = fs::path(EXO_SOURCE_DIR) / "build" / "bin" / "exosuit";
  const auto found = exo::findDataDir(exe.string());
  ASSERT_TRUE(found.has_value());
  EXPECT_TRUE(fs::equivalent(*found, EXO_SHARED_DATA));
}

TEST(DataPaths, NonexistentEnvironmentFolderIsSkipped) {
  ::setenv("EXO_DATA_DIR", "/nonexistent/exo-data", 1);
  const auto path = exo::dataSearchPath();
  EXPECT_EQ(path.front(), "/nonexistent/exo-data");
  const auto found = exo::findDataDir((fs::path(EXO_SOURCE_DIR) / "build" / "x").string());
  ASSERT_TRUE(found.has_value());
  EXPECT_NE(*found, "/nonexistent/exo-data");
  ::unsetenv("EXO_DATA_DIR");
}
