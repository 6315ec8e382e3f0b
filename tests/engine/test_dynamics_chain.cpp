// Newton–Euler chain: planar equivalence with Paper I, analytic static and gyroscopic cases.
#include "exo/dynamics.hpp"
#include "exo/error.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

using namespace exo;

namespace {

Eigen::Matrix3d rotZ(double phi) {
  return Eigen::AngleAxisd(phi, Vec3::UnitZ()).toRotationMatrix();
}

/// θ(t) = θ0 + A sin(w t + p) with analytic derivatives.
struct Sine {
  double th0, A, w, p;
  double f(double t) const { return th0 + A * std::sin(w * t + p); }
  double d(double t) const { return A * w * std::cos(w * t + p); }
  double dd(double t) const { return -A * w * w * std::sin(w * t + p); }
};

Eigen::Vector2d u(double th) {
  return {std::cos(th), std::sin(th)};
}
Eigen::Vector2d uPerp(double th) {
  return {-std::sin(th), std::cos(th)};
}

/// Point q − d·u(θ) − e·u⊥(θ) and its acceleration, for q with acceleration qa.
void bodyPoint(const Eigen::Vector2d& q, const Eigen::Vector2d& qa, const Sine& th, double t,
               double dAlong, double eAcross, Eigen::Vector2d& p, Eigen::Vector2d& pa) {
  const double a = th.f(t), ad = th.d(t), add = th.dd(t);
  p = q - dAlong * u(a) - eAcross * uPerp(a);
  // d/dt u = θ̇ u⊥, d/dt u⊥ = −θ̇ u
  pa = qa - dAlong * (add * uPerp(a) - ad * ad * u(a)) -
       eAcross * (-add * u(a) - ad * ad * uPerp(a));
}

Vec3 v3(const Eigen::Vector2d& v) {
  return {v.x(), v.y(), 0.0};
}

}  // namespace

// On motion confined to the sagittal plane the 3D recursion equals Paper I's planar model.
TEST(DynamicsChain, PlanarInputEqualsPaperIModel) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const std::array<double, 3> L{0.26, 0.43, 0.43};    // foot, shank, thigh (m)
  const std::array<double, 3> c{0.45, 0.43, 0.43};    // COM fraction from the proximal joint
  const std::array<double, 3> mass{1.09, 3.49, 7.5};  // kg
  const std::array<double, 3> Iz{0.0035, 0.049, 0.1238};
  // Segment angles of the distal → proximal axis (Paper I α, β, γ).
  const std::array<Sine, 3> th{Sine{M_PI + 0.1, 0.35, 5.7, 0.3},
                               Sine{M_PI / 2 + 0.1, 0.6, 5.7, 1.1},
                               Sine{M_PI / 2 - 0.1, 0.4, 5.7, 2.0}};
  std::array<ChainSegment, 3> model3;
  std::array<PlanarSegment, 3> model2;
  for (int j = 0; j < 3; ++j) {
    model2[j] = {mass[j], Iz[j]};
    model3[j].mass = mass[j];
    // segment frame: Y = distal → proximal axis; COM at −c L on Y (foot: plus an X offset)
    model3[j].com = Vec3(j == 0 ? 0.03 : 0.0, -c[j] * L[j], 0.0);
    model3[j].inertia = Eigen::Vector3d(0.7 * Iz[j], 0.2 * Iz[j], Iz[j]).asDiagonal();
  }
  for (int k = 0; k < 50; ++k) {
    const double t = 0.02 * k;
    // hip: forward motion with vertical and fore-aft oscillation
    const Eigen::Vector2d hip(1.2 * t + 0.02 * std::sin(11 * t),
                              0.9 + 0.03 * std::sin(11.4 * t + 0.2));
    const Eigen::Vector2d hipA(-0.02 * 121 * std::sin(11 * t),
                               -0.03 * 11.4 * 11.4 * std::sin(11.4 * t + 0.2));
    std::array<Eigen::Vector2d, 4> joint, jointA;  // hip, knee, ankle, (unused)
    joint[0] = hip;
    jointA[0] = hipA;
    // thigh (index 2) from the hip, shank (1) from the knee
    bodyPoint(joint[0], jointA[0], th[2], t, L[2], 0, joint[1], jointA[1]);  // knee
    bodyPoint(joint[1], jointA[1], th[1], t, L[1], 0, joint[2], jointA[2]);  // ankle
    std::array<PlanarState, 3> s2;
    std::array<SegmentState, 3> s3;
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector2d& P = joint[2 - j];
      const Eigen::Vector2d& PA = jointA[2 - j];
      Eigen::Vector2d com, comA;
      // COM at −cL along the axis and (foot) 0.03 m along segment X = −u⊥ ... X = Y rotated −90°
      // segment X axis = (sin θ, −cos θ) = −u⊥(θ)
      bodyPoint(P, PA, th[j], t, c[j] * L[j], j == 0 ? 0.03 : 0.0, com, comA);
      s2[j] = {com, comA, th[j].dd(t), P};
      s3[j].R = rotZ(th[j].f(t) - M_PI / 2);
      s3[j].com = v3(com);
      s3[j].comAcc = v3(comA);
      s3[j].omega = Vec3(0, 0, th[j].d(t));
      s3[j].alpha = Vec3(0, 0, th[j].dd(t));
      s3[j].proximal = v3(P);
      // the 3D COM must be where the model puts it
      ASSERT_LT((s3[j].R * model3[j].com + s3[j].proximal - s3[j].com).norm(), 1e-12);
    }
    const Eigen::Vector2d grf(150 * U(rng), 700 + 100 * U(rng));
    const Eigen::Vector2d cop = joint[2] + Eigen::Vector2d(0.1 * U(rng), -0.08);
    const double tz = 0.0;
    const auto r2 = solvePlanarPaperI(model2, s2, grf, cop, tz);
    ExternalWrench ext{v3(grf), v3(cop), Vec3::Zero()};
    std::array<JointLoad, 3> r3;
    solveChain(model3, s3, ext, r3);
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(r3[j].force.x(), r2[j].force.x(), 1e-9);
      EXPECT_NEAR(r3[j].force.y(), r2[j].force.y(), 1e-9);
      EXPECT_NEAR(r3[j].moment.z(), r2[j].moment, 1e-9) << "segment " << j << " t " << t;
      // planar input gives no out-of-plane load
      EXPECT_NEAR(r3[j].force.z(), 0.0, 1e-9);
      EXPECT_NEAR(r3[j].moment.x(), 0.0, 1e-9);
      EXPECT_NEAR(r3[j].moment.y(), 0.0, 1e-9);
    }
  }
}

// Quiet standing, foot flat and leg vertical, everything at rest: the ankle moment is the
// GRF times its lever arm minus the foot-weight term; knee and hip add their segments' weight.
TEST(DynamicsChain, StaticStandingMatchesLeverArms) {
  const double mf = 1.0875, ms = 3.4875, mt = 7.5, g = 9.81;
  const double F = 367.9;                    // N, half body weight
  const double xAnkle = 0.0;                 // ankle over the origin, 8 cm above the floor
  const double dCop = 0.045;                 // COP 4.5 cm in front of the ankle
  const double cFoot = 0.06;                 // foot COM 6 cm in front of the ankle
  const double xKnee = 0.012, xHip = -0.01;  // slight knee/hip offsets (m)
  std::array<ChainSegment, 3> model;
  std::array<SegmentState, 3> s;
  model[0] = {mf, Vec3(cFoot, -0.03, 0), Eigen::Matrix3d::Identity() * 0.004};
  model[1] = {ms, Vec3(0, -0.19, 0), Eigen::Matrix3d::Identity() * 0.05};
  model[2] = {mt, Vec3(0, -0.18, 0), Eigen::Matrix3d::Identity() * 0.12};
  const Vec3 ankle(xAnkle, 0.08, 0.1), knee(xKnee, 0.51, 0.1), hip(xHip, 0.94, 0.1);
  // shank and thigh axes tilted so that their Y axes point from the distal to the proximal joint
  auto frameAlong = [](const Vec3& distal, const Vec3& proximal) {
    const Vec3 y = (proximal - distal).normalized();
    const Vec3 z = Vec3::UnitZ();
    const Vec3 x = y.cross(z);
    Eigen::Matrix3d R;
    R << x, y, z;
    return R;
  };
  s[0].R = Eigen::Matrix3d::Identity();
  s[0].proximal = ankle;
  s[1].R = frameAlong(ankle, knee);
  s[1].proximal = knee;
  s[2].R = frameAlong(knee, hip);
  s[2].proximal = hip;
  for (int j = 0; j < 3; ++j) s[j].com = s[j].proximal + s[j].R * model[j].com;
  const Vec3 cop(xAnkle + dCop, 0.0, 0.1);
  ExternalWrench ext{Vec3(0, F, 0), cop, Vec3::Zero()};
  std::array<JointLoad, 3> r;
  solveChain(model, s, ext, r);
  // Ankle: GRF lever arm d, foot weight at c: M = −(F d − m_f g c) (plantarflexor, negative Z).
  EXPECT_NEAR(r[0].moment.z(), -(F * dCop - mf * g * cFoot), 1e-9);
  EXPECT_NEAR(r[0].force.y(), -(F - mf * g), 1e-9);
  EXPECT_NEAR(r[0].force.x(), 0.0, 1e-12);
  // Knee and hip: minus the moment about the joint of everything distal to it.
  auto momentAbout = [&](double x, int upTo) {
    double m = F * (cop.x() - x);
    const std::array<double, 3> ms3{mf, ms, mt};
    for (int j = 0; j <= upTo; ++j) m -= ms3[j] * g * (s[j].com.x() - x);
    return -m;
  };
  EXPECT_NEAR(r[1].moment.z(), momentAbout(knee.x(), 1), 1e-9);
  EXPECT_NEAR(r[2].moment.z(), momentAbout(hip.x(), 2), 1e-9);
  EXPECT_NEAR(r[2].force.y(), -(F - (mf + ms + mt) * g), 1e-9);
  // a purely vertical load in the sagittal plane makes no frontal/transverse moment
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(r[j].moment.head<2>().norm(), 0.0, 1e-9);
}

// One segment spinning at constant ω about a non-principal axis through its COM: the joint
// must supply exactly the gyroscopic moment ω × (Iω). Hand-derived: I = diag(I1, I2, I3),
// ω = (wx, wy, 0) ⇒ ω × Iω = (0, 0, wx wy (I2 − I1)).
TEST(DynamicsChain, PureRotationGyroscopicTerm) {
  const double I1 = 0.01, I2 = 0.05, I3 = 0.04, wx = 3.0, wy = 4.0;
  std::array<ChainSegment, 1> model{{{2.0, Vec3::Zero(), Vec3(I1, I2, I3).asDiagonal()}}};
  std::array<SegmentState, 1> s;
  s[0].omega = Vec3(wx, wy, 0);
  s[0].com = s[0].proximal = Vec3(0.3, 1.0, 0.2);  // joint at the COM
  std::array<JointLoad, 1> r;
  solveChain(model, s, ExternalWrench{}, r);
  EXPECT_NEAR(r[0].moment.x(), 0.0, 1e-12);
  EXPECT_NEAR(r[0].moment.y(), 0.0, 1e-12);
  EXPECT_NEAR(r[0].moment.z(), 0.48, 1e-12);  // 3·4·(0.05 − 0.01)
  EXPECT_NEAR(r[0].force.y(), 2.0 * 9.81, 1e-12);

  // Same body, rotated: the lab-frame inertia R I Rᵀ must give R (ω_b × I ω_b).
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized())).toRotationMatrix();
  s[0].R = R;
  s[0].omega = R * Vec3(wx, wy, 0);
  solveChain(model, s, ExternalWrench{}, r);
  EXPECT_NEAR((r[0].moment - R * Vec3(0, 0, 0.48)).norm(), 0.0, 1e-12);
}

// The same spinning segment driven through sampled rotation matrices: segmentMotion's ω and α
// (from Ṙ Rᵀ) reproduce the hand value, and the gyroscopic switch removes it.
TEST(DynamicsChain, GyroscopicFromSampledRotation) {
  const double I1 = 0.01, I2 = 0.05, I3 = 0.04, w = 5.0;
  const Vec3 axis = Vec3(3, 4, 0).normalized();  // ω = w·axis: wx = 3, wy = 4 at w = 5
  const double rate = 2000;
  SegmentTrack trk;
  const int n = 200;
  trk.origin.resize(n, 3);
  for (int i = 0; i < n; ++i) {
    trk.R.push_back(Eigen::AngleAxisd(w * i / rate, axis).toRotationMatrix());
    trk.origin.row(i) = Vec3(0, 1, 0).transpose();
  }
  SegmentInertia in;
  in.mass = 2;
  in.inertia = Vec3(I1, I2, I3).asDiagonal();
  const SegmentMotion m = segmentMotion(trk, in, rate);
  for (int i = 2; i < n - 2; i += 37) {
    EXPECT_NEAR((m.omega.row(i).transpose() - w * axis).norm(), 0.0, 1e-4 * w);
    EXPECT_LT(m.alpha.row(i).norm(), 1e-3);
    std::array<ChainSegment, 1> model{{{in.mass, in.com, in.inertia}}};
    std::array<SegmentState, 1> s;
    s[0].R = trk.R[i];
    s[0].omega = m.omega.row(i).transpose();
    s[0].alpha = m.alpha.row(i).transpose();
    s[0].com = s[0].proximal = trk.origin.row(i).transpose();
    std::array<JointLoad, 1> r;
    solveChain(model, s, ExternalWrench{}, r);
    // body-frame value: ω_b = Rᵀ ω stays (3, 4, 0) for rotation about the body-fixed axis
    EXPECT_NEAR((trk.R[i].transpose() * r[0].moment - Vec3(0, 0, 0.48)).norm(), 0.0, 2e-3);
  }
}

TEST(DynamicsChain, SizeMismatchThrows) {
  std::array<ChainSegment, 2> model{};
  std::array<SegmentState, 3> s{};
  std::array<JointLoad, 3> r{};
  EXPECT_THROW(solveChain(model, s, ExternalWrench{}, r), std::invalid_argument);
}

TEST(DynamicsCurves, NormalizeAndStats) {
  Track x(11, 3);
  for (int i = 0; i < 11; ++i) x.row(i) = Vec3(i, 2 * i, -i).transpose();
  const CycleCurves c = normalizeTrack(x, 1.0, 10.0, 1.2, 1.8);  // frames 2..8
  EXPECT_NEAR(c(0, 0), 2.0, 1e-12);
  EXPECT_NEAR(c(50, 1), 10.0, 1e-12);
  EXPECT_NEAR(c(100, 2), -8.0, 1e-12);
  EXPECT_THROW(normalizeTrack(x, 1.0, 10.0, 1.5, 2.5), InputError);
  CycleCurves d = c.array() + 2.0;
  const CurveStats st = curveStats({&c, &d});
  EXPECT_NEAR(st.mean(10, 0), c(10, 0) + 1.0, 1e-12);
  EXPECT_NEAR(st.sd(10, 0), std::sqrt(2.0), 1e-12);
  Eigen::VectorXd a = Eigen::VectorXd::LinSpaced(20, 0, 1), b = 2 * a.array() + 1;
  EXPECT_NEAR(agreement(a, b).r, 1.0, 1e-12);
}
