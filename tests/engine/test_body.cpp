// Body stage on synthetic input: rotation sequences, clinical sign conventions, angle-driven
// round trip, marker-driven reconstruction of a known skeleton (lateral offset and static
// calibration), marker-set parsing and selection, error messages.
#include "exo/angles.hpp"
#include "exo/body.hpp"
#include "exo/error.hpp"
#include "exo/markerset.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

using namespace exo;
using Mat3 = Eigen::Matrix3d;

namespace {

constexpr double kPi = std::numbers::pi;
double deg(double d) {
  return d * kPi / 180;
}

Mat3 rotZ(double t) {
  return Eigen::AngleAxisd(t, Vec3::UnitZ()).toRotationMatrix();
}
Mat3 rotX(double t) {
  return Eigen::AngleAxisd(t, Vec3::UnitX()).toRotationMatrix();
}

SubjectInfo subject() {
  SubjectInfo s;
  s.id = "synthetic";
  s.sex = Sex::Male;
  s.height = 1.75;
  s.mass = 75;
  return s;
}

// A gait-like angle series: n frames of one cycle, sinusoids with physiological ranges.
AngleSeries gaitAngles(int n) {
  AngleSeries a;
  a.rate = 100;
  a.description = "synthetic gait";
  a.pelvis.resize(n, 3);
  for (auto& side : a.joints)
    for (auto& j : side) j.resize(n, 3);
  for (int f = 0; f < n; ++f) {
    const double p = 2 * kPi * f / (n - 1);
    a.pelvis.row(f) << deg(-12 + 2 * std::sin(2 * p)), deg(4 * std::sin(p)), deg(6 * std::cos(p));
    for (int s = 0; s < 2; ++s) {
      const double q = p + s * kPi;  // left half a cycle later
      a.joints[s][0].row(f) << deg(15 + 25 * std::cos(q)), deg(4 * std::sin(q)),
          deg(-5 + 6 * std::sin(q + 0.3));
      a.joints[s][1].row(f) << deg(30 - 28 * std::cos(q + 0.6)), deg(2 * std::sin(q)),
          deg(3 * std::cos(q));
      a.joints[s][2].row(f) << deg(2 + 12 * std::sin(q - 0.4)), deg(-3 * std::sin(q)),
          deg(4 * std::cos(q + 1));
    }
  }
  return a;
}

void addMarker(Trial& t, const std::string& label, const Track& xyz) {
  Marker m;
  m.label = label;
  m.xyz = xyz;
  t.markers.push_back(std::move(m));
}

// Places WBDS-labelled markers on a posed skeleton, consistent with the body stage's model:
// lateral knee/ankle markers at half the given joint widths along ±Z, GTR lateral of the hip
// centre, TT anterior of the knee centre, MT1/MT5 either side of the toe point.
Trial markersOnSkeleton(const Kinematics& k, double kneeWidth, double ankleWidth, bool medial) {
  const int n = k.frameCount;
  Trial t;
  t.name = "synthetic";
  t.format = "test";
  t.markerRate = k.rate;
  t.frameCount = n;
  Track rasi(n, 3), lasi(n, 3), rpsi(n, 3), lpsi(n, 3);
  const double pw = k.pelvisWidth, pd = k.pelvisDepth;
  for (int f = 0; f < n; ++f) {
    const Mat3& R = k.segment(SegmentId::Pelvis).R[f];
    const Vec3 o = k.segment(SegmentId::Pelvis).origin.row(f).transpose();
    rasi.row(f) = (o + R * Vec3(0, 0, pw / 2)).transpose();
    lasi.row(f) = (o + R * Vec3(0, 0, -pw / 2)).transpose();
    rpsi.row(f) = (o + R * Vec3(-pd, 0, 0.04)).transpose();
    lpsi.row(f) = (o + R * Vec3(-pd, 0, -0.04)).transpose();
  }
  addMarker(t, "R.ASIS", rasi);
  addMarker(t, "L.ASIS", lasi);
  addMarker(t, "R.PSIS", rpsi);
  addMarker(t, "L.PSIS", lpsi);
  for (int s = 0; s < 2; ++s) {
    const Side side = static_cast<Side>(s);
    const double lat = side == Side::Right ? 1 : -1;
    const std::string p = side == Side::Right ? "R." : "L.";
    Track gtr(n, 3), kne(n, 3), knm(n, 3), hf(n, 3), tt(n, 3), ank(n, 3), med(n, 3), hee(n, 3),
        mt1(n, 3), mt5(n, 3);
    const auto& T = k.segment(legSegment(side, LegSegment::Thigh));
    const auto& S = k.segment(legSegment(side, LegSegment::Shank));
    const auto& F = k.segment(legSegment(side, LegSegment::Foot));
    const auto& leg = k.leg(side);
    for (int f = 0; f < n; ++f) {
      const Vec3 hjc = leg.hip.row(f).transpose(), kjc = leg.knee.row(f).transpose(),
                 ajc = leg.ankle.row(f).transpose(), toe = leg.toe.row(f).transpose();
      gtr.row(f) = (hjc + T.R[f] * Vec3(0, 0.0, lat * 0.08)).transpose();
      kne.row(f) = (kjc + T.R[f] * Vec3(0, 0, lat * kneeWidth / 2)).transpose();
      knm.row(f) = (kjc - T.R[f] * Vec3(0, 0, lat * kneeWidth / 2)).transpose();
      hf.row(f) = (kjc + S.R[f] * Vec3(-0.02, -0.05, lat * 0.045)).transpose();
      tt.row(f) = (kjc + S.R[f] * Vec3(0.04, -0.03, 0)).transpose();
      ank.row(f) = (ajc + S.R[f] * Vec3(0, 0, lat * ankleWidth / 2)).transpose();
      med.row(f) = (ajc - S.R[f] * Vec3(0, 0, lat * ankleWidth / 2)).transpose();
      hee.row(f) = leg.heel.row(f);
      mt1.row(f) = (toe - F.R[f] * Vec3(0, 0, lat * 0.03)).transpose();
      mt5.row(f) = (toe + F.R[f] * Vec3(0, 0, lat * 0.03)).transpose();
    }
    addMarker(t, p + "GTR", gtr);
    addMarker(t, p + "Knee", kne);
    addMarker(t, p + "HF", hf);
    addMarker(t, p + "TT", tt);
    addMarker(t, p + "Ankle", ank);
    addMarker(t, p + "Heel", hee);
    addMarker(t, p + "MT1", mt1);
    addMarker(t, p + "MT5", mt5);
    if (medial) {
      addMarker(t, p + "Knee.Medial", knm);
      addMarker(t, p + "Ankle.Medial", med);
    }
  }
  return t;
}

double maxAngleError(const Kinematics& a, const Kinematics& b) {
  double e = 0;
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < kJointCount; ++j)
      e = std::max(e, (a.jointAngles[s][j] - b.jointAngles[s][j]).cwiseAbs().maxCoeff());
  return e;
}

Trial trialWithLabels(const std::vector<std::string>& labels) {
  Trial t;
  t.name = "labels";
  t.files = {"labels.test"};
  t.frameCount = 1;
  t.markerRate = 100;
  for (const auto& l : labels) {
    Marker m;
    m.label = l;
    m.xyz = Track::Zero(1, 3);
    t.markers.push_back(m);
  }
  return t;
}

std::vector<std::string> trcLabels(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  for (int i = 0; i < 4; ++i) std::getline(in, line);
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string f;
  int col = 0;
  while (std::getline(ss, f, '\t')) {
    while (!f.empty() && (f.back() == '\r' || f.back() == ' ')) f.pop_back();
    if (col++ >= 2 && !f.empty()) out.push_back(f);
  }
  return out;
}

}  // namespace

TEST(Angles, CardanAndEulerRoundTrip) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.4, 1.4);
  for (int i = 0; i < 200; ++i) {
    const Vec3 abc(u(rng) * 2, u(rng), u(rng) * 2);
    const Vec3 back = cardanZXY(fromCardanZXY(abc));
    EXPECT_LT((back - abc).norm(), 1e-12);
    EXPECT_LT((eulerZYX(fromEulerZYX(abc)) - abc).norm(), 1e-12);
    // Definitions: the products of elementary rotations.
    const Mat3 R =
        rotZ(abc[0]) * rotX(abc[1]) * Eigen::AngleAxisd(abc[2], Vec3::UnitY()).toRotationMatrix();
    EXPECT_LT((R - fromCardanZXY(abc)).norm(), 1e-12);
  }
}

TEST(Angles, ClinicalSignConventions) {
  const Mat3 I = Mat3::Identity();
  // Hip flexion: thigh rotated so the knee (at −Y) moves forward (+X).
  const Mat3 thighFlexed = rotZ(deg(30));
  EXPECT_GT((thighFlexed * Vec3(0, -1, 0)).x(), 0);
  EXPECT_NEAR(clinicalJointAngles(I, thighFlexed, Joint::Hip, Side::Right)[0], deg(30), 1e-12);
  EXPECT_NEAR(clinicalJointAngles(I, thighFlexed, Joint::Hip, Side::Left)[0], deg(30), 1e-12);
  // Knee flexion: shank rotated so the ankle moves backwards.
  const Mat3 shankFlexed = rotZ(deg(-40));
  EXPECT_LT((shankFlexed * Vec3(0, -1, 0)).x(), 0);
  EXPECT_NEAR(clinicalJointAngles(I, shankFlexed, Joint::Knee, Side::Right)[0], deg(40), 1e-12);
  // Ankle dorsiflexion: toes (+X) up.
  const Mat3 footUp = rotZ(deg(10));
  EXPECT_GT((footUp * Vec3(1, 0, 0)).y(), 0);
  EXPECT_NEAR(clinicalJointAngles(I, footUp, Joint::Ankle, Side::Left)[0], deg(10), 1e-12);
  // Adduction: the distal end moves medially (right leg: towards −Z; left: towards +Z).
  const Mat3 addR = rotX(deg(8)), addL = rotX(deg(-8));
  EXPECT_LT((addR * Vec3(0, -1, 0)).z(), 0);
  EXPECT_NEAR(clinicalJointAngles(I, addR, Joint::Hip, Side::Right)[1], deg(8), 1e-12);
  EXPECT_NEAR(clinicalJointAngles(I, addL, Joint::Hip, Side::Left)[1], deg(8), 1e-12);
  // Internal rotation: the anterior axis turns medially.
  const Mat3 intR = Eigen::AngleAxisd(deg(12), Vec3::UnitY()).toRotationMatrix();
  EXPECT_LT((intR * Vec3(1, 0, 0)).z(), 0);
  EXPECT_NEAR(clinicalJointAngles(I, intR, Joint::Hip, Side::Right)[2], deg(12), 1e-12);
  EXPECT_NEAR(clinicalJointAngles(I, intR.transpose(), Joint::Hip, Side::Left)[2], deg(12), 1e-12);
  // Relative to a rotated proximal segment the result is unchanged.
  const Mat3 P = rotZ(0.3) * rotX(-0.2);
  EXPECT_NEAR(clinicalJointAngles(P, P * thighFlexed, Joint::Hip, Side::Right)[0], deg(30), 1e-12);
  // Elevation: thigh with the knee forward leans backwards → positive.
  EXPECT_NEAR(sagittalElevation(thighFlexed), deg(30), 1e-12);
}

TEST(PoseFromAngles, RecomputedJointAnglesEqualInput) {
  const AngleSeries a = gaitAngles(101);
  const SegmentLengths L = segmentLengthsFromHeight(1.75, Sex::Male);
  const Kinematics k = poseFromAngles(a, L);
  EXPECT_EQ(k.source, KinematicSource::AngleDriven);
  ASSERT_EQ(k.frameCount, 101);
  double err = 0;
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < kJointCount; ++j)
      err = std::max(err, (k.jointAngles[s][j] - a.joints[s][j]).cwiseAbs().maxCoeff());
  std::printf("angle-driven round trip: max |error| = %.3g rad\n", err);
  EXPECT_LT(err, 1e-9);
  // Geometry: the segment lengths hold in every frame, the lowest foot point is on the floor,
  // the pelvis moves forward at the set speed.
  for (int f = 0; f < k.frameCount; ++f) {
    for (Side side : {Side::Right, Side::Left}) {
      const auto& leg = k.leg(side);
      EXPECT_NEAR((leg.hip.row(f) - leg.knee.row(f)).norm(), 0.245 * 1.75, 1e-12);
      EXPECT_NEAR((leg.knee.row(f) - leg.ankle.row(f)).norm(), 0.246 * 1.75, 1e-12);
    }
    const double low = std::min({k.leg(Side::Right).heel(f, 1), k.leg(Side::Right).toe(f, 1),
                                 k.leg(Side::Left).heel(f, 1), k.leg(Side::Left).toe(f, 1)});
    EXPECT_NEAR(low, 0, 1e-12);
    EXPECT_NEAR(k.segment(SegmentId::Pelvis).origin(f, 0), 1.2 * f / 100.0, 1e-12);
    // Right hip centre is to the right of the left one (pelvis Z = right).
    EXPECT_GT(k.leg(Side::Right).hip(f, 2), k.leg(Side::Left).hip(f, 2));
  }
  // Segment frames are rotations (orthonormal, det +1).
  for (const auto& seg : k.segments)
    for (const auto& R : seg.R) {
      EXPECT_LT((R.transpose() * R - Mat3::Identity()).norm(), 1e-12);
      EXPECT_NEAR(R.determinant(), 1, 1e-12);
    }
}

TEST(PoseFromAngles, WbdsAngCurvesAdapter) {
  CurveTable ang;
  ang.source = "synthetic ang";
  ang.inDegrees = true;
  ang.abscissa = Eigen::VectorXd::LinSpaced(101, 0, 100);
  const char* segs[] = {"Pelvis", "Hip", "Knee", "Ankle", "Foot"};
  for (const char* s : segs)
    for (const char* side : {"R", "L"})
      for (const char* ax : {"X", "Y", "Z"})
        ang.columns.push_back(std::string(side) + s + "Angle" + ax);
  ang.values.resize(101, static_cast<Eigen::Index>(ang.columns.size()));
  for (Eigen::Index c = 0; c < ang.values.cols(); ++c)
    for (int i = 0; i < 101; ++i)
      ang.values(i, c) = 10 * std::sin(2 * kPi * i / 100.0 + static_cast<double>(c));
  const AngleSeries a = angleSeriesFromWbds(ang, 1.0, 0.5);
  EXPECT_NEAR(a.rate, 100, 1e-12);
  const int lk = ang.column("LKneeAngleZ"), rk = ang.column("RKneeAngleZ");
  // Right: unchanged, converted to rad. Left: shifted by half a cycle (50 samples).
  EXPECT_NEAR(a.joints[0][1](30, 0), deg(ang.values(30, rk)), 1e-12);
  EXPECT_NEAR(a.joints[1][1](70, 0), deg(ang.values(20, lk)), 1e-12);
  EXPECT_NEAR(a.joints[1][1](20, 0), deg(ang.values(70, lk)), 1e-12);
  EXPECT_NEAR(a.pelvis(5, 0), -deg(ang.values(5, ang.column("RPelvisAngleZ"))), 1e-12);
  const Kinematics k = poseFromAngles(a, segmentLengthsFromHeight(1.6));
  EXPECT_NEAR(k.jointAngles[1][2](40, 0), a.joints[1][2](40, 0), 1e-9);
  ang.columns[static_cast<std::size_t>(lk)] = "renamed";
  EXPECT_THROW(angleSeriesFromWbds(ang, 1.0), InputError);
}

TEST(MarkerDriven, RecoversKnownSkeletonWithLateralOffset) {
  const SubjectInfo s = subject();
  const Kinematics truth = poseFromAngles(gaitAngles(121), segmentLengthsFromHeight(s.height));
  const double kw = kKneeWidthPerHeight * s.height, aw = kAnkleWidthPerHeight * s.height;
  const Trial t = markersOnSkeleton(truth, kw, aw, false);
  const MarkerSet& set = chooseMarkerSet(t);
  EXPECT_EQ(set.name, "WBDS");
  const Kinematics k = computeKinematics(t, set, s);
  const double err = maxAngleError(k, truth);
  std::printf("marker-driven vs known skeleton (lateral offset): max |angle error| = %.3g rad\n",
              err);
  EXPECT_LT(err, 1e-9);
  for (Side side : {Side::Right, Side::Left}) {
    EXPECT_LT((k.leg(side).knee - truth.leg(side).knee).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((k.leg(side).ankle - truth.leg(side).ankle).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_NEAR(k.segment(legSegment(side, LegSegment::Thigh)).length, 0.245 * 1.75, 1e-9);
  }
  EXPECT_NEAR(k.pelvisWidth, truth.pelvisWidth, 1e-12);
  // The note says which method and widths were used.
  bool noted = false;
  for (const auto& n : k.notes) noted = noted || n.find("default 0.078 H") != std::string::npos;
  EXPECT_TRUE(noted);
  // Segment angles are consistent with the frames.
  EXPECT_NEAR(k.segmentAngles[1][10], sagittalElevation(truth.segments[1].R[10]), 1e-9);
  EXPECT_LT((k.segmentEuler[3] - truth.segmentEuler[3]).cwiseAbs().maxCoeff(), 1e-9);

  // A body model built from the measured lengths.
  const BodyModel m = buildBodyModel(s, segmentLengthsFromKinematics(k, s));
  EXPECT_NEAR(m.segments[1].length, 0.245 * 1.75, 1e-9);
}

TEST(MarkerDriven, StaticCalibrationBeatsWrongDefaultWidth) {
  const SubjectInfo s = subject();
  const Kinematics truth = poseFromAngles(gaitAngles(81), segmentLengthsFromHeight(s.height));
  const double kw = 0.105, aw = 0.075;  // not the defaults (0.1365, 0.0928)
  const Trial walk = markersOnSkeleton(truth, kw, aw, false);
  Trial still = markersOnSkeleton(truth, kw, aw, true);
  still.name = "static";
  const MarkerSet& set = builtinMarkerSet("WBDS");
  const Kinematics def = computeKinematics(walk, set, s);
  const Kinematics cal = computeKinematics(walk, still, set, s);
  const double eDef = maxAngleError(def, truth), eCal = maxAngleError(cal, truth);
  std::printf("static calibration: max |angle error| %.3g rad (default widths: %.3g rad)\n", eCal,
              eDef);
  EXPECT_LT(eCal, 1e-9);
  EXPECT_GT(eDef, 1e-3);
  const StaticCalibration c = calibrateStatic(still, set, s);
  EXPECT_NEAR(c.kneeWidth[0], kw, 1e-12);
  EXPECT_NEAR(c.ankleWidth[1], aw, 1e-12);
  // Medial markers in the walking trial itself are used directly.
  const Kinematics med = computeKinematics(still, set, s);
  EXPECT_LT(maxAngleError(med, truth), 1e-9);
  // A static trial without medial markers is refused, naming them.
  try {
    calibrateStatic(walk, set, s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("RKNM"), std::string::npos) << e.what();
  }
}

TEST(MarkerDriven, MissingMarkersGiveNaNFramesAndANote) {
  const SubjectInfo s = subject();
  const Kinematics truth = poseFromAngles(gaitAngles(50), segmentLengthsFromHeight(s.height));
  Trial t = markersOnSkeleton(truth, 0.12, 0.08, false);
  t.marker("L.TT")->xyz.row(20).setConstant(std::nan(""));
  const Kinematics k = computeKinematics(t, builtinMarkerSet("WBDS"), s);
  EXPECT_TRUE(std::isnan(k.jointAngles[1][2](20, 0)));
  EXPECT_FALSE(std::isnan(k.jointAngles[0][2](20, 0)));
  bool noted = false;
  for (const auto& n : k.notes) noted = noted || n.find("frames 20") != std::string::npos;
  EXPECT_TRUE(noted);
  // Height unknown and no widths → explicit error.
  SubjectInfo noH = s;
  noH.height = std::nan("");
  EXPECT_THROW(computeKinematics(t, builtinMarkerSet("WBDS"), noH), InputError);
  BodyOptions o;
  o.kneeWidth = {0.12, 0.12};
  o.ankleWidth = {0.08, 0.08};
  EXPECT_NO_THROW(computeKinematics(t, builtinMarkerSet("WBDS"), noH, o));
}

TEST(MarkerSets, BuiltinsParseAndChooseByLabels) {
  const auto& sets = builtinMarkerSets();
  ASSERT_EQ(sets.size(), 3u);
  EXPECT_EQ(sets[0].name, "WBDS");
  EXPECT_EQ(sets[1].name, "PlugInGait");
  EXPECT_EQ(sets[2].name, "OpenSimRajagopal");
  // WBDS header labels.
  {
    std::ifstream in(std::string(EXO_SHARED_DATA) + "/wbds/WBDS27walkO01Cmkr.txt");
    std::string header;
    std::getline(in, header);
    std::vector<std::string> labels;
    std::stringstream ss(header);
    std::string f;
    while (std::getline(ss, f, '\t'))
      if (f.size() > 1 && f.back() == 'X') labels.push_back(f.substr(0, f.size() - 1));
    EXPECT_EQ(labels.size(), 22u);
    EXPECT_EQ(chooseMarkerSet(trialWithLabels(labels)).name, "WBDS");
  }
  // BMClab walk1 TRC (WBDS names plus medial markers).
  EXPECT_EQ(chooseMarkerSet(
                trialWithLabels(trcLabels(std::string(EXO_SHARED_DATA) + "/bmclab/walk1.trc")))
                .name,
            "WBDS");
  // OpenSim Rajagopal walking and static trials.
  const auto raj =
      trcLabels(std::string(EXO_SHARED_DATA) + "/opensim-rajagopal/motion_capture_walk.trc");
  EXPECT_EQ(raj.size(), 41u);
  EXPECT_EQ(chooseMarkerSet(trialWithLabels(raj)).name, "OpenSimRajagopal");
  const auto rajStatic =
      trcLabels(std::string(EXO_SHARED_DATA) + "/opensim-rajagopal/static_walk_1.trc");
  const Trial st = trialWithLabels(rajStatic);
  EXPECT_EQ(chooseMarkerSet(st).name, "OpenSimRajagopal");
  EXPECT_TRUE(resolveMarkers(st, builtinMarkerSet("OpenSimRajagopal")).find("RKNM"));
  EXPECT_TRUE(resolveMarkers(st, builtinMarkerSet("OpenSimRajagopal")).find("LMED"));
  // Plug-in Gait labels of BMClab Gait.c3d (POINT:LABELS), one with a Vicon subject prefix.
  const std::vector<std::string> pig = {"RSHO", "ROFF", "RELB", "RWRI",       "LSHO", "LELB",
                                        "LWRI", "RASI", "LASI", "VSAC",       "RTHI", "RKNE",
                                        "RSHA", "RANK", "RHEE", "RTOE",       "LTHI", "LKNE",
                                        "LSHA", "LANK", "LHEE", "Sub01:LTOE", "C7",   "IJ"};
  const Trial pt = trialWithLabels(pig);
  EXPECT_EQ(chooseMarkerSet(pt).name, "PlugInGait");
  EXPECT_TRUE(missingLandmarks(pt, builtinMarkerSet("PlugInGait")).empty());
  EXPECT_GT(markerSetCoverage(pt, builtinMarkerSet("PlugInGait")),
            markerSetCoverage(pt, builtinMarkerSet("WBDS")));
}

TEST(MarkerSets, MissingLandmarksAreNamed) {
  const Trial t = trialWithLabels({"R.ASIS", "L.ASIS", "R.PSIS", "L.PSIS", "R.GTR", "R.Knee",
                                   "R.HF", "R.TT", "R.Ankle", "R.MT1", "R.MT5", "L.GTR", "L.Knee",
                                   "L.TT", "L.Ankle", "L.Heel", "L.MT1"});
  try {
    chooseMarkerSet(t);
    FAIL();
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("RHEE"), std::string::npos) << w;
    EXPECT_NE(w.find("LMT1+LMT5|LTOE"), std::string::npos) << w;
    EXPECT_NE(w.find("WBDS"), std::string::npos) << w;
    EXPECT_NE(w.find("labels.test"), std::string::npos) << w;
  }
  try {
    computeKinematics(t, builtinMarkerSet("PlugInGait"), subject());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("PlugInGait"), std::string::npos) << e.what();
  }
}

TEST(MarkerSets, UserJsonAndBadJson) {
  const std::string ok = R"({"name": "Mine", "landmarks": {"RASI": ["ASIS_R", "RASIS"],
                            "LASI": "ASIS_L"}})";
  const MarkerSet m = parseMarkerSet(ok, "mine.json");
  EXPECT_EQ(m.name, "Mine");
  EXPECT_EQ(m.landmarks.at("RASI").size(), 2u);
  const Trial t = trialWithLabels({"RASIS", "ASIS_L"});
  EXPECT_EQ(resolveMarkers(t, m).find("RASI")->label, "RASIS");
  EXPECT_THROW(parseMarkerSet("{\"name\": \"x\", \"landmarks\": {\"RASI\": 3}}", "a.json"),
               InputError);
  EXPECT_THROW(parseMarkerSet("{\"name\": \"x\", \"landmarks\": {\"NOPE\": \"a\"}}", "a.json"),
               InputError);
  EXPECT_THROW(parseMarkerSet("{\"landmarks\": {}}", "a.json"), InputError);
  try {
    parseMarkerSet("{\"name\": \"x\", ", "broken.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.json"), std::string::npos);
  }
  // Loading a built-in JSON from its path gives the same mapping.
  const MarkerSet fromFile =
      loadMarkerSet(std::string(EXO_SOURCE_DIR) + "/resources/markersets/wbds.json");
  EXPECT_EQ(fromFile.landmarks, builtinMarkerSet("WBDS").landmarks);
  EXPECT_THROW(loadMarkerSet("/nonexistent/x.json"), InputError);
  EXPECT_THROW(builtinMarkerSet("Nope"), InputError);
}
