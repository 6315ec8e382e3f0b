#include "exo/widgets/widgets_info.hpp"

namespace exo::widgets {
const char* libraryName() { return "exo_widgets"; }
}  // namespace exo::widgets
