#pragma once
/// \file pulley.hpp
/// From synergies to hardware: pulley radii, the n*-motor cascade of moving pulleys, motor angle
/// profiles, cable travel, feasibility and the motor torque check (Paper III eqs 3–6, METHOD.md
/// section 9). Input: a SynergyInput (normally cable extensions Δl/H) and its SynergyResult.
///
/// Conventions:
/// - Wearer: the target height H_w (m). Q is Δl/H, so the wearer's extensions are Q·H_w (m) and
///   σ_j(m) = σ_j(Q)·H_w. For an input that is not height-normalized the "metres" are simply the
///   units of Q (radii then have no physical meaning; a warning says so).
/// - Radii (eq 6): r_jk = C · e_kj · σ_j(m), k = 1..n*. One constant C for all motors, either
///   given or solved so that max |r_jk| = maxRadius. The sign of r_jk is the winding direction:
///   +1 = a positive motor rotation pays cable out (lengthens the joint's cable), −1 = the cable
///   is wound the other way round.
/// - Cascade (eq 4): the joint's displacement is Δl_j = Σ_k C_k Δl_jk with C_k = 1/2^(n*−1) for
///   k ≤ 2 and 1/2^(n*−k+1) for k > 2 (n* = 1: C_1 = 1): moving pulley 1 averages motor 1 and
///   motor 2, moving pulley s averages the output of stage s−1 and motor s+1.
/// - Motor angle (eq 5): θ_k(t) = PC_k(t) / (C_k · C) (rad). Each pulley additionally carries a
///   constant angular offset θ0_jk = μ_j(m) / (m_j · C_k · r_jk), m_j = number of pulleys of joint
///   j with a non-zero radius (the thesis' Q̄/n* split), so that
///   Σ_k C_k (θ_k + θ0_jk) r_jk = Q̂_j · H_w exactly (the reconstruction in metres).
/// - Cycle profiles are the mean (± SD) over subjects of each cycle sample; all subject blocks
///   must have the same number of samples. Time = sample/(m − 1) × cycle duration.
/// - Speeds: central differences, second-order one-sided at the ends (METHOD.md section 3).
/// - Feasibility: the cable would have to be pushed where its extension lengthens,
///   dΔl_j/dt > 0 (Paper III §5), computed on the mean target curve of the wearer; when tensions
///   are given, also where every subject's tension is zero (the demanded moment would push).
/// - Torque: the load torque on motor k at the pulley shaft is τ_k = Σ_j C_k T_j r_jk (N·m; the
///   moving pulleys divide the joint tension T_j by 2 per stage, i.e. pulley jk carries C_k T_j);
///   at the motor shaft τ_k / (N η). Compared with the motor's continuous torque.
/// Thread contract: free functions over values; results are plain values.

#include "exo/synergy.hpp"

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace exo {

/// Cascade coefficients C_1..C_n* of eq 4.
std::vector<double> cascadeCoefficients(int nstar);

/// Motor and gearbox against which the demanded torque is checked.
struct MotorLimits {
  double gearRatio = 33;             ///< N (Paper III testbench: 33 and 79)
  double efficiency = 0.9;           ///< η
  double continuousTorque = 0.0956;  ///< N·m at the motor shaft (Paper II)
};

struct PulleyOptions {
  int nstar = 1;                  ///< motors (1..n)
  double wearerHeight = 0;        ///< m; 0 = mean of the input's subject heights
  std::optional<double> C;        ///< pulley size constant; unset = solve from maxRadius
  double maxRadius = 0.019;       ///< m, largest |r| when C is solved (Paper II pulley)
  double minRadius = 0.004;       ///< m, smallest manufacturable |r| (warning below)
  double cycleDuration = 0;       ///< s; 0 = mean of the input's stride durations
  double cableDiameter = 0.0015;  ///< m (Paper III testbench steel cable)
  MotorLimits motor;
};

/// A time interval of the normalized cycle, samples [first, last] inclusive.
struct CycleInterval {
  int first = 0;
  int last = 0;
  double startPercent = 0;
  double endPercent = 0;
};

/// One pulley: joint DOF j on motor k.
struct Pulley {
  int dof = 0;    ///< column of Q
  int motor = 0;  ///< k, 0-based
  std::string dofName;
  int joint = -1, side = -1;      ///< as in SynergyDof
  double radius = 0;              ///< r_jk, m, signed
  int direction = 0;              ///< sign of r_jk (+1 / −1; 0 for a zero radius)
  double cascadeCoefficient = 0;  ///< C_k
  double angleOffset = 0;         ///< θ0_jk, rad
  double travel = 0;              ///< m, range of the cable moved by this pulley over the cycle
  double turns = 0;               ///< travel / (2π |r|): cable turns stored on the pulley
  bool belowMinimum = false;      ///< |r| < minRadius
};

/// The moving-pulley train of one joint: nodes 0..n*−1 are the motor pulleys of motors 1..n*,
/// nodes n*..2n*−2 the moving pulleys (stage 1 first). The last node is the joint's output.
struct TransmissionNode {
  enum class Kind { MotorPulley, MovingPulley };
  Kind kind = Kind::MotorPulley;
  int motor = -1;                     ///< MotorPulley: k (0-based)
  int stage = -1;                     ///< MovingPulley: 1..n*−1
  std::array<int, 2> inputs{-1, -1};  ///< MovingPulley: the two node ids it averages
  int output = -1;                    ///< node id this node feeds (−1 = the joint cable)
  double gainToJoint = 1;             ///< displacement of the joint per displacement of this node
  double radius = 0;                  ///< MotorPulley: r_jk (m)
};

struct JointTransmission {
  int dof = 0;
  std::string dofName;
  std::vector<TransmissionNode> nodes;
  int outputNode = 0;
};

/// Largest rotation of a motor over the mean cycle: peak-to-peak range and the share of the
/// cycle between the minimum and the maximum.
struct RotationSwing {
  double range = 0;          ///< rad
  int fromSample = 0;        ///< sample of the first extreme
  int toSample = 0;          ///< sample of the second extreme
  double cycleFraction = 0;  ///< |toSample − fromSample| / (m − 1)
};

struct DofFeasibility {
  int dof = 0;
  std::vector<CycleInterval> lengthening;  ///< dΔl/dt > 0: the cable would be pushed
  double lengtheningFraction = 0;          ///< share of the cycle samples
  std::vector<CycleInterval> zeroTension;  ///< every subject's T = 0 (empty without tensions)
};

/// Demanded torque on each motor from the cable tensions (needs SynergyInput::tension).
struct MotorTorqueCheck {
  Eigen::MatrixXd pulleyTorque;     ///< m × n*, N·m at the pulley shaft, mean over subjects
  Eigen::MatrixXd motorTorque;      ///< m × n*, N·m at the motor shaft (÷ N η)
  Eigen::VectorXd peakMotorTorque;  ///< n*, max |τ| at the motor shaft over subjects and cycle
  std::vector<std::vector<CycleInterval>> overload;  ///< per motor, |mean τ_m| > continuous
  /// Same as peakMotorTorque if every cable had its own motor pulley of the same radius and the
  /// signs did not cancel (Σ |T r|): shows how much the opposite windings help.
  Eigen::VectorXd peakMotorTorqueNoCancel;
};

/// The full pulley design for one synergy result.
struct PulleyDesign {
  int nstar = 1;
  double C = 0;
  double wearerHeight = 0;      ///< m
  double cycleDuration = 0;     ///< s
  std::vector<double> Ck;       ///< cascade coefficients
  Eigen::MatrixXd radius;       ///< n × n*, m, signed
  Eigen::MatrixXd angleOffset;  ///< n × n*, rad
  std::vector<Pulley> pulleys;  ///< motor-major: motor 1 all DOFs, then motor 2, ...
  // Cycle profiles (m samples):
  Eigen::VectorXd time;          ///< s
  Eigen::VectorXd cyclePercent;  ///< %
  Eigen::MatrixXd motorAngle;    ///< m × n*, θ_k, rad, mean over subjects (no offset)
  Eigen::MatrixXd motorAngleSd;  ///< m × n*, rad
  Eigen::MatrixXd motorSpeed;    ///< m × n*, rad/s at the pulley shaft
  Eigen::MatrixXd target;        ///< m × n, wearer's mean Δl_j (m)
  Eigen::MatrixXd delivered;     ///< m × n, Σ_k C_k (θ_k + θ0_jk) r_jk of the mean profile (m)
  Eigen::MatrixXd pulleyCable;   ///< m × (n·n*), Δl_jk = (θ_k + θ0_jk) r_jk, column k·n + j
  std::vector<RotationSwing> swings;            ///< per motor
  std::vector<JointTransmission> transmission;  ///< per DOF
  std::vector<DofFeasibility> feasibility;      ///< per DOF
  std::optional<MotorTorqueCheck> torque;
  std::vector<std::string> warnings;
};

/// θ_k = PC_k / (C_k C) for every row of the input: N × n*, rad (no offsets).
Eigen::MatrixXd motorAngles(const PcaResult& pca, int nstar, double C);

/// Joint displacements of the cascade, Δl_j = Σ_k C_k (θ_k + θ0_jk) r_jk, for each row of θ
/// (rows × n*): rows × n, metres.
Eigen::MatrixXd cascadeDisplacement(const Eigen::Ref<const Eigen::MatrixXd>& theta,
                                    const Eigen::Ref<const Eigen::MatrixXd>& radius,
                                    const Eigen::Ref<const Eigen::MatrixXd>& angleOffset,
                                    const std::vector<double>& Ck);

/// The moving-pulley train of every DOF as drawable data (see TransmissionNode).
std::vector<JointTransmission> transmissionStructure(const PulleyDesign& design,
                                                     const std::vector<SynergyDof>& dofs);

/// Radii, offsets, profiles, travel, transmission, feasibility and torque check.
/// Throws InputError for n* outside 1..n, a missing wearer height or cycle duration, unequal
/// subject blocks, or a non-positive C / maxRadius.
PulleyDesign designPulleys(const SynergyInput& input, const SynergyResult& synergy,
                           const PulleyOptions& options);

/// Exports (atomic: written to a temporary file in the same folder, then renamed).
/// Pulley table: joint, leg, motor, radius (m), direction, travel (m), turns, offset (rad).
void writePulleyTableCsv(const std::string& path, const PulleyDesign& design);
void writePulleyTableJson(const std::string& path, const PulleyDesign& design);
/// Motor position profile: time_s, cycle_pct, then per motor angle_rad, speed_rad_s,
/// motor_rpm (at the motor shaft through the gearbox).
void writeMotorProfileCsv(const std::string& path, const PulleyDesign& design,
                          const MotorLimits& motor);

/// Writes `text` to `path` atomically (temp file + rename). Throws InputError on failure.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace exo
