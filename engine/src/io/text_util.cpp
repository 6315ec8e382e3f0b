#include "io/text_util.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

namespace exo::io {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw InputError({path, -1, -1, -1, ""}, "cannot open the file");
  const auto size = in.tellg();
  if (size < 0) throw InputError({path, -1, -1, -1, ""}, "cannot read the file size");
  std::string buf(static_cast<std::size_t>(size), '\0');
  in.seekg(0);
  if (size > 0 && !in.read(buf.data(), size))
    throw InputError({path, -1, -1, -1, ""}, "read error");
  if (isBlank(buf)) throw InputError({path, 1, -1, -1, ""}, "the file is empty");
  return buf;
}

bool LineCursor::next(std::string_view& line) {
  if (pos_ >= buf_.size()) return false;
  std::size_t end = buf_.find_first_of("\r\n", pos_);
  if (end == std::string_view::npos) end = buf_.size();
  line = buf_.substr(pos_, end - pos_);
  pos_ = end;
  if (pos_ < buf_.size() && buf_[pos_] == '\r') ++pos_;
  if (pos_ < buf_.size() && buf_[pos_] == '\n') ++pos_;
  ++number_;
  return true;
}

bool LineCursor::nextNonBlank(std::string_view& line) {
  while (next(line))
    if (!isBlank(line)) return true;
  return false;
}

static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

std::string_view trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && isSpace(s[b])) ++b;
  while (e > b && isSpace(s[e - 1])) --e;
  return s.substr(b, e - b);
}

bool isBlank(std::string_view s) { return trim(s).empty(); }

void splitDelim(std::string_view line, char delim, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t start = 0;
  for (;;) {
    const std::size_t p = line.find(delim, start);
    if (p == std::string_view::npos) {
      out.push_back(trim(line.substr(start)));
      return;
    }
    out.push_back(trim(line.substr(start, p - start)));
    start = p + 1;
  }
}

void splitWhitespace(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t i = 0;
  const std::size_t n = line.size();
  while (i < n) {
    while (i < n && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i >= n) break;
    std::size_t j = i;
    while (j < n && line[j] != ' ' && line[j] != '\t') ++j;
    out.push_back(line.substr(i, j - i));
    i = j;
  }
}

void splitCsv(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t i = 0;
  const std::size_t n = line.size();
  for (;;) {
    while (i < n && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i < n && line[i] == '"') {
      std::size_t j = i + 1;
      while (j < n) {
        if (line[j] == '"') {
          if (j + 1 < n && line[j + 1] == '"') {
            j += 2;
            continue;
          }
          break;
        }
        ++j;
      }
      out.push_back(line.substr(i + 1, std::min(j, n) - i - 1));
      i = j + 1;  // past the closing quote
      while (i < n && line[i] != ',') ++i;
    } else {
      std::size_t j = line.find(',', i);
      if (j == std::string_view::npos) j = n;
      out.push_back(trim(line.substr(i, j - i)));
      i = j;
    }
    if (i >= n) return;
    ++i;  // past the comma
    if (i == n) {
      out.push_back(std::string_view());
      return;
    }
  }
}

Cell parseCell(std::string_view s, double& v) {
  s = trim(s);
  if (s.empty()) {
    v = std::numeric_limits<double>::quiet_NaN();
    return Cell::Missing;
  }
  const char* b = s.data();
  const char* e = b + s.size();
  if (*b == '+') ++b;
  // from_chars accepts "nan", "inf" (any case); we classify them ourselves.
  const char* d = (*b == '-') ? b + 1 : b;
  if (d < e && (*d == 'n' || *d == 'N')) {
    const std::string_view w(d, static_cast<std::size_t>(e - d));
    if (w == "nan" || w == "NaN" || w == "NAN" || w == "NA" || w == "N/A" ||
        w.substr(0, 4) == "nan(") {
      v = std::numeric_limits<double>::quiet_NaN();
      return Cell::Missing;
    }
    return Cell::Bad;
  }
  if (b == e) return Cell::Bad;
  const auto r = std::from_chars(b, e, v);
  if (r.ec != std::errc() || r.ptr != e || !std::isfinite(v)) return Cell::Bad;
  v += 0.0;  // -0 → +0
  return Cell::Number;
}

void fail(const std::string& file, std::int64_t line, const std::string& field,
          const std::string& problem) {
  throw InputError({file, line, -1, -1, field}, problem);
}

std::string notANumber(std::string_view text) {
  std::string t(text.substr(0, 40));
  if (text.size() > 40) t += "...";
  return "not a number (\"" + t + "\")";
}

double requireNumber(std::string_view s, const std::string& file, std::int64_t line,
                     const std::string& field) {
  double v = 0;
  switch (parseCell(s, v)) {
    case Cell::Number: return v;
    case Cell::Missing:
      fail(file, line, field, trim(s).empty() ? "empty field (a number is required)"
                                              : "missing value (a number is required)");
    case Cell::Bad: break;
  }
  fail(file, line, field, notANumber(trim(s)));
}

double snapRate(double estimate) {
  const double whole = std::round(estimate);
  if (whole > 0 && std::abs(estimate - whole) <= 0.005 * estimate) return whole;
  return std::round(estimate * 100.0) / 100.0;
}

std::string lower(std::string_view s) {
  std::string r(s);
  for (char& c : r)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return r;
}

bool endsWith(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}
bool startsWith(std::string_view s, std::string_view prefix) {
  return s.size() >= prefix.size() && s.substr(0, prefix.size()) == prefix;
}

std::string baseName(const std::string& path) {
  const auto p = path.find_last_of('/');
  return p == std::string::npos ? path : path.substr(p + 1);
}

std::string stem(const std::string& path) {
  std::string b = baseName(path);
  const auto d = b.find_last_of('.');
  return d == std::string::npos || d == 0 ? b : b.substr(0, d);
}

// ---- lab frame → ISB -------------------------------------------------------------------------

namespace {

bool isPelvisLabel(const std::string& label) {
  const std::string l = lower(label);
  for (const char* k : {"asis", "psis", "asi", "psi", "iliac", "sacr", "s2"})
    if (l.find(k) != std::string::npos) return true;
  return false;
}

bool isAsis(const std::string& l) { return l.find("asi") != std::string::npos; }
bool isPsis(const std::string& l) {
  return l.find("psi") != std::string::npos || l.find("sacr") != std::string::npos ||
         l == "s2";
}

/// Side of a label from its prefix/suffix: 'R', 'L' or 0, and the label without the side.
char sideOf(const std::string& label, std::string& rest) {
  const std::size_t n = label.size();
  if (n >= 3 && (label[1] == '.' || label[1] == '_') && (label[0] == 'R' || label[0] == 'L' ||
                                                         label[0] == 'r' || label[0] == 'l')) {
    rest = label.substr(2);
    return static_cast<char>(label[0] == 'r' || label[0] == 'R' ? 'R' : 'L');
  }
  if (n >= 3 && label[n - 2] == '_' && (label[n - 1] == 'r' || label[n - 1] == 'l' ||
                                        label[n - 1] == 'R' || label[n - 1] == 'L')) {
    rest = label.substr(0, n - 2);
    return static_cast<char>(label[n - 1] == 'r' || label[n - 1] == 'R' ? 'R' : 'L');
  }
  if (n >= 3 && (label[0] == 'R' || label[0] == 'L') && label[1] >= 'A' && label[1] <= 'Z') {
    rest = label.substr(1);
    return label[0];
  }
  return 0;
}

double meanX(const Trial& t, const std::vector<int>& idx, int frame, bool& ok) {
  double s = 0;
  int n = 0;
  for (int i : idx) {
    const double x = t.markers[static_cast<std::size_t>(i)].xyz(frame, 0);
    if (std::isfinite(x)) {
      s += x;
      ++n;
    }
  }
  ok = n > 0;
  return n ? s / n : 0.0;
}

}  // namespace

AxisChange decideAxisChange(const Trial& t) {
  AxisChange c;
  if (t.markers.empty() || t.frameCount < 1) return c;
  std::vector<int> pelvis;
  for (std::size_t i = 0; i < t.markers.size(); ++i)
    if (isPelvisLabel(t.markers[i].label)) pelvis.push_back(static_cast<int>(i));
  std::vector<int> all(t.markers.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  const std::vector<int>& use = pelvis.empty() ? all : pelvis;

  double first = 0, last = 0;
  bool haveFirst = false, haveLast = false;
  for (int f = 0; f < t.frameCount && !haveFirst; ++f) first = meanX(t, use, f, haveFirst);
  for (int f = t.frameCount - 1; f >= 0 && !haveLast; --f) last = meanX(t, use, f, haveLast);
  const double travel = last - first;
  if (haveFirst && haveLast && std::abs(travel) >= 0.2) {
    c.turnY = travel < 0;
  } else {
    // Static trial: facing direction from the mean ASIS − mean PSIS vector.
    double ax = 0, px = 0;
    long na = 0, np = 0;
    for (int i : pelvis) {
      const Marker& m = t.markers[static_cast<std::size_t>(i)];
      const std::string l = lower(m.label);
      const bool a = isAsis(l), p = isPsis(l);
      if (!a && !p) continue;
      for (int f = 0; f < t.frameCount; ++f) {
        const double x = m.xyz(f, 0);
        if (!std::isfinite(x)) continue;
        if (a) ax += x, ++na;
        else px += x, ++np;
      }
    }
    if (na && np) c.turnY = (ax / na - px / np) < 0;
  }

  // Handedness from R/L pairs, in the frame after the turn (a turn flips Z too).
  int votesMirror = 0, votesKeep = 0;
  for (std::size_t i = 0; i < t.markers.size(); ++i) {
    std::string restR;
    if (sideOf(t.markers[i].label, restR) != 'R') continue;
    for (std::size_t j = 0; j < t.markers.size(); ++j) {
      std::string restL;
      if (sideOf(t.markers[j].label, restL) != 'L' || restL != restR) continue;
      double s = 0;
      long n = 0;
      for (int f = 0; f < t.frameCount; ++f) {
        const double d = t.markers[i].xyz(f, 2) - t.markers[j].xyz(f, 2);
        if (std::isfinite(d)) s += d, ++n;
      }
      if (n == 0) continue;
      const double dz = (c.turnY ? -1.0 : 1.0) * s / static_cast<double>(n);
      if (dz < -0.005) ++votesMirror;
      else if (dz > 0.005) ++votesKeep;
    }
  }
  c.mirrorZ = votesMirror > votesKeep;
  return c;
}

void applyAxisChange(ForcePlate& p, const AxisChange& c) {
  if (!c.turnY && !c.mirrorZ) return;
  // Positions and forces: turn = diag(-1,1,-1), mirror = diag(1,1,-1); the free moment is a
  // pseudo-vector: it picks up det = -1 under the mirror (M' = -S M).
  const double sx = c.turnY ? -1.0 : 1.0;
  const double sz = (c.turnY ? -1.0 : 1.0) * (c.mirrorZ ? -1.0 : 1.0);
  const double det = c.mirrorZ ? -1.0 : 1.0;
  p.force.col(0) *= sx;
  p.force.col(2) *= sz;
  p.cop.col(0) *= sx;
  p.cop.col(2) *= sz;
  p.freeMoment.col(0) *= det * sx;
  p.freeMoment.col(1) *= det;
  p.freeMoment.col(2) *= det * sz;
  for (Vec3& v : p.corners) {
    v.x() *= sx;
    v.z() *= sz;
  }
}

void applyAxisChange(Trial& t, const AxisChange& c) {
  if (!c.turnY && !c.mirrorZ) return;
  const double sx = c.turnY ? -1.0 : 1.0;
  const double sz = (c.turnY ? -1.0 : 1.0) * (c.mirrorZ ? -1.0 : 1.0);
  for (Marker& m : t.markers) {
    m.xyz.col(0) *= sx;
    m.xyz.col(2) *= sz;
  }
  for (ForcePlate& p : t.plates) applyAxisChange(p, c);
  if (c.turnY) t.warnings.emplace_back(kTurnYWarning);
  if (c.mirrorZ) t.warnings.emplace_back(kMirrorZWarning);
}

AxisChange appliedAxisChange(const Trial& t) {
  AxisChange c;
  for (const auto& w : t.warnings) {
    if (w == kTurnYWarning) c.turnY = true;
    if (w == kMirrorZWarning) c.mirrorZ = true;
  }
  return c;
}

}  // namespace exo::io
