#pragma once
/// \file angles.hpp
/// Rotation sequences and the clinical joint-angle convention (METHOD.md section 1).
///
/// Segment frames: X anterior, Y proximal, Z to the subject's right, for both legs.
/// Joint rotation R_rel = R_proximalᵀ R_distal (distal axes in proximal coordinates), decomposed
/// as Z-X-Y Cardan angles R_rel = Rz(a) Rx(b) Ry(c) (Grood & Suntay 1983; Wu et al. 2002, ISB):
/// a about the proximal Z (flexion axis), b about the floating axis, c about the distal Y.
/// Clinical angles (flexion, adduction, internal rotation), in rad, with the WBDS `ang` signs:
///   hip   flexion = +a, knee flexion = −a, ankle dorsiflexion = +a;
///   adduction (ankle: inversion) = +b right, −b left; internal rotation = +c right, −c left.
/// Segment orientation in the lab: Z-Y-X Euler angles R = Rz(a) Ry(b) Rx(c) (thesis convention).
/// Sagittal elevation: angle of the segment's Y axis from the lab vertical in the lab X-Y plane,
/// positive when the axis leans backwards (distal end ahead, e.g. thigh at heel strike).
/// Thread contract: pure functions.

#include "exo/kinematics.hpp"

#include <Eigen/Core>

namespace exo {

/// (a, b, c) with R = Rz(a) Rx(b) Ry(c); b in [−π/2, π/2].
Vec3 cardanZXY(const Eigen::Matrix3d& R);
Eigen::Matrix3d fromCardanZXY(const Vec3& abc);
/// (a, b, c) with R = Rz(a) Ry(b) Rx(c); b in [−π/2, π/2].
Vec3 eulerZYX(const Eigen::Matrix3d& R);
Eigen::Matrix3d fromEulerZYX(const Vec3& abc);

/// Clinical (flexion, adduction, internal rotation) of `joint` on `side` from the proximal and
/// distal segment rotation matrices (columns = axes in the lab).
Vec3 clinicalJointAngles(const Eigen::Matrix3d& Rproximal, const Eigen::Matrix3d& Rdistal,
                         Joint joint, Side side);
/// The relative rotation R_proximalᵀ R_distal that has the given clinical angles (inverse of
/// clinicalJointAngles).
Eigen::Matrix3d relativeRotationFromClinical(const Vec3& clinical, Joint joint, Side side);
/// Sagittal elevation angle of a segment (rad), see above.
double sagittalElevation(const Eigen::Matrix3d& R);

}  // namespace exo
