#pragma once
/// \file gait.hpp
/// Strides and the time-normalized cycle (METHOD.md section 4), shared by every stage that
/// reports per-stride curves.

#include "exo/trial.hpp"

#include <Eigen/Core>
#include <vector>

namespace exo {

/// Samples of a normalized gait cycle: 0, 1, ..., 100 % .
inline constexpr int kCycleSamples = 101;

/// One stride of one leg: initial contact to the next initial contact of the same foot.
struct Stride {
  Side side = Side::Right;
  double start = 0;            ///< s, initial contact
  double end = 0;              ///< s, next initial contact of the same foot
  double toeOff = -1;          ///< s, toe-off inside the stride, -1 if unknown
  int plate = -1;              ///< index of the plate that carries the whole stance, -1 if none
  bool stanceOnPlate = false;  ///< the whole stance (IC → toe-off) is on `plate`
  /// Opposite-foot initial contact inside the stride, as a fraction 0–1 of the stride (-1 if
  /// unknown); used to phase-shift the other leg's curves.
  double contralateralContact = -1;
};

/// A curve over one normalized cycle: kCycleSamples rows × columns.
using CycleCurves = Eigen::Matrix<double, kCycleSamples, Eigen::Dynamic>;

}  // namespace exo
