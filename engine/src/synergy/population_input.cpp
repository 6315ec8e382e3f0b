// The bridge from a computed population (kinematics + dynamics per subject) to the synergy
// stage: a cable population on one right stride per subject and the same windows for angles.
#include "exo/cable.hpp"
#include "exo/error.hpp"
#include "exo/population.hpp"
#include "exo/synergy.hpp"

namespace exo {

SynergyPopulation synergyPopulation(const PopulationResult& population) {
  SynergyPopulation out;
  auto cp = std::make_shared<CablePopulation>();
  for (const SubjectOutcome& o : population.subjects) {
    if (!o.result) {
      out.notes.push_back("subject " + o.subject.id + " skipped: " + o.error);
      continue;
    }
    const SubjectResult& r = *o.result;
    const LegResult& right = r.leg(Side::Right);
    // Synergies need kinematics only: prefer a stride that passed the dynamics checks (its
    // moments give meaningful tensions), else the first complete right stride (noted).
    const Stride* stride = nullptr;
    if (right.hasStrides()) {
      stride = &right.used.front().stride;
    } else if (!right.strides.empty()) {
      stride = &right.strides.front();
      out.notes.push_back("subject " + o.subject.id +
                          ": no right stride passed the dynamics checks; the first right stride "
                          "is used (its tensions come from incomplete plate data)");
    }
    if (stride == nullptr || !r.kinematics) {
      out.notes.push_back("subject " + o.subject.id + " skipped: no right stride");
      continue;
    }
    CableSubjectInput in;
    in.subject = r.subject;
    in.kinematics = r.kinematics.get();
    in.stride = *stride;
    for (int side = 0; side < 2; ++side)
      for (int j = 0; j < kJointCount; ++j) {
        const Track& m = r.legs[side].loads.momentDistal[j];
        if (m.rows() == r.kinematics->frameCount && m.rows() > 0) in.moments[side][j] = m.col(2);
      }
    cp->subjects.push_back(sampleCableSubject(in));
    out.kinematics.push_back(
        {r.subject.id, r.subject.height, r.kinematics.get(), in.stride.start, in.stride.end});
    out.keep.push_back(o.result);
  }
  if (cp->subjects.empty()) {
    const ErrorLocation loc{"population", -1, -1, -1, "subjects"};
    throw InputError(loc, "no subject of the population could be used for synergies");
  }
  out.cables = std::move(cp);
  return out;
}

}  // namespace exo
