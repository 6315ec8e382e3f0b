#pragma once
/// \file trial_events.hpp
/// The events stage on a whole raw trial in one call (METHOD.md section 4): pick a marker set,
/// take each foot's heel and toe landmarks and the pelvis reference from it, low-pass the trial
/// (filterTrial), then detectContacts on the RAW plates, zeniEvents on the filtered tracks,
/// combineEvents and findStrides per leg — the chain the CLI, the GUI and the tests run.
/// Landmarks (markerset.hpp vocabulary): heel xHEE; toe = mid-point of xMT1 and xMT5, else
/// xTOE; pelvis = mid-point of RPSI and LPSI, else SACR. Units as in events.hpp (s, m, N).
/// Thread contract: pure function on plain values; safe to call concurrently.

#include "exo/events.hpp"
#include "exo/markerset.hpp"
#include "exo/signal.hpp"
#include "exo/trial.hpp"

#include <array>
#include <string>
#include <vector>

namespace exo {

/// Foot and pelvis tracks of a trial (m, lab frame, marker clock), taken from its markers.
struct EventLandmarks {
  Feet feet;
  Track pelvis;
  /// Landmarks that were needed and not found ("RHEE", "RMT1+RMT5|RTOE", "RPSI+LPSI|SACR");
  /// empty when feet and pelvis are complete.
  std::vector<std::string> missing;
  /// Label(s) used, for display: {"R heel: R.Heel", "R toe: mid(R.MT1, R.MT5)", ...}.
  std::vector<std::string> used;
};

/// Heel, toe and pelvis tracks from resolved markers (see the file comment for the rule).
/// Tracks of missing landmarks are left empty (0 rows) and listed in `missing`.
EventLandmarks eventLandmarks(const ResolvedMarkers& markers);

/// Everything the events stage finds in one trial.
struct TrialEvents {
  const MarkerSet* markerSet = nullptr;  ///< set the landmarks came from (built-in registry)
  bool feetFound = false;                ///< heel, toe and pelvis landmarks of both feet resolved
  /// Why there are no contacts / events when !feetFound: missing landmarks of the best set.
  std::string whyNot;
  EventLandmarks landmarks;                    ///< on the filtered trial
  std::vector<PlateContact> contacts;          ///< detectContacts on the raw plates, by start time
  std::vector<GaitEvent> zeni;                 ///< zeniEvents on the filtered tracks (uncorrected)
  EventSet events;                             ///< combineEvents(contacts, zeni)
  std::array<std::vector<Stride>, 2> strides;  ///< findStrides, indexed by Side
  std::vector<std::string> warnings;           ///< from detectContacts and combineEvents
  /// from filterTrial (gap filling, leading / trailing NaN), without the raw trial's own notes
  std::vector<std::string> signalWarnings;
};

/// SignalOptions for events only: throwOnLongGap = false, resamplePlates = false.
inline SignalOptions eventSignalOptions() {
  SignalOptions s;
  s.throwOnLongGap = false;
  s.resamplePlates = false;
  return s;
}

/// Runs the chain on a raw trial (markers at the native rate, unfiltered plates). `set` = the
/// marker set to use; nullptr = the built-in set with the best coverage among those that
/// resolve every foot / pelvis landmark (events need only those, not a full kinematic set).
/// No such set → feetFound = false, whyNot names the missing landmarks, nothing else is run.
/// `signal` is passed to filterTrial; the default (eventSignalOptions) leaves marker gaps
/// longer than maxGap NaN (the events stage skips NaN frames) and does not resample plates.
/// Throws InputError on bad rates or mismatched plates.
TrialEvents detectTrialEvents(const Trial& raw, const MarkerSet* set = nullptr,
                              const EventOptions& options = {},
                              const SignalOptions& signal = eventSignalOptions());

}  // namespace exo
