#pragma once
/// \file body.hpp
/// The body stage: joint centres, segment frames and angles from markers (METHOD.md sections
/// 1, 6) or from joint-angle time series (section 6b). Output: exo::Kinematics.
///
/// Marker-driven (computeKinematics):
/// - Pelvis: origin mid-ASIS; Z from left to right ASIS; X anterior, orthogonal to Z in the
///   plane of the ASIS and mid-PSIS (or SACR); Y = Z × X.
/// - Hip joint centre: Harrington et al. (2007) J Biomech 40:595–602, in the pelvis frame with
///   PW (inter-ASIS) and PD (mid-ASIS to mid-PSIS) in mm, means over the trial:
///   x = −0.24 PD − 9.9, y = −0.30 PW − 10.9, z = ±(0.33 PW + 7.3) (+ right).
/// - Knee / ankle centres, in order of preference: (1) a static calibration (mid-points of the
///   lateral and medial epicondyle / malleolus markers expressed in the thigh technical frame
///   {KNE, HJC, GTR|THI} and the shank technical frame {ANK, KJC, TT|HF|TIB}); (2) medial
///   markers in the trial itself (mid-points); (3) the lateral marker offset medially by half
///   the joint width (BodyOptions; default kKneeWidthPerHeight·H, kAnkleWidthPerHeight·H), the
///   medial direction orthogonal to the segment axis: knee — away from GTR|THI in the plane
///   {HJC, KNE, GTR|THI}; ankle — Y × X_TT (X_TT = anterior direction of TT from the knee
///   centre) or away from HF|TIB. Which one was used is written in Kinematics::notes.
/// - Thigh: origin HJC, Y = KJC→HJC, Z = lateral (right leg) / medial (left leg) direction of
///   KNE − KJC orthogonal to Y, X = Y × Z. Shank: origin KJC, Y = AJC→KJC, Z from ANK − AJC.
///   Foot: origin AJC, X = heel → toe (mid MT1/MT5, else TOE), Y = AJC − heel orthogonal to X
///   ("up"), Z = X × Y. So Z points to the subject's right for both legs.
/// - Segment lengths: means over the trial. Joint and segment angles: see exo/angles.hpp.
/// Frames where a needed marker is missing (NaN) give NaN outputs and a note naming them.
/// Thread contract: pure functions of their arguments.

#include "exo/anthropometry.hpp"
#include "exo/kinematics.hpp"
#include "exo/markerset.hpp"
#include "exo/trial.hpp"

#include <array>
#include <optional>
#include <string>

namespace exo {

/// Default joint widths (between the lateral and medial marker centres) per height, used when
/// neither a static trial nor medial markers exist. Measured on the medial-marker trials shipped
/// in shared/data (BMClab walk1/walk2, OpenSim Rajagopal static: knee 128–142 mm, ankle
/// 87–96 mm for adults of ~1.7–1.8 m); see docs/body.md.
inline constexpr double kKneeWidthPerHeight = 0.078;
inline constexpr double kAnkleWidthPerHeight = 0.053;

/// Knee and ankle centres measured on a static (calibration) trial, in the technical frames.
struct StaticCalibration {
  std::string source;                  ///< static trial name
  std::array<Vec3, 2> kneeInThigh{};   ///< KJC in the thigh technical frame (m), [side]
  std::array<Vec3, 2> ankleInShank{};  ///< AJC in the shank technical frame (m), [side]
  std::array<double, 2> kneeWidth{};   ///< m, lateral–medial marker distance
  std::array<double, 2> ankleWidth{};  ///< m
};

struct BodyOptions {
  std::optional<StaticCalibration> calibration;  ///< from calibrateStatic()
  /// Joint widths (m, marker centre to marker centre) for the lateral-offset method; ≤ 0 means
  /// the default per height. Index [side].
  std::array<double, 2> kneeWidth{0, 0};
  std::array<double, 2> ankleWidth{0, 0};
};

/// Measures knee and ankle centres on a static trial (needs pelvis, lateral and medial knee
/// and ankle markers, and the thigh/shank reference markers). Throws InputError naming the
/// missing landmarks.
StaticCalibration calibrateStatic(const Trial& staticTrial, const MarkerSet& set,
                                  const SubjectInfo& subject);

/// Marker-driven kinematics of a (filtered) trial. Throws InputError listing missing landmarks
/// and the marker set tried, or if the subject height is needed (lateral-offset method) and
/// unknown.
Kinematics computeKinematics(const Trial& filteredTrial, const MarkerSet& set,
                             const SubjectInfo& subject, const BodyOptions& options = {});
/// Same, calibrating knee and ankle centres on `staticTrial` first.
Kinematics computeKinematics(const Trial& filteredTrial, const Trial& staticTrial,
                             const MarkerSet& set, const SubjectInfo& subject,
                             BodyOptions options = {});

// ---------------------------------------------------------------- angle-driven (section 6b)

/// Time series driving the skeleton. All angles in rad.
struct AngleSeries {
  double rate = 0;       ///< Hz (frames per second)
  double startTime = 0;  ///< s
  /// Pelvis orientation in the lab, Z-X-Y Cardan (a, b, c) of R_pelvis = Rz(a) Rx(b) Ry(c),
  /// frames × 3 (a > 0 = posterior tilt, i.e. anterior tilt is −a).
  Track pelvis;
  /// Clinical joint angles (flexion, adduction, internal rotation), frames × 3, [side][joint]
  /// with the convention of exo/angles.hpp.
  std::array<std::array<Track, kJointCount>, 2> joints;
  std::string description;
};

struct PoseOptions {
  double speed = 1.2;  ///< m/s, constant forward speed of the pelvis (X)
  /// Pelvis width/depth (m); ≤ 0 → kPelvisWidthPerHeight / kPelvisDepthPerHeight × H.
  double pelvisWidth = 0, pelvisDepth = 0;
  /// Put the lowest heel/toe point of either foot on the floor (Y = 0) in every frame
  /// (vertical pelvis motion follows); false keeps the pelvis at the height of the mean.
  bool footOnFloor = true;
};

/// Angle-driven kinematics: a skeleton with the given segment lengths (segmentLengthsFrom…)
/// posed by composing R_pelvis → R_thigh = R_pelvis R_hip → R_shank = R_thigh R_knee →
/// R_foot = R_shank R_ankle (R_joint from relativeRotationFromClinical). Hip centres by
/// Harrington from the pelvis width/depth; knee = hip − L_thigh Y_thigh; ankle = knee −
/// L_shank Y_shank; heel/toe from `lengths`. Pelvis origin moves at constant forward speed.
/// Throws InputError if the series are empty or of different lengths.
Kinematics poseFromAngles(const AngleSeries& angles, const SegmentLengths& lengths,
                          const PoseOptions& options = {});

/// Builds an AngleSeries from a WBDS `ang` CurveTable (columns RPelvisAngleX..LFootAngleZ,
/// 101 rows over the right stride for R columns, the left stride for L columns, degrees).
/// Source convention (WBDS / Visual3D, checked on the data): Z = flexion (hip, knee flexion and
/// ankle dorsiflexion positive), X = adduction, Y = internal rotation, both sides with the
/// same clinical signs; pelvis Z = anterior tilt (+). The pelvis comes from the R columns, the
/// left joint angles are shifted by `leftPhase` (fraction of the stride, circular: the L value
/// at right-stride phase p is the L curve at p − leftPhase), stated in the description.
/// `cycleDuration` (s) sets the time base. Throws InputError naming a missing column.
AngleSeries angleSeriesFromWbds(const CurveTable& ang, double cycleDuration,
                                double leftPhase = 0.5);

}  // namespace exo
