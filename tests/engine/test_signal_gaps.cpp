// Cubic-spline gap filling of marker tracks.
#include "exo/error.hpp"
#include "exo/signal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "exo/io.hpp"

namespace {
constexpr double kPi = std::numbers::pi;
const double kNaN = std::nan("");

/// A knee-like marker walking at 1.2 m/s with gait-frequency harmonics (m, 150 Hz).
exo::Track walkingMarker(int n, double fs) {
  exo::Track t(n, 3);
  for (int i = 0; i < n; ++i) {
    const double s = i / fs, w = 2 * kPi * 0.9;
    t.row(i) << 1.2 * s + 0.08 * std::sin(w * s) + 0.02 * std::sin(2 * w * s + 0.3),
        0.45 + 0.015 * std::sin(2 * w * s) + 0.005 * std::sin(3 * w * s),
        0.12 + 0.01 * std::sin(w * s);
  }
  return t;
}
}  // namespace

TEST(CubicSpline, InterpolatesAndIsExactOnLines) {
  Eigen::VectorXd t(5), y(5), at(4);
  t << 0, 1, 2.5, 3, 5;
  y = 2.0 * t.array() - 1.0;
  at << 0.5, 2.0, 2.5, 4.9;
  const Eigen::VectorXd v = exo::cubicSpline(t, y, at);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(v[i], 2 * at[i] - 1, 1e-12);
  Eigen::VectorXd y2(5);
  y2 << 0, 1, -1, 2, 0;
  EXPECT_NEAR(exo::cubicSpline(t, y2, t)[2], -1.0, 1e-12);
  Eigen::VectorXd bad(5);
  bad << 0, 1, 1, 2, 3;
  EXPECT_THROW(exo::cubicSpline(bad, y2, at), exo::InputError);
}

TEST(FillGaps, RestoresTenRemovedFramesToBelowOneMillimetre) {
  const exo::Track truth = walkingMarker(300, 150);
  double worst = 0;
  for (int start : {20, 100, 157, 270}) {
    exo::Track t = truth;
    for (int i = start; i < start + 10; ++i) t.row(i).setConstant(kNaN);
    const exo::GapReport r = exo::fillGaps(t, 10, "R.Knee");
    ASSERT_EQ(r.filled.size(), 1u);
    EXPECT_EQ(r.filled[0], std::make_pair(start, start + 9));
    EXPECT_EQ(r.filledFrames(), 10);
    worst = std::max(worst, (t - truth).rowwise().norm().maxCoeff());
  }
  std::printf("synthetic marker, 10-frame gap: max error %.4f mm\n", worst * 1e3);
  EXPECT_LT(worst, 1e-3);
}

TEST(FillGaps, ElevenFramesThrowNamingMarkerAndFrames) {
  exo::Track t = walkingMarker(300, 150);
  const exo::Track before = [&] {
    for (int i = 120; i <= 130; ++i) t(i, 0) = kNaN;  // one coordinate missing is missing
    return t;
  }();
  try {
    exo::fillGaps(t, 10, "L.TT");
    FAIL();
  } catch (const exo::InputError& e) {
    EXPECT_EQ(e.where().field, "L.TT");
    EXPECT_EQ(e.where().frame, 120);
    const std::string w = e.what();
    EXPECT_NE(w.find("L.TT"), std::string::npos);
    EXPECT_NE(w.find("frames 120\u2013130"), std::string::npos) << w;
    EXPECT_NE(w.find("11 frames"), std::string::npos) << w;
  }
  // unchanged after the throw (NaN compare: use isnan pattern)
  for (int i = 0; i < 300; ++i) EXPECT_EQ(std::isnan(t(i, 0)), std::isnan(before(i, 0)));
  // a larger limit accepts it
  EXPECT_NO_THROW(exo::fillGaps(t, 11, "L.TT"));
}

TEST(FillGaps, LeadingTrailingAndSeveralGaps) {
  const exo::Track truth = walkingMarker(200, 150);
  exo::Track t = truth;
  for (int i = 0; i < 4; ++i) t.row(i).setConstant(kNaN);
  for (int i = 195; i < 200; ++i) t.row(i).setConstant(kNaN);
  t.row(50).setConstant(kNaN);
  for (int i = 60; i < 63; ++i) t(i, 2) = kNaN;
  const exo::GapReport r = exo::fillGaps(t, 10, "R.TT");
  EXPECT_EQ(r.leadingNaN, 4);
  EXPECT_EQ(r.trailingNaN, 5);
  ASSERT_EQ(r.filled.size(), 2u);
  EXPECT_EQ(r.summary(),
            "R.TT: filled frame 50, frames 60\u201362; missing in the first 4 frames (left NaN); "
            "missing in the last 5 frames (left NaN)");
  EXPECT_TRUE(std::isnan(t(0, 0)));
  EXPECT_TRUE(std::isnan(t(199, 1)));
  EXPECT_LT((t.middleRows(4, 191) - truth.middleRows(4, 191)).cwiseAbs().maxCoeff(), 1e-5);

  exo::Track none = exo::Track::Constant(10, 3, kNaN);
  const exo::GapReport e = exo::fillGaps(none, 10, "X");
  EXPECT_TRUE(e.empty);
  exo::Track full = truth;
  EXPECT_EQ(exo::fillGaps(full, 10, "X").summary(), "");
}

TEST(FillGapsWbds, RealMarkersTenFrameGaps) {
  // Every marker of WBDS27: 10-frame gaps (67 ms) cut every 25 frames — in every phase of the
  // stride, including heel strike — and filled. Three measures:
  //  raw      — filled raw samples vs the recorded ones (includes the recording noise);
  //  smooth   — the same on the low-passed track (interpolation error alone);
  //  pipeline — lowPass(track with gap) vs lowPass(track): what the gap does downstream.
  const std::string dir = std::string(EXO_SHARED_DATA) + "/wbds/";
  const exo::Trial tr =
      exo::readWbdsTrial(dir + "WBDS27walkO01Cmkr.txt", dir + "WBDS27walkO01Cgrf.txt");
  double worstSmooth[2] = {0, 0}, worstPipe[2] = {0, 0};  // [non-foot, foot]
  for (const exo::Marker& m : tr.markers) {
    const exo::Track smooth = exo::lowPass(m.xyz, tr.markerRate, {}, m.label);
    double raw = 0, sm = 0, pipe = 0, rawSq = 0;
    int count = 0;
    for (int start = 30; start + 40 < m.xyz.rows(); start += 25) {
      exo::Track t = m.xyz, ts = smooth;
      for (int i = start; i < start + 10; ++i) {
        t.row(i).setConstant(kNaN);
        ts.row(i).setConstant(kNaN);
      }
      const exo::Track piped = exo::lowPass(t, tr.markerRate, {}, m.label);
      const exo::GapReport r = exo::fillGaps(t, 10, m.label);
      ASSERT_EQ(r.filledFrames(), 10);
      exo::fillGaps(ts, 10, m.label);
      const Eigen::VectorXd e = (t - m.xyz).middleRows(start, 10).rowwise().norm();
      raw = std::max(raw, e.maxCoeff());
      rawSq += e.squaredNorm();
      count += 10;
      sm = std::max(sm, (ts - smooth).middleRows(start, 10).rowwise().norm().maxCoeff());
      pipe = std::max(pipe, (piped - smooth).rowwise().norm().maxCoeff());
    }
    const bool foot = m.label.find("Heel") != std::string::npos ||
                      m.label.find("MT") != std::string::npos ||
                      m.label.find("Ankle") != std::string::npos;
    std::printf(
        "WBDS27 %-14s max error raw %6.3f mm (RMS %5.3f), smooth %6.3f mm, pipeline %6.3f mm\n",
        m.label.c_str(), raw * 1e3, std::sqrt(rawSq / count) * 1e3, sm * 1e3, pipe * 1e3);
    worstSmooth[foot] = std::max(worstSmooth[foot], sm);
    worstPipe[foot] = std::max(worstPipe[foot], pipe);
    const bool pelvisOrHip = m.label.find("ASIS") != std::string::npos ||
                             m.label.find("PSIS") != std::string::npos ||
                             m.label.find("GTR") != std::string::npos;
    if (pelvisOrHip) {  // the smooth markers: sub-millimetre
      EXPECT_LT(sm, 1e-3) << m.label;
      EXPECT_LT(std::sqrt(rawSq / count), 1e-3) << m.label;
    }
    EXPECT_LT(raw, foot ? 0.015 : 0.005) << m.label;
  }
  std::printf(
      "worst: pelvis/thigh/shank markers smooth %.3f mm pipeline %.3f mm; foot markers "
      "smooth %.3f mm pipeline %.3f mm\n",
      worstSmooth[0] * 1e3, worstPipe[0] * 1e3, worstSmooth[1] * 1e3, worstPipe[1] * 1e3);
  EXPECT_LT(worstSmooth[0], 2e-3);
  EXPECT_LT(worstPipe[0], 4e-3);
}
