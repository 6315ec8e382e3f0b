#pragma once
/// \file events.hpp
/// Events stage (METHOD.md section 4): force-plate contacts, kinematic events (Zeni et al.
/// 2008), their combination, strides per leg and time normalization to 0–100 % of a stride.
///
/// Inputs are plain tracks so this stage does not depend on a marker-set mapping: the caller
/// gives, per foot, a heel track and a toe track (for WBDS: R.Heel and the mid-point of R.MT1 and
/// R.MT5), and a pelvis reference track (WBDS: mid-PSIS), all in m, lab frame, on the trial's
/// marker clock (Trial::markerRate, Trial::startTime), ideally low-passed (filterTrial).
/// Plate thresholds are applied to the plates passed in: give the RAW trial (native plate rate,
/// unfiltered) so one-frame features are seen as recorded.
/// Times are s on the trial clock, forces N, distances m.
/// Thread contract: pure functions on plain values; safe to call concurrently.

#include "exo/gait.hpp"
#include "exo/trial.hpp"

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace exo {

/// Landmarks of one foot (frames × 3, m, lab frame, marker clock). NaN frames are skipped.
struct FootTracks {
  Track heel;  ///< heel marker
  Track toe;   ///< toe marker or mid metatarsal heads
};
/// Indexed by Side (0 = right, 1 = left).
using Feet = std::array<FootTracks, 2>;

struct EventOptions {
  double forceThreshold = 20.0;  ///< N: loaded while vertical force > this
  /// s: a dip below the threshold lasting at most max(1, round(maxDip · rate)) plate samples
  /// inside a contact is merged into it (WBDS 34 plate 3: one sample at 300 Hz).
  double maxDip = 0.004;
  double minContact = 0.05;  ///< s: shorter loaded runs are rejected as blips
  /// N: if the last sample above the threshold exceeds this, the force did not unload through
  /// the threshold but was cut (WBDS 42 plate 4: 533 N → 0; WBDS 37 plate 3: 77 N → 0): the
  /// toe-off is unknown and the contact not clean. A natural toe-off passes the threshold
  /// within one sample of it (≤ 38 N in every WBDS trial at 300 Hz).
  double abruptDropForce = 60.0;
  /// Peak below this fraction of the largest peak of the trial = partial (edge) contact, not
  /// clean (WBDS 28 plate 2: 124 N; WBDS 35 plate 3: 261 N).
  double partialFraction = 0.5;
  /// Two feet on one plate: not clean when, in more than this fraction of the loaded samples,
  /// the COP is nearer the other foot while that foot stands (heel or toe within groundHeight
  /// m of its lowest position in the trial and slower than groundSpeed m/s horizontally).
  double otherFootFraction = 0.1;
  double groundHeight = 0.03;
  double groundSpeed = 0.5;
  /// When the plate states its corners: a contact whose COP at the first (last) loaded
  /// sample lies within this distance of the plate border started (ended) with the foot
  /// partly off the plate (heel behind it, toes beyond it): that event is not on the plate.
  double edgeMargin = 0.005;
  /// Foot assignment uses the plate samples with Fy ≥ this fraction of the contact's peak.
  double copLoadFraction = 0.2;
  double zeniMinSeparation = 0.6;  ///< s: same-foot Zeni events are at least this far apart
  double zeniProminence = 0.02;    ///< m: an extremum must stand out this much on both sides
  double matchTolerance = 0.1;     ///< s: a Zeni and a plate event this close are the same event
  double consistencyWarn = 0.05;   ///< s: warn when a matched pair differs by more
  /// Shift the unmatched Zeni events by the trial's mean plate − Zeni difference (per event
  /// kind) when the trial has at least one matched pair of that kind. Zeni's heel maximum
  /// precedes the 20 N plate crossing systematically (≈ 20–40 ms on WBDS), so without the
  /// shift a stride from a plate IC to a Zeni IC would be short by that much.
  bool correctZeniBias = true;
};

/// One foot contact on one force plate.
struct PlateContact {
  int plate = -1;         ///< index into Trial::plates
  std::string plateName;  ///< Trial::plates[plate].name
  /// Initial contact and toe-off (s): the threshold crossings, linearly interpolated between
  /// the samples either side (upward for start, downward for end).
  double start = 0, end = 0;
  int firstSample = -1, lastSample = -1;  ///< plate rows above threshold, inclusive
  Side side = Side::Right;                ///< foot the contact was assigned to
  double meanCopX = 0, meanCopZ = 0;      ///< m, force-weighted mean COP over the loaded samples
  double peakForce = 0;                   ///< N, vertical
  double footDistance = 0;       ///< m, mean horizontal distance COP → assigned foot (heel–toe)
  double otherFootDistance = 0;  ///< m, the same for the other foot
  /// fraction of loaded samples where the COP is nearer the other foot and that foot stands
  double otherFootCloser = 0;
  bool cleanStart = true;  ///< `start` is a real initial contact
  bool cleanEnd = true;    ///< `end` is a real toe-off
  bool clean = true;       ///< whole stance measured: usable for inverse dynamics
  std::string note;        ///< why not clean, merged dips, ...
};

/// Plate contacts of a trial, in order of start time. Per plate: loaded runs (Fy > threshold),
/// dips ≤ maxDip merged, runs shorter than minContact rejected (reported in `warnings`), then
/// flags: start at the first / end at the last recorded sample (not clean start / end), abrupt
/// end (abruptDropForce), partial (partialFraction), two feet (otherFootFraction), start or
/// end at the plate border (edgeMargin, when Trial::plates[i].corners are known). Each contact
/// is assigned to the foot whose heel–toe segment is nearer (horizontal X–Z distance) to the
/// COP over the samples with Fy ≥ copLoadFraction · peak. Throws InputError when the feet
/// tracks do not match the marker frame count or a plate has mismatched rows.
std::vector<PlateContact> detectContacts(const Trial& trial, const Feet& feet,
                                         const EventOptions& options = {},
                                         std::vector<std::string>* warnings = nullptr);

/// Walking direction: horizontal unit vector (Y = 0) of the pelvis displacement over the
/// trial; +X when the pelvis moves less than 0.1 m (treadmill).
Vec3 walkingDirection(const Track& pelvis);

/// Zeni et al. (2008) events from kinematics: along the walking direction, heel position
/// relative to the pelvis has maxima at initial contact, toe position relative to the pelvis
/// minima at toe-off. Extrema must be interior, positive (IC) / negative (TO), the largest
/// within ± zeniMinSeparation / 2 and stand out by zeniProminence on both sides; times are
/// refined by a parabola through the three samples. source = "Zeni 2008". Sorted by time.
std::vector<GaitEvent> zeniEvents(const Feet& feet, const Track& pelvis, double rate,
                                  double startTime, const EventOptions& options = {});

/// A plate event and the Zeni event it replaced.
struct EventMatch {
  Side side = Side::Right;
  GaitEvent::Kind kind = GaitEvent::Kind::InitialContact;
  int plate = -1;
  double plateTime = 0, zeniTime = 0;                         ///< s
  double difference() const { return plateTime - zeniTime; }  ///< s, plate − Zeni
};

struct EventSet {
  std::vector<GaitEvent> events;    ///< sorted by time
  std::vector<EventMatch> matches;  ///< consistency check plate vs Zeni (uncorrected Zeni)
  std::vector<std::string> warnings;
  double icBias = 0;  ///< s, mean plate − Zeni IC difference added to unmatched Zeni ICs
  double toBias = 0;  ///< s, the same for toe-offs
};

/// Plate events where the plate saw them (IC of contacts with cleanStart, toe-off of contacts
/// with cleanEnd; source = plate name), Zeni events elsewhere. A Zeni event within
/// matchTolerance of a plate event of the same foot and kind is replaced by it and recorded in
/// `matches`; pairs differing by more than consistencyWarn add a warning. With
/// correctZeniBias the remaining Zeni events are shifted by the mean difference of their kind
/// (source "Zeni 2008, bias-corrected").
EventSet combineEvents(const std::vector<PlateContact>& contacts,
                       const std::vector<GaitEvent>& zeni, const EventOptions& options = {});

/// Strides of one leg: each initial contact to the next of the same foot. toeOff = first
/// toe-off of that foot inside; plate / stanceOnPlate from the contact whose IC starts the
/// stride (stanceOnPlate only when that contact is clean and also gave the toe-off);
/// contralateralContact = first opposite-foot IC inside, as a fraction of the stride.
std::vector<Stride> findStrides(const std::vector<GaitEvent>& events,
                                const std::vector<PlateContact>& contacts, Side side);

/// Time normalization of one stride: kCycleSamples (101) rows at start + k/100·(end − start),
/// from `columns` (rows = frames at `rate` Hz, row 0 at `startTime`), by a natural cubic spline
/// through the frames of the stride and 3 frames either side (where they exist). Throws
/// InputError if the stride is not inside the data or a sample it needs is NaN.
Eigen::MatrixXd normalizeCycle(const Eigen::MatrixXd& columns, double rate, double startTime,
                               const Stride& stride);
/// The same for a track: 101 × 3.
Track normalizeCycle(const Track& track, double rate, double startTime, const Stride& stride);

}  // namespace exo
