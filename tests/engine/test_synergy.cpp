// PCA, reconstruction, pulley radii, cascade and exports on synthetic and analytic data.
#include "exo/error.hpp"
#include "exo/kinematics.hpp"
#include "exo/pulley.hpp"
#include "exo/synergy.hpp"

#include <gtest/gtest.h>
#include <Eigen/SVD>
#include <nlohmann/json.hpp>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

namespace {

using exo::SynergyInput;
constexpr double kPi = std::numbers::pi;

/// S subjects × 101 samples × 6 DOFs of gait-like curves (two harmonics, phase per DOF, noise,
/// subject-specific amplitude), height-normalized like cable extensions.
SynergyInput syntheticInput(int subjects = 4, unsigned seed = 7, double noise = 0.002) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uni(0.8, 1.2);
  const int m = 101, n = 6;
  SynergyInput in;
  in.variables = exo::SynergyVariables::CableExtensions;
  in.heightNormalized = true;
  const char* names[6] = {"hip R", "knee R", "ankle R", "hip L", "knee L", "ankle L"};
  for (int j = 0; j < n; ++j) in.dofs.push_back({names[j], j % 3, j / 3});
  in.Q.resize(subjects * m, n);
  const double amp[6] = {0.05, 0.02, 0.06, 0.05, 0.02, 0.06};
  const double phase[6] = {0.0, 0.3, 0.2, kPi, kPi + 0.3, kPi + 0.2};
  for (int s = 0; s < subjects; ++s) {
    in.subjectRowStart.push_back(s * m);
    in.subjectIds.push_back(std::to_string(27 + s));
    in.subjectHeights.push_back(1.55 + 0.05 * s);
    in.strideDurations.push_back(1.0 + 0.05 * s);
    const double g = uni(rng);
    for (int i = 0; i < m; ++i) {
      const double p = i / 100.0;
      for (int j = 0; j < n; ++j)
        in.Q(s * m + i, j) = g * amp[j] * std::sin(2 * kPi * p + phase[j]) +
                             0.3 * amp[j] * std::sin(4 * kPi * p + 0.7 * j) + 0.01 * j +
                             noise * gauss(rng);
    }
  }
  return in;
}

Eigen::MatrixXd standardized(const Eigen::MatrixXd& Q) {
  Eigen::MatrixXd Z = Q.rowwise() - Q.colwise().mean();
  for (Eigen::Index j = 0; j < Z.cols(); ++j)
    Z.col(j) /= std::sqrt(Z.col(j).squaredNorm() / double(Z.rows() - 1));
  return Z;
}

TEST(Pca, FullReconstructionIsExact) {
  const auto in = syntheticInput();
  const auto pca = exo::computePca(in.Q);
  const auto rec = exo::reconstruct(pca, in.Q, 6);
  EXPECT_LT((rec.Qhat - in.Q).cwiseAbs().maxCoeff(), 1e-10);
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(rec.r2(j), 1.0, 1e-10);
    EXPECT_LT(rec.rmse(j), 1e-10);
  }
}

TEST(Pca, EigenSolutionAgreesWithSvdOfStandardizedData) {
  const auto in = syntheticInput(5, 11, 0.01);
  const auto pca = exo::computePca(in.Q);
  const Eigen::MatrixXd Z = standardized(in.Q) / std::sqrt(double(in.Q.rows() - 1));
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Z, Eigen::ComputeThinV);
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(pca.eigenvalues(k), svd.singularValues()(k) * svd.singularValues()(k), 1e-10);
    // Same direction up to sign (eigenvalues are distinct for this data).
    EXPECT_NEAR(std::abs(pca.eigenvectors.col(k).dot(svd.matrixV().col(k))), 1.0, 1e-8);
  }
  // Scores are Z E; their column variances equal the eigenvalues.
  for (int k = 0; k < 6; ++k)
    EXPECT_NEAR(pca.scores.col(k).squaredNorm() / double(in.Q.rows() - 1), pca.eigenvalues(k),
                1e-10);
}

TEST(Pca, VafSumsToOneAndIsDescending) {
  const auto pca = exo::computePca(syntheticInput().Q);
  EXPECT_NEAR(pca.vaf.sum(), 1.0, 1e-12);
  EXPECT_NEAR(pca.eigenvalues.sum(), 6.0, 1e-10);  // trace of a correlation matrix
  EXPECT_DOUBLE_EQ(pca.cumulativeVaf(5), 1.0);
  for (int k = 1; k < 6; ++k) {
    EXPECT_GE(pca.eigenvalues(k - 1), pca.eigenvalues(k));
    EXPECT_NEAR(pca.cumulativeVaf(k) - pca.cumulativeVaf(k - 1), pca.vaf(k), 1e-12);
  }
}

TEST(Pca, SignConventionAndOrthonormality) {
  const auto pca = exo::computePca(syntheticInput(3, 5, 0.01).Q);
  EXPECT_LT((pca.eigenvectors.transpose() * pca.eigenvectors - Eigen::MatrixXd::Identity(6, 6))
                .cwiseAbs()
                .maxCoeff(),
            1e-12);
  for (int k = 0; k < 6; ++k) {
    Eigen::Index j;
    pca.eigenvectors.col(k).cwiseAbs().maxCoeff(&j);
    EXPECT_GT(pca.eigenvectors(j, k), 0) << "component " << k;
  }
}

TEST(Pca, InvariantToScalingAndShiftingAColumn) {
  auto in = syntheticInput();
  const auto a = exo::computePca(in.Q);
  auto Q2 = in.Q;
  Q2.col(2) = Q2.col(2) * 1000.0 + Eigen::VectorXd::Constant(Q2.rows(), 5.0);
  Q2.col(4) *= 1e-3;
  const auto b = exo::computePca(Q2);
  EXPECT_LT((a.eigenvalues - b.eigenvalues).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT((a.eigenvectors - b.eigenvectors).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((a.scores - b.scores).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((a.vaf - b.vaf).cwiseAbs().maxCoeff(), 1e-12);
  const auto ra = exo::reconstruct(a, in.Q, 2);
  const auto rb = exo::reconstruct(b, Q2, 2);
  EXPECT_LT((ra.r2 - rb.r2).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_NEAR(rb.rmse(2), 1000.0 * ra.rmse(2), 1e-9 * rb.rmse(2) + 1e-12);
}

TEST(Pca, MeanR2OverDofsEqualsCumulativeVaf) {
  const auto in = syntheticInput(4, 3, 0.01);
  const auto pca = exo::computePca(in.Q);
  for (int ns = 1; ns <= 6; ++ns) {
    const auto rec = exo::reconstruct(pca, in.Q, ns);
    EXPECT_NEAR(rec.r2.mean(), pca.cumulativeVaf(ns - 1), 1e-10) << "n* = " << ns;
  }
}

TEST(Pca, RankOneAnalyticCase) {
  // Columns a_j s(t) + b_j: one component carries everything, e_1 = sign(a)/√3, tie broken by
  // the lowest index (a_0 > 0, so e_1 = (1, −1, 1)/√3).
  Eigen::MatrixXd Q(50, 3);
  const double a[3] = {1.0, -2.0, 3.0}, b[3] = {0.5, 1.0, -2.0};
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 3; ++j) Q(i, j) = a[j] * std::sin(0.3 * i) + b[j];
  const auto pca = exo::computePca(Q);
  EXPECT_NEAR(pca.eigenvalues(0), 3.0, 1e-10);
  EXPECT_NEAR(pca.vaf(0), 1.0, 1e-10);
  const double r = 1 / std::sqrt(3.0);
  EXPECT_NEAR(pca.eigenvectors(0, 0), r, 1e-10);
  EXPECT_NEAR(pca.eigenvectors(1, 0), -r, 1e-10);
  EXPECT_NEAR(pca.eigenvectors(2, 0), r, 1e-10);
  const auto rec = exo::reconstruct(pca, Q, 1);
  EXPECT_LT((rec.Qhat - Q).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(PcaErrors, ConstantColumnIsNamed) {
  auto in = syntheticInput();
  in.Q.col(4).setConstant(0.25);
  try {
    exo::analyzeSynergies(in, {});
    FAIL() << "no error";
  } catch (const exo::InputError& e) {
    EXPECT_EQ(e.where().field, "knee L");
    EXPECT_NE(std::string(e.what()).find("constant"), std::string::npos) << e.what();
  }
  in.Q.col(4).setZero();
  EXPECT_THROW(exo::computePca(in.Q), exo::InputError);
}

TEST(PcaErrors, ConstantColumnInOneSubjectNamesTheSubject) {
  auto in = syntheticInput();
  in.Q.block(202, 1, 101, 1).setConstant(0.1);  // subject 3 (id "29"), knee R
  try {
    exo::analyzeSynergies(in, {});
    FAIL() << "no error";
  } catch (const exo::InputError& e) {
    EXPECT_EQ(e.where().field, "knee R");
    EXPECT_NE(std::string(e.what()).find("subject 29"), std::string::npos) << e.what();
  }
}

TEST(PcaErrors, TooFewSamplesAndNonFinite) {
  Eigen::MatrixXd Q = Eigen::MatrixXd::Random(6, 6);
  try {
    exo::computePca(Q);
    FAIL() << "no error";
  } catch (const exo::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("too few samples"), std::string::npos) << e.what();
  }
  auto in = syntheticInput();
  in.Q(57, 3) = std::numeric_limits<double>::quiet_NaN();
  try {
    exo::analyzeSynergies(in, {});
    FAIL() << "no error";
  } catch (const exo::InputError& e) {
    EXPECT_EQ(e.where().field, "hip L");
    EXPECT_EQ(e.where().frame, 57);
  }
  in = syntheticInput();
  EXPECT_THROW(exo::analyzeSynergies(in, {.nstar = 7, .perSubject = true}), exo::InputError);
  in.subjectRowStart = {0, 300, 200};
  EXPECT_THROW(exo::analyzeSynergies(in, {}), exo::InputError);
}

TEST(Synergy, PerSubjectSummaryIsMeanAndSampleSd) {
  const auto in = syntheticInput(5, 21, 0.01);
  const auto r = exo::analyzeSynergies(in, {});
  ASSERT_EQ(r.subjects.size(), 5u);
  for (int k = 0; k < 6; ++k) {
    std::vector<double> v;
    for (int s = 0; s < 5; ++s) {
      const auto p = exo::computePca(in.Q.middleRows(s * 101, 101));
      v.push_back(p.cumulativeVaf(k));
    }
    double mean = 0;
    for (double x : v) mean += x / 5;
    double ss = 0;
    for (double x : v) ss += (x - mean) * (x - mean);
    EXPECT_NEAR(r.subjectCumulativeVaf.mean(k), mean, 1e-12);
    EXPECT_NEAR(r.subjectCumulativeVaf.sd(k), std::sqrt(ss / 4), 1e-12);
  }
  const std::string table = exo::formatVafTable(r);
  EXPECT_NE(table.find("±"), std::string::npos);
}

TEST(Synergy, AnalyzerReuseMatchesFreshRun) {
  exo::SynergyAnalyzer an;
  const auto a = syntheticInput(4, 1);
  const auto b = syntheticInput(3, 2);
  an.run(a, {.nstar = 2});
  const auto& rb = an.run(b, {.nstar = 3});
  const auto fresh = exo::analyzeSynergies(b, {.nstar = 3});
  EXPECT_EQ((rb.pooled.scores - fresh.pooled.scores).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((rb.reconstruction.Qhat - fresh.reconstruction.Qhat).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(rb.subjects.size(), 3u);
}

TEST(Cascade, CoefficientsOfEquation4) {
  EXPECT_EQ(exo::cascadeCoefficients(1), std::vector<double>({1.0}));
  EXPECT_EQ(exo::cascadeCoefficients(2), std::vector<double>({0.5, 0.5}));
  EXPECT_EQ(exo::cascadeCoefficients(3), std::vector<double>({0.25, 0.25, 0.5}));
  EXPECT_EQ(exo::cascadeCoefficients(4), std::vector<double>({0.125, 0.125, 0.25, 0.5}));
  for (int ns = 1; ns <= 6; ++ns) {
    double sum = 0;
    for (double c : exo::cascadeCoefficients(ns)) sum += c;
    EXPECT_DOUBLE_EQ(sum, 1.0);  // a common motion of all motors moves the joint as much
  }
}

TEST(Cascade, ReproducesTheReconstructionInMetres) {
  const auto in = syntheticInput(4, 9, 0.005);
  for (int ns = 1; ns <= 3; ++ns) {
    const auto syn = exo::analyzeSynergies(in, {.nstar = ns});
    exo::PulleyOptions po;
    po.nstar = ns;
    po.wearerHeight = 1.70;
    const auto d = exo::designPulleys(in, syn, po);
    // Radii follow eq 6 with σ in metres.
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < ns; ++k)
        EXPECT_NEAR(d.radius(j, k), d.C * syn.pooled.eigenvectors(j, k) * syn.pooled.sd(j) * 1.70,
                    1e-15);
    EXPECT_NEAR(d.radius.cwiseAbs().maxCoeff(), po.maxRadius, 1e-15);
    const Eigen::MatrixXd theta = exo::motorAngles(syn.pooled, ns, d.C);
    const Eigen::MatrixXd dl = exo::cascadeDisplacement(theta, d.radius, d.angleOffset, d.Ck);
    EXPECT_LT((dl - syn.reconstruction.Qhat * 1.70).cwiseAbs().maxCoeff(), 1e-12) << ns;
    // The mean cycle profile delivers the mean of the reconstruction.
    Eigen::MatrixXd meanRec = Eigen::MatrixXd::Zero(101, 6);
    for (int s = 0; s < 4; ++s) meanRec += syn.reconstruction.Qhat.middleRows(s * 101, 101) * 1.70;
    meanRec /= 4;
    EXPECT_LT((d.delivered - meanRec).cwiseAbs().maxCoeff(), 1e-12);
    // The drawable transmission: motor-pulley gains are the C_k, one output per joint.
    for (const auto& t : d.transmission) {
      ASSERT_EQ(t.nodes.size(), static_cast<std::size_t>(2 * ns - 1));
      EXPECT_EQ(t.nodes[t.outputNode].output, -1);
      for (int k = 0; k < ns; ++k) EXPECT_DOUBLE_EQ(t.nodes[k].gainToJoint, d.Ck[k]);
    }
  }
  // n* = n: the cascade reproduces Q itself.
  const auto syn = exo::analyzeSynergies(in, {.nstar = 6});
  exo::PulleyOptions po;
  po.nstar = 6;
  po.C = 0.05;
  const auto d = exo::designPulleys(in, syn, po);
  const Eigen::MatrixXd dl =
      exo::cascadeDisplacement(exo::motorAngles(syn.pooled, 6, d.C), d.radius, d.angleOffset, d.Ck);
  EXPECT_LT((dl - in.Q * d.wearerHeight).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_NEAR(d.wearerHeight, (1.55 + 1.60 + 1.65 + 1.70) / 4, 1e-12);
}

TEST(Pulleys, SpeedSwingAndFeasibilityOnAnalyticCurves) {
  // One subject, Δl_j/H = a_j sin(2π p): θ_1 ∝ sin, so the speed is analytic.
  SynergyInput in;
  in.variables = exo::SynergyVariables::CableExtensions;
  in.heightNormalized = true;
  in.Q.resize(101, 2);
  for (int i = 0; i < 101; ++i) {
    const double p = i / 100.0;
    in.Q(i, 0) = 0.04 * std::sin(2 * kPi * p);
    in.Q(i, 1) = -0.02 * std::sin(2 * kPi * p) + 0.01;
  }
  in.dofs = {{"hip R", 0, 0}, {"hip L", 0, 1}};
  in.subjectHeights = {1.6};
  in.strideDurations = {1.2};
  in.tension = Eigen::MatrixXd::Zero(101, 2);
  for (int i = 0; i < 101; ++i) {
    in.tension(i, 0) = i < 50 ? 100.0 : 0.0;
    in.tension(i, 1) = 40.0;
  }
  const auto syn = exo::analyzeSynergies(in, {.nstar = 1});
  EXPECT_NEAR(syn.pooled.vaf(0), 1.0, 1e-12);
  exo::PulleyOptions po;
  po.maxRadius = 0.02;
  const auto d = exo::designPulleys(in, syn, po);
  // Radii: right 20 mm, left −10 mm: opposite windings.
  EXPECT_NEAR(d.radius(0, 0), 0.02, 1e-15);
  EXPECT_NEAR(d.radius(1, 0), -0.01, 1e-12);
  EXPECT_EQ(d.pulleys[0].direction, 1);
  EXPECT_EQ(d.pulleys[1].direction, -1);
  // θ = Δl_R / r_R (up to the constant) = 0.04·1.6 sin / 0.02 = 3.2 sin(2π t/T) rad.
  const double T = 1.2;
  double maxErr = 0;
  for (int i = 1; i < 100; ++i) {
    const double t = i / 100.0 * T;
    EXPECT_NEAR(d.motorAngle(i, 0) - d.motorAngle(0, 0), 3.2 * std::sin(2 * kPi * t / T), 1e-12);
    maxErr = std::max(maxErr,
                      std::abs(d.motorSpeed(i, 0) - 3.2 * 2 * kPi / T * std::cos(2 * kPi * t / T)));
  }
  EXPECT_LT(maxErr, 3.2 * 2 * kPi / T * 0.003);  // O(dt²) central differences
  EXPECT_NEAR(d.swings[0].range, 6.4, 0.01);
  EXPECT_NEAR(d.swings[0].cycleFraction, 0.5, 1e-12);
  EXPECT_NEAR(d.pulleys[0].travel, 0.128, 1e-3);
  EXPECT_NEAR(d.pulleys[1].travel, 0.064, 1e-3);
  // Lengthening where cos > 0: 0–25 % and 75–100 % for the right, 25–75 % for the left.
  ASSERT_EQ(d.feasibility[0].lengthening.size(), 2u);
  EXPECT_EQ(d.feasibility[0].lengthening[0].first, 0);
  EXPECT_EQ(d.feasibility[0].lengthening[0].last, 24);
  EXPECT_EQ(d.feasibility[0].lengthening[1].first, 76);
  EXPECT_EQ(d.feasibility[0].lengthening[1].last, 100);
  ASSERT_EQ(d.feasibility[1].lengthening.size(), 1u);
  EXPECT_EQ(d.feasibility[1].lengthening[0].first, 26);
  EXPECT_EQ(d.feasibility[1].lengthening[0].last, 74);
  ASSERT_EQ(d.feasibility[0].zeroTension.size(), 1u);
  EXPECT_EQ(d.feasibility[0].zeroTension[0].first, 50);
  EXPECT_TRUE(d.feasibility[1].zeroTension.empty());
  // Torque Σ T_j r_j: 100·0.02 − 40·0.01 = 1.6 N·m on the pulley shaft in the first half; in
  // the second half only the left cable pulls: −0.4 N·m. Opposite windings cancel part of it.
  ASSERT_TRUE(d.torque.has_value());
  EXPECT_NEAR(d.torque->pulleyTorque(10, 0), 1.6, 1e-12);
  EXPECT_NEAR(d.torque->pulleyTorque(80, 0), -0.4, 1e-12);
  EXPECT_NEAR(d.torque->peakMotorTorque(0), 1.6 / (33 * 0.9), 1e-12);
  EXPECT_NEAR(d.torque->peakMotorTorqueNoCancel(0), 2.4 / (33 * 0.9), 1e-12);
  EXPECT_TRUE(d.torque->overload[0].empty());  // 1.6 / 29.7 = 54 mN·m < 95.6 mN·m
  exo::PulleyOptions weak = po;
  weak.motor.continuousTorque = 0.03;
  const auto dw = exo::designPulleys(in, syn, weak);
  ASSERT_EQ(dw.torque->overload[0].size(), 1u);
  EXPECT_EQ(dw.torque->overload[0][0].first, 0);
  EXPECT_EQ(dw.torque->overload[0][0].last, 49);
}

TEST(Pulleys, MinimumRadiusWarningsAndOptionErrors) {
  const auto in = syntheticInput();
  const auto syn = exo::analyzeSynergies(in, {.nstar = 2});
  exo::PulleyOptions po;
  po.nstar = 2;
  po.maxRadius = 0.006;
  po.minRadius = 0.004;
  const auto d = exo::designPulleys(in, syn, po);
  int below = 0;
  for (const auto& p : d.pulleys) below += p.belowMinimum;
  EXPECT_GT(below, 0);
  int warned = 0;
  for (const auto& w : d.warnings) warned += w.find("minimum manufacturable") != std::string::npos;
  EXPECT_EQ(warned, below);
  po.nstar = 3;  // more motors than the synergy result's reconstruction: allowed (≤ n)
  EXPECT_NO_THROW(exo::designPulleys(in, syn, po));
  po.nstar = 7;
  EXPECT_THROW(exo::designPulleys(in, syn, po), exo::InputError);
  po.nstar = 1;
  po.C = 0.0;
  EXPECT_THROW(exo::designPulleys(in, syn, po), exo::InputError);
  auto noDur = in;
  noDur.strideDurations.clear();
  po.C.reset();
  EXPECT_THROW(exo::designPulleys(noDur, exo::analyzeSynergies(noDur, {}), po), exo::InputError);
}

TEST(Export, TablesAndProfileRoundTrip) {
  const auto in = syntheticInput();
  const auto syn = exo::analyzeSynergies(in, {.nstar = 2});
  exo::PulleyOptions po;
  po.nstar = 2;
  const auto d = exo::designPulleys(in, syn, po);
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("exo_synergy_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  exo::writePulleyTableCsv((dir / "pulleys.csv").string(), d);
  exo::writePulleyTableJson((dir / "pulleys.json").string(), d);
  exo::writeMotorProfileCsv((dir / "motor.csv").string(), d, po.motor);
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
  }
  EXPECT_EQ(files, 3);
  std::ifstream csv(dir / "pulleys.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("joint,leg,motor,radius_m,direction,travel_m", 0), 0u);
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    if (rows == 1) {
      EXPECT_EQ(line.rfind("hip,right,1,", 0), 0u) << line;
    }
  }
  EXPECT_EQ(rows, 12);
  std::ifstream js(dir / "pulleys.json");
  const auto j = nlohmann::json::parse(js);
  EXPECT_EQ(j["pulleys"].size(), 12u);
  EXPECT_NEAR(j["pulleys"][3]["radius_m"].get<double>(), d.radius(3, 0), 1e-15);
  EXPECT_EQ(j["transmission"][0]["nodes"].size(), 3u);
  std::ifstream mp(dir / "motor.csv");
  std::getline(mp, line);
  EXPECT_EQ(line,
            "time_s,cycle_pct,motor1_angle_rad,motor1_speed_rad_s,motor1_rpm,"
            "motor2_angle_rad,motor2_speed_rad_s,motor2_rpm");
  rows = 0;
  std::string last;
  while (std::getline(mp, line)) {
    ++rows;
    last = line;
  }
  EXPECT_EQ(rows, 101);
  EXPECT_NEAR(std::stod(last.substr(0, last.find(','))), d.cycleDuration, 1e-9);
  EXPECT_THROW(exo::writePulleyTableCsv((dir / "missing" / "x.csv").string(), d), exo::InputError);
  fs::remove_all(dir);
}

}  // namespace

namespace {

TEST(AngleInput, SamplesBothLegsOnTheWindowInstants) {
  // Angles linear in time (exact under linear interpolation) plus a per-DOF offset.
  exo::Kinematics k;
  k.rate = 100;
  k.startTime = 0.5;
  k.frameCount = 300;
  for (int side = 0; side < 2; ++side)
    for (int j = 0; j < 3; ++j) {
      exo::Track a(300, 3);
      for (int f = 0; f < 300; ++f)
        a.row(f) << 0.1 * (side * 3 + j + 1) * (k.timeOf(f) - 0.5) + j, 0.0, 0.0;
      k.jointAngles[side][j] = a;
    }
  for (int s = 0; s < exo::kSegmentCount; ++s) {
    k.segmentAngles[s].resize(300);
    for (int f = 0; f < 300; ++f) k.segmentAngles[s](f) = std::sin(2.0 * k.timeOf(f) + s);
  }
  std::vector<exo::SynergySubjectKinematics> subs = {{"27", 1.6, &k, 0.8, 1.9},
                                                     {"28", 1.7, &k, 1.0, 2.1}};
  const auto in = exo::angleSynergyInput(subs, exo::SynergyVariables::JointAngles);
  ASSERT_EQ(in.Q.rows(), 202);
  EXPECT_EQ(in.dofs[4].name, "knee L");
  for (int i = 0; i < 101; i += 25) {
    const double t = 1.0 + 1.1 * i / 100.0;
    EXPECT_NEAR(in.Q(101 + i, 4), 0.1 * 5 * (t - 0.5) + 1, 1e-12);
  }
  EXPECT_NEAR(in.strideDurations[0], 1.1, 1e-15);
  const auto seg = exo::angleSynergyInput(subs, exo::SynergyVariables::SegmentAngles);
  EXPECT_EQ(seg.dofs[5].name, "foot L");
  // foot L = SegmentId::LFoot = 6; sin is interpolated linearly: error O(h²).
  EXPECT_NEAR(seg.Q(50, 5), std::sin(2.0 * 1.35 + 6), 1e-4);
  subs[1].windowEnd = 3.6;  // leaves the trial (last frame at 3.49 s)
  try {
    exo::angleSynergyInput(subs, exo::SynergyVariables::JointAngles);
    FAIL() << "no error";
  } catch (const exo::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("subject 28"), std::string::npos) << e.what();
  }
}

}  // namespace
