// Design document: defaults and validation (METHOD.md section 8, docs/design-format.md).
#include "exo/design.hpp"

#include "exo/error.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <utility>

namespace exo {

const char* pointSegmentName(PointSegment s) {
  switch (s) {
    case PointSegment::Thigh:
      return "thigh";
    case PointSegment::Shank:
      return "shank";
    case PointSegment::Foot:
      return "foot";
    case PointSegment::Heel:
      return "heel";
  }
  return "?";
}

int Design::find(Joint j, Side s) const {
  for (std::size_t i = 0; i < subsystems.size(); ++i)
    if (subsystems[i].joint == j && subsystems[i].side == s) return static_cast<int>(i);
  return -1;
}

namespace {

CablePoint pt(PointSegment s, double c, double ap) {
  return CablePoint{s, c, ap, 0.0};
}

CableSubsystem makeDefault(Joint j, Side s) {
  CableSubsystem c;
  c.joint = j;
  c.side = s;
  c.name = std::string(jointName(j)) + " " + sideLetter(s);
  switch (j) {
    case Joint::Hip:
      c.anchor = pt(PointSegment::Thigh, 0.6, -0.08);
      c.assistance = 0.30;
      c.actuator.pulleyRadius = 0.0126;
      c.actuator.gearRatio = 33;
      break;
    case Joint::Knee:
      c.via = {pt(PointSegment::Thigh, 0.8, -0.06)};
      c.anchor = pt(PointSegment::Shank, 0.3, -0.07);
      c.assistance = 0.0;
      c.actuator.pulleyRadius = 0.0126;
      c.actuator.gearRatio = 33;
      break;
    case Joint::Ankle:
      c.via = {pt(PointSegment::Thigh, 0.8, -0.06), pt(PointSegment::Shank, 0.3, -0.07)};
      c.anchor = pt(PointSegment::Heel, 0.0, 0.0);
      c.assistance = 0.15;
      c.actuator.pulleyRadius = 0.019;
      c.actuator.gearRatio = 79;
      break;
  }
  return c;
}

/// Proximal-to-distal level of a point's segment: thigh 1, shank 2, foot/heel 3.
int level(PointSegment s) {
  return s == PointSegment::Heel ? 3 : static_cast<int>(s) + 1;
}
/// Level of the distal segment of a joint: hip → thigh 1, knee → shank 2, ankle → foot 3.
int jointLevel(Joint j) {
  switch (j) {
    case Joint::Hip:
      return 1;
    case Joint::Knee:
      return 2;
    case Joint::Ankle:
      return 3;
  }
  return 1;
}

class Checker {
 public:
  explicit Checker(const std::string& source) : source_(source) {}
  // Field names are prefix + key, concatenated only when a check fails.
  [[noreturn]] void fail(const std::string& prefix, const char* key,
                         const std::string& problem) const {
    ErrorLocation w;
    w.file = source_;
    w.field = prefix + key;
    throw InputError(w, problem);
  }
  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    fail(field, "", problem);
  }
  void finite(const std::string& f, const char* k, double v) const {
    if (!std::isfinite(v)) fail(f, k, "must be a finite number");
  }
  void range(const std::string& f, const char* k, double v, double lo, double hi,
             const char* what) const {
    finite(f, k, v);
    if (v < lo || v > hi) fail(f, k, std::string(what) + " (got " + fmt(v) + ")");
  }
  void positive(const std::string& f, const char* k, double v, const char* what) const {
    finite(f, k, v);
    if (!(v > 0)) fail(f, k, std::string(what) + " (got " + fmt(v) + ")");
  }
  void nonNegative(const std::string& f, const char* k, double v, const char* what) const {
    finite(f, k, v);
    if (v < 0) fail(f, k, std::string(what) + " (got " + fmt(v) + ")");
  }
  static std::string fmt(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
  }

 private:
  const std::string& source_;
};

void checkPoint(const Checker& ck, const std::string& f, const CablePoint& p) {
  const int s = static_cast<int>(p.segment);
  if (s < 0 || s > 3) ck.fail(f, ".segment", "unknown segment");
  ck.range(f, ".c", p.c, 0.0, 1.0, "fraction along the segment must lie in [0, 1]");
  ck.range(f, ".ap", p.ap, -0.5, 0.5, "anterior/posterior offset must lie in [-0.5, 0.5] m");
  ck.range(f, ".ml", p.ml, -0.5, 0.5, "medial/lateral offset must lie in [-0.5, 0.5] m");
}

}  // namespace

Design defaultDesign() {
  Design d;
  d.name = "default (METHOD.md section 8)";
  for (Joint j : {Joint::Hip, Joint::Knee, Joint::Ankle})
    for (Side s : {Side::Right, Side::Left}) d.subsystems.push_back(makeDefault(j, s));
  return d;
}

void validateDesign(const Design& d, const std::string& sourceName) {
  const Checker ck(sourceName);
  if (d.subsystems.empty()) ck.fail("subsystems", "a design needs at least one cable subsystem");
  std::set<std::string> names;
  std::set<std::pair<int, int>> jointLegs;
  for (std::size_t i = 0; i < d.subsystems.size(); ++i) {
    const CableSubsystem& c = d.subsystems[i];
    const std::string f = "subsystems[" + std::to_string(i) + "]";
    if (c.name.empty()) ck.fail(f, ".name", "must not be empty");
    if (!names.insert(c.name).second) ck.fail(f, ".name", "duplicate name '" + c.name + "'");
    const int j = static_cast<int>(c.joint), s = static_cast<int>(c.side);
    if (j < 0 || j >= kJointCount) ck.fail(f, ".joint", "unknown joint");
    if (s < 0 || s > 1) ck.fail(f, ".leg", "unknown leg");
    if (!jointLegs.insert({j, s}).second)
      ck.fail(
          f, ".joint",
          std::string("a second ") + sideName(c.side) + " " + jointName(c.joint) + " subsystem");
    ck.nonNegative(f, ".exit.backpackLength", c.exit.backpackLength,
                   "backpack length must be ≥ 0 m");
    ck.range(f, ".exit.t1", c.exit.t1, 0.0, 1.0, "t1 must lie in [0, 1]");
    ck.range(f, ".exit.torsoFraction", c.exit.torsoFraction, 1e-6, 1.0,
             "torso fraction of height must lie in (0, 1]");
    ck.range(f, ".exit.ml", c.exit.ml, -0.5, 0.5, "exit lateral offset must lie in [-0.5, 0.5] m");
    for (std::size_t k = 0; k < c.via.size(); ++k)
      checkPoint(ck, f + ".via[" + std::to_string(k) + "]", c.via[k]);
    checkPoint(ck, f + ".anchor", c.anchor);
    if (level(c.anchor.segment) < jointLevel(c.joint))
      ck.fail(f, ".anchor.segment",
              std::string("a ") + jointName(c.joint) + " cable must be anchored distal to the " +
                  jointName(c.joint) + " (got the " + pointSegmentName(c.anchor.segment) + ")");
    // Two consecutive points fixed at the same place of the same segment: a cable segment of
    // zero length at every frame (its direction, hence the force, is undefined).
    for (std::size_t k = 0; k + 1 < c.via.size() + 1; ++k) {
      const CablePoint& a = c.via[k];
      const CablePoint& b = k + 1 < c.via.size() ? c.via[k + 1] : c.anchor;
      const bool heelPair = a.segment == PointSegment::Heel && b.segment == PointSegment::Heel;
      const bool same =
          a.segment == b.segment && a.ap == b.ap && a.ml == b.ml && (heelPair || a.c == b.c);
      if (same) {
        const std::string fb =
            k + 1 < c.via.size() ? f + ".via[" + std::to_string(k + 1) + "]" : f + ".anchor";
        ck.fail(fb, "zero-length cable segment: coincides with the previous point");
      }
    }
    ck.range(f, ".assistance", c.assistance, 0.0, 1.0, "assistance fraction must lie in [0, 1]");
    for (std::size_t k = 0; k < c.windows.size(); ++k) {
      const std::string fw = f + ".windows[" + std::to_string(k) + "]";
      ck.range(fw, ".start", c.windows[k].start, 0.0, 100.0, "window start must lie in [0, 100] %");
      ck.range(fw, ".end", c.windows[k].end, 0.0, 100.0, "window end must lie in [0, 100] %");
      if (c.windows[k].start == c.windows[k].end) ck.fail(fw, "empty window (start = end)");
    }
    ck.positive(f, ".smoothingCutoff", c.smoothingCutoff, "cut-off must be > 0 Hz");
    const Actuator& a = c.actuator;
    ck.positive(f, ".actuator.pulleyRadius", a.pulleyRadius, "pulley radius must be > 0 m");
    ck.positive(f, ".actuator.gearRatio", a.gearRatio, "gear ratio must be > 0");
    ck.range(f, ".actuator.efficiency", a.efficiency, 1e-9, 1.0, "efficiency must lie in (0, 1]");
    ck.positive(f, ".actuator.continuousTorque", a.continuousTorque,
                "continuous motor torque must be > 0 N·m");
    ck.positive(f, ".actuator.gearboxContinuousTorque", a.gearboxContinuousTorque,
                "continuous gearbox torque must be > 0 N·m");
    ck.positive(f, ".actuator.maxSpeed", a.maxSpeed, "motor speed limit must be > 0 rad/s");
    ck.positive(f, ".cableStiffness", c.cableStiffness, "cable stiffness must be > 0 N/m");
    ck.nonNegative(f, ".body.a", c.body.a, "quadratic body stiffness must be ≥ 0 N/m²");
    ck.nonNegative(f, ".body.b", c.body.b, "linear body stiffness must be ≥ 0 N/m");
    if (c.body.enabled && !(c.body.a + c.body.b > 0))
      ck.fail(f, ".body", "an enabled body stiffness law needs a > 0 or b > 0");
  }
}

}  // namespace exo
