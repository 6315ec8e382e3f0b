// Natural cubic spline, marker gap filling and NaN-aware low-pass of marker tracks.
#include "exo/error.hpp"
#include "exo/signal.hpp"

#include <cmath>

namespace exo {

namespace {

bool frameValid(const Track& t, Eigen::Index i) {
  return std::isfinite(t(i, 0)) && std::isfinite(t(i, 1)) && std::isfinite(t(i, 2));
}

std::string range(int a, int b) {
  return a == b ? "frame " + std::to_string(a)
                : "frames " + std::to_string(a) + "\u2013" + std::to_string(b);
}

}  // namespace

int GapReport::filledFrames() const {
  int n = 0;
  for (const auto& [a, b] : filled) n += b - a + 1;
  return n;
}

std::string GapReport::summary() const {
  std::string s;
  if (empty) return label + ": no valid frame";
  if (!filled.empty()) {
    s = label + ": filled ";
    for (std::size_t i = 0; i < filled.size(); ++i) {
      if (i) s += ", ";
      s += range(filled[i].first, filled[i].second);
    }
  }
  auto add = [&](const std::string& part) { s += s.empty() ? label + ": " + part : "; " + part; };
  for (const auto& [a, b] : unfilled)
    add(range(a, b) + " missing (" + std::to_string(b - a + 1) +
        " frames, too long to fill): left NaN");
  if (leadingNaN > 0)
    add("missing in the first " + std::to_string(leadingNaN) + " frames (left NaN)");
  if (trailingNaN > 0)
    add("missing in the last " + std::to_string(trailingNaN) + " frames (left NaN)");
  return s;
}

Eigen::VectorXd cubicSpline(const Eigen::VectorXd& t, const Eigen::VectorXd& y,
                            const Eigen::VectorXd& at) {
  const Eigen::Index n = t.size();
  if (n < 2 || y.size() != n)
    throw InputError({"", -1, -1, -1, "spline"},
                     "a cubic spline needs at least 2 points and as many values as abscissae");
  for (Eigen::Index i = 1; i < n; ++i)
    if (!(t[i] > t[i - 1]))
      throw InputError({"", -1, i, -1, "spline"}, "abscissae must be strictly increasing");
  // Second derivatives M (natural: M0 = Mn-1 = 0) by the Thomas algorithm.
  Eigen::VectorXd M = Eigen::VectorXd::Zero(n);
  if (n > 2) {
    const Eigen::Index m = n - 2;
    Eigen::VectorXd diag(m), rhs(m), upper(m);
    for (Eigen::Index k = 0; k < m; ++k) {
      const Eigen::Index i = k + 1;
      const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
      diag[k] = 2.0 * (h0 + h1);
      upper[k] = h1;
      rhs[k] = 6.0 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
    }
    for (Eigen::Index k = 1; k < m; ++k) {
      const double lower = t[k + 1] - t[k];  // h_{i-1} of row k (i = k + 1)
      const double w = lower / diag[k - 1];
      diag[k] -= w * upper[k - 1];
      rhs[k] -= w * rhs[k - 1];
    }
    M[m] = rhs[m - 1] / diag[m - 1];
    for (Eigen::Index k = m - 2; k >= 0; --k) M[k + 1] = (rhs[k] - upper[k] * M[k + 2]) / diag[k];
  }
  Eigen::VectorXd out(at.size());
  Eigen::Index j = 0;
  for (Eigen::Index q = 0; q < at.size(); ++q) {
    const double x = at[q];
    // Interval search: start from the previous one (queries are usually sorted).
    if (j > 0 && x < t[j]) j = 0;
    while (j < n - 2 && x > t[j + 1]) ++j;
    const double h = t[j + 1] - t[j];
    const double a = t[j + 1] - x, b = x - t[j];
    out[q] = M[j] * a * a * a / (6 * h) + M[j + 1] * b * b * b / (6 * h) +
             (y[j] / h - M[j] * h / 6) * a + (y[j + 1] / h - M[j + 1] * h / 6) * b;
  }
  return out;
}

GapReport fillGaps(Track& track, int maxGap, const std::string& label, int context,
                   bool throwOnLongGap) {
  GapReport rep;
  rep.label = label;
  const int n = static_cast<int>(track.rows());
  int first = 0;
  while (first < n && !frameValid(track, first)) ++first;
  if (first == n) {
    rep.empty = n > 0;
    rep.leadingNaN = n;
    return rep;
  }
  int last = n - 1;
  while (!frameValid(track, last)) --last;
  rep.leadingNaN = first;
  rep.trailingNaN = n - 1 - last;
  // Collect interior gaps, reject long ones before touching the track.
  std::vector<std::pair<int, int>> gaps;
  for (int i = first; i <= last; ++i) {
    if (frameValid(track, i)) continue;
    int j = i;
    while (!frameValid(track, j + 1)) ++j;
    gaps.emplace_back(i, j);
    i = j;
  }
  for (const auto& [a, b] : gaps)
    if (b - a + 1 > maxGap && throwOnLongGap)
      throw InputError({"", -1, a, -1, label},
                       "marker '" + label + "' is missing in " + range(a, b) + " (" +
                           std::to_string(b - a + 1) + " frames), longer than the " +
                           std::to_string(maxGap) +
                           "-frame limit for gap filling: the trial is unusable for this marker");
  const int ctx = std::max(context, 2);
  for (const auto& [a, b] : gaps) {
    if (b - a + 1 > maxGap) {
      rep.unfilled.emplace_back(a, b);
      continue;
    }
    // Valid frames on each side, up to ctx, stopping at the previous/next missing frame. The
    // original (unfilled) neighbourhood is used: gaps are filled left to right, so a previous
    // gap already filled counts as valid, which only adds spline support.
    std::vector<int> support;
    for (int i = a - 1, k = 0; i >= 0 && k < ctx && frameValid(track, i); --i, ++k)
      support.insert(support.begin(), i);
    for (int i = b + 1, k = 0; i < n && k < ctx && frameValid(track, i); ++i, ++k)
      support.push_back(i);
    Eigen::VectorXd t(static_cast<Eigen::Index>(support.size()));
    for (std::size_t k = 0; k < support.size(); ++k) t[static_cast<Eigen::Index>(k)] = support[k];
    Eigen::VectorXd at(b - a + 1);
    for (int i = a; i <= b; ++i) at[i - a] = i;
    for (int c = 0; c < 3; ++c) {
      Eigen::VectorXd y(t.size());
      for (Eigen::Index k = 0; k < t.size(); ++k)
        y[k] = track(support[static_cast<std::size_t>(k)], c);
      const Eigen::VectorXd v = cubicSpline(t, y, at);
      for (int i = a; i <= b; ++i) track(i, c) = v[i - a];
    }
    rep.filled.emplace_back(a, b);
  }
  return rep;
}

Track lowPass(const Track& track, double fs, const LowPass& lp, const std::string& label,
              int maxGap, GapReport* report, bool throwOnLongGap) {
  Track t = track;
  GapReport rep = fillGaps(t, maxGap, label, 10, throwOnLongGap);
  if (report) *report = rep;
  if (rep.empty) return t;
  const int n = static_cast<int>(t.rows());
  const SosFilter f = butterworthLowPass(lp.order, lp.cutoff, fs);
  for (int a = 0; a < n; ++a) {
    if (!frameValid(t, a)) continue;
    int b = a;
    while (b + 1 < n && frameValid(t, b + 1)) ++b;
    for (int c = 0; c < 3; ++c) {
      const Eigen::VectorXd seg = t.col(c).segment(a, b - a + 1);
      t.col(c).segment(a, b - a + 1) = filtfilt(f, seg, lp.padding, label);
    }
    a = b;
  }
  return t;
}

}  // namespace exo
