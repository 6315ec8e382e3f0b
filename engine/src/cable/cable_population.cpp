// Cable population from the pipeline's per-subject results (io → signal → events → body →
// dynamics), and the WBDS thesis population loader used by the CLI, tests and benchmarks.
#include "exo/cable.hpp"
#include "exo/error.hpp"

#if __has_include("exo/pipeline.hpp") && __has_include("exo/population.hpp")
#include "exo/pipeline.hpp"
#include "exo/population.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace exo {

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& field,
                       const std::string& problem) {
  ErrorLocation w;
  w.file = file;
  w.field = field;
  throw InputError(w, problem);
}

/// Value of a 101-sample curve at a phase fraction ψ ∈ [0, 1] (linear).
double atPhase(const CycleCurves& c, int col, double psi) {
  const double x = std::clamp(psi, 0.0, 1.0) * (kCycleSamples - 1);
  const int i0 = std::min(static_cast<int>(std::floor(x)), kCycleSamples - 2);
  const double a = x - i0;
  return (1 - a) * c(i0, col) + a * c(i0 + 1, col);
}

}  // namespace

bool cablePopulationAvailable() {
  return true;
}

namespace {

/// A leg's own normalized stride curve (N·m/kg) as N·m on the window's instants, shifted by
/// `phase` (the leg's IC as a fraction of the window).
Eigen::VectorXd shiftedMoment(const StrideDynamics& sd, int joint, double mass, double phase) {
  Eigen::VectorXd m(kCycleSamples);
  const CycleCurves& c = sd.momentDistal[static_cast<std::size_t>(joint)];
  for (int i = 0; i < kCycleSamples; ++i) {
    double psi = i / 100.0 - phase;
    if (psi < 0) psi += 1;
    m[i] = mass * atPhase(c, 2, psi);
  }
  return m;
}

bool sameStride(const Stride& a, const Stride& b) {
  return std::abs(a.start - b.start) < 1e-9 && std::abs(a.end - b.end) < 1e-9;
}

}  // namespace

CableSubject cableSubjectFromResult(const SubjectResult& r, double smoothingCutoff,
                                    const SubjectResult* angleDriven) {
  const std::string& id = r.subject.id;
  if (!r.kinematics) fail(id, "kinematics", "subject result without kinematics");
  const LegResult& right = r.leg(Side::Right);
  if (right.strides.empty()) {
    std::string why = "no right stride (two right initial contacts) in the trial";
    for (const std::string& w : r.warnings) why += "; " + w;
    fail(id, "right stride", why);
  }
  CableSubjectInput in;
  in.subject = r.subject;
  in.kinematics = r.kinematics.get();
  in.stride = right.hasStrides() ? right.used.front().stride : right.strides.front();
  in.smoothingCutoff = smoothingCutoff;
  const double phase =
      in.stride.contralateralContact >= 0 ? in.stride.contralateralContact : r.contralateralPhase;
  in.otherContactTime = in.stride.start + phase * (in.stride.end - in.stride.start);
  const double mass = r.subject.mass;
  char buf[200];
  for (Side side : {Side::Right, Side::Left}) {
    const auto si = static_cast<std::size_t>(side);
    const LegResult& leg = r.leg(side);
    const double shift = side == Side::Right ? 0.0 : phase;
    const bool windowIsPlateStride =
        side == Side::Right && leg.hasStrides() && sameStride(leg.used.front().stride, in.stride);
    const LegResult* ad = angleDriven ? &angleDriven->leg(side) : nullptr;
    if (windowIsPlateStride) {
      for (int j = 0; j < kJointCount; ++j)
        in.moments[si][static_cast<std::size_t>(j)] =
            leg.loads.momentDistal[static_cast<std::size_t>(j)].col(2);
      in.momentSource[si] = "inverse dynamics of the analysed stride (stance on a plate)";
    } else if (leg.hasStrides()) {
      // The leg's stance inside the window is (partly) off the plates: its own plate stride,
      // shifted onto the window's instants, gives the moments.
      for (int j = 0; j < kJointCount; ++j)
        in.cycleMoments[si][static_cast<std::size_t>(j)] =
            shiftedMoment(leg.used.front(), j, mass, shift);
      std::snprintf(buf, sizeof buf, "own plate stride %.3f–%.3f s, shifted by %.1f %%",
                    leg.used.front().stride.start, leg.used.front().stride.end, 100 * shift);
      in.momentSource[si] = buf;
    } else if (ad && ad->hasStrides()) {
      for (int j = 0; j < kJointCount; ++j)
        in.cycleMoments[si][static_cast<std::size_t>(j)] =
            shiftedMoment(ad->used.front(), j, mass, shift);
      std::snprintf(buf, sizeof buf,
                    "no plate under this leg in the raw trial: angle-driven dynamics of the "
                    "dataset's mean curves (ang + knt GRF), shifted by %.1f %%",
                    100 * shift);
      in.momentSource[si] = buf;
    } else {
      for (int j = 0; j < kJointCount; ++j)
        in.moments[si][static_cast<std::size_t>(j)] =
            leg.loads.momentDistal[static_cast<std::size_t>(j)].col(2);
      in.momentSource[si] =
          "per-frame inverse dynamics WITHOUT plate under the stance (stance moments missing)";
    }
  }
  CableSubject s = sampleCableSubject(in);
  for (const std::string& w : r.warnings) s.notes.push_back(w);
  return s;
}

std::shared_ptr<const CablePopulation> loadCablePopulation(const std::string& dir,
                                                           const std::vector<std::string>& ids,
                                                           double smoothingCutoff) {
  Population pop = loadPopulation(dir);
  if (!ids.empty()) {
    std::vector<PopulationSubject> kept;
    for (const PopulationSubject& s : pop.subjects)
      if (std::find(ids.begin(), ids.end(), s.info.id) != ids.end()) kept.push_back(s);
    pop.subjects = std::move(kept);
  }
  if (pop.subjects.empty()) fail(dir, "Subject", "no subject selected");
  PopulationOptions options;
  options.threads = 2;
  const PopulationResult res = computePopulation(pop, options);
  // Angle-driven results (dataset mean curves) supply the moments of a leg that never stands on
  // a plate in the raw trial.
  options.source = PopulationSource::AngleDriven;
  const PopulationResult angles = computePopulation(pop, options);
  auto out = std::make_shared<CablePopulation>();
  for (std::size_t k = 0; k < res.subjects.size(); ++k) {
    const SubjectOutcome& o = res.subjects[k];
    if (!o.result) fail(dir, "subject " + o.subject.id, o.error);
    const SubjectResult* ad =
        k < angles.subjects.size() ? angles.subjects[k].result.get() : nullptr;
    out->subjects.push_back(cableSubjectFromResult(*o.result, smoothingCutoff, ad));
  }
  return out;
}

}  // namespace exo

#else

namespace exo {

bool cablePopulationAvailable() {
  return false;
}

std::shared_ptr<const CablePopulation> loadCablePopulation(const std::string& dir,
                                                           const std::vector<std::string>&,
                                                           double) {
  ErrorLocation w;
  w.file = dir;
  throw InputError(w, "this build has no dynamics pipeline (exo/pipeline.hpp) to load subjects");
}

}  // namespace exo

#endif
