#include "exo/trial.hpp"

namespace exo {

int CurveTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

const Marker* Trial::marker(const std::string& label) const {
  for (const auto& m : markers)
    if (m.label == label) return &m;
  return nullptr;
}

Marker* Trial::marker(const std::string& label) {
  for (auto& m : markers)
    if (m.label == label) return &m;
  return nullptr;
}

}  // namespace exo
