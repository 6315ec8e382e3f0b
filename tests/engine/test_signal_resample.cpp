// Resampling force plates onto the marker clock, and filterTrial on a synthetic trial.
#include "exo/error.hpp"
#include "exo/signal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {
constexpr double kPi = std::numbers::pi;

double fyAt(double t) {
  return 600 + 200 * std::sin(2 * kPi * 2 * t);
}
double fxAt(double t) {
  return 50 * std::cos(2 * kPi * 3 * t);
}

exo::ForcePlate smoothPlate(double rate, double seconds) {
  exo::ForcePlate p;
  p.name = "plate 1";
  p.rate = rate;
  const int n = static_cast<int>(seconds * rate);
  p.force.resize(n, 3);
  p.cop.resize(n, 3);
  p.freeMoment.resize(n, 3);
  for (int i = 0; i < n; ++i) {
    const double t = i / rate;
    p.force.row(i) << fxAt(t), fyAt(t), 0;
    p.cop.row(i) << 0.3 + 0.1 * t, 0, -0.2;
    p.freeMoment.row(i) << 0, 2 * std::sin(2 * kPi * t), 0;
  }
  return p;
}

/// A stance: half-sine vertical force between t0 and t1 (peak 700 N), COP walking from
/// heel (x0) to toe (x0 + 0.25 m); unloaded rows: zero force, COP at the plate centre.
exo::ForcePlate stancePlate(double rate, double seconds, double t0, double t1) {
  exo::ForcePlate p;
  p.name = "plate 4";
  p.rate = rate;
  const int n = static_cast<int>(seconds * rate);
  p.force = exo::Track::Zero(n, 3);
  p.freeMoment = exo::Track::Zero(n, 3);
  p.cop.resize(n, 3);
  for (int i = 0; i < n; ++i) {
    const double t = i / rate;
    p.cop.row(i) << 0.3, 0, -0.203;
    if (t > t0 && t < t1) {
      const double u = (t - t0) / (t1 - t0);
      const double fy = 700 * std::sin(kPi * u);
      if (fy > 20) {  // the file zeroes small forces
        p.force.row(i) << 0.1 * fy * std::cos(kPi * u), fy, 0.02 * fy;
        p.cop.row(i) << 0.2 + 0.25 * u, 0, -0.18;
      }
    }
  }
  return p;
}
}  // namespace

TEST(Resample, Linear300To150IsExactOnCoincidentSamples) {
  const exo::ForcePlate p = smoothPlate(300, 3);
  const exo::ForcePlate r = exo::resamplePlate(p, 150, 0.0, 450, 0.0);
  ASSERT_EQ(r.force.rows(), 450);
  EXPECT_EQ(r.rate, 150);
  for (int k = 0; k < 450; ++k) {
    const double t = k / 150.0;
    EXPECT_NEAR(r.force(k, 1), fyAt(t), 1e-9);
    EXPECT_NEAR(r.force(k, 0), fxAt(t), 1e-9);
    EXPECT_NEAR(r.cop(k, 0), 0.3 + 0.1 * t, 1e-12);
  }
}

TEST(Resample, AntiAliasedDownsamplingMatchesAnalytic) {
  // 300 → 150 with the default anti-alias filter (60 Hz), marker clock offset by half a
  // plate sample: interpolation error ≤ h²/8 max|f''| and filter gain ≈ 1 − 1e-6 at 3 Hz.
  const exo::ForcePlate p = smoothPlate(300, 3);
  const double t0 = 0.5 / 300;
  const exo::ForcePlate r = exo::resamplePlate(p, 150, t0, 440);
  const double h = 1.0 / 300;
  const double boundFy = h * h / 8 * 200 * std::pow(2 * kPi * 2, 2) + 0.01;
  const double boundFx = h * h / 8 * 50 * std::pow(2 * kPi * 3, 2) + 0.01;
  for (int k = 10; k < 430; ++k) {
    const double t = t0 + k / 150.0;
    EXPECT_NEAR(r.force(k, 1), fyAt(t), boundFy) << k;
    EXPECT_NEAR(r.force(k, 0), fxAt(t), boundFx) << k;
  }
}

TEST(Resample, OtherRatios) {
  // 450 → 150 and 2000 → 100 with a 400 Hz disturbance that must not alias.
  for (double from : {450.0, 2000.0}) {
    const double to = from == 450 ? 150 : 100;
    exo::ForcePlate p = smoothPlate(from, 4);
    for (int i = 0; i < p.force.rows(); ++i)
      p.force(i, 1) += 30 * std::sin(2 * kPi * std::min(400.0, 0.45 * from) * i / from);
    const int frames = static_cast<int>(3.9 * to);
    const exo::ForcePlate r = exo::resamplePlate(p, to, 0.0, frames);
    double worst = 0;
    for (int k = 20; k < frames - 20; ++k)
      worst = std::max(worst, std::abs(r.force(k, 1) - fyAt(k / to)));
    std::printf("%g -> %g Hz: max |Fy - analytic| = %.3f N (disturbance 30 N)\n", from, to, worst);
    EXPECT_LT(worst, 1.0);
  }
  // equal rates: unchanged
  const exo::ForcePlate p = smoothPlate(150, 1);
  const exo::ForcePlate same = exo::resamplePlate(p, 150, 0.0, 150);
  EXPECT_EQ((same.force - p.force).norm(), 0.0);
  // outside the recording: no load
  const exo::ForcePlate longer = exo::resamplePlate(p, 150, 0.0, 200, 0);
  EXPECT_EQ(longer.force.row(199).norm(), 0.0);
}

TEST(Resample, CopIsForceWeightedAndHeldAtTheEdges) {
  const exo::ForcePlate p = stancePlate(300, 2, 0.4, 1.1);
  const exo::ForcePlate r = exo::resamplePlate(p, 150, 0.0, 300);
  for (int k = 0; k < 300; ++k) {
    const double t = k / 150.0;
    if (r.force(k, 1) >= 20) {
      const double u = (t - 0.4) / 0.7;
      EXPECT_NEAR(r.cop(k, 0), 0.2 + 0.25 * u, 0.002) << "frame " << k;
      EXPECT_NEAR(r.cop(k, 2), -0.18, 1e-9);
    } else if (r.force(k, 1) <= 0) {
      EXPECT_NEAR(r.cop(k, 0), 0.3, 1e-12);  // plate centre
    }
  }
}

TEST(FilterTrial, FillsFiltersAndResamples) {
  exo::Trial tr;
  tr.name = "synthetic";
  tr.markerRate = 150;
  tr.frameCount = 300;
  exo::Marker m;
  m.label = "R.TT";
  m.xyz.resize(300, 3);
  for (int i = 0; i < 300; ++i) {
    const double t = i / 150.0;
    m.xyz.row(i) << 1.2 * t, 0.45 + 0.02 * std::sin(2 * kPi * t), 0.12;
  }
  const exo::Track truth = m.xyz;
  for (int i = 201; i <= 209; ++i) m.xyz.row(i).setConstant(std::nan(""));
  tr.markers.push_back(m);
  tr.plates.push_back(stancePlate(300, 2, 0.4, 1.1));
  const exo::Trial f = exo::filterTrial(tr);
  ASSERT_EQ(f.warnings.size(), 1u);
  EXPECT_EQ(f.warnings[0], "R.TT: filled frames 201\u2013209");
  EXPECT_LT((f.markers[0].xyz - truth).middleRows(5, 290).cwiseAbs().maxCoeff(), 2e-4);
  const exo::ForcePlate& p = f.plates[0];
  EXPECT_EQ(p.rate, 150);
  ASSERT_EQ(p.force.rows(), 300);
  double worstCop = 0, worstFy = 0;
  for (int k = 0; k < 300; ++k) {
    const double t = k / 150.0;
    if (p.force(k, 1) >= 100) {
      worstCop = std::max(worstCop, std::abs(p.cop(k, 0) - (0.2 + 0.25 * (t - 0.4) / 0.7)));
      worstFy = std::max(worstFy, std::abs(p.force(k, 1) - 700 * std::sin(kPi * (t - 0.4) / 0.7)));
    }
    EXPECT_GE(p.force(k, 1), 0.0);
  }
  std::printf("filterTrial: COP error under load %.2f mm, Fy error %.1f N\n", worstCop * 1e3,
              worstFy);
  EXPECT_LT(worstCop, 0.003);
  EXPECT_LT(worstFy, 25.0);  // the 20 N cut of the synthetic file is smoothed
}

TEST(FilterTrial, LongGapNamesMarkerAndFrames) {
  exo::Trial tr;
  tr.name = "synthetic";
  tr.files = {"WBDS35walkO01Cmkr.txt"};
  tr.markerRate = 150;
  tr.frameCount = 100;
  exo::Marker m;
  m.label = "L.TT";
  m.xyz = exo::Track::Constant(100, 3, 0.5);
  for (int i = 40; i <= 52; ++i) m.xyz.row(i).setConstant(std::nan(""));
  tr.markers.push_back(m);
  try {
    exo::filterTrial(tr);
    FAIL();
  } catch (const exo::InputError& e) {
    EXPECT_EQ(e.where().file, "WBDS35walkO01Cmkr.txt");
    EXPECT_EQ(e.where().field, "L.TT");
    EXPECT_NE(std::string(e.what()).find("frames 40\u201352"), std::string::npos) << e.what();
  }
}
