#pragma once
/// \file dynamics.hpp
/// 3D Newton–Euler inverse dynamics of the leg (thesis Paper II eqs 1–8; METHOD.md section 7).
///
/// The recursion is written once, as a free function over a chain of segments ordered distal →
/// proximal (foot, shank, thigh), Pinocchio style: a read-only model (`ChainSegment`: inertial
/// parameters in the segment frame) and a per-frame state (`SegmentState`: pose, COM
/// acceleration, angular velocity and acceleration, joint centres, all in the lab frame).
///
/// Conventions (docs/dynamics.md has the full table and the WBDS column mapping):
/// - lab frame ISB: X forward, Y up, Z to the subject's right; g = (0, −9.81, 0) m/s².
/// - `JointLoad::force` / `moment` = force and net moment exerted BY THE PROXIMAL segment ON THE
///   DISTAL one at the joint centre (internal moment), lab frame, N and N·m.
/// - Projected on the distal segment's axes (X anterior, Y proximal, Z right, both legs), the
///   Z component is positive for hip flexor, knee extensor and ankle dorsiflexor moments.
/// Thread contract: every function here is pure (no shared state); call from any thread.

#include "exo/gait.hpp"
#include "exo/kinematics.hpp"
#include "exo/trial.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace exo {

/// Standard gravity vector in the lab frame (m/s²).
inline const Vec3 kGravity{0.0, -9.81, 0.0};

// ---------------------------------------------------------------------------------------------
// The chain recursion (model / state / result)
// ---------------------------------------------------------------------------------------------

/// Inertial model of one chain segment, in its own segment frame.
struct ChainSegment {
  double mass = 0;                                    ///< kg, > 0
  Vec3 com = Vec3::Zero();                            ///< COM in segment coordinates (m)
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the COM, segment axes (kg·m²)
};

/// Kinematic state of one segment at one instant, lab frame.
struct SegmentState {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  ///< columns = segment axes in the lab
  Vec3 com = Vec3::Zero();                          ///< COM position (m)
  Vec3 comAcc = Vec3::Zero();                       ///< COM linear acceleration (m/s²)
  Vec3 omega = Vec3::Zero();                        ///< angular velocity (rad/s)
  Vec3 alpha = Vec3::Zero();                        ///< angular acceleration (rad/s²)
  Vec3 proximal = Vec3::Zero();  ///< proximal joint centre (m): ankle for the foot, ...
};

/// External load on the most distal segment (the plate's action on the foot), lab frame.
/// Zero force and moment in swing.
struct ExternalWrench {
  Vec3 force = Vec3::Zero();       ///< N, force of the ground on the foot
  Vec3 cop = Vec3::Zero();         ///< m, point of application (centre of pressure)
  Vec3 freeMoment = Vec3::Zero();  ///< N·m, free moment (normally only Y non-zero)
};

/// Load that the proximal segment exerts on the distal one at their joint centre (lab frame).
struct JointLoad {
  Vec3 force = Vec3::Zero();   ///< N
  Vec3 moment = Vec3::Zero();  ///< N·m, net (internal) joint moment
};

/// Newton–Euler recursion over a chain ordered distal → proximal.
/// For segment j with proximal joint P_j, COM c_j and distal load (F_d at point D, moment M_d):
///   F_j = m_j (a_j − g) − F_d
///   M_j = I_j α_j + ω_j × (I_j ω_j) − (P_j − c_j) × F_j − (D − c_j) × F_d − M_d
/// with I_j = R_j I_j^seg R_jᵀ, the external wrench as distal load of segment 0, and
/// (F_d, M_d, D) = (−F_{j−1}, −M_{j−1}, P_{j−1}) for the others.
/// \param model  inertial parameters, size n
/// \param state  per-segment state at one instant, size n
/// \param ext    external wrench on segment 0
/// \param out    joint loads at each segment's proximal joint, size n (ankle, knee, hip)
/// No allocation. Throws std::invalid_argument on size mismatch.
void solveChain(std::span<const ChainSegment> model, std::span<const SegmentState> state,
                const ExternalWrench& ext, std::span<JointLoad> out);

// ---------------------------------------------------------------------------------------------
// The planar model of Paper I (independent implementation, sagittal X–Y plane)
// ---------------------------------------------------------------------------------------------

/// Scalar-planar segment of Paper I: mass, Iz about the COM.
struct PlanarSegment {
  double mass = 0;  ///< kg
  double Iz = 0;    ///< kg·m² about the COM, axis Z
};

/// Planar state: positions and accelerations in the X–Y plane (m, m/s²), angular acceleration
/// about Z (rad/s²).
struct PlanarState {
  Eigen::Vector2d com = Eigen::Vector2d::Zero();
  Eigen::Vector2d comAcc = Eigen::Vector2d::Zero();
  double thetaDdot = 0;
  Eigen::Vector2d proximal = Eigen::Vector2d::Zero();
};

/// Planar joint load: Fx, Fy (N) and Mz (N·m), same action convention as JointLoad.
struct PlanarLoad {
  Eigen::Vector2d force = Eigen::Vector2d::Zero();
  double moment = 0;
};

/// Paper I eqs 1–9 for foot (0), shank (1), thigh (2) written out as three scalar segment
/// solutions, exactly as printed (with the sign of each term derived from its free-body
/// diagram). Ground force `grf` (N) at `cop` (m), free moment `tz` about Z (N·m, zero in the
/// paper). Used as the cross-check of solveChain on planar input.
std::array<PlanarLoad, 3> solvePlanarPaperI(const std::array<PlanarSegment, 3>& model,
                                            const std::array<PlanarState, 3>& state,
                                            const Eigen::Vector2d& grf, const Eigen::Vector2d& cop,
                                            double tz = 0.0);

/// The average subject of Paper I, Table 1, and its planar leg model.
/// Masses are Dempster fractions of body mass (thigh 0.100, shank 0.0465, foot 0.0145, thorax
/// 0.216), lengths are fractions of height (thigh 0.245 H, shank 0.246 H, foot 0.152 H; METHOD.md
/// section 5), COM at 0.433 of thigh and shank from the proximal joint and at mid-foot (Dempster),
/// and Iz are the values printed in Table 1 (kg·m², scaled by m L² when height or mass differ
/// from 1.75 m / 75 kg).
struct PaperISubject {
  double height = 1.75;                   ///< m
  double mass = 75;                       ///< kg
  std::array<double, 3> segmentMass{};    ///< kg, [foot, shank, thigh]
  std::array<double, 3> segmentLength{};  ///< m
  std::array<double, 3> comFraction{};    ///< COM distance from the proximal joint / length
  std::array<double, 3> Iz{};             ///< kg·m² about the COM
  double thoraxMass = 0;                  ///< kg
};
PaperISubject paperIAverageSubject(double height = 1.75, double mass = 75);

/// Paper I eq 16: segment angles (rad, from +X counter-clockwise seen from the right, of the
/// axis pointing from the distal to the proximal end; for the foot from toe to heel) from ankle
/// dorsiflexion A, knee flexion B and hip flexion C (rad):
/// α_foot = A − B + C + π, β_shank = −B + C + π/2, γ_thigh = C + π/2.
std::array<double, 3> paperISegmentAngles(double ankleDorsiflexion, double kneeFlexion,
                                          double hipFlexion);

/// Modelled centre of pressure during stance (Paper I eqs 10–11, after its Fig. 2): position
/// along the heel → toe line as a fraction of foot length, piecewise linear over three
/// sub-phases of stance (heel rocker 0–15 %, ankle rocker 15–60 %, forefoot rocker 60–100 %):
/// 0.08 → 0.30 → 0.65 → 0.95. `stanceFraction` in [0, 1] (clamped).
double modelledCopFraction(double stanceFraction);

// ---------------------------------------------------------------------------------------------
// Leg dynamics over a whole trial
// ---------------------------------------------------------------------------------------------

/// Per-frame ground wrench on one foot (frames × 3 each); rows with zero force in swing.
struct FootLoadTrack {
  Track force;                                    ///< N
  Track cop;                                      ///< m (meaningless where force is zero)
  Track freeMoment;                               ///< N·m
  Eigen::Matrix<bool, Eigen::Dynamic, 1> loaded;  ///< frame has a plate (or modelled) load
};

/// Joint loads of one leg, frame by frame. Index [joint] with Joint::Hip/Knee/Ankle.
struct LegLoads {
  std::array<Track, kJointCount> force;           ///< N, lab frame
  std::array<Track, kJointCount> moment;          ///< N·m, lab frame
  std::array<Track, kJointCount> momentDistal;    ///< N·m, on the distal segment's axes
  std::array<Track, kJointCount> momentProximal;  ///< N·m, on the proximal segment's axes
  std::array<Track, kJointCount> forceDistal;     ///< N, on the distal segment's axes
};

/// Options of the leg dynamics.
struct DynamicsOptions {
  /// Include ω × (Iω) (on by default; off only to study its size).
  bool gyroscopic = true;
};

/// Per-frame derivatives of a trial's segment kinematics, ready for solveChain.
/// Central differences (second order), one-sided second-order at the ends; ω from the
/// rotation matrices (ω× = Ṙ Rᵀ), α = dω/dt. Needs at least 3 frames.
struct SegmentMotion {
  Track com, comVel, comAcc, omega, alpha;  ///< lab frame, SI
};
SegmentMotion segmentMotion(const SegmentTrack& seg, const SegmentInertia& inertia, double rate);

/// Newton–Euler over every frame of one leg.
/// \param kin   kinematics (marker- or angle-driven); frames × segments
/// \param body  inertial parameters (segment frames as in kinematics.hpp)
/// \param foot  ground wrench on this leg's foot, kin.frameCount rows
/// Throws InputError when sizes disagree or a frame is not finite.
LegLoads computeLegLoads(const Kinematics& kin, const BodyModel& body, Side side,
                         const FootLoadTrack& foot, const DynamicsOptions& options = {});

// ---------------------------------------------------------------------------------------------
// Per-stride normalized results (consumed by cable, synergy, GUI)
// ---------------------------------------------------------------------------------------------

/// Which frame a moment is expressed in.
enum class MomentFrame { Distal = 0, Lab = 1, Proximal = 2 };

/// One stride of one leg, time-normalized to kCycleSamples (0..100 %).
/// Every curve is kCycleSamples × 3 (X, Y, Z components). Moments N·m/kg, forces N/kg.
struct StrideDynamics {
  Stride stride;
  std::array<CycleCurves, kJointCount> momentDistal;    ///< [joint], distal segment axes
  std::array<CycleCurves, kJointCount> momentLab;       ///< [joint], lab axes
  std::array<CycleCurves, kJointCount> momentProximal;  ///< [joint], proximal segment axes
  std::array<CycleCurves, kJointCount> force;           ///< [joint], lab axes, N/kg
  CycleCurves grf;                                      ///< ground force on the foot, N/kg
  const CycleCurves& moment(Joint j, MomentFrame f = MomentFrame::Distal) const;
};

/// Mean ± SD of curves (kCycleSamples × 3 each), SD with n − 1 (0 when n = 1).
struct CurveStats {
  CycleCurves mean;
  CycleCurves sd;
  int n = 0;
};

/// Time-normalizes rows [t0, t1] of a per-frame track to kCycleSamples samples (linear
/// interpolation on the trial clock); `startTime`, `rate` give the track's time base.
/// Throws InputError if the interval leaves the track.
CycleCurves normalizeTrack(const Track& track, double startTime, double rate, double t0, double t1);

/// Mean and SD of a set of equally sized curves.
CurveStats curveStats(const std::vector<const CycleCurves*>& curves);

/// Correlation coefficient r and RMS difference between two equal-length vectors.
struct Agreement {
  double r = 0;
  double rms = 0;
};
Agreement agreement(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

}  // namespace exo
