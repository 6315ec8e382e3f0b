#pragma once
#include <QString>

namespace exo::app {
/// The program version, as in `exosuit-workbench --version`.
QString versionString();
}  // namespace exo::app
