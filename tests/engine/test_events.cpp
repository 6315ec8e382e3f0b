// Events on synthetic trials with known answers: contacts and their flags, foot assignment,
// Zeni extrema, combination, strides, time normalization.
#include "exo/error.hpp"
#include "exo/events.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {
constexpr double kPi = std::numbers::pi;

/// A plate at 300 Hz over `seconds`, unloaded (COP at its centre).
exo::ForcePlate emptyPlate(const std::string& name, double cx, double seconds) {
  exo::ForcePlate p;
  p.name = name;
  p.rate = 300;
  const int n = static_cast<int>(seconds * 300);
  p.force = exo::Track::Zero(n, 3);
  p.freeMoment = exo::Track::Zero(n, 3);
  p.cop.resize(n, 3);
  for (int i = 0; i < n; ++i) p.cop.row(i) << cx, 0, -0.2;
  return p;
}

/// Adds a stance: Fy = peak·sin(π u) for u in (0, 1) over [t0, t1], COP from heelX to heelX +
/// 0.2 at z; samples ≤ 15 N are zeroed as in the WBDS files.
void addStance(exo::ForcePlate& p, double t0, double t1, double peak, double heelX, double z) {
  for (int i = 0; i < p.force.rows(); ++i) {
    const double t = i / p.rate;
    if (t <= t0 || t >= t1) continue;
    const double u = (t - t0) / (t1 - t0);
    const double f = peak * std::sin(kPi * u);
    if (f <= 15) continue;
    p.force(i, 1) = f;
    p.cop.row(i) << heelX + 0.2 * u, 0, z;
  }
}

struct Scene {
  exo::Trial trial;
  exo::Feet feet;
};

/// Right foot standing at x = 0.2 (heel) … 0.4 (toe), z = -0.15; left foot at x = 0.8 … 1.0,
/// z = -0.35; 150 Hz markers for 2 s.
Scene scene() {
  Scene s;
  s.trial.name = "synthetic";
  s.trial.markerRate = 150;
  s.trial.frameCount = 300;
  for (int side = 0; side < 2; ++side) {
    const double x = side == 0 ? 0.2 : 0.8, z = side == 0 ? -0.15 : -0.35;
    s.feet[side].heel = exo::Track(300, 3);
    s.feet[side].toe = exo::Track(300, 3);
    for (int i = 0; i < 300; ++i) {
      s.feet[side].heel.row(i) << x, 0.05, z;
      s.feet[side].toe.row(i) << x + 0.2, 0.03, z;
    }
  }
  return s;
}
}  // namespace

TEST(Contacts, ThresholdCrossingsAreInterpolated) {
  Scene s = scene();
  exo::ForcePlate p = emptyPlate("plate 4", 0.3, 2);
  addStance(p, 0.3, 0.9, 700, 0.2, -0.15);
  s.trial.plates.push_back(p);
  const auto c = exo::detectContacts(s.trial, s.feet);
  ASSERT_EQ(c.size(), 1u);
  // Crossing of 20 N by 700 sin(π u): u = asin(20/700)/π; the file zeroes ≤ 15 N, so the
  // interpolation from the zero sample is within one sample of it.
  const double u = std::asin(20.0 / 700) / kPi;
  EXPECT_NEAR(c[0].start, 0.3 + 0.6 * u, 1.0 / 300);
  EXPECT_NEAR(c[0].end, 0.9 - 0.6 * u, 1.0 / 300);
  EXPECT_EQ(c[0].side, exo::Side::Right);
  EXPECT_TRUE(c[0].clean) << c[0].note;
  EXPECT_NEAR(c[0].peakForce, 700, 1);
  EXPECT_NEAR(c[0].meanCopX, 0.3, 0.005);  // force-weighted mean of a symmetric profile
  EXPECT_LT(c[0].footDistance, 0.03);
  EXPECT_GT(c[0].otherFootDistance, 0.3);
}

TEST(Contacts, DipsMergedBlipsRejectedCutsAndPartialsFlagged) {
  Scene s = scene();
  exo::ForcePlate a = emptyPlate("plate 4", 0.3, 2);
  addStance(a, 0.3, 0.9, 700, 0.2, -0.15);
  a.force(200, 1) = 0;  // one-sample dip (WBDS 34 plate 3)
  a.force(30, 1) = 63;  // one-sample blip (WBDS 33 plate 4)
  exo::ForcePlate b = emptyPlate("plate 3", 0.9, 2);
  addStance(b, 1.0, 1.6, 650, 0.8, -0.35);
  for (int i = static_cast<int>(1.4 * 300); i < b.force.rows(); ++i) b.force(i, 1) = 0;  // cut
  exo::ForcePlate c = emptyPlate("plate 1", 1.5, 2);
  addStance(c, 1.2, 1.8, 150, 0.2, -0.15);  // partial: 150 N
  exo::ForcePlate d = emptyPlate("plate 2", 2.1, 2);
  addStance(d, -0.2, 0.4, 600, 0.8, -0.35);  // loaded from the first sample
  s.trial.plates = {a, b, c, d};
  std::vector<std::string> warn;
  const auto cs = exo::detectContacts(s.trial, s.feet, {}, &warn);
  ASSERT_EQ(cs.size(), 4u);
  ASSERT_EQ(warn.size(), 1u);
  EXPECT_EQ(warn[0].rfind("plate 4: rejected a 1-sample blip (peak 63 N) at samples 31", 0), 0u)
      << warn[0];
  // sorted by start: d (0.0), a (0.3), b (1.0), c (1.2)
  EXPECT_EQ(cs[0].plateName, "plate 2");
  EXPECT_FALSE(cs[0].cleanStart);
  EXPECT_TRUE(cs[0].cleanEnd);
  EXPECT_EQ(cs[0].side, exo::Side::Left);
  EXPECT_EQ(cs[1].plateName, "plate 4");
  EXPECT_TRUE(cs[1].clean) << cs[1].note;
  EXPECT_NE(cs[1].note.find("merged a 1-sample dip below 20 N at sample 201"), std::string::npos);
  EXPECT_EQ(cs[2].plateName, "plate 3");
  EXPECT_FALSE(cs[2].clean);
  EXPECT_TRUE(cs[2].cleanStart);
  EXPECT_FALSE(cs[2].cleanEnd);
  EXPECT_NE(cs[2].note.find("drops abruptly"), std::string::npos);
  EXPECT_EQ(cs[2].side, exo::Side::Left);
  EXPECT_EQ(cs[3].plateName, "plate 1");
  EXPECT_FALSE(cs[3].clean);
  EXPECT_NE(cs[3].note.find("partial contact: peak 150 N vs 700 N"), std::string::npos);
}

TEST(Contacts, TwoFeetOnOnePlateAreFlagged) {
  Scene s = scene();
  exo::ForcePlate p = emptyPlate("plate 4", 0.5, 2);
  addStance(p, 0.3, 0.9, 700, 0.2, -0.15);  // right foot
  exo::ForcePlate q = emptyPlate("tmp", 0.5, 2);
  addStance(q, 0.7, 1.3, 700, 0.8, -0.35);  // then the left foot on the same plate
  for (int i = 0; i < p.force.rows(); ++i) {
    const double f1 = p.force(i, 1), f2 = q.force(i, 1);
    if (f1 + f2 > 0) p.cop.row(i) = (f1 * p.cop.row(i) + f2 * q.cop.row(i)) / (f1 + f2);
    p.force(i, 1) = f1 + f2;
  }
  s.trial.plates = {p};
  const auto cs = exo::detectContacts(s.trial, s.feet);
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_FALSE(cs[0].clean);
  EXPECT_FALSE(cs[0].cleanStart);
  EXPECT_FALSE(cs[0].cleanEnd);
  EXPECT_NE(cs[0].note.find("also stands on the plate"), std::string::npos) << cs[0].note;
}

TEST(Contacts, FootTracksMustMatchTheTrial) {
  Scene s = scene();
  s.feet[1].toe.conservativeResize(100, 3);
  s.trial.plates = {emptyPlate("plate 1", 1.5, 2)};
  EXPECT_THROW(exo::detectContacts(s.trial, s.feet), exo::InputError);
}

namespace {
/// Walking at 1.2 m/s; heel − pelvis = 0.3 cos(2π (t − icR)/T) for the right foot (maxima at
/// icR + kT), the left half a period later; toe − pelvis = 0.1 − 0.3 cos(2π(t − toR)/T)... minima
/// at toR + kT.
struct Walk {
  exo::Feet feet;
  exo::Track pelvis;
  double T = 1.1, icR = 0.237, toR = 0.237 + 0.66;
};
Walk walk(double rate, double seconds) {
  Walk w;
  const int n = static_cast<int>(seconds * rate);
  w.pelvis.resize(n, 3);
  for (int s = 0; s < 2; ++s) {
    w.feet[s].heel.resize(n, 3);
    w.feet[s].toe.resize(n, 3);
  }
  for (int i = 0; i < n; ++i) {
    const double t = i / rate;
    const double px = 1.2 * t;
    w.pelvis.row(i) << px, 0.95, 0;
    for (int s = 0; s < 2; ++s) {
      const double shift = s * w.T / 2;
      const double h = 0.3 * std::cos(2 * kPi * (t - w.icR - shift) / w.T);
      const double o = 0.05 - 0.3 * std::cos(2 * kPi * (t - w.toR - shift) / w.T);
      w.feet[s].heel.row(i) << px + h, 0.05, s ? -0.1 : 0.1;
      w.feet[s].toe.row(i) << px + o, 0.03, s ? -0.1 : 0.1;
    }
  }
  return w;
}
}  // namespace

TEST(Zeni, FindsHeelMaximaAndToeMinimaToSubFrame) {
  const Walk w = walk(150, 4);
  const auto ev = exo::zeniEvents(w.feet, w.pelvis, 150, 0);
  int ic[2] = {0, 0}, to[2] = {0, 0};
  for (const auto& e : ev) {
    const int s = static_cast<int>(e.side);
    const double base =
        (e.kind == exo::GaitEvent::Kind::InitialContact ? w.icR : w.toR) + s * w.T / 2;
    const double k = std::round((e.time - base) / w.T);
    EXPECT_NEAR(e.time, base + k * w.T, 2e-4) << "parabolic refinement";
    EXPECT_EQ(e.source, "Zeni 2008");
    (e.kind == exo::GaitEvent::Kind::InitialContact ? ic : to)[s]++;
  }
  // 4 s: right ICs at 0.237, 1.337, 2.437, 3.537; left at 0.787, 1.887, 2.987 (3.987 > end)
  EXPECT_EQ(ic[0], 4);
  EXPECT_EQ(ic[1], 3);
  EXPECT_GE(to[0], 3);
  EXPECT_GE(to[1], 3);
  EXPECT_NEAR(exo::walkingDirection(w.pelvis).x(), 1.0, 1e-12);
}

TEST(Zeni, WalkingTheOtherWayUsesTheDirectionOfTravel) {
  Walk w = walk(150, 3);
  // Mirror X: walking towards −X. Heel maxima along the direction stay at the same times.
  w.pelvis.col(0) *= -1;
  for (auto& f : w.feet) {
    f.heel.col(0) *= -1;
    f.toe.col(0) *= -1;
  }
  const auto ev = exo::zeniEvents(w.feet, w.pelvis, 150, 0);
  ASSERT_FALSE(ev.empty());
  for (const auto& e : ev)
    if (e.kind == exo::GaitEvent::Kind::InitialContact && e.side == exo::Side::Right) {
      const double k = std::round((e.time - w.icR) / w.T);
      EXPECT_NEAR(e.time, w.icR + k * w.T, 2e-4);
    }
}

TEST(CombineEvents, PlateReplacesZeniAndBiasIsRemoved) {
  using K = exo::GaitEvent::Kind;
  std::vector<exo::GaitEvent> zeni = {{K::InitialContact, exo::Side::Right, 0.20, "Zeni 2008"},
                                      {K::InitialContact, exo::Side::Left, 0.75, "Zeni 2008"},
                                      {K::InitialContact, exo::Side::Right, 1.30, "Zeni 2008"},
                                      {K::ToeOff, exo::Side::Right, 0.88, "Zeni 2008"}};
  exo::PlateContact c;
  c.plate = 3;
  c.plateName = "plate 4";
  c.side = exo::Side::Right;
  c.start = 0.23;
  c.end = 0.86;
  const exo::EventSet set = exo::combineEvents({c}, zeni);
  ASSERT_EQ(set.matches.size(), 2u);
  EXPECT_NEAR(set.icBias, 0.03, 1e-12);
  EXPECT_NEAR(set.toBias, -0.02, 1e-12);
  ASSERT_EQ(set.events.size(), 4u);
  EXPECT_EQ(set.events[0].source, "plate 4");
  EXPECT_NEAR(set.events[0].time, 0.23, 1e-12);
  EXPECT_NEAR(set.events[1].time, 0.78, 1e-12);  // left IC, shifted by the bias
  EXPECT_EQ(set.events[1].source, "Zeni 2008, bias-corrected");
  EXPECT_NEAR(set.events[3].time, 1.33, 1e-12);
  // Without correction the Zeni times stay.
  exo::EventOptions o;
  o.correctZeniBias = false;
  EXPECT_NEAR(exo::combineEvents({c}, zeni, o).events[1].time, 0.75, 1e-12);
  // A large disagreement warns.
  c.start = 0.29;
  EXPECT_EQ(exo::combineEvents({c}, zeni).warnings.size(), 1u);
}

TEST(Strides, FromEventsWithPlatesAndContralateralContact) {
  using K = exo::GaitEvent::Kind;
  exo::PlateContact c;
  c.plate = 3;
  c.plateName = "plate 4";
  c.side = exo::Side::Right;
  c.start = 0.2;
  c.end = 0.86;
  const std::vector<exo::GaitEvent> ev = {{K::InitialContact, exo::Side::Right, 0.2, "plate 4"},
                                          {K::ToeOff, exo::Side::Left, 0.33, "x"},
                                          {K::InitialContact, exo::Side::Left, 0.75, "x"},
                                          {K::ToeOff, exo::Side::Right, 0.86, "plate 4"},
                                          {K::InitialContact, exo::Side::Right, 1.3, "x"},
                                          {K::ToeOff, exo::Side::Right, 1.95, "x"},
                                          {K::InitialContact, exo::Side::Right, 2.4, "x"}};
  const auto r = exo::findStrides(ev, {c}, exo::Side::Right);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_DOUBLE_EQ(r[0].start, 0.2);
  EXPECT_DOUBLE_EQ(r[0].end, 1.3);
  EXPECT_DOUBLE_EQ(r[0].toeOff, 0.86);
  EXPECT_EQ(r[0].plate, 3);
  EXPECT_TRUE(r[0].stanceOnPlate);
  EXPECT_NEAR(r[0].contralateralContact, 0.5, 1e-12);
  EXPECT_EQ(r[1].plate, -1);
  EXPECT_FALSE(r[1].stanceOnPlate);
  EXPECT_DOUBLE_EQ(r[1].toeOff, 1.95);
  EXPECT_EQ(r[1].contralateralContact, -1);
  EXPECT_TRUE(exo::findStrides(ev, {c}, exo::Side::Left).empty());  // one left IC only
  c.clean = false;
  EXPECT_FALSE(exo::findStrides(ev, {c}, exo::Side::Right)[0].stanceOnPlate);
}

TEST(NormalizeCycle, ExactOnLinesAccurateOnSmoothCurves) {
  const double rate = 150, t0 = 0.5;
  const int n = 400;
  Eigen::MatrixXd cols(n, 2);
  for (int i = 0; i < n; ++i) {
    const double t = t0 + i / rate;
    cols(i, 0) = 3.0 * t - 1.0;
    cols(i, 1) = std::sin(2 * kPi * 0.9 * t);
  }
  exo::Stride s;
  s.start = 0.8123;
  s.end = 1.9345;
  const Eigen::MatrixXd c = exo::normalizeCycle(cols, rate, t0, s);
  ASSERT_EQ(c.rows(), exo::kCycleSamples);
  double worst = 0;
  for (int k = 0; k < exo::kCycleSamples; ++k) {
    const double t = s.start + (s.end - s.start) * k / 100.0;
    EXPECT_NEAR(c(k, 0), 3 * t - 1, 1e-12);
    worst = std::max(worst, std::abs(c(k, 1) - std::sin(2 * kPi * 0.9 * t)));
  }
  EXPECT_LT(worst, 1e-6);
  exo::Track tr(n, 3);
  tr.col(0) = cols.col(0);
  tr.col(1) = cols.col(1);
  tr.col(2).setConstant(2.0);
  const exo::Track ct = exo::normalizeCycle(tr, rate, t0, s);
  EXPECT_LT((ct.col(0) - c.col(0)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((ct.col(2).array() - 2.0).abs().maxCoeff(), 1e-12);
  // the stride must lie inside the data, and NaN inside it is an error
  exo::Stride out = s;
  out.end = t0 + n / rate + 0.1;
  EXPECT_THROW(exo::normalizeCycle(cols, rate, t0, out), exo::InputError);
  cols(200, 1) = std::nan("");
  EXPECT_THROW(exo::normalizeCycle(cols, rate, t0, s), exo::InputError);
}
