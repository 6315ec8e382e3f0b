#pragma once
/// \file text_util.hpp (private to the io stage)
/// Shared pieces of the text readers: whole-file reading, a line cursor that counts lines,
/// allocation-free field splitting, std::from_chars number parsing, error helpers and the
/// lab-frame → ISB axis decision shared by every marker format.
/// Thread contract: free functions without shared state; a LineCursor is used by one thread.

#include "exo/error.hpp"
#include "exo/trial.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace exo::io {

/// Whole file as bytes. Throws InputError (file named) when it cannot be opened or is empty.
std::string readFile(const std::string& path);

/// Iterates the lines of a buffer ("\n", "\r\n" or "\r\n" endings); numbers are 1-based.
class LineCursor {
 public:
  explicit LineCursor(std::string_view buf) : buf_(buf) {}
  /// Next line without its end-of-line characters; false at the end of the buffer.
  bool next(std::string_view& line);
  /// 1-based number of the line last returned by next().
  std::int64_t number() const { return number_; }
  /// Skips lines that are empty or only whitespace; false at the end.
  bool nextNonBlank(std::string_view& line);

 private:
  std::string_view buf_;
  std::size_t pos_ = 0;
  std::int64_t number_ = 0;
};

std::string_view trim(std::string_view s);
bool isBlank(std::string_view s);

/// Splits at every `delim` (fields keep inner spaces; trimmed of surrounding whitespace).
/// `out` is cleared and refilled: no allocation once its capacity suffices.
void splitDelim(std::string_view line, char delim, std::vector<std::string_view>& out);
/// Splits at runs of spaces / tabs (no empty fields).
void splitWhitespace(std::string_view line, std::vector<std::string_view>& out);
/// CSV with double-quoted fields ("" inside quotes = a quote; quotes are removed only when the
/// field has no escaped quotes, which covers the tables we read). Fields trimmed.
void splitCsv(std::string_view line, std::vector<std::string_view>& out);

/// Result of parsing one numeric cell.
enum class Cell { Number, Missing, Bad };
/// Number with std::from_chars (a leading '+' allowed); "", "NaN", "nan", "-nan", "NA" give
/// Missing with v = quiet NaN; anything else that is not a whole number field gives Bad.
/// Infinite values are Bad.
Cell parseCell(std::string_view s, double& v);

/// Throws InputError at file:line for field `field`.
[[noreturn]] void fail(const std::string& file, std::int64_t line, const std::string& field,
                       const std::string& problem);
/// "not a number (\"abc\")" with the text shortened to 40 characters.
std::string notANumber(std::string_view text);

/// Parses a cell that must be a finite number (Missing is an error too).
double requireNumber(std::string_view s, const std::string& file, std::int64_t line,
                     const std::string& field);

/// Snaps a sampling-rate estimate to a whole Hz when within 0.5 %, else keeps 0.01 Hz.
double snapRate(double estimate);

/// Lower-case copy (ASCII).
std::string lower(std::string_view s);
bool endsWith(std::string_view s, std::string_view suffix);
bool startsWith(std::string_view s, std::string_view prefix);
/// File name without folders.
std::string baseName(const std::string& path);
/// File name without folders and without the last extension.
std::string stem(const std::string& path);

// ---- lab frame → ISB -------------------------------------------------------------------------

/// Axis change from a file's lab frame to ISB, decided from the markers. Motion-capture systems
/// report right-handed coordinates, so the change is a turn about the vertical (Y) by a multiple
/// of 90° (exact: coordinates are only swapped and negated). When, after the turn, the markers
/// labelled R lie on the subject's left (−Z), the R/L labels are swapped, not the geometry.
struct AxisChange {
  int quarterTurns = 0;     ///< 0..3: turn about +Y by quarterTurns × 90° (right-hand rule)
  bool swapLabels = false;  ///< R/L label prefixes/suffixes exchanged
  bool identity() const { return quarterTurns == 0 && !swapLabels; }
  /// The rotation matrix (ISB vector = R × file vector).
  Eigen::Matrix3d rotation() const;
};
/// Warning texts stored in Trial::warnings; readers that add plates later find the turn there.
inline constexpr const char* kTurnWarningPrefix = "axes: turned ";
inline constexpr const char* kSwapWarning =
    "axes: R/L labels swapped (markers labelled R lie on the subject's left, -Z, in a "
    "right-handed lab frame)";

/// Decides the change from the heading (pelvis travel; for a static trial the ASIS − PSIS
/// direction) and from paired R/L marker labels.
AxisChange decideAxisChange(const Trial& t);
/// Applies the change to every marker and plate and records the warnings.
void applyAxisChange(Trial& t, const AxisChange& c);
/// The turn already applied to a trial (read back from its warnings; swapLabels false).
AxisChange appliedAxisChange(const Trial& t);
/// Applies the turn to one plate (force, COP, free moment, corners).
void applyAxisChange(ForcePlate& p, const AxisChange& c);
/// The label of the other side ("R.Knee" → "L.Knee", "RASI" → "LASI", "calcn_r" → "calcn_l"),
/// or "" when the label has no side.
std::string otherSideLabel(const std::string& label);

}  // namespace exo::io
