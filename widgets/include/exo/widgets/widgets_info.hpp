#pragma once
namespace exo::widgets {
const char* libraryName();
}  // namespace exo::widgets
