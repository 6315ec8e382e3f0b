// Butterworth design and zero-lag filtering against the analytic response.
#include "exo/error.hpp"
#include "exo/signal.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

namespace {

constexpr double kPi = std::numbers::pi;

Eigen::VectorXd sine(double f, double fs, int n, double amp = 1.0, double offset = 0.0) {
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x[i] = offset + amp * std::sin(2 * kPi * f * i / fs);
  return x;
}

/// Least-squares amplitude and phase (rad, relative to sin) of the f-Hz component of
/// y[from, to), plus the offset.
struct Fit {
  double amp, phase, offset;
};
Fit fitSine(const Eigen::VectorXd& y, double f, double fs, int from, int to) {
  const int m = to - from;
  Eigen::MatrixXd A(m, 3);
  for (int k = 0; k < m; ++k) {
    const double t = (from + k) / fs;
    A(k, 0) = std::sin(2 * kPi * f * t);
    A(k, 1) = std::cos(2 * kPi * f * t);
    A(k, 2) = 1.0;
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(Eigen::VectorXd(y.segment(from, m)));
  return {std::hypot(c[0], c[1]), std::atan2(c[1], c[0]), c[2]};
}

/// Analytic magnitude of one pass of a bilinear Butterworth (pre-warped): 1/sqrt(1 + r^(2N)).
double analyticPass(int order, double f, double fc, double fs) {
  const double r = std::tan(kPi * f / fs) / std::tan(kPi * fc / fs);
  return 1.0 / std::sqrt(1.0 + std::pow(r, 2 * order));
}

}  // namespace

TEST(Butterworth, DesignHasHalfPowerAtCutoffAndUnitDcGain) {
  for (int order : {1, 2, 3, 4, 5, 8}) {
    for (double fs : {100.0, 150.0, 300.0, 2000.0}) {
      const exo::SosFilter f = exo::butterworthLowPass(order, 10.0, fs);
      EXPECT_EQ(static_cast<int>(f.sections.size()), (order + 1) / 2);
      EXPECT_NEAR(exo::magnitudeResponse(f, 10.0), 1.0 / std::sqrt(2.0), 1e-12)
          << "order " << order << " fs " << fs;
      EXPECT_NEAR(exo::magnitudeResponse(f, 0.0), 1.0, 1e-12);
      for (double fr : {2.0, 20.0, 0.4 * fs})
        EXPECT_NEAR(exo::magnitudeResponse(f, fr), analyticPass(order, fr, 10.0, fs), 1e-10);
    }
  }
}

TEST(Butterworth, BadParametersThrow) {
  EXPECT_THROW(exo::butterworthLowPass(2, 75.0, 150.0), exo::InputError);
  EXPECT_THROW(exo::butterworthLowPass(2, 0.0, 150.0), exo::InputError);
  EXPECT_THROW(exo::butterworthLowPass(0, 10.0, 150.0), exo::InputError);
  EXPECT_THROW(exo::butterworthLowPass(2, 10.0, 0.0), exo::InputError);
  try {
    exo::butterworthLowPass(2, 80.0, 150.0);
    FAIL();
  } catch (const exo::InputError& e) {
    EXPECT_EQ(e.where().field, "cutoff");
  }
}

TEST(Filtfilt, SinusoidAtCutoffHasGainOneHalfAndNoLag) {
  const double fs = 150, fc = 10;
  const int n = 3000;  // 20 s
  const Eigen::VectorXd y = exo::lowPass(sine(fc, fs, n), fs);
  const Fit fit = fitSine(y, fc, fs, 300, n - 300);
  RecordProperty("gain_at_fc", std::to_string(fit.amp));
  std::printf("filtfilt gain at fc = %.8f (expected 0.5), phase %.2e rad\n", fit.amp, fit.phase);
  EXPECT_NEAR(fit.amp, 0.5, 0.005);  // 1 %
  EXPECT_NEAR(fit.phase, 0.0, 1e-3);
}

TEST(Filtfilt, DcAndRampArePreservedIncludingEnds) {
  const Eigen::VectorXd c = Eigen::VectorXd::Constant(200, 3.25);
  const Eigen::VectorXd y = exo::lowPass(c, 150.0);
  EXPECT_LT((y - c).cwiseAbs().maxCoeff(), 1e-12);
  // A ramp: odd reflection continues it exactly; only the steady-state start assumption
  // (constant) leaves a transient inside the padding.
  Eigen::VectorXd r(300);
  for (int i = 0; i < 300; ++i) r[i] = 0.5 + 0.01 * i;
  const Eigen::VectorXd yr = exo::lowPass(r, 150.0);
  EXPECT_LT((yr - r).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(Filtfilt, LowFrequencyPassesUnchanged) {
  const double fs = 150;
  const int n = 1500;
  const Eigen::VectorXd x = sine(1.0, fs, n, 0.2, 1.0);
  const Eigen::VectorXd y = exo::lowPass(x, fs);
  const Fit fit = fitSine(y, 1.0, fs, 0, n);  // whole record, ends included
  EXPECT_NEAR(fit.amp, 0.2, 0.2 * 0.005);
  EXPECT_NEAR(fit.phase, 0.0, 1e-3);
  EXPECT_NEAR(fit.offset, 1.0, 1e-4);
  // pointwise, ends included (reflective padding)
  EXPECT_LT((y - x).cwiseAbs().maxCoeff(), 0.2 * 0.005);
}

TEST(Filtfilt, HighFrequencyAttenuatedAsAnalytic) {
  const double fs = 150;
  const int n = 3000;
  for (double f : {20.0, 30.0, 50.0}) {
    const Eigen::VectorXd y = exo::lowPass(sine(f, fs, n), fs);
    const Fit fit = fitSine(y, f, fs, 300, n - 300);
    const double expect = std::pow(analyticPass(2, f, 10.0, fs), 2);
    EXPECT_NEAR(fit.amp, expect, 0.01 * expect + 1e-9) << f << " Hz";
  }
}

TEST(Filtfilt, OddOrderAndOtherRates) {
  const double fs = 1000, fc = 25;
  const exo::SosFilter f = exo::butterworthLowPass(3, fc, fs);
  const Eigen::VectorXd y = exo::filtfilt(f, sine(fc, fs, 8000));
  const Fit fit = fitSine(y, fc, fs, 1000, 7000);
  EXPECT_NEAR(fit.amp, 0.5, 0.005);
  EXPECT_NEAR(fit.phase, 0.0, 1e-3);
}

TEST(Filtfilt, ShortSignalsAndPadding) {
  const exo::SosFilter f = exo::butterworthLowPass(2, 10, 150);
  EXPECT_EQ(exo::padLength(f, 1000), 45);
  EXPECT_EQ(exo::padLength(f, 10), 9);
  Eigen::VectorXd one(1);
  one << 4.0;
  EXPECT_EQ(exo::filtfilt(f, one)[0], 4.0);
  // Shorter than the padding: still defined, constants kept exactly.
  const Eigen::VectorXd three = Eigen::VectorXd::Constant(3, -2.5);
  EXPECT_LT((exo::filtfilt(f, three) - three).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(exo::filtfilt(f, Eigen::VectorXd()).size(), 0);
}

TEST(Filtfilt, NaNThrowsNamingTheSample) {
  Eigen::VectorXd x = sine(1, 150, 100);
  x[37] = std::nan("");
  try {
    exo::lowPass(x, 150.0, {}, "Fy3");
    FAIL();
  } catch (const exo::InputError& e) {
    EXPECT_EQ(e.where().frame, 37);
    EXPECT_EQ(e.where().field, "Fy3");
  }
}

TEST(Filtfilt, ColumnsAreIndependent) {
  Eigen::MatrixXd m(400, 2);
  m.col(0) = sine(2, 150, 400);
  m.col(1) = sine(25, 150, 400, 3.0);
  const Eigen::MatrixXd y = exo::lowPassColumns(m, 150.0);
  EXPECT_LT((y.col(0) - exo::lowPass(Eigen::VectorXd(m.col(0)), 150.0)).norm(), 1e-14);
  EXPECT_LT((y.col(1) - exo::lowPass(Eigen::VectorXd(m.col(1)), 150.0)).norm(), 1e-14);
}

TEST(FiltfiltTrack, FillsShortGapsAndKeepsEndNaN) {
  const int n = 300;
  exo::Track t(n, 3);
  for (int i = 0; i < n; ++i) {
    const double s = i / 150.0;
    t.row(i) << 1.2 * s, 0.9 + 0.02 * std::sin(2 * kPi * s), 0.1;
  }
  const exo::Track clean = exo::lowPass(t, 150.0, {}, "R.TT");
  EXPECT_EQ((exo::lowPass(t, 150.0) - clean).norm(), 0.0);  // Track overload with defaults
  exo::Track holed = t;
  for (int i = 100; i < 108; ++i) holed.row(i).setConstant(std::nan(""));
  holed.row(0).setConstant(std::nan(""));
  holed.row(n - 1).setConstant(std::nan(""));
  exo::GapReport rep;
  const exo::Track y = exo::lowPass(holed, 150.0, {}, "R.TT", 10, &rep);
  ASSERT_EQ(rep.filled.size(), 1u);
  EXPECT_EQ(rep.filled[0], std::make_pair(100, 107));
  EXPECT_EQ(rep.leadingNaN, 1);
  EXPECT_EQ(rep.trailingNaN, 1);
  EXPECT_TRUE(std::isnan(y(0, 0)));
  EXPECT_TRUE(std::isnan(y(n - 1, 2)));
  EXPECT_LT((y.middleRows(20, n - 40) - clean.middleRows(20, n - 40)).cwiseAbs().maxCoeff(), 1e-4);

  exo::Track longGap = t;
  for (int i = 50; i < 61; ++i) longGap(i, 1) = std::nan("");
  try {
    exo::lowPass(longGap, 150.0, {}, "L.Heel");
    FAIL();
  } catch (const exo::InputError& e) {
    EXPECT_EQ(e.where().field, "L.Heel");
    EXPECT_EQ(e.where().frame, 50);
    EXPECT_NE(std::string(e.what()).find("frames 50\u201360"), std::string::npos) << e.what();
  }
}
