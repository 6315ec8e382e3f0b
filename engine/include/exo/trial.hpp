#pragma once
/// \file trial.hpp
/// The one in-memory model of a gait trial that every reader fills and every later stage reads.
///
/// Conventions (METHOD.md section 1), established by the readers before a Trial leaves `io`:
/// - SI units: metres, seconds, newtons, newton-metres.
/// - ISB lab frame: X forward in the walking direction, Y up, Z to the subject's right.
/// - Missing marker samples are quiet NaN in all three coordinates.
/// Thread contract: a plain value; once built it is read-only and may be shared between threads.

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace exo {

using Vec3 = Eigen::Vector3d;
/// frames × 3 matrix of lab-frame coordinates (row = frame).
using Track = Eigen::Matrix<double, Eigen::Dynamic, 3>;

enum class Side { Right = 0, Left = 1 };
inline const char* sideName(Side s) {
  return s == Side::Right ? "right" : "left";
}
inline char sideLetter(Side s) {
  return s == Side::Right ? 'R' : 'L';
}

enum class Sex { Female, Male, Unknown };

/// Who walked. height in m, mass in kg, age in years (NaN when unknown).
struct SubjectInfo {
  std::string id;
  Sex sex = Sex::Unknown;
  double age = std::numeric_limits<double>::quiet_NaN();
  double height = std::numeric_limits<double>::quiet_NaN();  ///< m
  double mass = std::numeric_limits<double>::quiet_NaN();    ///< kg
};

/// One labelled marker trajectory. xyz in m, lab frame, NaN rows where the marker was not seen.
struct Marker {
  std::string label;
  Track xyz;
  /// Per-frame residual from C3D (m; negative = invalid); empty when the format has none.
  Eigen::VectorXd residual;
};

/// One force plate resampled or recorded at `rate`. All vectors in the lab frame.
/// `force` is the force the plate exerts ON the body (vertical component positive = upward),
/// `cop` the centre of pressure (m), `freeMoment` the free moment about the vertical through the
/// COP (N·m, vector form, normally only Y non-zero). Rows where the plate is unloaded carry zero
/// force and moment; their COP is whatever the file had (the plate centre for WBDS).
struct ForcePlate {
  std::string name;
  double rate = 0;       ///< Hz
  double startTime = 0;  ///< s, time of row 0 on the trial clock
  Track force;
  Track cop;
  Track freeMoment;
  /// Plate outline corners in the lab frame (m), when the format states them (C3D, our CSV).
  std::vector<Vec3> corners;
  /// C3D FORCE_PLATFORM TYPE (1–4), 0 for formats that deliver force/COP directly.
  int type = 0;
};

/// A gait event on the trial clock.
struct GaitEvent {
  enum class Kind { InitialContact, ToeOff };
  Kind kind = Kind::InitialContact;
  Side side = Side::Right;
  double time = 0;     ///< s
  std::string source;  ///< "plate 3", "Zeni 2008", "file", ...
};

/// Named curves on a common abscissa: OpenSim .mot/.sto coordinates, WBDS ang/knt per-cent
/// curves, generic CSV columns. Units are whatever the column says (see `units`).
struct CurveTable {
  std::string source;
  std::vector<std::string> columns;  ///< column labels, without the abscissa
  Eigen::VectorXd abscissa;          ///< time in s or cycle in %
  Eigen::MatrixXd values;            ///< rows × columns
  std::string abscissaName = "time";
  bool inDegrees = false;  ///< angles stored in degrees (as in the file)
  /// Index of a column, or -1.
  int column(const std::string& name) const;
};

/// Everything read from one trial (one or several files).
struct Trial {
  std::string name;                ///< short name for display ("WBDS27walkO01C")
  std::vector<std::string> files;  ///< every file that contributed
  std::string format;              ///< "WBDS", "C3D", "TRC+MOT", "TRC+FORCES", "CSV", ...

  double markerRate = 0;  ///< Hz
  double startTime = 0;   ///< s, time of frame 0
  int frameCount = 0;
  std::vector<Marker> markers;

  std::vector<ForcePlate> plates;
  std::vector<GaitEvent> events;  ///< events stated by the file, later completed by `events`
  std::optional<SubjectInfo> subject;
  std::vector<CurveTable> curves;     ///< extra curve tables (e.g. generalized coordinates)
  std::vector<std::string> warnings;  ///< non-fatal findings (gaps filled, axes rotated, ...)

  /// Time of frame i in s.
  double timeOf(int frame) const { return startTime + frame / markerRate; }
  /// Pointer to a marker by label (exact match), or nullptr.
  const Marker* marker(const std::string& label) const;
  Marker* marker(const std::string& label);
};

}  // namespace exo
