#include "app_info.hpp"

namespace exo::app {
QString versionString() {
  return QStringLiteral(EXO_VERSION);
}
}  // namespace exo::app
