#pragma once
/// \file design.hpp
/// The Design document: every user choice of the cable actuation (METHOD.md section 8), as a
/// plain value that the GUI edits, the engine evaluates and JSON stores.
///
/// Point convention (docs/design-format.md): a cable point is fixed to one segment of the
/// subsystem's own leg and stored as (c, ap, ml):
///   - c  ∈ [0, 1]: fraction of the segment length from its proximal end along the segment axis
///        (thigh: hip → knee, shank: knee → ankle, foot: downward from the ankle centre along the
///        foot's −Y axis);
///   - ap (m): offset along the segment's X axis, positive anterior, negative posterior;
///   - ml (m): offset along the segment's Z axis, positive LATERAL for both legs. The segment Z
///        axis points to the subject's right, so the signed Z coordinate is +ml on the right leg
///        and −ml on the left leg (the two legs are mirror images for the same design).
///   Lab position = origin + R · (ap, −c·L, ±ml) with L the segment length.
///   A `Heel` point is fixed to the foot at the heel marker: foot-frame X and Y of the heel
///   marker (mean over the analysed stride), X shifted by ap, Z = ±ml measured from the ankle
///   centre's sagittal plane (ml = 0: "same height as the heel marker, ML coordinate of the
///   ankle", Paper II §3.2); c is not used for heel points.
/// The backpack exit is fixed in the pelvis frame: `backpackLength` behind the leg's hip joint
/// centre (−X of the pelvis), t1 × torso length above it (+Y), ±ml lateral (Paper II Table 1).
/// Thread contract: plain values; copy freely, share read-only between threads.

#include "exo/kinematics.hpp"
#include "exo/trial.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace exo {

/// JSON schema version written by toJson and the only one designFromJson accepts.
inline constexpr int kDesignSchemaVersion = 1;

/// Segment a cable point is fixed to (always on the subsystem's own leg).
enum class PointSegment { Thigh = 0, Shank = 1, Foot = 2, Heel = 3 };
const char* pointSegmentName(PointSegment s);  ///< "thigh", "shank", "foot", "heel"

/// One via (trajectory) point or anchor point.
struct CablePoint {
  PointSegment segment = PointSegment::Thigh;
  double c = 0.5;  ///< fraction along the segment from its proximal end, [0, 1]
  double ap = 0;   ///< m, + anterior / − posterior, segment X
  double ml = 0;   ///< m, + lateral / − medial (mirrored between legs)
  bool operator==(const CablePoint&) const = default;
};

/// Where the cable leaves the backpack (pelvis-fixed).
struct BackpackExit {
  double backpackLength = 0.32;  ///< m behind the hip joint centre, ≥ 0
  double t1 = 0;  ///< height above the hip centre as a fraction of torso length, [0, 1]
  double torsoFraction = 0.288;  ///< torso length / body height (hip to shoulder, Winter), (0, 1]
  double ml = 0;                 ///< m, + lateral of the hip joint centre
  bool operator==(const BackpackExit&) const = default;
};

/// A phase interval of the normalized cycle, in % (0–100). start > end wraps through 100 → 0.
struct ActuationWindow {
  double start = 0;  ///< %
  double end = 100;  ///< %
  bool operator==(const ActuationWindow&) const = default;
};

/// Motor and gearbox of one subsystem (Paper II Table 1).
struct Actuator {
  double pulleyRadius = 0.0126;        ///< m, > 0
  double gearRatio = 33;               ///< motor turns per pulley turn, > 0
  double efficiency = 0.9;             ///< gearbox efficiency, (0, 1]
  double continuousTorque = 0.0956;    ///< N·m at the motor shaft, > 0
  double gearboxContinuousTorque = 4;  ///< N·m after the gearbox, > 0
  double maxSpeed = 1675.5;            ///< rad/s at the motor shaft (16 000 rpm), > 0
  bool operator==(const Actuator&) const = default;
};

/// Human-body stiffness law in series with the cable: F(x) = a x² + b x (N, x in m).
struct BodyStiffness {
  bool enabled = true;
  double a = 8899.7;  ///< N/m², ≥ 0
  double b = 99.546;  ///< N/m, ≥ 0, a + b > 0
  bool operator==(const BodyStiffness&) const = default;
};

/// One cable serving one joint of one leg.
struct CableSubsystem {
  std::string name;  ///< unique, e.g. "hip R"
  Joint joint = Joint::Hip;
  Side side = Side::Right;
  bool enabled = true;  ///< disabled subsystems are not evaluated
  BackpackExit exit;
  std::vector<CablePoint> via;  ///< ordered from the backpack to the anchor
  CablePoint anchor;            ///< must lie distal to `joint`
  double assistance = 0.3;      ///< fraction p of the biological moment, [0, 1]
  std::vector<ActuationWindow> windows{ActuationWindow{}};  ///< where the demand is non-zero
  bool smoothDemand = true;     ///< low-pass the biological moment (Paper II: 10 Hz)
  double smoothingCutoff = 10;  ///< Hz, > 0
  Actuator actuator;
  double cableStiffness = 6e5;  ///< N/m, > 0
  BodyStiffness body;
  bool operator==(const CableSubsystem&) const = default;

  /// Number of points of the path, backpack exit included.
  int pointCount() const { return static_cast<int>(via.size()) + 2; }
};

/// How each cable's extension is referenced (METHOD.md section 4).
enum class ExtensionReference {
  OwnContact,  ///< Δl = 0 at the initial contact of the cable's own leg (thesis, default)
  Common,      ///< Δl = 0 at t = 0 of the analysed window for both legs
};

/// The design document.
struct Design {
  std::string name = "default";
  ExtensionReference reference = ExtensionReference::OwnContact;
  std::vector<CableSubsystem> subsystems;
  bool operator==(const Design&) const = default;

  /// Index of the subsystem for a joint and leg, or -1.
  int find(Joint j, Side s) const;
};

/// METHOD.md section 8 defaults: hip, knee, ankle × right, left (in that order). Hip: anchor at
/// 60 % thigh, 8 cm posterior, p = 30 %, r = 12.6 mm, 1:33. Knee: via 80 % thigh (6 cm
/// posterior), anchor 30 % shank (7 cm posterior), p = 0 (Paper II assists only hip and ankle;
/// the knee cable serves extensions and synergies), hip actuator. Ankle: via 80 % thigh and 30 %
/// shank, anchor on the back of the heel, p = 15 %, r = 19 mm, 1:79. Backpack 0.32 m, t1 = 0,
/// cable 6·10⁵ N/m, body law of Paper II eq. 10, demand smoothed at 10 Hz, whole-cycle windows.
Design defaultDesign();

/// Throws InputError naming `sourceName` and the offending field (e.g.
/// "subsystems[2].via[0].c") for the first invalid value.
void validateDesign(const Design& d, const std::string& sourceName = "design");

/// Serializes (schema version kDesignSchemaVersion); doubles round-trip exactly.
std::string toJson(const Design& d);
/// Parses and validates. Throws InputError (file = sourceName, line, field) on malformed JSON,
/// unknown or missing fields, wrong types, an unknown schema version or invalid values.
Design designFromJson(std::string_view json, const std::string& sourceName);
/// File helpers around toJson / designFromJson.
Design loadDesign(const std::string& path);
void saveDesign(const Design& d, const std::string& path);

}  // namespace exo
