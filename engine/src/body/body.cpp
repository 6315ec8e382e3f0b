#include "exo/body.hpp"

#include "exo/angles.hpp"
#include "exo/error.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

namespace exo {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using Mat3 = Eigen::Matrix3d;

std::string trialFile(const Trial& t) {
  return t.files.empty() ? t.name : t.files.front();
}

Vec3 row(const Track& t, int f) {
  return t.row(f).transpose();
}

// Unit vector of v orthogonal to unit u.
Vec3 orthoUnit(const Vec3& v, const Vec3& u) {
  return (v - v.dot(u) * u).normalized();
}

// Frame from origin o and points: e1 = unit(p1 − o), e3 = unit(e1 × (p2 − o)), e2 = e3 × e1.
Mat3 technicalFrame(const Vec3& o, const Vec3& p1, const Vec3& p2) {
  const Vec3 e1 = (p1 - o).normalized();
  const Vec3 e3 = e1.cross(p2 - o).normalized();
  Mat3 R;
  R.col(0) = e1;
  R.col(1) = e3.cross(e1);
  R.col(2) = e3;
  return R;
}

// Resolved landmarks of one trial with the option logic of the marker set.
struct Landmarks {
  const Track* rasi = nullptr;
  const Track* lasi = nullptr;
  const Track* rpsi = nullptr;
  const Track* lpsi = nullptr;
  const Track* sacr = nullptr;
  struct Leg {
    const Track* thighRef = nullptr;  // GTR or THI
    std::string thighRefName;
    const Track* kne = nullptr;
    const Track* knm = nullptr;
    const Track* shankRef = nullptr;  // TT (anterior) or HF / TIB (lateral)
    std::string shankRefName;
    bool thighRefIsGtr = false;
    const Track* ank = nullptr;
    const Track* med = nullptr;
    // Two shank markers besides ANK (TT and HF, or TIB): the shank can be tracked rigidly.
    const Track* cluster1 = nullptr;
    const Track* cluster2 = nullptr;
    const Track* hee = nullptr;
    const Track* mt1 = nullptr;
    const Track* mt5 = nullptr;
    const Track* toe = nullptr;
  };
  std::array<Leg, 2> legs;
};

Landmarks resolveLandmarks(const Trial& trial, const MarkerSet& set, bool needMedial) {
  std::vector<std::string> missing = missingLandmarks(trial, set);
  const ResolvedMarkers r = resolveMarkers(trial, set);
  if (needMedial)
    for (const char* s : {"R", "L"})
      for (const char* n : {"KNM", "MED"})
        if (!r.find(std::string(s) + n)) missing.push_back(std::string(s) + n);
  if (!missing.empty()) {
    std::string list;
    for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
    std::string labels;
    for (const auto& name : {"RASI", "RKNE", "RANK"}) {
      const auto it = set.landmarks.find(name);
      if (it != set.landmarks.end())
        labels += std::string(labels.empty() ? "" : ", ") + name + "=" + it->second.front();
    }
    throw InputError({trialFile(trial), -1, -1, -1, "markers"},
                     "trial lacks landmarks " + list + " of marker set '" + set.name + "' (" +
                         set.origin + "; e.g. " + labels + ")");
  }
  auto get = [&](const std::string& n) -> const Track* {
    const Marker* m = r.find(n);
    return m ? &m->xyz : nullptr;
  };
  Landmarks L;
  L.rasi = get("RASI");
  L.lasi = get("LASI");
  L.rpsi = get("RPSI");
  L.lpsi = get("LPSI");
  L.sacr = get("SACR");
  if (!(L.rpsi && L.lpsi)) L.rpsi = L.lpsi = nullptr;
  for (int s = 0; s < 2; ++s) {
    const std::string p = s == 0 ? "R" : "L";
    auto& g = L.legs[s];
    for (const char* n : {"GTR", "THI"})
      if (!g.thighRef && get(p + n)) {
        g.thighRef = get(p + n);
        g.thighRefName = p + n;
        g.thighRefIsGtr = std::string(n) == "GTR";
      }
    for (const char* n : {"TT", "HF", "TIB"})
      if (!g.shankRef && get(p + n)) {
        g.shankRef = get(p + n);
        g.shankRefName = p + n;
      }
    {
      std::vector<const Track*> c;
      for (const char* n : {"TT", "HF", "TIB"})
        if (get(p + n)) c.push_back(get(p + n));
      if (c.size() >= 2) {
        g.cluster1 = c[0];
        g.cluster2 = c[1];
      }
    }
    g.kne = get(p + "KNE");
    g.knm = get(p + "KNM");
    g.ank = get(p + "ANK");
    g.med = get(p + "MED");
    g.hee = get(p + "HEE");
    g.mt1 = get(p + "MT1");
    g.mt5 = get(p + "MT5");
    g.toe = get(p + "TOE");
    if (!(g.mt1 && g.mt5)) g.mt1 = g.mt5 = nullptr;
  }
  return L;
}

Vec3 midPsis(const Landmarks& L, int f) {
  return L.rpsi ? Vec3(0.5 * (row(*L.rpsi, f) + row(*L.lpsi, f))) : row(*L.sacr, f);
}

Mat3 pelvisFrame(const Vec3& rasi, const Vec3& lasi, const Vec3& psis) {
  const Vec3 o = 0.5 * (rasi + lasi);
  const Vec3 z = (rasi - lasi).normalized();
  const Vec3 x = orthoUnit(o - psis, z);
  Mat3 R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

// Harrington 2007, PW/PD in m, result in m in the pelvis frame.
Vec3 harrington(double pw, double pd, Side side) {
  const double PW = pw * 1000, PD = pd * 1000;
  const double z = 0.33 * PW + 7.3;
  return 1e-3 * Vec3(-0.24 * PD - 9.9, -0.30 * PW - 10.9, side == Side::Right ? z : -z);
}

Vec3 toeOf(const Landmarks::Leg& g, int f) {
  return g.mt1 ? Vec3(0.5 * (row(*g.mt1, f) + row(*g.mt5, f))) : row(*g.toe, f);
}

Vec3 footToe(const Landmarks::Leg& g, int f) {
  return toeOf(g, f);
}

// Mean pelvis width / depth over the finite frames.
std::pair<double, double> pelvisSize(const Landmarks& L, int frames) {
  double w = 0, d = 0;
  int n = 0;
  for (int f = 0; f < frames; ++f) {
    const Vec3 r = row(*L.rasi, f), l = row(*L.lasi, f), p = midPsis(L, f);
    if (!r.allFinite() || !l.allFinite() || !p.allFinite()) continue;
    w += (r - l).norm();
    d += (0.5 * (r + l) - p).norm();
    ++n;
  }
  if (n == 0) return {kNaN, kNaN};
  return {w / n, d / n};
}

double sideSign(Side side) {
  return side == Side::Right ? 1.0 : -1.0;
}

// Lateral direction at the knee, orthogonal to the thigh axis u: away from the greater
// trochanter (a lateral landmark) when there is one; otherwise the pelvis's medio-lateral axis
// (a THI wand / cluster marker may sit anywhere on the thigh; this ignores hip rotation).
Vec3 kneeLateral(const Landmarks::Leg& g, const Vec3& hjc, const Vec3& ref, const Vec3& u,
                 const Mat3& Rpelvis, Side side) {
  if (g.thighRefIsGtr) return orthoUnit(ref - hjc, u);
  return orthoUnit(sideSign(side) * Rpelvis.col(2), u);
}

// Lateral direction at the ankle, orthogonal to the shank axis u: from the tibial tuberosity
// (anterior: lateral = anterior × up on the right), else away from the fibular head (lateral),
// else the thigh's medio-lateral axis (a TIB marker's placement is unknown; ignores knee
// rotation).
Vec3 ankleLateral(const Landmarks::Leg& g, int f, const Vec3& kjc, const Vec3& u, Side side,
                  const Mat3& Rthigh) {
  const Vec3 ref = row(*g.shankRef, f);
  if (g.shankRefName.ends_with("TT")) {
    const Vec3 a = orthoUnit(ref - kjc, u);
    return side == Side::Right ? Vec3(a.cross(u)) : Vec3(u.cross(a));
  }
  if (g.shankRefName.ends_with("HF")) return orthoUnit(ref - kjc, u);
  return orthoUnit(sideSign(side) * Rthigh.col(2), u);
}

// Lateral-offset joint centre: c = lateral − (w/2) n̂ with n̂ the lateral direction orthogonal to
// the segment axis (proximal − c), iterated to a fixed point.
template <class LatFn>
Vec3 offsetCentre(const Vec3& proximal, const Vec3& lateral, double width, LatFn latDir) {
  Vec3 c = lateral;
  for (int it = 0; it < 60; ++it) {  // contraction ≈ width / (2 L) per step: converges fast
    const Vec3 u = (proximal - c).normalized();
    const Vec3 next = lateral - 0.5 * width * latDir(u);
    const double step = (next - c).norm();
    c = next;
    if (step < 1e-14) break;
  }
  return c;
}

Mat3 segmentFrame(const Vec3& proximal, const Vec3& distal, const Vec3& lateralMarker, Side side) {
  const Vec3 y = (proximal - distal).normalized();
  Vec3 z = orthoUnit(lateralMarker - distal, y);
  if (side == Side::Left) z = -z;
  Mat3 R;
  R.col(0) = y.cross(z);
  R.col(1) = y;
  R.col(2) = z;
  return R;
}

Mat3 footFrame(const Vec3& heel, const Vec3& toe, const Vec3& ajc) {
  const Vec3 x = (toe - heel).normalized();
  const Vec3 y = orthoUnit(ajc - heel, x);
  Mat3 R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = x.cross(y);
  return R;
}

void allocate(Kinematics& k, int n) {
  k.frameCount = n;
  for (auto& s : k.segments) {
    s.R.assign(static_cast<std::size_t>(n), Mat3::Constant(kNaN));
    s.origin = Track::Constant(n, 3, kNaN);
  }
  for (auto& leg : k.legs)
    for (Track* t : {&leg.hip, &leg.knee, &leg.ankle, &leg.heel, &leg.toe})
      *t = Track::Constant(n, 3, kNaN);
  for (auto& side : k.jointAngles)
    for (auto& j : side) j = Track::Constant(n, 3, kNaN);
  for (auto& a : k.segmentAngles) a = Eigen::VectorXd::Constant(n, kNaN);
  for (auto& e : k.segmentEuler) e = Track::Constant(n, 3, kNaN);
}

// Angles and lengths from the frames already stored in k.
void finishAngles(Kinematics& k) {
  const int n = k.frameCount;
  for (int s = 0; s < 2; ++s) {
    const Side side = static_cast<Side>(s);
    const SegmentId th = legSegment(side, LegSegment::Thigh),
                    sh = legSegment(side, LegSegment::Shank),
                    ft = legSegment(side, LegSegment::Foot);
    const std::array<std::pair<SegmentId, SegmentId>, 3> pairs = {
        std::pair{SegmentId::Pelvis, th}, std::pair{th, sh}, std::pair{sh, ft}};
    for (int j = 0; j < kJointCount; ++j) {
      const Joint joint = static_cast<Joint>(j);
      const auto& P = k.segment(pairs[j].first).R;
      const auto& D = k.segment(pairs[j].second).R;
      for (int f = 0; f < n; ++f) {
        if (!P[f].allFinite() || !D[f].allFinite()) continue;
        k.jointAngles[s][j].row(f) = clinicalJointAngles(P[f], D[f], joint, side).transpose();
      }
    }
  }
  for (int i = 0; i < kSegmentCount; ++i) {
    const auto& R = k.segments[i].R;
    for (int f = 0; f < n; ++f) {
      if (!R[f].allFinite()) continue;
      k.segmentAngles[i][f] = sagittalElevation(R[f]);
      k.segmentEuler[i].row(f) = eulerZYX(R[f]).transpose();
    }
  }
}

double meanDistance(const Track& a, const Track& b) {
  double s = 0;
  int n = 0;
  for (int f = 0; f < a.rows(); ++f) {
    const double d = (a.row(f) - b.row(f)).norm();
    if (std::isfinite(d)) {
      s += d;
      ++n;
    }
  }
  return n ? s / n : kNaN;
}

std::string frameRanges(const std::vector<int>& frames) {
  std::ostringstream os;
  for (std::size_t i = 0; i < frames.size();) {
    std::size_t j = i;
    while (j + 1 < frames.size() && frames[j + 1] == frames[j] + 1) ++j;
    if (i) os << ", ";
    os << frames[i];
    if (j > i) os << "-" << frames[j];
    i = j + 1;
  }
  return os.str();
}

void requireHeight(const SubjectInfo& s, const std::string& why) {
  if (!std::isfinite(s.height) || s.height <= 0)
    throw InputError({s.id.empty() ? "subject" : s.id, -1, -1, -1, "height"},
                     "subject height is needed (" + why + ") but unknown");
}

}  // namespace

StaticCalibration calibrateStatic(const Trial& st, const MarkerSet& set, const SubjectInfo&) {
  const Landmarks L = resolveLandmarks(st, set, true);
  const int n = st.frameCount;
  const auto [pw, pd] = pelvisSize(L, n);
  if (!std::isfinite(pw))
    throw InputError({trialFile(st), -1, -1, -1, "pelvis"}, "no frame with all pelvis markers");
  StaticCalibration cal;
  cal.source = st.name;
  for (int s = 0; s < 2; ++s) {
    const Side side = static_cast<Side>(s);
    const auto& g = L.legs[s];
    Vec3 knee = Vec3::Zero(), ankle = Vec3::Zero();
    double kw = 0, aw = 0;
    int cnt = 0;
    for (int f = 0; f < n; ++f) {
      const Vec3 rasi = row(*L.rasi, f), lasi = row(*L.lasi, f), psis = midPsis(L, f);
      const Vec3 kne = row(*g.kne, f), knm = row(*g.knm, f), ank = row(*g.ank, f),
                 med = row(*g.med, f), tref = row(*g.thighRef, f), sref = row(*g.shankRef, f);
      if (!(rasi.allFinite() && lasi.allFinite() && psis.allFinite() && kne.allFinite() &&
            knm.allFinite() && ank.allFinite() && med.allFinite() && tref.allFinite() &&
            sref.allFinite()))
        continue;
      const Mat3 Rp = pelvisFrame(rasi, lasi, psis);
      const Vec3 hjc = 0.5 * (rasi + lasi) + Rp * harrington(pw, pd, side);
      const Vec3 kjc = 0.5 * (kne + knm), ajc = 0.5 * (ank + med);
      const Mat3 Tt = technicalFrame(kne, hjc, tref);
      const Mat3 Ts = technicalFrame(ank, kjc, sref);
      knee += Tt.transpose() * (kjc - kne);
      ankle += Ts.transpose() * (ajc - ank);
      kw += (kne - knm).norm();
      aw += (ank - med).norm();
      ++cnt;
    }
    if (cnt == 0)
      throw InputError({trialFile(st), -1, -1, -1, std::string(sideName(side)) + " leg"},
                       "static trial has no frame with every marker needed for calibration");
    cal.kneeInThigh[s] = knee / cnt;
    cal.ankleInShank[s] = ankle / cnt;
    cal.kneeWidth[s] = kw / cnt;
    cal.ankleWidth[s] = aw / cnt;
  }
  return cal;
}

Kinematics computeKinematics(const Trial& trial, const MarkerSet& set, const SubjectInfo& subject,
                             const BodyOptions& opt) {
  if (trial.frameCount <= 0 || !(trial.markerRate > 0))
    throw InputError({trialFile(trial), -1, -1, -1, "markers"},
                     "trial has no marker frames or no marker rate");
  const Landmarks L = resolveLandmarks(trial, set, false);
  const int n = trial.frameCount;
  Kinematics k;
  k.source = KinematicSource::MarkerDriven;
  k.description = "markers of " + trial.name + " (marker set " + set.name + ")";
  k.rate = trial.markerRate;
  k.startTime = trial.startTime;
  allocate(k, n);

  const auto [pw, pd] = pelvisSize(L, n);
  if (!std::isfinite(pw))
    throw InputError({trialFile(trial), -1, -1, -1, "pelvis"}, "no frame with all pelvis markers");
  k.pelvisWidth = pw;
  k.pelvisDepth = pd;
  {
    std::ostringstream os;
    os << "hip joint centres: Harrington et al. 2007 with PW = " << pw * 1000
       << " mm, PD = " << pd * 1000 << " mm (" << (L.rpsi ? "mid-PSIS" : "SACR") << ")";
    k.notes.push_back(os.str());
  }

  // Knee / ankle centre method per side.
  enum class Method { Static, Medial, Offset };
  std::array<Method, 2> method{};
  std::array<double, 2> kw{}, aw{};
  for (int s = 0; s < 2; ++s) {
    const Side side = static_cast<Side>(s);
    const auto& g = L.legs[s];
    std::ostringstream os;
    os << sideName(side) << " knee/ankle centres: ";
    if (opt.calibration) {
      method[s] = Method::Static;
      os << "static calibration '" << opt.calibration->source << "' (knee width "
         << opt.calibration->kneeWidth[s] * 1000 << " mm, ankle width "
         << opt.calibration->ankleWidth[s] * 1000 << " mm)";
    } else if (g.knm && g.med) {
      method[s] = Method::Medial;
      os << "mid-points of lateral and medial markers of the trial";
    } else {
      method[s] = Method::Offset;
      const bool defK = !(opt.kneeWidth[s] > 0), defA = !(opt.ankleWidth[s] > 0);
      if (defK || defA) requireHeight(subject, "default joint widths");
      kw[s] = defK ? kKneeWidthPerHeight * subject.height : opt.kneeWidth[s];
      aw[s] = defA ? kAnkleWidthPerHeight * subject.height : opt.ankleWidth[s];
      os << "lateral markers offset medially by half the joint width: knee width " << kw[s] * 1000
         << " mm" << (defK ? " (default 0.078 H)" : "") << ", ankle width " << aw[s] * 1000 << " mm"
         << (defA ? " (default 0.053 H)" : "") << "; medial direction "
         << (g.thighRefIsGtr ? "away from " + g.thighRefName : std::string("along the pelvis axis"))
         << " (knee) and "
         << (g.shankRefName.ends_with("TT")   ? "from " + g.shankRefName + " (anterior)"
             : g.shankRefName.ends_with("HF") ? "away from " + g.shankRefName
                                              : std::string("along the thigh axis"))
         << " (ankle)";
    }
    k.notes.push_back(os.str());
  }

  std::vector<int> bad;
  for (int f = 0; f < n; ++f) {
    const Vec3 rasi = row(*L.rasi, f), lasi = row(*L.lasi, f), psis = midPsis(L, f);
    bool ok = rasi.allFinite() && lasi.allFinite() && psis.allFinite();
    if (!ok) {
      bad.push_back(f);
      continue;
    }
    const Mat3 Rp = pelvisFrame(rasi, lasi, psis);
    const Vec3 op = 0.5 * (rasi + lasi);
    k.segments[0].R[f] = Rp;
    k.segments[0].origin.row(f) = op.transpose();
    for (int s = 0; s < 2; ++s) {
      const Side side = static_cast<Side>(s);
      const auto& g = L.legs[s];
      const Vec3 hjc = op + Rp * harrington(pw, pd, side);
      const Vec3 kne = row(*g.kne, f), ank = row(*g.ank, f), hee = row(*g.hee, f),
                 toe = footToe(g, f), tref = row(*g.thighRef, f), sref = row(*g.shankRef, f);
      if (!(kne.allFinite() && ank.allFinite() && hee.allFinite() && toe.allFinite() &&
            tref.allFinite() && sref.allFinite())) {
        ok = false;
        continue;
      }
      Vec3 kjc = kne, ajc = ank;
      switch (method[s]) {
        case Method::Static: {
          kjc = kne + technicalFrame(kne, hjc, tref) * opt.calibration->kneeInThigh[s];
          ajc = ank + technicalFrame(ank, kjc, sref) * opt.calibration->ankleInShank[s];
          break;
        }
        case Method::Medial: {
          const Vec3 knm = row(*g.knm, f), med = row(*g.med, f);
          if (!knm.allFinite() || !med.allFinite()) {
            ok = false;
            continue;
          }
          kjc = 0.5 * (kne + knm);
          ajc = 0.5 * (ank + med);
          break;
        }
        case Method::Offset: {
          kjc = offsetCentre(hjc, kne, kw[s],
                             [&](const Vec3& u) { return kneeLateral(g, hjc, tref, u, Rp, side); });
          const Mat3 Rt = segmentFrame(hjc, kjc, kne, side);
          ajc = offsetCentre(kjc, ank, aw[s],
                             [&](const Vec3& u) { return ankleLateral(g, f, kjc, u, side, Rt); });
          break;
        }
      }
      auto& leg = k.legs[s];
      leg.hip.row(f) = hjc.transpose();
      leg.knee.row(f) = kjc.transpose();
      leg.ankle.row(f) = ajc.transpose();
      leg.heel.row(f) = hee.transpose();
      leg.toe.row(f) = toe.transpose();
      auto& T = k.segments[static_cast<int>(legSegment(side, LegSegment::Thigh))];
      auto& S = k.segments[static_cast<int>(legSegment(side, LegSegment::Shank))];
      auto& F = k.segments[static_cast<int>(legSegment(side, LegSegment::Foot))];
      T.R[f] = segmentFrame(hjc, kjc, kne, side);
      T.origin.row(f) = hjc.transpose();
      S.R[f] = segmentFrame(kjc, ajc, ank, side);
      S.origin.row(f) = kjc.transpose();
      F.R[f] = footFrame(hee, toe, ajc);
      F.origin.row(f) = ajc.transpose();
    }
    if (!ok) bad.push_back(f);
  }
  if (static_cast<int>(bad.size()) == n)
    throw InputError({trialFile(trial), -1, -1, -1, "markers"},
                     "no frame has every marker the kinematics needs");
  if (!bad.empty())
    k.notes.push_back("frames " + frameRanges(bad) +
                      ": a needed marker is missing; outputs there are NaN");

  // Rigid shank tracking (CAST, Cappozzo et al. 1995): when the shank carries two markers
  // besides ANK (WBDS: TT and HF), the knee centre the shank uses is its mean position in the
  // technical frame {ANK, TT, HF}, so skin motion of the lateral knee marker over the femoral
  // condyle does not tilt the shank. The thigh keeps the thigh-tracked centre (legs[].knee).
  for (int s = 0; s < 2; ++s) {
    const Side side = static_cast<Side>(s);
    const auto& g = L.legs[s];
    if (!g.cluster1) continue;
    auto& leg = k.legs[s];
    Vec3 mean = Vec3::Zero();
    int cnt = 0;
    for (int f = 0; f < n; ++f) {
      const Vec3 kjc = row(leg.knee, f), ank = row(*g.ank, f), c1 = row(*g.cluster1, f),
                 c2 = row(*g.cluster2, f);
      if (!(kjc.allFinite() && ank.allFinite() && c1.allFinite() && c2.allFinite())) continue;
      mean += technicalFrame(ank, c1, c2).transpose() * (kjc - ank);
      ++cnt;
    }
    if (cnt == 0) continue;
    mean /= cnt;
    auto& S = k.segments[static_cast<int>(legSegment(side, LegSegment::Shank))];
    auto& F = k.segments[static_cast<int>(legSegment(side, LegSegment::Foot))];
    for (int f = 0; f < n; ++f) {
      const Vec3 ank = row(*g.ank, f), c1 = row(*g.cluster1, f), c2 = row(*g.cluster2, f);
      if (!(row(leg.knee, f).allFinite() && ank.allFinite() && c1.allFinite() && c2.allFinite()))
        continue;
      const Vec3 kjcS = ank + technicalFrame(ank, c1, c2) * mean;
      Vec3 ajc = row(leg.ankle, f);
      if (method[s] == Method::Offset)
        ajc = offsetCentre(kjcS, ank, aw[s], [&](const Vec3& u) {
          return ankleLateral(
              g, f, kjcS, u, side,
              k.segments[static_cast<int>(legSegment(side, LegSegment::Thigh))].R[f]);
        });
      leg.ankle.row(f) = ajc.transpose();
      S.R[f] = segmentFrame(kjcS, ajc, ank, side);
      S.origin.row(f) = kjcS.transpose();
      F.R[f] = footFrame(row(leg.heel, f), row(leg.toe, f), ajc);
      F.origin.row(f) = ajc.transpose();
    }
    std::ostringstream os;
    os << sideName(side) << " shank tracked rigidly by ANK and two shank markers (knee centre "
       << "at its trial-mean position in that frame)";
    k.notes.push_back(os.str());
  }

  k.segments[0].length = pw;
  for (int s = 0; s < 2; ++s) {
    const Side side = static_cast<Side>(s);
    const auto& leg = k.legs[s];
    k.segments[static_cast<int>(legSegment(side, LegSegment::Thigh))].length =
        meanDistance(leg.hip, leg.knee);
    k.segments[static_cast<int>(legSegment(side, LegSegment::Shank))].length =
        meanDistance(k.segment(legSegment(side, LegSegment::Shank)).origin, leg.ankle);
    k.segments[static_cast<int>(legSegment(side, LegSegment::Foot))].length =
        meanDistance(leg.heel, leg.toe);
  }
  finishAngles(k);
  return k;
}

Kinematics computeKinematics(const Trial& trial, const Trial& staticTrial, const MarkerSet& set,
                             const SubjectInfo& subject, BodyOptions options) {
  options.calibration = calibrateStatic(staticTrial, set, subject);
  return computeKinematics(trial, set, subject, options);
}

// ---------------------------------------------------------------- angle-driven

Kinematics poseFromAngles(const AngleSeries& a, const SegmentLengths& L, const PoseOptions& opt) {
  const int n = static_cast<int>(a.pelvis.rows());
  const std::string who = a.description.empty() ? "joint angles" : a.description;
  if (n == 0) throw InputError({who, -1, -1, -1, "pelvis"}, "no frames");
  if (!(a.rate > 0)) throw InputError({who, -1, -1, -1, "rate"}, "rate must be positive");
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < kJointCount; ++j)
      if (a.joints[s][j].rows() != n)
        throw InputError(
            {who, -1, -1, -1,
             std::string(sideName(static_cast<Side>(s))) + " " + jointName(static_cast<Joint>(j))},
            "has " + std::to_string(a.joints[s][j].rows()) + " frames, pelvis has " +
                std::to_string(n));
  const double pw = opt.pelvisWidth > 0 ? opt.pelvisWidth : L.pelvisWidth;
  const double pd = opt.pelvisDepth > 0 ? opt.pelvisDepth : L.pelvisDepth;
  if (!(pw > 0) || !(pd > 0))
    throw InputError({who, -1, -1, -1, "pelvis width"}, "pelvis width/depth must be positive");
  for (int s = 0; s < 2; ++s)
    if (!(L.thigh[s] > 0) || !(L.shank[s] > 0))
      throw InputError({who, -1, -1, -1, "segment lengths"},
                       "thigh/shank lengths must be positive");

  Kinematics k;
  k.source = KinematicSource::AngleDriven;
  k.description = who;
  k.rate = a.rate;
  k.startTime = a.startTime;
  allocate(k, n);
  k.pelvisWidth = pw;
  k.pelvisDepth = pd;
  {
    std::ostringstream os;
    os << "angle-driven skeleton: segment lengths from " << L.source << "; pelvis PW " << pw * 1000
       << " mm, PD " << pd * 1000
       << " mm; hip centres by Harrington 2007; pelvis moves forward at a constant " << opt.speed
       << " m/s"
       << (opt.footOnFloor ? ", height set so the lowest heel/toe touches the floor (Y = 0)"
                           : ", at constant height");
    k.notes.push_back(os.str());
  }

  std::vector<double> lowest(static_cast<std::size_t>(n), 0.0);
  for (int f = 0; f < n; ++f) {
    if (!a.pelvis.row(f).allFinite()) continue;
    const Mat3 Rp = fromCardanZXY(row(a.pelvis, f));
    const Vec3 op(opt.speed * (f / a.rate), 0, 0);
    k.segments[0].R[f] = Rp;
    k.segments[0].origin.row(f) = op.transpose();
    double low = std::numeric_limits<double>::infinity();
    for (int s = 0; s < 2; ++s) {
      const Side side = static_cast<Side>(s);
      const Vec3 hip = row(a.joints[s][0], f), knee = row(a.joints[s][1], f),
                 ankle = row(a.joints[s][2], f);
      if (!hip.allFinite() || !knee.allFinite() || !ankle.allFinite()) continue;
      const Mat3 Rt = Rp * relativeRotationFromClinical(hip, Joint::Hip, side);
      const Mat3 Rs = Rt * relativeRotationFromClinical(knee, Joint::Knee, side);
      const Mat3 Rf = Rs * relativeRotationFromClinical(ankle, Joint::Ankle, side);
      const Vec3 hjc = op + Rp * harrington(pw, pd, side);
      const Vec3 kjc = hjc - L.thigh[s] * Rt.col(1);
      const Vec3 ajc = kjc - L.shank[s] * Rs.col(1);
      const Vec3 heel = ajc + Rf * L.heel[s], toe = ajc + Rf * L.toe[s];
      low = std::min({low, heel.y(), toe.y()});
      auto& leg = k.legs[s];
      leg.hip.row(f) = hjc.transpose();
      leg.knee.row(f) = kjc.transpose();
      leg.ankle.row(f) = ajc.transpose();
      leg.heel.row(f) = heel.transpose();
      leg.toe.row(f) = toe.transpose();
      auto& T = k.segments[static_cast<int>(legSegment(side, LegSegment::Thigh))];
      auto& S = k.segments[static_cast<int>(legSegment(side, LegSegment::Shank))];
      auto& F = k.segments[static_cast<int>(legSegment(side, LegSegment::Foot))];
      T.R[f] = Rt;
      T.origin.row(f) = hjc.transpose();
      S.R[f] = Rs;
      S.origin.row(f) = kjc.transpose();
      F.R[f] = Rf;
      F.origin.row(f) = ajc.transpose();
    }
    lowest[static_cast<std::size_t>(f)] = std::isfinite(low) ? low : 0.0;
  }
  // Vertical placement.
  double meanLow = 0;
  for (double v : lowest) meanLow += v / n;
  for (int f = 0; f < n; ++f) {
    const double dy = -(opt.footOnFloor ? lowest[static_cast<std::size_t>(f)] : meanLow);
    k.segments[0].origin(f, 1) += dy;
    for (int i = 1; i < kSegmentCount; ++i) k.segments[i].origin(f, 1) += dy;
    for (auto& leg : k.legs)
      for (Track* t : {&leg.hip, &leg.knee, &leg.ankle, &leg.heel, &leg.toe}) (*t)(f, 1) += dy;
  }
  k.segments[0].length = pw;
  for (int s = 0; s < 2; ++s) {
    const Side side = static_cast<Side>(s);
    k.segments[static_cast<int>(legSegment(side, LegSegment::Thigh))].length = L.thigh[s];
    k.segments[static_cast<int>(legSegment(side, LegSegment::Shank))].length = L.shank[s];
    k.segments[static_cast<int>(legSegment(side, LegSegment::Foot))].length =
        (L.toe[s] - L.heel[s]).norm();
  }
  finishAngles(k);
  return k;
}

AngleSeries angleSeriesFromWbds(const CurveTable& ang, double cycleDuration, double leftPhase) {
  const std::string who = ang.source.empty() ? "ang curves" : ang.source;
  const Eigen::Index rows = ang.values.rows();
  if (rows < 2) throw InputError({who, -1, -1, -1, ""}, "needs at least two rows");
  if (!(cycleDuration > 0))
    throw InputError({who, -1, -1, -1, "cycle duration"}, "must be positive");
  const double toRad = ang.inDegrees ? std::numbers::pi / 180.0 : 1.0;
  auto col = [&](const std::string& name) -> Eigen::VectorXd {
    const int c = ang.column(name);
    if (c < 0) throw InputError({who, -1, -1, -1, name}, "column missing");
    return ang.values.col(c) * toRad;
  };
  // Circular resampling of a stride curve (rows span 0–100 %, last row = first of next cycle).
  const Eigen::Index intervals = rows - 1;
  auto shifted = [&](const Eigen::VectorXd& v, double phase) {
    Eigen::VectorXd out(rows);
    for (Eigen::Index i = 0; i < rows; ++i) {
      double p = static_cast<double>(i) - phase * static_cast<double>(intervals);
      p = std::fmod(p, static_cast<double>(intervals));
      if (p < 0) p += static_cast<double>(intervals);
      const auto i0 = static_cast<Eigen::Index>(std::floor(p));
      const double t = p - static_cast<double>(i0);
      const Eigen::Index i1 = std::min(i0 + 1, intervals);
      out[i] = (1 - t) * v[i0] + t * v[i1];
    }
    return out;
  };
  AngleSeries a;
  a.rate = static_cast<double>(intervals) / cycleDuration;
  a.description = "joint angles of " + who;
  a.pelvis.resize(rows, 3);
  // Pelvis: Cardan a = −tilt (Z column, anterior +), b = X column, c = Y column.
  a.pelvis.col(0) = -col("RPelvisAngleZ");
  a.pelvis.col(1) = col("RPelvisAngleX");
  a.pelvis.col(2) = col("RPelvisAngleY");
  const char* joints[3] = {"Hip", "Knee", "Ankle"};
  for (int s = 0; s < 2; ++s) {
    const std::string p = s == 0 ? "R" : "L";
    for (int j = 0; j < 3; ++j) {
      Track t(rows, 3);
      const std::string base = p + joints[j] + "Angle";
      t.col(0) = col(base + "Z");
      t.col(1) = col(base + "X");
      t.col(2) = col(base + "Y");
      if (s == 1 && leftPhase != 0)
        for (int c = 0; c < 3; ++c) t.col(c) = shifted(t.col(c), leftPhase);
      a.joints[s][j] = t;
    }
  }
  std::ostringstream os;
  os << "; left curves shifted by " << leftPhase * 100 << " % of the stride";
  a.description += os.str();
  return a;
}

}  // namespace exo
