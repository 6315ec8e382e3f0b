// Joint flexion and segment elevation angles of a population, sampled on each subject's
// analysed window, as a SynergyInput (Paper III Fig. 8 comparison variables).
#include "exo/error.hpp"
#include "exo/gait.hpp"
#include "exo/kinematics.hpp"
#include "exo/synergy.hpp"

#include <cmath>

namespace exo {

namespace {

/// Linear interpolation of a per-frame signal at time t (s). Returns NaN outside the trial.
double sampleAt(const Kinematics& k, const Eigen::Ref<const Eigen::VectorXd>& x, double t) {
  const double f = (t - k.startTime) * k.rate;
  const Eigen::Index last = x.size() - 1;
  if (!(f >= -1e-9) || !(f <= last + 1e-9) || last < 0)
    return std::numeric_limits<double>::quiet_NaN();
  const Eigen::Index i0 = std::min<Eigen::Index>(static_cast<Eigen::Index>(std::floor(f)),
                                                 std::max<Eigen::Index>(last - 1, 0));
  if (last == 0) return x(0);
  const double a = std::clamp(f - static_cast<double>(i0), 0.0, 1.0);
  return (1 - a) * x(i0) + a * x(i0 + 1);
}

}  // namespace

SynergyInput angleSynergyInput(const std::vector<SynergySubjectKinematics>& subjects,
                               SynergyVariables which) {
  if (which != SynergyVariables::JointAngles && which != SynergyVariables::SegmentAngles) {
    const ErrorLocation loc{"synergy input", -1, -1, -1, "variables"};
    throw InputError(loc, "angleSynergyInput builds joint or segment angles only");
  }
  if (subjects.empty()) {
    const ErrorLocation loc{"synergy input", -1, -1, -1, "subjects"};
    throw InputError(loc, "no subjects");
  }
  const bool joints = which == SynergyVariables::JointAngles;
  SynergyInput in;
  in.variables = which;
  in.heightNormalized = false;
  in.description = joints ? "joint flexion angles (rad)" : "segment elevation angles (rad)";
  static const char* jointNames[3] = {"hip", "knee", "ankle"};
  static const char* segNames[3] = {"thigh", "shank", "foot"};
  for (int side = 0; side < 2; ++side)
    for (int j = 0; j < 3; ++j)
      in.dofs.push_back(
          {std::string(joints ? jointNames[j] : segNames[j]) + (side == 0 ? " R" : " L"), j, side});
  const int S = static_cast<int>(subjects.size());
  in.Q.resize(S * kCycleSamples, 6);
  Eigen::VectorXd signal;
  for (int s = 0; s < S; ++s) {
    const SynergySubjectKinematics& sub = subjects[s];
    const ErrorLocation base{"subject " + sub.id, -1, -1, -1, ""};
    if (sub.kinematics == nullptr) throw InputError(base, "no kinematics");
    const Kinematics& k = *sub.kinematics;
    if (!(sub.windowEnd > sub.windowStart) || !(k.rate > 0))
      throw InputError(base, "the analysed window or the frame rate is empty");
    in.subjectRowStart.push_back(s * kCycleSamples);
    in.subjectIds.push_back(sub.id);
    in.subjectHeights.push_back(sub.height);
    in.strideDurations.push_back(sub.windowEnd - sub.windowStart);
    for (int side = 0; side < 2; ++side)
      for (int j = 0; j < 3; ++j) {
        const int col = side * 3 + j;
        if (joints) {
          const Track& a = k.jointAngles[side][j];
          signal = a.rows() > 0 ? Eigen::VectorXd(a.col(0)) : Eigen::VectorXd();
        } else {
          const SegmentId seg = legSegment(static_cast<Side>(side), static_cast<LegSegment>(2 - j));
          signal = k.segmentAngles[static_cast<int>(seg)];
        }
        for (int i = 0; i < kCycleSamples; ++i) {
          const double t =
              sub.windowStart + (sub.windowEnd - sub.windowStart) * i / (kCycleSamples - 1);
          const double v = sampleAt(k, signal, t);
          if (!std::isfinite(v)) {
            const ErrorLocation loc{
                "subject " + sub.id, -1,
                static_cast<std::int64_t>(std::llround((t - k.startTime) * k.rate)), -1,
                in.dofs[col].name};
            throw InputError(loc, "angle missing or not finite at t = " + std::to_string(t) +
                                      " s (window " + std::to_string(sub.windowStart) + "–" +
                                      std::to_string(sub.windowEnd) + " s)");
          }
          in.Q(s * kCycleSamples + i, col) = v;
        }
      }
  }
  return in;
}

}  // namespace exo
