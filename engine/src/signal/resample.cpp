// Linear resampling and force-plate resampling onto another clock.
#include "exo/error.hpp"
#include "exo/signal.hpp"

#include <cmath>

namespace exo {

namespace {

void checkRate(double r, const std::string& field) {
  if (!(r > 0) || !std::isfinite(r))
    throw InputError({"", -1, -1, -1, field}, "sampling rate must be positive");
}

}  // namespace

Eigen::MatrixXd resampleLinear(const Eigen::MatrixXd& y, double fromRate, double fromStart,
                               double toRate, double toStart, int n) {
  checkRate(fromRate, "fromRate");
  checkRate(toRate, "toRate");
  if (y.rows() == 0)
    throw InputError({"", -1, -1, -1, "signal"}, "cannot resample an empty signal");
  Eigen::MatrixXd out(std::max(n, 0), y.cols());
  const Eigen::Index last = y.rows() - 1;
  for (int k = 0; k < n; ++k) {
    const double u = (toStart + k / toRate - fromStart) * fromRate;
    if (u <= 0) {
      out.row(k) = y.row(0);
    } else if (u >= static_cast<double>(last)) {
      out.row(k) = y.row(last);
    } else {
      const Eigen::Index i = static_cast<Eigen::Index>(std::floor(u));
      const double w = u - static_cast<double>(i);
      out.row(k) = (1.0 - w) * y.row(i) + w * y.row(i + 1);
    }
  }
  return out;
}

Track copFromWeighted(const Eigen::VectorXd& fy, const Track& weighted, const Track& rawCop,
                      double threshold) {
  const Eigen::Index n = fy.size();
  Track cop = rawCop;
  Eigen::Index i = 0;
  while (i < n) {
    if (!(fy[i] > 0)) {
      ++i;
      continue;
    }
    Eigen::Index j = i;
    while (j + 1 < n && fy[j + 1] > 0) ++j;
    // Run [i, j] of positive vertical force: ratio where loaded, hold elsewhere.
    Eigen::Index firstLoaded = -1, lastLoaded = -1;
    for (Eigen::Index k = i; k <= j; ++k)
      if (fy[k] >= threshold) {
        cop.row(k) = weighted.row(k) / fy[k];
        if (firstLoaded < 0) firstLoaded = k;
        lastLoaded = k;
      }
    if (firstLoaded >= 0) {
      for (Eigen::Index k = i; k < firstLoaded; ++k) cop.row(k) = cop.row(firstLoaded);
      for (Eigen::Index k = lastLoaded + 1; k <= j; ++k) cop.row(k) = cop.row(lastLoaded);
      // Dips below the threshold inside the run hold the previous loaded value.
      for (Eigen::Index k = firstLoaded + 1; k < lastLoaded; ++k)
        if (fy[k] < threshold) cop.row(k) = cop.row(k - 1);
    }
    i = j + 1;
  }
  return cop;
}

ForcePlate resamplePlate(const ForcePlate& plate, double rate, double startTime, int frames,
                         double antiAliasCutoff, double copThreshold) {
  checkRate(plate.rate, "plate '" + plate.name + "' rate");
  checkRate(rate, "rate");
  const Eigen::Index n = plate.force.rows();
  if (n == 0 || plate.cop.rows() != n || plate.freeMoment.rows() != n)
    throw InputError({"", -1, -1, -1, plate.name},
                     "plate force, COP and free moment must have the same, non-zero row count");
  if (rate == plate.rate && startTime == plate.startTime && frames == n) return plate;

  double fc = antiAliasCutoff;
  if (fc < 0) fc = rate < plate.rate ? 0.4 * rate : 0.0;
  Track force = plate.force, moment = plate.freeMoment;
  Track weighted(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) weighted.row(i) = plate.force(i, 1) * plate.cop.row(i);
  if (fc > 0) {
    const SosFilter f = butterworthLowPass(2, fc, plate.rate);
    for (int c = 0; c < 3; ++c) {
      force.col(c) = filtfilt(f, Eigen::VectorXd(force.col(c)), -1, plate.name + " force");
      moment.col(c) = filtfilt(f, Eigen::VectorXd(moment.col(c)), -1, plate.name + " moment");
      weighted.col(c) = filtfilt(f, Eigen::VectorXd(weighted.col(c)), -1, plate.name + " COP");
    }
  }
  ForcePlate out;
  out.name = plate.name;
  out.rate = rate;
  out.startTime = startTime;
  out.corners = plate.corners;
  out.type = plate.type;
  out.force = resampleLinear(force, plate.rate, plate.startTime, rate, startTime, frames);
  out.freeMoment = resampleLinear(moment, plate.rate, plate.startTime, rate, startTime, frames);
  const Track w = resampleLinear(weighted, plate.rate, plate.startTime, rate, startTime, frames);
  Track raw(frames, 3);
  const double spanEnd = static_cast<double>(n - 1);
  for (int k = 0; k < frames; ++k) {
    const double u = (startTime + k / rate - plate.startTime) * plate.rate;
    const double tol = 1e-9 * std::max(1.0, std::abs(u));
    if (u < -tol || u > spanEnd + tol) {  // outside the recording: no load
      out.force.row(k).setZero();
      out.freeMoment.row(k).setZero();
    }
    const Eigen::Index near =
        static_cast<Eigen::Index>(std::clamp(std::lround(u), 0L, static_cast<long>(n - 1)));
    raw.row(k) = plate.cop.row(near);
  }
  out.cop = copFromWeighted(out.force.col(1), w, raw, copThreshold);
  return out;
}

}  // namespace exo
