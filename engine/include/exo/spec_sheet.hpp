#pragma once
/// \file spec_sheet.hpp
/// The specification sheet of a synergy-based pulley train (METHOD.md section 10): pulley radii,
/// winding directions, cable travel, manufacturable geometry, the shaft layout, and the gear
/// specification (ratio, output torque and speed demanded — peak and RMS over the cycle —,
/// required continuous (RMS) and peak torque at the motor, efficiency assumed, the suggested
/// gearhead and motor of the catalogue), the VAF and the warnings. JSON and CSV (docs/export.md
/// documents both layouts). Radii are written with 17 significant digits: they read back equal.
/// Thread contract: free functions over read-only values.

#include "exo/catalogue.hpp"
#include "exo/pulley.hpp"
#include "exo/pulley_train.hpp"
#include "exo/synergy.hpp"

#include <string>

namespace exo {

/// Everything a spec sheet is made of (not owned; all must outlive the call).
struct SpecSheetSources {
  const SynergyInput* input = nullptr;
  const SynergyResult* synergy = nullptr;
  const PulleyDesign* design = nullptr;
  const PulleyTrain* train = nullptr;
  const GearCheck* gears = nullptr;
  const Catalogue* catalogue = nullptr;
  std::string designName;  ///< e.g. "default"
  std::string population;  ///< e.g. the population folder
  std::string generator;   ///< e.g. "exosuit export 0.1.0"
};

/// Throws InputError when a required source is missing.
std::string specSheetJson(const SpecSheetSources& s);
/// Long format `section,item,field,value,unit` (one value per row).
std::string specSheetCsv(const SpecSheetSources& s);
/// One row per manufacturable pulley: name, joint, leg, motor, radii, groove, width, bore,
/// turns, axial position (mm for lengths, like a drawing).
std::string pulleyGeometryCsv(const PulleyTrain& train);

}  // namespace exo
