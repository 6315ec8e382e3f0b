// Zeni et al. (2008) kinematic events, combination with plate events, strides, normalization.
#include "exo/error.hpp"
#include "exo/events.hpp"
#include "exo/signal.hpp"

#include <algorithm>
#include <cmath>

namespace exo {

namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

/// Interior extrema of s (NaN = missing) that are the largest (sign = +1) or smallest (−1) in
/// ± half window, stand out by `prominence` on both sides within the window, and have the
/// required sign. Returns fractional frame indices (parabolic refinement).
std::vector<double> extrema(const Eigen::VectorXd& s, int sign, int halfWindow, double prominence) {
  std::vector<double> out;
  const int n = static_cast<int>(s.size());
  for (int i = 1; i + 1 < n; ++i) {
    const double v = sign * s[i];
    if (!std::isfinite(v) || !(v > 0)) continue;
    if (!std::isfinite(s[i - 1]) || !std::isfinite(s[i + 1])) continue;
    if (!(v >= sign * s[i - 1] && v > sign * s[i + 1])) continue;
    bool best = true;
    double dropL = 0, dropR = 0;
    for (int k = std::max(0, i - halfWindow); k <= std::min(n - 1, i + halfWindow) && best; ++k) {
      if (k == i || !std::isfinite(s[k])) continue;
      const double w = sign * s[k];
      if (w > v) best = false;
      if (k < i) dropL = std::max(dropL, v - w);
      if (k > i) dropR = std::max(dropR, v - w);
    }
    if (!best || dropL < prominence || dropR < prominence) continue;
    const double a = s[i - 1], b = s[i], c = s[i + 1];
    const double den = a - 2 * b + c;
    const double d = den != 0 ? std::clamp(0.5 * (a - c) / den, -0.5, 0.5) : 0.0;
    if (!out.empty() && i + d - out.back() < halfWindow) continue;  // plateau duplicates
    out.push_back(i + d);
  }
  return out;
}

}  // namespace

Vec3 walkingDirection(const Track& pelvis) {
  Eigen::Index a = 0, b = pelvis.rows() - 1;
  while (a < pelvis.rows() && !pelvis.row(a).allFinite()) ++a;
  while (b >= 0 && !pelvis.row(b).allFinite()) --b;
  if (a >= b) return Vec3::UnitX();
  Vec3 d = (pelvis.row(b) - pelvis.row(a)).transpose();
  d.y() = 0;
  if (d.norm() < 0.1) return Vec3::UnitX();
  return d.normalized();
}

std::vector<GaitEvent> zeniEvents(const Feet& feet, const Track& pelvis, double rate,
                                  double startTime, const EventOptions& o) {
  if (!(rate > 0)) throw InputError({"", -1, -1, -1, "rate"}, "marker rate must be positive");
  const Eigen::Index n = pelvis.rows();
  for (int s = 0; s < 2; ++s)
    if (feet[s].heel.rows() != n || feet[s].toe.rows() != n)
      throw InputError({"", -1, -1, -1, std::string(s ? "left" : "right") + " foot"},
                       "foot and pelvis tracks must have the same number of frames");
  const Vec3 dir = walkingDirection(pelvis);
  const int half = std::max(1, static_cast<int>(std::lround(0.5 * o.zeniMinSeparation * rate)));
  std::vector<GaitEvent> out;
  for (int s = 0; s < 2; ++s) {
    const Eigen::VectorXd heel = (feet[s].heel - pelvis) * dir;
    const Eigen::VectorXd toe = (feet[s].toe - pelvis) * dir;
    for (double f : extrema(heel, +1, half, o.zeniProminence))
      out.push_back({GaitEvent::Kind::InitialContact, static_cast<Side>(s), startTime + f / rate,
                     "Zeni 2008"});
    for (double f : extrema(toe, -1, half, o.zeniProminence))
      out.push_back(
          {GaitEvent::Kind::ToeOff, static_cast<Side>(s), startTime + f / rate, "Zeni 2008"});
  }
  std::sort(out.begin(), out.end(),
            [](const GaitEvent& a, const GaitEvent& b) { return a.time < b.time; });
  return out;
}

EventSet combineEvents(const std::vector<PlateContact>& contacts,
                       const std::vector<GaitEvent>& zeni, const EventOptions& o) {
  EventSet set;
  struct PlateEvent {
    GaitEvent ev;
    int plate;
  };
  std::vector<PlateEvent> plateEvents;
  for (const PlateContact& c : contacts) {
    if (c.cleanStart)
      plateEvents.push_back(
          {{GaitEvent::Kind::InitialContact, c.side, c.start, c.plateName}, c.plate});
    if (c.cleanEnd)
      plateEvents.push_back({{GaitEvent::Kind::ToeOff, c.side, c.end, c.plateName}, c.plate});
  }
  std::vector<bool> used(plateEvents.size(), false);
  std::vector<GaitEvent> unmatched;
  double sum[2] = {0, 0};
  int count[2] = {0, 0};
  for (const GaitEvent& z : zeni) {
    int best = -1;
    double bestDt = o.matchTolerance;
    for (std::size_t k = 0; k < plateEvents.size(); ++k) {
      const GaitEvent& p = plateEvents[k].ev;
      if (used[k] || p.kind != z.kind || p.side != z.side) continue;
      const double dt = std::abs(p.time - z.time);
      if (dt <= bestDt) {
        bestDt = dt;
        best = static_cast<int>(k);
      }
    }
    if (best < 0) {
      unmatched.push_back(z);
      continue;
    }
    used[static_cast<std::size_t>(best)] = true;
    const PlateEvent& p = plateEvents[static_cast<std::size_t>(best)];
    EventMatch m{z.side, z.kind, p.plate, p.ev.time, z.time};
    set.matches.push_back(m);
    const int kind = z.kind == GaitEvent::Kind::InitialContact ? 0 : 1;
    sum[kind] += m.difference();
    ++count[kind];
    if (std::abs(m.difference()) > o.consistencyWarn)
      set.warnings.push_back(std::string(sideName(z.side)) + " " +
                             (kind == 0 ? "initial contact" : "toe-off") + " on " + p.ev.source +
                             " at " + fmt("%.3f", p.ev.time) +
                             " s differs from the kinematic (Zeni) estimate by " +
                             fmt("%.0f", 1e3 * m.difference()) + " ms");
  }
  if (o.correctZeniBias) {
    set.icBias = count[0] ? sum[0] / count[0] : 0.0;
    set.toBias = count[1] ? sum[1] / count[1] : 0.0;
  }
  for (GaitEvent z : unmatched) {
    const bool ic = z.kind == GaitEvent::Kind::InitialContact;
    if (o.correctZeniBias && count[ic ? 0 : 1] > 0) {
      z.time += ic ? set.icBias : set.toBias;
      z.source = "Zeni 2008, bias-corrected";
    }
    set.events.push_back(z);
  }
  for (const PlateEvent& p : plateEvents) set.events.push_back(p.ev);
  std::sort(set.events.begin(), set.events.end(),
            [](const GaitEvent& a, const GaitEvent& b) { return a.time < b.time; });
  return set;
}

std::vector<Stride> findStrides(const std::vector<GaitEvent>& events,
                                const std::vector<PlateContact>& contacts, Side side) {
  std::vector<double> ic, to, opp;
  for (const GaitEvent& e : events) {
    if (e.side == side && e.kind == GaitEvent::Kind::InitialContact) ic.push_back(e.time);
    if (e.side == side && e.kind == GaitEvent::Kind::ToeOff) to.push_back(e.time);
    if (e.side != side && e.kind == GaitEvent::Kind::InitialContact) opp.push_back(e.time);
  }
  std::sort(ic.begin(), ic.end());
  std::sort(to.begin(), to.end());
  std::sort(opp.begin(), opp.end());
  std::vector<Stride> out;
  for (std::size_t k = 0; k + 1 < ic.size(); ++k) {
    Stride s;
    s.side = side;
    s.start = ic[k];
    s.end = ic[k + 1];
    for (double t : to)
      if (t > s.start && t < s.end) {
        s.toeOff = t;
        break;
      }
    for (double t : opp)
      if (t > s.start && t < s.end) {
        s.contralateralContact = (t - s.start) / (s.end - s.start);
        break;
      }
    for (const PlateContact& c : contacts) {
      if (c.side != side || !c.cleanStart || std::abs(c.start - s.start) > 1e-9) continue;
      s.plate = c.plate;
      s.stanceOnPlate = c.clean && s.toeOff >= 0 && std::abs(c.end - s.toeOff) <= 1e-9;
      break;
    }
    out.push_back(s);
  }
  return out;
}

Eigen::MatrixXd normalizeCycle(const Eigen::MatrixXd& columns, double rate, double startTime,
                               const Stride& stride) {
  if (!(rate > 0)) throw InputError({"", -1, -1, -1, "rate"}, "sampling rate must be positive");
  const Eigen::Index n = columns.rows();
  const double u0 = (stride.start - startTime) * rate, u1 = (stride.end - startTime) * rate;
  const double tol = 1e-6;
  if (!(stride.end > stride.start) || u0 < -tol || u1 > static_cast<double>(n - 1) + tol)
    throw InputError({"", -1, -1, -1, "stride"},
                     "stride " + fmt("%.3f", stride.start) + "\u2013" + fmt("%.3f", stride.end) +
                         " s is not inside the data (" + fmt("%.3f", startTime) + "\u2013" +
                         fmt("%.3f", startTime + static_cast<double>(n - 1) / rate) + " s)");
  const Eigen::Index a = std::max<Eigen::Index>(0, static_cast<Eigen::Index>(std::floor(u0)) - 3);
  const Eigen::Index b =
      std::min<Eigen::Index>(n - 1, static_cast<Eigen::Index>(std::ceil(u1)) + 3);
  Eigen::VectorXd t(b - a + 1), at(kCycleSamples);
  for (Eigen::Index i = a; i <= b; ++i) t[i - a] = static_cast<double>(i);
  for (int k = 0; k < kCycleSamples; ++k)
    at[k] = std::clamp(u0 + (u1 - u0) * k / (kCycleSamples - 1.0), 0.0, static_cast<double>(n - 1));
  Eigen::MatrixXd out(kCycleSamples, columns.cols());
  for (Eigen::Index c = 0; c < columns.cols(); ++c) {
    const Eigen::VectorXd y = columns.col(c).segment(a, b - a + 1);
    for (Eigen::Index i = 0; i < y.size(); ++i)
      if (!std::isfinite(y[i]))
        throw InputError({"", -1, a + i, -1, "column " + std::to_string(c)},
                         "missing sample inside the stride: fill gaps before normalizing");
    out.col(c) = cubicSpline(t, y, at);
  }
  return out;
}

Track normalizeCycle(const Track& track, double rate, double startTime, const Stride& stride) {
  return normalizeCycle(Eigen::MatrixXd(track), rate, startTime, stride);
}

}  // namespace exo
