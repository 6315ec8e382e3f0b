#pragma once
/// \file c3d.hpp
/// The project's own C3D reader (C3D.org format description; no third-party code).
///
/// Two levels:
/// - readC3dRaw(): the file's content as stored — header, parameter groups, 3D points in file
///   units, analog channels after offset and scale. No interpretation beyond decoding.
/// - readC3d(): an exo::Trial in SI units and the ISB lab frame (X forward, Y up, Z right), with
///   force plates (TYPE 1–4) converted to force on the body, COP and free moment, and events.
///
/// Supported: processor types Intel (84), DEC (85, VAX F-float), MIPS (86, big-endian); integer
/// and floating-point storage (sign of POINT:SCALE / header scale); signed and unsigned analog;
/// multi-part labels (LABELS, LABELS2, …); files with more than 65535 frames through
/// TRIAL:ACTUAL_START_FIELD / ACTUAL_END_FIELD.
///
/// Bad input throws exo::InputError naming the file, the byte offset and the field ("header word
/// 2", "POINT:USED", "FORCE_PLATFORM:CHANNEL", …). Every size is validated against the file size
/// before anything is allocated; nothing is read outside the file buffer.
/// Thread contract: free functions without shared state; safe to call concurrently.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "exo/trial.hpp"

namespace exo {

/// Processor (number format) byte of the parameter section: 83 + {1, 2, 3}.
enum class C3dProcessor { Intel = 84, Dec = 85, Mips = 86 };
const char* c3dProcessorName(C3dProcessor p);

/// One event of the header's event section (4-character labels, at most 18).
struct C3dHeaderEvent {
  std::string label;  ///< up to 4 characters, trailing blanks removed
  double time = 0;    ///< s
  bool displayed = false;
};

/// The 512-byte header (block 1). Word numbers follow the C3D documentation (1-based 16-bit).
struct C3dHeader {
  int parameterBlock = 0;         ///< word 1 low byte: first block of the parameter section
  int pointCount = 0;             ///< word 2
  int analogPerFrame = 0;         ///< word 3: analog values per 3D frame (channels × samples)
  int firstFrame = 0;             ///< word 4 (1-based)
  int lastFrame = 0;              ///< word 5
  int maxInterpolationGap = 0;    ///< word 6
  double scale = 0;               ///< words 7–8: point scale; < 0 means floating-point storage
  int dataStartBlock = 0;         ///< word 9
  int analogSamplesPerFrame = 0;  ///< word 10
  double frameRate = 0;           ///< words 11–12, Hz
  C3dProcessor processor = C3dProcessor::Intel;  ///< from the parameter section's 4th byte
  bool hasLabelRangeSection = false;             ///< word 148 == 12345
  int labelRangeBlock = 0;                       ///< word 149
  std::vector<C3dHeaderEvent> events;            ///< words 150–234
};

/// One parameter. Arrays are stored as in the file: first dimension varies fastest.
struct C3dParameter {
  std::string name;
  std::string description;
  int type = 0;  ///< -1 char, 1 byte, 2 int16, 4 float
  bool locked = false;
  std::vector<int> dims;         ///< as stored (for char: dims[0] = string length)
  std::int64_t offset = -1;      ///< byte offset of the parameter record in the file
  std::int64_t dataOffset = -1;  ///< byte offset of its first data byte
  /// type -1: the strings (trailing blanks removed); count = product of dims[1..], at least 1.
  std::vector<std::string> strings;
  /// type 1 (signed byte) and 2 (int16): the values; type 4: empty.
  std::vector<int> ints;
  /// every numeric type as double (type 1, 2, 4); empty for char.
  std::vector<double> values;

  /// Number of elements (strings for char, numbers otherwise).
  std::size_t size() const { return type == -1 ? strings.size() : values.size(); }
  /// Element i as double (throws std::out_of_range).
  double number(std::size_t i = 0) const { return values.at(i); }
  /// Element i as string (throws std::out_of_range).
  const std::string& string(std::size_t i = 0) const { return strings.at(i); }
  /// Byte offset of element i in the file (for error messages).
  std::int64_t elementOffset(std::size_t i) const;
};

struct C3dGroup {
  std::string name;
  std::string description;
  int id = 0;  ///< positive group number
  bool locked = false;
  std::int64_t offset = -1;  ///< byte offset of the group record
  std::vector<C3dParameter> parameters;
  const C3dParameter* param(const std::string& name) const;
};

/// The raw content of a C3D file.
struct C3dFile {
  std::string path;
  std::size_t fileSize = 0;
  C3dHeader header;
  std::vector<C3dGroup> groups;
  std::vector<std::string> warnings;  ///< non-fatal inconsistencies found while reading

  bool floatStorage = false;  ///< data stored as floats (scale < 0)
  double pointScale = 1;      ///< |scale| applied to integer coordinates and residuals
  int frameCount = 0;         ///< lastFrame − firstFrame + 1 (or from TRIAL:ACTUAL_*_FIELD)
  int firstFrame = 1;         ///< 1-based number of the first stored frame
  int pointCount = 0;
  int analogChannels = 0;
  int analogSamplesPerFrame = 0;
  double pointRate = 0;         ///< Hz
  double analogRate = 0;        ///< Hz (= pointRate × analogSamplesPerFrame)
  std::int64_t dataOffset = 0;  ///< byte offset of frame 0

  /// frames × points × 4 (x, y, z, residual), x fastest within a point, then point, then frame.
  /// Coordinates in file units (POINT:UNITS) after scaling; residual = (low byte of the 4th
  /// word) × |scale|, or −1 when the point is invalid (4th word negative).
  std::vector<double> points;
  /// Camera mask (high byte of the 4th word), frames × points; 0 for invalid points.
  std::vector<std::uint8_t> cameraMask;
  /// (frameCount × analogSamplesPerFrame) × channels: (raw − offset) · scale[ch] · GEN_SCALE.
  Eigen::MatrixXd analog;

  /// Point p of frame f, component c (0..2 xyz, 3 residual). No bounds check.
  double point(int f, int p, int c) const {
    return points[(static_cast<std::size_t>(f) * pointCount + p) * 4 + c];
  }
  const C3dGroup* group(const std::string& name) const;
  /// Parameter by group and name (case-insensitive), or nullptr.
  const C3dParameter* param(const std::string& group, const std::string& name) const;
  /// Strings of NAME, NAME2, NAME3, … concatenated (the C3D convention for > 255 entries).
  std::vector<std::string> strings(const std::string& group, const std::string& name) const;
  /// Numbers of NAME, NAME2, … concatenated.
  std::vector<double> numbers(const std::string& group, const std::string& name) const;
  /// POINT:LABELS (… LABELS2 …) for the stored points; "P<n>" where a label is missing.
  std::vector<std::string> pointLabels() const;
  /// ANALOG:LABELS for the stored channels; "A<n>" where missing.
  std::vector<std::string> analogLabels() const;
};

/// Reads a C3D file as stored. Throws InputError on any inconsistency that prevents decoding.
C3dFile readC3dRaw(const std::string& path);
/// Same, from a buffer already in memory; `name` is used in messages.
C3dFile parseC3d(const std::vector<std::uint8_t>& bytes, const std::string& name);

/// Reads a C3D file into a Trial (SI, ISB frame). See the file comment for conventions; the axis
/// rotation applied is stated in Trial::warnings ("C3D lab axes → ISB: …").
Trial readC3d(const std::string& path);
/// Converts already decoded raw content.
Trial c3dToTrial(const C3dFile& raw);

/// Vertical force threshold (N) below which a plate row is treated as unloaded: force and free
/// moment set to zero, COP set to the plate centre.
inline constexpr double kC3dUnloadedForce = 20.0;

}  // namespace exo
