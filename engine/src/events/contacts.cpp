// Force-plate contacts: thresholding, dip merging, blip rejection, anomaly flags, foot assignment.
#include "exo/error.hpp"
#include "exo/events.hpp"

#include <algorithm>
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

bool finiteRow(const Track& t, Eigen::Index i) { return t.row(i).allFinite(); }

struct Run {
  int a, b;  // inclusive sample range above threshold
  std::vector<int> dips;
};

}  // namespace

std::vector<PlateContact> detectContacts(const Trial& trial, const Feet& feet,
                                         const EventOptions& o, std::vector<std::string>* warnings) {
  const std::string file = trial.files.empty() ? trial.name : trial.files.back();
  for (int s = 0; s < 2; ++s)
    for (const Track* t : {&feet[s].heel, &feet[s].toe})
      if (t->rows() != trial.frameCount)
        throw InputError({trial.name, -1, -1, -1, std::string(s ? "left" : "right") + " foot"},
                         "foot track has " + std::to_string(t->rows()) +
                             " frames, the trial has " + std::to_string(trial.frameCount));
  if (!(trial.markerRate > 0))
    throw InputError({trial.name, -1, -1, -1, "markerRate"}, "marker rate must be positive");
  auto note = [&](const std::string& s) {
    if (warnings) warnings->push_back(s);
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
      int used = 0, otherCloser = 0;
      std::vector<int> closer;  // per used sample: 0 = right nearer, 1 = left nearer
      for (int k = r.a; k <= r.b; ++k) {
        const double f = fy(k);
        if (!(f > 0) || !p.cop.row(k).allFinite()) continue;
        wsum += f;
        cx += f * p.cop(k, 0);
        cz += f * p.cop(k, 2);
        if (f < o.copLoadFraction * c.peakForce) continue;
        const double t = timeOf(k);
        const long fr = std::lround((t - trial.startTime) * trial.markerRate);
        if (fr < 0 || fr >= trial.frameCount) continue;
        const Eigen::Index m = static_cast<Eigen::Index>(fr);
        bool ok = true;
        double d[2];
        for (int s = 0; s < 2; ++s) {
          if (!finiteRow(feet[s].heel, m) || !finiteRow(feet[s].toe, m)) {
            ok = false;
            break;
          }
          d[s] = segmentDistance(p.cop.row(k).transpose(), feet[s].heel.row(m).transpose(),
                                 feet[s].toe.row(m).transpose());
        }
        if (!ok) continue;
        dist[0] += d[0];
        dist[1] += d[1];
        closer.push_back(d[1] < d[0] ? 1 : 0);
        ++used;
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
        for (int v : closer) otherCloser += v != s;
        c.otherFootCloser = static_cast<double>(otherCloser) / used;
        if (c.otherFootCloser > o.otherFootFraction) {
          c.clean = c.cleanEnd = false;  // the force ends with the later foot
          notes.push_back("COP nearer the other foot in " + fmt("%.0f", 100 * c.otherFootCloser) +
                          " % of the stance: both feet on the plate?");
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
