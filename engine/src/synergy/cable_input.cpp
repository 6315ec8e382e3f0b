// The six cable extensions (Δl/H) and tensions of a cable result as a SynergyInput (the
// default variables of Paper III).
#include "exo/cable.hpp"
#include "exo/error.hpp"
#include "exo/gait.hpp"
#include "exo/synergy.hpp"

namespace exo {

SynergyInput cableSynergyInput(const CableResult& cables, const CablePopulation* population) {
  const int S = static_cast<int>(cables.subjectIds.size());
  if (S == 0) {
    const ErrorLocation loc{"cable result", -1, -1, -1, "subjects"};
    throw InputError(loc, "no subjects");
  }
  if (population != nullptr && static_cast<int>(population->subjects.size()) != S) {
    const ErrorLocation loc{"cable result", -1, -1, -1, "population"};
    throw InputError(loc, "the population does not match the cable result");
  }
  SynergyInput in;
  in.variables = SynergyVariables::CableExtensions;
  in.heightNormalized = true;
  in.description = "cable extensions Δl/H, design '" + cables.design.name + "'";
  in.Q.resize(S * kCycleSamples, 6);
  in.tension.resize(S * kCycleSamples, 6);
  static const char* names[3] = {"hip", "knee", "ankle"};
  for (int side = 0; side < 2; ++side)
    for (int j = 0; j < 3; ++j) {
      const int col = side * 3 + j;
      in.dofs.push_back({std::string(names[j]) + (side == 0 ? " R" : " L"), j, side});
      const SubsystemResult* r = cables.find(static_cast<Joint>(j), static_cast<Side>(side));
      if (r == nullptr) {
        const ErrorLocation loc{"design '" + cables.design.name + "'", -1, -1, -1, "subsystems"};
        throw InputError(loc, "no enabled cable for the " + in.dofs[col].name +
                                  " DOF: the synergy stage needs all six cables");
      }
      for (int s = 0; s < S; ++s) {
        in.Q.block(s * kCycleSamples, col, kCycleSamples, 1) =
            r->extensionPerHeight.perSubject.col(s);
        in.tension.block(s * kCycleSamples, col, kCycleSamples, 1) = r->tension.perSubject.col(s);
      }
    }
  for (int s = 0; s < S; ++s) {
    in.subjectRowStart.push_back(s * kCycleSamples);
    in.subjectIds.push_back(cables.subjectIds[s]);
    if (s < static_cast<int>(cables.heights.size())) in.subjectHeights.push_back(cables.heights[s]);
    if (population != nullptr) in.strideDurations.push_back(population->subjects[s].duration);
  }
  if (static_cast<int>(in.subjectHeights.size()) != S) in.subjectHeights.clear();
  return in;
}

}  // namespace exo
