// Force-plate contacts: thresholding, dip merging, blip rejection, anomaly flags, foot assignment.
#include "exo/error.hpp"
#include "exo/events.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace exo {

namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

/// Horizontal (X–Z) distance from point p to the segment a–b.
double segmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Eigen::Vector2d P(p.x(), p.z()), A(a.x(), a.z()), B(b.x(), b.z());
  const Eigen::Vector2d ab = B - A;
  const double L2 = ab.squaredNorm();
  const double u = L2 > 0 ? std::clamp((P - A).dot(ab) / L2, 0.0, 1.0) : 0.0;
  return (P - (A + u * ab)).norm();
}

bool finiteRow(const Track& t, Eigen::Index i) {
  return t.row(i).allFinite();
}

/// Horizontal (X–Z) distance from p to the border of the polygon `corners`.
double outlineEdgeDistance(const Vec3& p, const std::vector<Vec3>& corners) {
  double best = 1e300;
  for (std::size_t i = 0; i < corners.size(); ++i)
    best = std::min(best, segmentDistance(p, corners[i], corners[(i + 1) % corners.size()]));
  return best;
}

/// Per frame: is this marker standing (low and slow)?
std::vector<char> grounded(const Track& t, double rate, double height, double speed) {
  const Eigen::Index n = t.rows();
  std::vector<char> g(static_cast<std::size_t>(n), 0);
  double minY = 1e300;
  for (Eigen::Index i = 0; i < n; ++i)
    if (t.row(i).allFinite()) minY = std::min(minY, t(i, 1));
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!t.row(i).allFinite() || t(i, 1) > minY + height) continue;
    const Eigen::Index a = std::max<Eigen::Index>(0, i - 1),
                       b = std::min<Eigen::Index>(n - 1, i + 1);
    if (a == b || !t.row(a).allFinite() || !t.row(b).allFinite()) continue;
    const double vx = (t(b, 0) - t(a, 0)) * rate / static_cast<double>(b - a);
    const double vz = (t(b, 2) - t(a, 2)) * rate / static_cast<double>(b - a);
    g[static_cast<std::size_t>(i)] = std::hypot(vx, vz) < speed;
  }
  return g;
}

struct Run {
  int a, b;  // inclusive sample range above threshold
  std::vector<int> dips;
};

}  // namespace

std::vector<PlateContact> detectContacts(const Trial& trial, const Feet& feet,
                                         const EventOptions& o,
                                         std::vector<std::string>* warnings) {
  const std::string file = trial.files.empty() ? trial.name : trial.files.back();
  for (int s = 0; s < 2; ++s)
    for (const Track* t : {&feet[s].heel, &feet[s].toe})
      if (t->rows() != trial.frameCount)
        throw InputError({trial.name, -1, -1, -1, std::string(s ? "left" : "right") + " foot"},
                         "foot track has " + std::to_string(t->rows()) + " frames, the trial has " +
                             std::to_string(trial.frameCount));
  if (!(trial.markerRate > 0))
    throw InputError({trial.name, -1, -1, -1, "markerRate"}, "marker rate must be positive");
  auto note = [&](const std::string& s) {
    if (warnings) warnings->push_back(s);
  };

  std::array<std::array<std::vector<char>, 2>, 2> ground;  // [side][heel, toe]
  for (int s = 0; s < 2; ++s) {
    ground[s][0] = grounded(feet[s].heel, trial.markerRate, o.groundHeight, o.groundSpeed);
    ground[s][1] = grounded(feet[s].toe, trial.markerRate, o.groundHeight, o.groundSpeed);
  }
  auto stands = [&](int s, Eigen::Index m) {
    const std::size_t k = static_cast<std::size_t>(m);
    return ground[s][0][k] || ground[s][1][k];
  };

  std::vector<PlateContact> out;
  for (std::size_t pi = 0; pi < trial.plates.size(); ++pi) {
    const ForcePlate& p = trial.plates[pi];
    const int n = static_cast<int>(p.force.rows());
    if (p.cop.rows() != n)
      throw InputError({file, -1, -1, -1, p.name}, "plate force and COP row counts differ");
    if (n == 0) continue;
    if (!(p.rate > 0))
      throw InputError({file, -1, -1, -1, p.name}, "plate sampling rate must be positive");
    const double thr = o.forceThreshold;
    auto fy = [&](int i) { return p.force(i, 1); };
    auto loaded = [&](int i) { return fy(i) > thr; };  // NaN → not loaded
    auto timeOf = [&](double sample) { return p.startTime + sample / p.rate; };

    // 1. Runs above threshold, 2. merge short dips.
    std::vector<Run> runs;
    for (int i = 0; i < n; ++i) {
      if (!loaded(i)) continue;
      int j = i;
      while (j + 1 < n && loaded(j + 1)) ++j;
      runs.push_back({i, j, {}});
      i = j;
    }
    const int maxDip = std::max(1, static_cast<int>(std::lround(o.maxDip * p.rate)));
    std::vector<Run> merged;
    for (const Run& r : runs) {
      if (!merged.empty() && r.a - merged.back().b - 1 <= maxDip) {
        for (int k = merged.back().b + 1; k < r.a; ++k) merged.back().dips.push_back(k);
        merged.back().b = r.b;
      } else {
        merged.push_back(r);
      }
    }
    // 3. Reject blips.
    std::vector<Run> kept;
    for (const Run& r : merged) {
      const double dur = (r.b - r.a + 1) / p.rate;
      if (dur < o.minContact) {
        double peak = 0;
        for (int k = r.a; k <= r.b; ++k) peak = std::max(peak, fy(k));
        note(p.name + ": rejected a " + std::to_string(r.b - r.a + 1) + "-sample blip (peak " +
             fmt("%.0f", peak) + " N) at samples " + std::to_string(r.a + 1) + "\u2013" +
             std::to_string(r.b + 1) + " (t = " + fmt("%.3f", timeOf(r.a)) + " s)");
        continue;
      }
      kept.push_back(r);
    }
    for (const Run& r : kept) {
      PlateContact c;
      c.plate = static_cast<int>(pi);
      c.plateName = p.name;
      c.firstSample = r.a;
      c.lastSample = r.b;
      // Interpolated crossings.
      if (r.a > 0 && std::isfinite(fy(r.a - 1)) && fy(r.a) > fy(r.a - 1))
        c.start = timeOf(r.a - 1 + (thr - fy(r.a - 1)) / (fy(r.a) - fy(r.a - 1)));
      else
        c.start = timeOf(r.a);
      if (r.b + 1 < n && std::isfinite(fy(r.b + 1)) && fy(r.b) > fy(r.b + 1))
        c.end = timeOf(r.b + (fy(r.b) - thr) / (fy(r.b) - fy(r.b + 1)));
      else
        c.end = timeOf(r.b);
      for (int k = r.a; k <= r.b; ++k) c.peakForce = std::max(c.peakForce, fy(k));
      std::vector<std::string> notes;
      if (!r.dips.empty())
        notes.push_back("merged a " + std::to_string(r.dips.size()) + "-sample dip below " +
                        fmt("%.0f", thr) + " N at sample " + std::to_string(r.dips.front() + 1));
      if (r.a == 0) {
        c.cleanStart = false;
        notes.push_back("loaded from the first sample: initial contact not seen");
      }
      if (r.b == n - 1) {
        c.cleanEnd = false;
        notes.push_back("loaded until the last sample: toe-off not seen");
      } else if (fy(r.b) > o.abruptDropForce) {
        c.cleanEnd = false;
        notes.push_back("force drops abruptly from " + fmt("%.0f", fy(r.b)) + " N to " +
                        fmt("%.0f", fy(r.b + 1)) + " N at sample " + std::to_string(r.b + 2) +
                        ": cut off, toe-off not measured");
      }
      // Force-weighted mean COP and foot assignment.
      double wsum = 0, cx = 0, cz = 0;
      double dist[2] = {0, 0};
      int used = 0;
      struct Sample {
        double d[2];
        bool stands[2];
        bool strong;
      };
      std::vector<Sample> samples;
      for (int k = r.a; k <= r.b; ++k) {
        const double f = fy(k);
        if (!(f > thr) || !p.cop.row(k).allFinite()) continue;
        wsum += f;
        cx += f * p.cop(k, 0);
        cz += f * p.cop(k, 2);
        const long fr = std::lround((timeOf(k) - trial.startTime) * trial.markerRate);
        if (fr < 0 || fr >= trial.frameCount) continue;
        const Eigen::Index m = static_cast<Eigen::Index>(fr);
        Sample smp{};
        bool ok = true;
        for (int s = 0; s < 2 && ok; ++s) {
          ok = finiteRow(feet[s].heel, m) && finiteRow(feet[s].toe, m);
          if (!ok) break;
          smp.d[s] = segmentDistance(p.cop.row(k).transpose(), feet[s].heel.row(m).transpose(),
                                     feet[s].toe.row(m).transpose());
          smp.stands[s] = stands(s, m);
        }
        if (!ok) continue;
        smp.strong = f >= o.copLoadFraction * c.peakForce;
        if (smp.strong) {
          dist[0] += smp.d[0];
          dist[1] += smp.d[1];
          ++used;
        }
        samples.push_back(smp);
      }
      if (wsum > 0) {
        c.meanCopX = cx / wsum;
        c.meanCopZ = cz / wsum;
      }
      if (used == 0) {
        c.clean = false;
        notes.push_back("no foot marker data during the contact: foot unknown (right assumed)");
      } else {
        const int s = dist[1] < dist[0] ? 1 : 0;
        c.side = static_cast<Side>(s);
        c.footDistance = dist[s] / used;
        c.otherFootDistance = dist[1 - s] / used;
        int other = 0;
        for (const Sample& q : samples) other += q.d[1 - s] < q.d[s] && q.stands[1 - s];
        c.otherFootCloser = static_cast<double>(other) / static_cast<double>(samples.size());
        if (c.otherFootCloser > o.otherFootFraction) {
          // Neither crossing belongs to one foot: the force starts with one, ends with the other.
          c.clean = c.cleanStart = c.cleanEnd = false;
          notes.push_back("the " + std::string(sideName(static_cast<Side>(1 - s))) +
                          " foot also stands on the plate: COP nearer it in " +
                          fmt("%.0f", 100 * c.otherFootCloser) + " % of the loaded samples");
        }
      }
      // Border contacts.
      if (p.corners.size() >= 3) {
        const double dStart = outlineEdgeDistance(p.cop.row(r.a).transpose(), p.corners);
        const double dEnd = outlineEdgeDistance(p.cop.row(r.b).transpose(), p.corners);
        if (dStart < o.edgeMargin) {
          c.clean = c.cleanStart = false;
          notes.push_back("first loaded at the plate border (COP " + fmt("%.0f", 1e3 * dStart) +
                          " mm from it): the foot landed partly off the plate");
        }
        if (dEnd < o.edgeMargin && c.cleanEnd) {
          c.clean = c.cleanEnd = false;
          notes.push_back("last loaded at the plate border (COP " + fmt("%.0f", 1e3 * dEnd) +
                          " mm from it): the foot left partly off the plate");
        }
      }
      if (!c.cleanStart || !c.cleanEnd) c.clean = false;
      c.note.clear();
      for (std::size_t k = 0; k < notes.size(); ++k) c.note += (k ? "; " : "") + notes[k];
      out.push_back(std::move(c));
    }
  }
  // Partial contacts, relative to the largest peak of the trial.
  double maxPeak = 0;
  for (const PlateContact& c : out) maxPeak = std::max(maxPeak, c.peakForce);
  for (PlateContact& c : out)
    if (c.peakForce < o.partialFraction * maxPeak) {
      // An edge contact: neither crossing is the foot's own event.
      c.clean = c.cleanStart = c.cleanEnd = false;
      c.note += std::string(c.note.empty() ? "" : "; ") + "partial contact: peak " +
                fmt("%.0f", c.peakForce) + " N vs " + fmt("%.0f", maxPeak) +
                " N on the trial's best plate";
    }
  std::sort(out.begin(), out.end(),
            [](const PlateContact& a, const PlateContact& b) { return a.start < b.start; });
  return out;
}

}  // namespace exo
