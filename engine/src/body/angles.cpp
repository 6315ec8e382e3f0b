#include "exo/angles.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace exo {
namespace {

Eigen::Matrix3d rotX(double t) {
  return Eigen::AngleAxisd(t, Vec3::UnitX()).toRotationMatrix();
}
Eigen::Matrix3d rotY(double t) {
  return Eigen::AngleAxisd(t, Vec3::UnitY()).toRotationMatrix();
}
Eigen::Matrix3d rotZ(double t) {
  return Eigen::AngleAxisd(t, Vec3::UnitZ()).toRotationMatrix();
}

double clampedAsin(double v) {
  return std::asin(std::clamp(v, -1.0, 1.0));
}

// Signs mapping Cardan (a, b, c) to clinical angles.
Vec3 clinicalSigns(Joint joint, Side side) {
  const double s = side == Side::Right ? 1.0 : -1.0;
  const double f = joint == Joint::Knee ? -1.0 : 1.0;
  return {f, s, s};
}

}  // namespace

Vec3 cardanZXY(const Eigen::Matrix3d& R) {
  // R = Rz(a) Rx(b) Ry(c): R(2,1) = sin b, R(0,1) = −sin a cos b, R(1,1) = cos a cos b,
  // R(2,0) = −cos b sin c, R(2,2) = cos b cos c.
  const double b = clampedAsin(R(2, 1));
  const double a = std::atan2(-R(0, 1), R(1, 1));
  const double c = std::atan2(-R(2, 0), R(2, 2));
  return {a, b, c};
}

Eigen::Matrix3d fromCardanZXY(const Vec3& abc) {
  return rotZ(abc[0]) * rotX(abc[1]) * rotY(abc[2]);
}

Vec3 eulerZYX(const Eigen::Matrix3d& R) {
  // R = Rz(a) Ry(b) Rx(c): R(2,0) = −sin b, R(1,0) = sin a cos b, R(0,0) = cos a cos b,
  // R(2,1) = cos b sin c, R(2,2) = cos b cos c.
  const double b = -clampedAsin(R(2, 0));
  const double a = std::atan2(R(1, 0), R(0, 0));
  const double c = std::atan2(R(2, 1), R(2, 2));
  return {a, b, c};
}

Eigen::Matrix3d fromEulerZYX(const Vec3& abc) {
  return rotZ(abc[0]) * rotY(abc[1]) * rotX(abc[2]);
}

Vec3 clinicalJointAngles(const Eigen::Matrix3d& Rp, const Eigen::Matrix3d& Rd, Joint joint,
                         Side side) {
  return cardanZXY(Rp.transpose() * Rd).cwiseProduct(clinicalSigns(joint, side));
}

Eigen::Matrix3d relativeRotationFromClinical(const Vec3& clinical, Joint joint, Side side) {
  return fromCardanZXY(clinical.cwiseProduct(clinicalSigns(joint, side)));
}

double sagittalElevation(const Eigen::Matrix3d& R) {
  const Vec3 y = R.col(1);
  return std::atan2(-y.x(), y.y());
}

}  // namespace exo
