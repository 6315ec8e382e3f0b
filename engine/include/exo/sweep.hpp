#pragma once
/// \file sweep.hpp
/// Design sweeps (Paper III Fig. 5): a grid over the fractions c of two cable points (e.g. the
/// hip anchor along the thigh × the knee via point), giving per cell and per affected subsystem
/// the flexion moment arm per unit force at every joint of its leg, the peak tension and the
/// peak side moment, over a population. Runs on worker threads, cancellable, with progress.

#include "exo/cable.hpp"
#include "exo/design.hpp"

#include <Eigen/Core>
#include <atomic>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace exo {

/// One swept coordinate: the fraction c of one point of one subsystem.
struct SweepAxis {
  int subsystem = 0;  ///< index in Design::subsystems
  int point = -1;     ///< via index 0 … via.size()−1, or -1 (or via.size()) for the anchor
  double from = 0;    ///< first c, in [0, 1]
  double to = 1;      ///< last c, in [0, 1]
  int steps = 50;     ///< grid values (≥ 2), evenly spaced from `from` to `to`
};

struct SweepRequest {
  Design design;  ///< the base design (validated)
  SweepAxis x, y;
  int threads = 2;            ///< worker threads including the calling one (≥ 1)
  std::vector<int> subjects;  ///< population indices to use; empty = all
};

/// Outputs for one subsystem touched by an axis. Matrices are y.steps rows × x.steps columns.
struct SweepOutput {
  int subsystem = -1;
  /// Cycle-and-population mean of the flexion (Z) moment arm per unit tension at each joint, m.
  std::array<Eigen::MatrixXd, kJointCount> flexionArm;
  Eigen::MatrixXd peakTension;     ///< N, population mean of the per-subject cycle peaks
  Eigen::MatrixXd peakSideMoment;  ///< N·m, population mean of per-subject peak |(X, Y)| of T·m
                                   ///< at the subsystem's joint
};

/// Immutable result of a sweep. Cells not computed (cancelled) or invalid (a zero-length cable
/// segment at some frame) hold NaN; `problems` says which and why.
struct SweepResult {
  SweepAxis x, y;
  Eigen::VectorXd xs, ys;  ///< grid values of c
  std::vector<SweepOutput> outputs;
  int completed = 0;  ///< cells computed
  bool cancelled = false;
  std::vector<std::string> problems;
};

/// progress(done, total): called from worker threads, never concurrently, at most ~100 times.
using SweepProgress = std::function<void(int done, int total)>;

/// Runs the sweep. Throws InputError for an invalid design or axis (naming the field).
/// Thread contract: reentrant; `population` is read-only shared input; `cancel` may be set
/// from any thread and is polled before every cell.
std::shared_ptr<const SweepResult> runSweep(const CablePopulation& population,
                                            const SweepRequest& request,
                                            const std::atomic<bool>* cancel = nullptr,
                                            const SweepProgress& progress = {});

/// CSV of a sweep: one row per touched subsystem and cell (x_c, y_c, flexion arms at hip, knee,
/// ankle in m, peak tension in N, peak side moment in N·m).
void writeSweepCsv(const SweepResult& r, const Design& d, std::ostream& out);

}  // namespace exo
