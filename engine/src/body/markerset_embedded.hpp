#pragma once
// Built-in marker-set JSON texts, generated from resources/markersets/*.json at configure time
// (engine/CMakeLists.txt). Internal to the engine.
#include <vector>

namespace exo::detail {

struct EmbeddedMarkerSet {
  const char* file;  ///< file name under resources/markersets/
  const char* json;  ///< its text
};

const std::vector<EmbeddedMarkerSet>& embeddedMarkerSets();

}  // namespace exo::detail
