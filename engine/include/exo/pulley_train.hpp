#pragma once
/// \file pulley_train.hpp
/// Manufacturable pulleys of a PulleyDesign (METHOD.md section 10): for every motor pulley the
/// drum, its cable groove, flanges, width from the cable turns it stores, the bore, and the
/// stack of pulleys along each motor shaft; plus a watertight triangle mesh of each pulley.
///
/// Geometry (all lengths in m; docs/export.md has the drawing):
/// - Pitch radius r_p = |r_jk| (the radius at the cable centre, the radius of eq 6).
/// - Groove (U): the cable of diameter d winds side by side in a channel between two flanges.
///   Channel bottom (drum) radius r_root = r_p − d/2; groove depth (root → flange rim) =
///   grooveDepthFactor·d (default 1.5 d); pitch between turns p = pitchFactor·d (default 1.1 d).
///   The flanks of the channel open by `flankAngle` (default 15°) towards the rim, so the groove
///   is a "U" with slightly tapered sides that guide the cable in.
/// - Turns stored n_t = ceil(turns + extraTurns) (at least 1): the cable turns the pulley moves
///   over the cycle (Pulley::turns) plus the dead turns kept wound for friction (default 1).
///   Channel width at the bottom b = n_t·p; channel width at the rim b + 2·depth·tan(flankAngle).
/// - Flange: radius r_o = r_root + depth (the outer radius), axial thickness `flangeThickness`
///   (default 1.5 mm). Total width W = b + 2·depth·tan(flankAngle) + 2·flangeThickness.
/// - Bore: radius = boreDiameter/2 (default 6 mm shaft). Throws InputError if the drum would be
///   thinner than `minWall` around the bore.
/// Thread contract: free functions over values.

#include "exo/pulley.hpp"

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace exo {

/// What a manufacturer needs besides the radii.
struct PulleyGeometryOptions {
  double cableDiameter = 0.0015;    ///< m, d (Paper III: 1.5 mm stainless steel)
  double pitchFactor = 1.1;         ///< pitch between turns / d, ≥ 1
  double grooveDepthFactor = 1.5;   ///< groove depth / d, > 0.5 (the cable must sit below the rim)
  double flankAngle = 15;           ///< degrees, [0, 45)
  double flangeThickness = 0.0015;  ///< m, > 0
  double boreDiameter = 0.006;      ///< m, > 0 (motor/gearhead output shaft)
  double minWall = 0.001;           ///< m, smallest drum wall around the bore
  double extraTurns = 1;            ///< dead turns kept on the drum, ≥ 0
  double spacer = 0.001;            ///< m, axial gap between neighbouring pulleys on a shaft
  int segments = 96;                ///< facets of the revolution, multiple of 4, ≥ 8
};

/// One manufacturable pulley.
struct PulleyGeometry {
  int dof = 0, motor = 0, joint = -1, side = -1;
  std::string name;              ///< e.g. "hip_R_m1"
  double pitchRadius = 0;        ///< m, |r_jk|
  int direction = 0;             ///< winding direction, sign of r_jk
  double rootRadius = 0;         ///< m, drum (groove bottom)
  double outerRadius = 0;        ///< m, flange rim
  double grooveDepth = 0;        ///< m
  double grooveWidthBottom = 0;  ///< m
  double grooveWidthTop = 0;     ///< m
  double pitch = 0;              ///< m between turns
  int storedTurns = 0;           ///< turns the groove holds
  double storedCable = 0;        ///< m of cable the groove holds (2π r_p n_t)
  double width = 0;              ///< m, axial, flange to flange
  double flangeThickness = 0;    ///< m
  double boreRadius = 0;         ///< m
  double axialPosition = 0;      ///< m, shaft-side face along its motor shaft (shaft layout)
};

/// Pulleys of one motor shaft, in stacking order (DOF order), with the total stack length.
struct ShaftLayout {
  int motor = 0;
  std::vector<int> pulleys;  ///< indices into PulleyTrain::pulleys
  double length = 0;         ///< m, first face to last face
};

struct PulleyTrain {
  PulleyGeometryOptions options;
  /// Same order as PulleyDesign::pulleys; zero radii and radii too small for the bore are
  /// skipped with a warning.
  std::vector<PulleyGeometry> pulleys;
  std::vector<ShaftLayout> shafts;  ///< one per motor
  std::vector<std::string> warnings;
};

/// Throws InputError naming the option for an invalid value, or naming the pulley whose groove
/// would cut into the bore wall.
void validatePulleyGeometryOptions(const PulleyGeometryOptions& o);
PulleyGeometry pulleyGeometry(const Pulley& p, const PulleyGeometryOptions& o);
PulleyTrain pulleyTrain(const PulleyDesign& design, const PulleyGeometryOptions& o);

/// "hip_R_m1": joint name, leg letter, 1-based motor (DOF name with spaces → '_' otherwise).
std::string pulleyFileStem(const Pulley& p);

/// Indexed triangle mesh, counter-clockwise triangles seen from outside (outward normals).
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;  ///< m
  std::vector<std::array<int, 3>> triangles;
};

/// The closed (r, z) profile of a pulley's cross-section, counter-clockwise in the (r, z) plane,
/// z along the shaft from 0 to width, r ≥ boreRadius.
std::vector<Eigen::Vector2d> pulleyProfile(const PulleyGeometry& g);
/// The pulley as a watertight solid of revolution about Z (the shaft), `segments` facets.
TriangleMesh pulleyMesh(const PulleyGeometry& g, int segments = 96);
/// Signed volume (m³, > 0 when the normals point outward) of a closed mesh.
double meshVolume(const TriangleMesh& m);

}  // namespace exo
