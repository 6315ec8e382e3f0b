#pragma once
/// \file catalogue.hpp
/// A small user-editable catalogue of motors, gearheads and cables (resources/catalogue/
/// motors.json, installed to <prefix>/share/exosuit-workbench/catalogue/motors.json) and the
/// motor + gearbox check of a pulley design against it (METHOD.md sections 8 and 10).
///
/// Units inside the engine are SI (N·m, rad/s, N, m); the JSON uses the catalogue units named
/// in each key (mN·m for motors, N·m for gearheads, rpm, mm, kg of safe working load).
///
/// Gear check, per motor k of the design (one motor drives all of its pulleys):
/// - output (pulley shaft) torque τ_k(t) = Σ_j C_k T_j r_jk (N·m, PulleyDesign::torque, mean
///   over subjects) and speed ω_k(t) = dθ_k/dt (rad/s, PulleyDesign::motorSpeed);
///   peak = max |·| over the cycle, RMS = √(mean ·²) over the cycle samples;
/// - for every gearhead × motor pair of the catalogue: motor torque τ_k / (N η) (peak, RMS),
///   motor speed N ω_k (peak, RMS). The pair passes when RMS motor torque ≤ the motor's
///   continuous torque, peak motor torque ≤ its peak torque, peak output torque ≤ the
///   gearhead's peak torque, RMS output torque ≤ its continuous torque, peak motor speed ≤
///   min(motor max speed, gearhead max input speed);
/// - suggestion: among passing pairs the one with the smallest utilisation (the largest of the
///   ratios above); when none passes, the pair with the smallest utilisation, flagged.
/// Thread contract: plain values and free functions.

#include "exo/pulley.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace exo {

inline constexpr int kCatalogueSchemaVersion = 1;

struct MotorSpec {
  std::string id, name;
  double nominalPower = 0;      ///< W
  double continuousTorque = 0;  ///< N·m at the motor shaft, > 0
  double peakTorque = 0;        ///< N·m, ≥ continuous
  double maxSpeed = 0;          ///< rad/s, > 0
};

struct GearheadSpec {
  std::string id, name;
  double ratio = 1;             ///< motor turns per output turn, > 0
  double efficiency = 0.9;      ///< (0, 1]
  double continuousTorque = 0;  ///< N·m at the output, > 0
  double peakTorque = 0;        ///< N·m at the output, ≥ continuous
  double maxInputSpeed = 0;     ///< rad/s at the input, > 0
};

struct CableSpec {
  std::string id, name;
  double diameter = 0;         ///< m, > 0
  double safeWorkingLoad = 0;  ///< N (the catalogue's kg × 9.80665)
};

struct Catalogue {
  std::vector<MotorSpec> motors;
  std::vector<GearheadSpec> gearheads;
  std::vector<CableSpec> cables;
  std::string source;  ///< file it was read from, or "built-in"
};

/// Parses and validates (throws InputError naming sourceName, the line and the field).
Catalogue catalogueFromJson(std::string_view json, const std::string& sourceName);
Catalogue loadCatalogue(const std::string& path);
/// The catalogue compiled into the program (a copy of resources/catalogue/motors.json).
std::string_view builtinCatalogueJson();
/// Catalogue search order: `EXO_CATALOGUE` (a file); `<exe>/../share/exosuit-workbench/
/// catalogue/motors.json`; the configured install prefix's same file; `resources/catalogue/
/// motors.json` in the current folder and in the executable's folder and its parents (source
/// checkout). Returns the existing candidates' first, or nullopt.
std::vector<std::string> catalogueSearchPath(const std::string& executablePath = {});
std::optional<std::string> findCatalogue(const std::string& executablePath = {});
/// findCatalogue() loaded, else the built-in one.
Catalogue defaultCatalogue(const std::string& executablePath = {});

/// Demanded torque and speed of one motor over the cycle.
struct MotorDemand {
  int motor = 0;
  double peakOutputTorque = 0;  ///< N·m at the pulley shaft (gearhead output)
  double rmsOutputTorque = 0;
  double peakOutputSpeed = 0;  ///< rad/s at the pulley shaft
  double rmsOutputSpeed = 0;
  double peakPower = 0;  ///< W, max |τ ω|
};

/// One gearhead × motor pair applied to a motor's demand.
struct GearCandidate {
  int gearhead = -1, motor = -1;  ///< indices into the catalogue
  double ratio = 0, efficiency = 0;
  double peakMotorTorque = 0, rmsMotorTorque = 0;  ///< N·m at the motor shaft
  double peakMotorSpeed = 0, rmsMotorSpeed = 0;    ///< rad/s at the motor shaft
  double utilisation = 0;                          ///< largest demand / limit ratio (≤ 1 passes)
  bool passes = false;
  std::vector<std::string> failures;  ///< which limits are exceeded
};

struct MotorGearCheck {
  MotorDemand demand;
  std::vector<GearCandidate> candidates;  ///< every pair, catalogue order (gearhead-major)
  int suggested = -1;                     ///< index into candidates, -1 if the catalogue is empty
};

/// Safe working load check of the joint cables (peak tension T_j over subjects and cycle).
struct CableCheck {
  int cable = -1;          ///< catalogue index (the one matching the design's diameter, else 0)
  double peakTension = 0;  ///< N, max over DOFs, subjects and samples
  std::string peakDof;
  double safeWorkingLoad = 0;  ///< N
  bool passes = true;
};

struct GearCheck {
  bool hasTorque = false;              ///< false: no tensions in the input, torque demand unknown
  std::vector<MotorGearCheck> motors;  ///< one per motor of the design
  std::optional<CableCheck> cable;
  std::vector<std::string> warnings;
};

MotorDemand motorDemand(const PulleyDesign& design, int motor);
/// `input` supplies the tensions for the cable check (may be empty). Throws InputError when
/// the catalogue has no motor or no gearhead.
GearCheck checkGears(const PulleyDesign& design, const SynergyInput& input,
                     const Catalogue& catalogue, double cableDiameter);

}  // namespace exo
