// The signal stage on a whole trial: gap filling, zero-lag low-pass, plates on the marker clock.
#include "exo/error.hpp"
#include "exo/signal.hpp"

#include <cmath>

namespace exo {

namespace {

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

/// Low-pass of one plate at its own rate with the COP rule of copFromWeighted.
ForcePlate filterPlate(const ForcePlate& p, const LowPass& lp, double copThreshold) {
  const Eigen::Index n = p.force.rows();
  if (p.cop.rows() != n || p.freeMoment.rows() != n)
    throw InputError({"", -1, -1, -1, p.name},
                     "plate force, COP and free moment must have the same row count");
  if (!(p.rate > 0))
    throw InputError({"", -1, -1, -1, p.name}, "plate sampling rate must be positive");
  ForcePlate out = p;
  if (n == 0) return out;
  const SosFilter f = butterworthLowPass(lp.order, lp.cutoff, p.rate);
  Track weighted(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(p.force(i, c)) || !std::isfinite(p.cop(i, c)) ||
          !std::isfinite(p.freeMoment(i, c)))
        throw InputError(
            {"", -1, i, -1, p.name},
            "plate '" + p.name + "' has a non-finite sample in row " + std::to_string(i));
    // Unloaded rows contribute nothing (their COP is a placeholder).
    weighted.row(i) = p.force(i, 1) > 0 ? Eigen::RowVector3d(p.force(i, 1) * p.cop.row(i))
                                        : Eigen::RowVector3d::Zero();
  }
  for (int c = 0; c < 3; ++c) {
    out.force.col(c) = filtfilt(f, Eigen::VectorXd(p.force.col(c)), lp.padding, p.name + " force");
    out.freeMoment.col(c) =
        filtfilt(f, Eigen::VectorXd(p.freeMoment.col(c)), lp.padding, p.name + " free moment");
    weighted.col(c) = filtfilt(f, Eigen::VectorXd(weighted.col(c)), lp.padding, p.name + " COP");
  }
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(out.force(i, 1) > 0)) {  // ringing outside a contact: a plate cannot pull
      out.force.row(i).setZero();
      out.freeMoment.row(i).setZero();
    }
  out.cop = copFromWeighted(out.force.col(1), weighted, p.cop, copThreshold);
  return out;
}

}  // namespace

Trial filterTrial(const Trial& trial, const SignalOptions& o) {
  if (!(trial.markerRate > 0))
    throw InputError({trial.name, -1, -1, -1, "markerRate"},
                     "marker sampling rate must be positive, got " + fmt(trial.markerRate));
  Trial out = trial;
  for (Marker& m : out.markers) {
    if (m.xyz.rows() != trial.frameCount && trial.frameCount > 0)
      throw InputError({trial.name, -1, -1, -1, m.label},
                       "marker has " + std::to_string(m.xyz.rows()) + " frames, trial has " +
                           std::to_string(trial.frameCount));
    GapReport rep;
    try {
      m.xyz =
          lowPass(m.xyz, trial.markerRate, o.markers, m.label, o.maxGap, &rep, o.throwOnLongGap);
    } catch (const InputError& e) {
      ErrorLocation w = e.where();
      if (w.file.empty()) w.file = trial.files.empty() ? trial.name : trial.files.front();
      throw InputError(w, e.problem());
    }
    const std::string s = rep.summary();
    if (!s.empty()) out.warnings.push_back(s);
  }
  out.plates.clear();
  for (const ForcePlate& p : trial.plates) {
    ForcePlate fp = filterPlate(p, o.plates, o.copThreshold);
    if (o.resamplePlates) {
      const double aa = o.plates.cutoff > 0.4 * trial.markerRate ? 0.4 * trial.markerRate : 0.0;
      const bool same = fp.rate == trial.markerRate && fp.startTime == trial.startTime &&
                        fp.force.rows() == trial.frameCount;
      if (!same) {
        fp = resamplePlate(fp, trial.markerRate, trial.startTime, trial.frameCount, aa,
                           o.copThreshold);
      }
    }
    out.plates.push_back(std::move(fp));
  }
  return out;
}

}  // namespace exo
