#pragma once
/// \file signal.hpp
/// Signal stage (METHOD.md section 3): Butterworth low-pass design and zero-lag filtering,
/// cubic-spline gap filling of marker tracks, resampling of force plates onto the marker
/// clock, finite-difference derivatives and angular velocity from rotation matrices, and
/// `filterTrial`, which applies all of it to a raw Trial.
///
/// Units: sampling rates and cut-offs in Hz, times in s, signals in whatever unit they carry
/// (derivatives are per second). Tracks are frames × 3, lab frame, m.
/// Thread contract: every function is pure (no global state) and may run concurrently on
/// different data.

#include "exo/trial.hpp"

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace exo {

// ---------------------------------------------------------------------------------------------
// Butterworth design and zero-lag filtering
// ---------------------------------------------------------------------------------------------

/// One second-order section H(z) = (b0 + b1 z⁻¹ + b2 z⁻²) / (1 + a1 z⁻¹ + a2 z⁻²).
/// A first-order section has b2 = a2 = 0.
struct Biquad {
  double b0 = 1, b1 = 0, b2 = 0;
  double a1 = 0, a2 = 0;
};

/// A digital filter as a cascade of second-order sections, with the parameters it was made
/// from. `order` is the order of ONE pass (filtfilt doubles it).
struct SosFilter {
  std::vector<Biquad> sections;
  int order = 0;
  double cutoff = 0;      ///< Hz, the −3 dB point of one pass
  double sampleRate = 0;  ///< Hz
};

/// Designs an order-`order` (any N ≥ 1) Butterworth low-pass with −3 dB at `cutoff` Hz for
/// data sampled at `sampleRate` Hz: analog prototype poles, cut-off pre-warped
/// (Ωc = 2 fs tan(π fc / fs)), bilinear transform, one biquad per conjugate pole pair plus one
/// first-order section when N is odd. Each section has unit DC gain. One pass has
/// |H(fc)| = 1/√2 exactly. Throws InputError (field "cutoff"/"order") unless
/// 0 < cutoff < sampleRate / 2 and 1 ≤ order ≤ 20.
SosFilter butterworthLowPass(int order, double cutoff, double sampleRate);

/// Magnitude of ONE pass of `f` at frequency `freq` Hz (evaluated on the unit circle).
double magnitudeResponse(const SosFilter& f, double freq);

/// Low-pass settings used by the convenience overloads and filterTrial.
/// Default: 2nd-order Butterworth at 10 Hz run forward and backward (4th order overall,
/// −6 dB, i.e. gain 1/2, at 10 Hz), as in the thesis.
struct LowPass {
  int order = 2;         ///< order of one pass
  double cutoff = 10.0;  ///< Hz
  /// Samples of reflective padding at each end; < 0 = default padLength().
  int padding = -1;
};

/// Default padding: three periods of the cut-off, and never less than 3·(2·sections + 1)
/// samples (the transient of the cascade, as scipy counts it), clipped to n − 1:
/// min(n − 1, max(⌈3·fs/fc⌉, 3·(2·⌈N/2⌉ + 1))).
int padLength(const SosFilter& f, int n);

/// Zero-lag forward-backward filtering. The signal is extended at both ends by `padding`
/// samples of odd (point-symmetric) reflection about the end sample, x[−k] = 2x[0] − x[k],
/// each section starts in its steady state for the first padded sample, the cascade runs
/// forward, then backward, and the padding is cut off. Combined response |H(f)|², zero phase.
/// padding < 0 → padLength(f, n); it is clipped to n − 1. Signals of 0 or 1 samples are
/// returned unchanged. Throws InputError (field = `name`, frame = first bad sample) on NaN/Inf.
Eigen::VectorXd filtfilt(const SosFilter& f, const Eigen::VectorXd& x, int padding = -1,
                         const std::string& name = "signal");

/// filtfilt with a Butterworth designed from `lp` for sampling rate `fs` (Hz).
Eigen::VectorXd lowPass(const Eigen::VectorXd& x, double fs, const LowPass& lp = {},
                        const std::string& name = "signal");
/// Each column of `columns` (rows = samples) filtered independently; no NaN allowed.
Eigen::MatrixXd lowPassColumns(const Eigen::MatrixXd& columns, double fs, const LowPass& lp = {},
                               const std::string& name = "signal");

// ---------------------------------------------------------------------------------------------
// Gap filling
// ---------------------------------------------------------------------------------------------

/// What fillGaps did to one track. Frame ranges are inclusive, 0-based.
struct GapReport {
  std::string label;
  std::vector<std::pair<int, int>> filled;  ///< interior gaps that were filled
  int leadingNaN = 0;   ///< frames of NaN at the start, left as NaN (no extrapolation)
  int trailingNaN = 0;  ///< frames of NaN at the end, left as NaN
  /// interior gaps longer than maxGap left as NaN (only when not throwing on long gaps)
  std::vector<std::pair<int, int>> unfilled;
  bool empty = false;  ///< the track has no valid frame at all (left untouched)
  int filledFrames() const;
  /// "R.TT: filled frames 401–409" style summary; empty string when nothing happened.
  std::string summary() const;
};

/// Fills interior NaN runs of ≤ `maxGap` frames (a frame is missing when any coordinate is
/// NaN) by a natural cubic spline, per coordinate, through up to `context` valid frames on each
/// side of the gap (stopping at the next gap or the track end; with one valid frame on a side
/// the spline uses what there is, down to linear with two points). Leading and trailing NaN runs
/// are left as NaN and reported: extrapolating a marker is not filling it — later stages
/// must use the valid span. A gap longer than `maxGap` throws InputError naming the marker
/// (field = label) and the frame range (frame = first missing frame) and changes nothing —
/// unless `throwOnLongGap` is false: then long gaps are left NaN and listed in `unfilled`.
GapReport fillGaps(Track& track, int maxGap = 10, const std::string& label = "marker",
                   int context = 10, bool throwOnLongGap = true);

/// Natural cubic spline through (t[i], y[i]) (t strictly increasing, ≥ 2 points; 2 points give
/// a straight line) evaluated at `at` (values outside [t0, tn] are extrapolated with the end
/// cubic). Throws InputError on fewer than 2 points or non-increasing t.
Eigen::VectorXd cubicSpline(const Eigen::VectorXd& t, const Eigen::VectorXd& y,
                            const Eigen::VectorXd& at);

/// Low-pass of a marker track (frames × 3) sampled at `fs`: gaps ≤ maxGap are filled first
/// (longer ones throw InputError naming `label` and the frames, or with throwOnLongGap = false
/// stay NaN), then every NaN-free run is filtered on its own (each with its own reflective
/// padding) and NaN frames stay NaN. `report` (optional) receives what the gap filling did.
Track lowPass(const Track& track, double fs, const LowPass& lp = {},
              const std::string& label = "marker", int maxGap = 10, GapReport* report = nullptr,
              bool throwOnLongGap = true);

// ---------------------------------------------------------------------------------------------
// Resampling
// ---------------------------------------------------------------------------------------------

/// Samples `y` (rate `fromRate`, first sample at `fromStart` s) at `n` instants
/// toStart + k / toRate by linear interpolation. Instants before the first / after the last
/// sample take the end value (hold). Does NOT anti-alias: filter first.
Eigen::MatrixXd resampleLinear(const Eigen::MatrixXd& y, double fromRate, double fromStart,
                               double toRate, double toStart, int n);

/// Resamples a plate onto another clock (`rate` Hz, row 0 at `startTime` s, `frames` rows).
/// Anti-aliasing: when `antiAliasCutoff` > 0, force and free moment (and the force-weighted
/// COP, see below) are first low-passed with a 2nd-order zero-lag Butterworth at that cut-off;
/// the default (< 0) uses 0.4·rate when downsampling and no filter otherwise; 0 = never filter
/// (the caller has already filtered below the new Nyquist rate). Then linear interpolation at
/// the new instants; outside the plate's recorded span force and moment are zero.
/// COP: resampled as force-weighted COP, cop = interp(Fy·cop) / interp(Fy) on rows where the
/// resampled vertical force ≥ `copThreshold` N; other rows hold the COP of the nearest such row
/// within the same run of positive force, or the raw COP of the nearest input row when the run
/// never reaches the threshold. Equal rates and start times return the plate unchanged.
ForcePlate resamplePlate(const ForcePlate& plate, double rate, double startTime, int frames,
                         double antiAliasCutoff = -1, double copThreshold = 20.0);

// ---------------------------------------------------------------------------------------------
// Derivatives
// ---------------------------------------------------------------------------------------------

/// dx/dt for samples at `fs` Hz: central difference (x[i+1] − x[i−1]) fs / 2 inside,
/// one-sided second-order (∓3x₀ ± 4x₁ ∓ x₂) fs / 2 at the ends, so quadratics are exact
/// everywhere. Two samples give their slope at both ends; fewer throw InputError.
Eigen::VectorXd derivative(const Eigen::VectorXd& x, double fs);
/// Column-wise derivative (rows = samples).
Eigen::MatrixXd derivativeColumns(const Eigen::MatrixXd& x, double fs);
/// Per-coordinate derivative of a track (m → m/s).
Track derivative(const Track& x, double fs);
/// d²x/dt²: (x[i+1] − 2x[i] + x[i−1]) fs² inside, one-sided (2x₀ − 5x₁ + 4x₂ − x₃) fs² at the
/// ends (second-order; cubics exact). Needs ≥ 4 samples (else InputError).
Eigen::VectorXd secondDerivative(const Eigen::VectorXd& x, double fs);
Track secondDerivative(const Track& x, double fs);

/// Rotation vector (axis · angle, rad, angle in [0, π]) of a rotation matrix.
Eigen::Vector3d rotationLog(const Eigen::Matrix3d& R);

/// Angular velocity in the global frame, rad/s, frames × 3, of orientations R[i] (columns =
/// body axes in the lab) sampled at `fs`: [ω]× = Ṙ Rᵀ, evaluated as the rotation vector of the
/// relative rotation across the central difference, ω_i = log(R[i+1] R[i−1]ᵀ) fs / 2, which
/// agrees with Ṙ Rᵀ to second order and is exact for a constant angular velocity; at the ends
/// the one-sided second-order form (4 log(R₁R₀ᵀ) − log(R₂R₀ᵀ)) fs / 2 (mirrored at the end).
/// Needs ≥ 2 frames (2 frames: the one relative rotation for both).
Track angularVelocity(const std::vector<Eigen::Matrix3d>& R, double fs);
/// Angular acceleration α = dω/dt (rad/s², global frame) by `derivative` of angularVelocity.
Track angularAcceleration(const std::vector<Eigen::Matrix3d>& R, double fs);

// ---------------------------------------------------------------------------------------------
// The whole stage
// ---------------------------------------------------------------------------------------------

struct SignalOptions {
  LowPass markers;  ///< marker low-pass (default 2nd order, 10 Hz, zero lag)
  LowPass plates;   ///< plate force / COP / free moment low-pass (same default)
  int maxGap = 10;  ///< longest marker gap filled (frames)
  /// A longer gap throws InputError (METHOD.md: the trial is unusable). false = leave it NaN,
  /// filter the runs either side separately and add a warning (for stages such as events that
  /// do not need the marker).
  bool throwOnLongGap = true;
  double copThreshold = 20;    ///< N, vertical force above which the COP is meaningful
  bool resamplePlates = true;  ///< put the plates on the marker clock
};

/// The signal stage on a whole trial, returning a new Trial:
/// - every marker: gaps ≤ maxGap filled (warning "R.TT: filled frames 401–409"; longer gaps
///   throw InputError naming the marker and frames), low-passed on its valid span; leading /
///   trailing NaN runs are kept and warned about; a marker with no valid frame is kept as is
///   with a warning.
/// - every plate: force and free moment low-passed at the plate's own rate. The COP is only
///   meaningful under load, and filtering the raw COP would smear the jump between the plate
///   centre (unloaded) and the foot: instead the force-weighted COP Fy·cop is low-passed and
///   divided by the low-passed Fy where that is ≥ copThreshold; elsewhere in a run of positive
///   filtered Fy the COP holds its nearest loaded value, and unloaded rows keep the raw COP.
///   Rows whose filtered Fy ≤ 0 (filter ringing) get zero force and moment.
/// - with resamplePlates, plates are then resampled onto the marker clock (resamplePlate with
///   the anti-alias filter only if the plate cut-off is above 0.4 × the marker rate).
/// Events, subject, curves are copied unchanged. Throws InputError on bad rates.
Trial filterTrial(const Trial& trial, const SignalOptions& options = {});

/// The COP rule of filterTrial on already filtered data: Fy = force.col(1),
/// weighted = Fy·cop (rows × 3) low-passed, rawCop = fallback for unloaded rows.
Track copFromWeighted(const Eigen::VectorXd& fy, const Track& weighted, const Track& rawCop,
                      double threshold);

}  // namespace exo
