#pragma once
/// \file io.hpp
/// Readers of the text gait formats (engine stage `io`) and the format dispatcher.
///
/// Every reader returns data in the conventions of trial.hpp: SI units (m, s, N, N·m), ISB lab
/// frame (X forward = walking direction, Y up, Z to the subject's right), NaN for missing marker
/// samples, plate force = force ON the body (+Y up), COP in m, free moment as a vector in N·m.
/// Readers that had to change the file's axes (180° turn about Y for a walk toward −X, mirror
/// of Z when the R./L. labels show a left-handed lab frame) say so in Trial::warnings.
/// Bad input throws exo::InputError naming file, line and field (column name).
/// Thread contract: all functions are re-entrant; they share no state.
/// File layouts and every decision taken on them are documented in docs/formats.md.

#include "exo/trial.hpp"

#include <string>
#include <vector>

namespace exo {

/// WBDS (Fukuchi 2018) raw trial. `mkrPath`: `*mkr.txt` (Time in s, then X Y Z in mm per
/// marker, tab separated). `grfPath`: `*grf.txt` (frame number, then 5 plates × Fx Fy Fz COPx
/// COPy COPz Ty) or "" for none. Marker rate from the Time column (snapped to a whole Hz);
/// plate rate = round(grf rows / mkr rows) × marker rate (WBDS37: 100 Hz for both).
/// Plate outline: 0.6 m (X) × 0.4 m (Z) around the COP the file reports while unloaded.
/// Free moment Ty: N·mm when max|Ty| / max|Fy| > 0.5 m (impossible as N·m), else N·m.
Trial readWbdsTrial(const std::string& mkrPath, const std::string& grfPath);

/// WBDS per-subject mean curves (`*ang.txt` degrees, `*knt.txt` N·m/kg and N/kg): abscissa
/// 0..100 % of the stride (abscissaName "percent"), columns as in the header. NaN fields are
/// kept as NaN. inDegrees is true when the columns are angles ("Angle" in the labels).
CurveTable readWbdsCurves(const std::string& path);

/// Subjects table. Accepts the WBDS subjects.csv (Subject, Sex, Age, Height_m, Mass_kg, ...)
/// and the project's population layout (id, sex, age, height_m | height_cm, mass_kg; see
/// docs/formats.md). Columns are found by name (case-insensitive), extra columns are ignored,
/// double-quoted fields may contain commas. Empty cells give NaN / Sex::Unknown.
std::vector<SubjectInfo> readSubjectsCsv(const std::string& path);

/// OpenSim / BMClab `.trc` marker file (units mm or m from the header, rate from DataRate).
Trial readTrc(const std::string& path);

/// BMClab `.forces` ([Force Data] header with NumberOfForcePlates, SampleRate,
/// NumberOfSamples; columns #Sample, FXp FYp FZp Xp Yp Zp MZp, mm and N·mm). Appends one
/// ForcePlate per plate to `into` (names "plate 1".."plate N"), in the frame `into` already uses
/// (the same axis changes as its markers are applied). COP and MZ in mm / N·mm unless the
/// magnitudes show m / N·m.
void readBmclabForces(const std::string& path, Trial& into);

/// OpenSim `.mot` / `.sto`: header key=value lines up to `endheader`, then a label row and
/// rows of numbers. inDegrees from the header (default: yes for .mot with rotational
/// coordinates as OpenSim writes them, taken literally from `inDegrees=`; absent → false).
CurveTable readMotSto(const std::string& path);

/// One <ExternalForce> of an OpenSim ExternalLoads .xml.
struct ExternalLoad {
  std::string name, appliedToBody, forceIdentifier, pointIdentifier, torqueIdentifier;
};
/// OpenSim ExternalLoads file: every ExternalForce element with its body and column prefixes.
std::vector<ExternalLoad> readExternalLoadsXml(const std::string& path);

/// External loads inferred from the column names of a GRF .mot when no .xml is at hand:
/// every `<id>vx/vy/vz` with `<base>px/py/pz` (base = id without its trailing "v"), torque
/// columns `<base with force→torque>x/y/z` when present; body "calcn_r"/"calcn_l" for prefixes
/// ending in _r/_l, else the prefix.
std::vector<ExternalLoad> externalLoadsFromColumns(const CurveTable& mot);

/// Ground reactions of an OpenSim GRF .mot, one ForcePlate per external load (named after the
/// body, e.g. "calcn_r"), at the .mot's own rate (resampled later by the signal stage).
/// Force columns <forceIdentifier>x/y/z (N), point <pointIdentifier>x/y/z (m),
/// torque <torqueIdentifier>x/y/z (N·m); the frame changes already applied to `into` are
/// applied to the plates too.
void addGroundReactionsFromMot(const CurveTable& mot, const std::vector<ExternalLoad>& loads,
                               Trial& into);

/// The project's plain CSV trial layout (docs/formats.md): `# key=value` metadata lines
/// (rate=, units=m|mm, name=), a header `time,<marker>_X,<marker>_Y,<marker>_Z,...` and
/// optional plate columns `<plate>_Fx,_Fy,_Fz,_COPx,_COPy,_COPz,_Tx,_Ty,_Tz` (N, m, N·m) at the
/// marker rate. Already in the ISB frame; no axes are changed.
Trial readCsvTrial(const std::string& path);

/// Winter's Table A.1 raw 2D stride coordinates (BMClab WinterTableA1.txt): quoted header
/// 'FRAME' 'TIME' '<marker>'..., a quoted unit line ('N' 'S' 'X' 'Y' ...), whitespace-separated
/// rows; coordinates in cm (→ m), X forward, Y up; Z = 0. Rate from the TIME column.
Trial readWinterTable(const std::string& path);

/// Opens a trial from one or more files, by extension and content:
/// - WBDS `*mkr.txt` (the `*grf.txt` beside it is found automatically when not given),
/// - `.trc` (+ `.forces`, or GRF `.mot` with its ExternalLoads `.xml`, given or found beside it
///   with the same stem),
/// - `.c3d`, `.csv` (project layout), Winter's Table A.1 2D coordinates (.txt).
/// Throws InputError for an unknown or inconsistent combination.
Trial loadTrial(const std::vector<std::string>& files);

/// What loadTrial would do with a single file, by extension and first bytes: "WBDS-mkr",
/// "WBDS-grf", "WBDS-curves", "subjects-csv", "trc", "forces", "mot", "external-loads-xml",
/// "c3d", "csv-trial", "winter-2d", or "" when unknown. Does not throw for unknown content (only
/// for an unreadable file).
std::string detectFormat(const std::string& path);

}  // namespace exo
