#pragma once
/// \file markerset.hpp
/// Marker sets: documented, editable mappings from the labels a file uses to the anatomical
/// landmarks the body stage needs. One small JSON file per set (resources/markersets/*.json,
/// compiled into the engine; a user file can be loaded from a path). Format:
/// ```json
/// { "name": "WBDS", "description": "...",
///   "landmarks": { "RASI": "R.ASIS", "RTHI": ["R.TH1", "R.TH2"], ... } }
/// ```
/// A landmark maps to one label or to a list of alternatives (the first present is used).
/// Labels match exactly, or after dropping a "subject:" prefix (C3D / Vicon style).
///
/// Landmark vocabulary (pelvis; then per side with prefix R or L):
///   RASI LASI   anterior superior iliac spines           (required)
///   RPSI LPSI   posterior superior iliac spines          (required, or SACR)
///   SACR        sacrum (replaces the PSIS mid-point)
///   xGTR        greater trochanter (thigh reference)     (xGTR or xTHI required)
///   xTHI        any other lateral thigh marker / wand / cluster marker
///   xKNE        lateral femoral epicondyle               (required)
///   xKNM        medial femoral epicondyle                (static trial; optional)
///   xHF xTT     head of fibula, tibial tuberosity        (shank reference: xTT, xHF or xTIB)
///   xTIB        any other lateral shank marker / wand / cluster marker
///   xANK        lateral malleolus                        (required)
///   xMED        medial malleolus                         (static trial; optional)
///   xHEE        heel (calcaneus)                         (required)
///   xMT1 xMT5   1st and 5th metatarsal heads             (both, or xTOE, required)
///   xTOE        toe / 2nd metatarsal head
/// Thread contract: plain values; the built-in registry is immutable and thread-safe.

#include "exo/trial.hpp"

#include <map>
#include <string>
#include <vector>

namespace exo {

struct MarkerSet {
  std::string name;
  std::string description;
  std::string origin;  ///< "built-in" or the path it was loaded from
  /// landmark → candidate labels, first present wins.
  std::map<std::string, std::vector<std::string>> landmarks;
};

/// All landmark names of the vocabulary above.
const std::vector<std::string>& landmarkVocabulary();

/// Parses a marker-set JSON text. `origin` names it in error messages. Throws InputError on bad
/// JSON, missing "name"/"landmarks", unknown landmark names, or non-string labels.
MarkerSet parseMarkerSet(const std::string& jsonText, const std::string& origin);
/// Reads and parses a marker-set JSON file.
MarkerSet loadMarkerSet(const std::string& path);
/// The built-in sets ("WBDS", "PlugInGait", "OpenSimRajagopal"), in that order.
const std::vector<MarkerSet>& builtinMarkerSets();
/// A built-in set by name (case-sensitive); throws InputError listing the names if unknown.
const MarkerSet& builtinMarkerSet(const std::string& name);

/// Landmark → marker resolved against a trial.
struct ResolvedMarkers {
  const MarkerSet* set = nullptr;
  std::map<std::string, const Marker*> byLandmark;  ///< only the landmarks found
  const Marker* find(const std::string& landmark) const;
};

/// Resolves every landmark of `set` that the trial has.
ResolvedMarkers resolveMarkers(const Trial& trial, const MarkerSet& set);
/// Landmarks required for marker-driven kinematics that `set` does not find in `trial`
/// (alternatives written "RPSI+LPSI|SACR"). Empty when the trial is usable.
std::vector<std::string> missingLandmarks(const Trial& trial, const MarkerSet& set);
/// Fraction (0–1) of the set's landmarks present in the trial, required ones weighted double.
double markerSetCoverage(const Trial& trial, const MarkerSet& set);
/// The built-in set with the best coverage of the trial's labels. Throws InputError naming the
/// missing landmarks of the best candidate if none has every required landmark.
const MarkerSet& chooseMarkerSet(const Trial& trial);

}  // namespace exo
