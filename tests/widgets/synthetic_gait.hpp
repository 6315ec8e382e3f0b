#pragma once
// Test-only synthetic walking pattern: builds exo::Kinematics from prescribed sagittal joint
// angles (hip, knee, ankle of both legs, left leg half a cycle later) on a pelvis that moves
// forward at constant speed. Used to drive the GUI in tests independently of the engine.
// Conventions as kinematics.hpp: segment X anterior, Y proximal, Z right; flexion about +Z.
#include "exo/kinematics.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace exo::guitest {

struct SyntheticGait {
  double rate = 100;        // Hz
  double strideTime = 1.1;  // s
  double speed = 1.2;       // m/s
  int strides = 2;
  double thigh = 0.42, shank = 0.41, foot = 0.25, pelvisWidth = 0.25, legSpread = 0.09;
};

/// Sagittal angles in rad at cycle phase p in [0, 1): hip flexion, knee flexion, ankle
/// dorsiflexion.
inline Eigen::Vector3d syntheticAngles(double p) {
  const double d = std::numbers::pi / 180;
  auto g = [](double x, double c, double w) {
    double dx = std::remainder(x - c, 1.0);
    return std::exp(-(dx / w) * (dx / w));
  };
  const double hip = (10 + 22 * std::cos(2 * std::numbers::pi * (p - 0.02))) * d;
  const double knee = (4 + 14 * g(p, 0.15, 0.07) + 58 * g(p, 0.72, 0.11)) * d;
  const double ankle = (2 + 8 * g(p, 0.45, 0.12) - 18 * g(p, 0.63, 0.06)) * d;
  return {hip, knee, ankle};
}

inline Kinematics makeSyntheticKinematics(const SyntheticGait& s = {}) {
  Kinematics k;
  k.source = KinematicSource::AngleDriven;
  k.description = "synthetic walking pattern (tests)";
  k.rate = s.rate;
  k.frameCount = static_cast<int>(std::lround(s.strides * s.strideTime * s.rate)) + 1;
  const int n = k.frameCount;
  for (auto& seg : k.segments) {
    seg.R.assign(n, Eigen::Matrix3d::Identity());
    seg.origin = Track::Zero(n, 3);
  }
  for (auto& leg : k.legs) {
    for (Track* t : {&leg.hip, &leg.knee, &leg.ankle, &leg.heel, &leg.toe}) *t = Track::Zero(n, 3);
  }
  k.pelvisWidth = s.pelvisWidth;
  k.pelvisDepth = 0.16;
  auto rotZ = [](double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); };
  for (int f = 0; f < n; ++f) {
    const double t = f / s.rate;
    const double phase = std::fmod(t / s.strideTime, 1.0);
    const Vec3 pelvis(s.speed * t, 0.95 + 0.02 * std::cos(4 * std::numbers::pi * phase), 0);
    const Eigen::Matrix3d Rp = rotZ(0.08);  // slight anterior tilt
    k.segments[0].R[f] = Rp;
    k.segments[0].origin.row(f) = pelvis.transpose();
    for (int side = 0; side < 2; ++side) {
      const double p = std::fmod(phase + (side == 1 ? 0.5 : 0.0), 1.0);
      const Eigen::Vector3d a = syntheticAngles(p);
      const double zs = side == 0 ? 1 : -1;
      const Vec3 hip = pelvis + Rp * Vec3(-0.03, -0.08, zs * s.legSpread);
      const Eigen::Matrix3d Rt = rotZ(a[0]);
      const Eigen::Matrix3d Rs = rotZ(a[0] - a[1]);
      const Eigen::Matrix3d Rf = rotZ(a[0] - a[1] + a[2]);
      const Vec3 knee = hip + Rt * Vec3(0, -s.thigh, 0);
      const Vec3 ankle = knee + Rs * Vec3(0, -s.shank, 0);
      const int base = side == 0 ? 1 : 4;
      k.segments[base].R[f] = Rt;
      k.segments[base].origin.row(f) = hip.transpose();
      k.segments[base + 1].R[f] = Rs;
      k.segments[base + 1].origin.row(f) = knee.transpose();
      k.segments[base + 2].R[f] = Rf;
      k.segments[base + 2].origin.row(f) = ankle.transpose();
      auto& leg = k.legs[side];
      leg.hip.row(f) = hip.transpose();
      leg.knee.row(f) = knee.transpose();
      leg.ankle.row(f) = ankle.transpose();
      leg.heel.row(f) = (ankle + Rf * Vec3(-0.05, -0.06, 0)).transpose();
      leg.toe.row(f) = (ankle + Rf * Vec3(s.foot - 0.05, -0.06, 0)).transpose();
      for (int j = 0; j < 3; ++j) {
        k.jointAngles[side][j] = Track::Zero(n, 3);
      }
    }
  }
  for (int side = 0; side < 2; ++side) {
    for (int f = 0; f < n; ++f) {
      const double p = std::fmod(f / s.rate / s.strideTime + (side == 1 ? 0.5 : 0.0), 1.0);
      const Eigen::Vector3d a = syntheticAngles(p);
      for (int j = 0; j < 3; ++j) k.jointAngles[side][j](f, 0) = a[j];
    }
  }
  k.segments[0].length = s.pelvisWidth;
  for (int base : {1, 4}) {
    k.segments[base].length = s.thigh;
    k.segments[base + 1].length = s.shank;
    k.segments[base + 2].length = s.foot;
  }
  return k;
}

}  // namespace exo::guitest
