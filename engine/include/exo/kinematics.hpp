#pragma once
/// \file kinematics.hpp
/// Output of the body stage: segment frames, joint centres, joint and segment angles of both
/// legs and the pelvis, frame by frame, plus the subject's segment inertial parameters.
/// Consumed by dynamics, cable, synergy and the 3D view.
///
/// Segment frames (METHOD.md section 1): X anterior, Y proximal (superior), Z to the subject's
/// right, for both legs. `R` columns are the segment axes expressed in the lab frame, so a point
/// with segment coordinates s sits at origin + R s in the lab.
/// Origins: pelvis = mid-ASIS; thigh = hip joint centre; shank = knee joint centre;
/// foot = ankle joint centre. Segment length: pelvis = inter-ASIS width, thigh = HJC–KJC,
/// shank = KJC–AJC, foot = heel–toe (mid metatarsal heads) distance.
/// Thread contract: plain values, read-only once built; share freely between threads.

#include "exo/trial.hpp"

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace exo {

enum class SegmentId { Pelvis = 0, RThigh, RShank, RFoot, LThigh, LShank, LFoot };
inline constexpr int kSegmentCount = 7;
/// Leg segments in chain order distal → proximal for Newton–Euler.
enum class LegSegment { Foot = 0, Shank = 1, Thigh = 2 };
enum class Joint { Hip = 0, Knee = 1, Ankle = 2 };
inline constexpr int kJointCount = 3;

inline SegmentId legSegment(Side s, LegSegment seg) {
  const int base = s == Side::Right ? 1 : 4;
  // thigh, shank, foot are stored in that order after the pelvis
  return static_cast<SegmentId>(base + (2 - static_cast<int>(seg)));
}
const char* segmentName(SegmentId s);  ///< "pelvis", "right thigh", ...
const char* jointName(Joint j);        ///< "hip", "knee", "ankle"

/// Pose of one segment over the trial.
struct SegmentTrack {
  std::vector<Eigen::Matrix3d> R;  ///< per frame: columns = segment X, Y, Z axes in the lab
  Track origin;                    ///< per frame origin (m, lab)
  double length = 0;               ///< m, mean over the trial (or from height when angle-driven)
};

/// Inertial parameters of one segment, in its own segment frame.
struct SegmentInertia {
  double mass = 0;                                    ///< kg
  Vec3 com = Vec3::Zero();                            ///< centre of mass in segment coordinates (m)
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the COM, segment axes (kg·m²)
  double length = 0;  ///< m, the length the table fractions refer to
};

/// Body-segment parameter table used (METHOD.md section 5).
enum class BspTable { DeLeva, DempsterWinter };

/// The subject's anthropometric model.
struct BodyModel {
  SubjectInfo subject;
  BspTable table = BspTable::DeLeva;
  std::array<SegmentInertia, kSegmentCount> segments{};
};

enum class KinematicSource { MarkerDriven, AngleDriven };

/// Per-leg landmark trajectories (m, lab frame).
struct LegLandmarks {
  Track hip, knee, ankle;  ///< joint centres
  Track heel, toe;         ///< heel marker, mid metatarsal heads (or toe marker)
};

/// Kinematics of one trial (marker-driven) or one cycle (angle-driven).
struct Kinematics {
  KinematicSource source = KinematicSource::MarkerDriven;
  std::string description;  ///< what produced it ("markers of WBDS27walkO01C", "ang curves")
  double rate = 0;          ///< Hz
  double startTime = 0;     ///< s
  int frameCount = 0;
  std::array<SegmentTrack, kSegmentCount> segments;
  std::array<LegLandmarks, 2> legs;  ///< indexed by Side
  double pelvisWidth = 0;            ///< inter-ASIS distance (m)
  double pelvisDepth = 0;            ///< mid-ASIS to mid-PSIS distance (m)
  /// Joint angles per side and joint: frames × 3 (flexion, adduction, internal rotation), rad,
  /// Z-X-Y Cardan of distal relative to proximal segment. Index [side][joint].
  std::array<std::array<Track, kJointCount>, 2> jointAngles;
  /// Sagittal elevation angle of each segment's Y axis from the vertical (rad), per frame.
  std::array<Eigen::VectorXd, kSegmentCount> segmentAngles;
  /// Orientation of each segment in the lab as Z-Y-X Euler angles (rad), frames × 3
  /// (thesis convention; exo/angles.hpp eulerZYX). Added by the body stage.
  std::array<Track, kSegmentCount> segmentEuler;
  std::vector<std::string> notes;  ///< assumptions made (joint widths used, pelvis model, ...)

  double timeOf(int frame) const { return startTime + frame / rate; }
  const SegmentTrack& segment(SegmentId s) const { return segments[static_cast<int>(s)]; }
  const LegLandmarks& leg(Side s) const { return legs[static_cast<int>(s)]; }
};

}  // namespace exo
