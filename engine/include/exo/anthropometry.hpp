#pragma once
/// \file anthropometry.hpp
/// Body-segment parameters (METHOD.md section 5): segment masses, centres of mass and principal
/// moments of inertia of the pelvis and both legs, from the subject's mass, sex and segment
/// lengths.
///
/// Tables compiled into the engine (values copied from shared/data/bsp/, checked against those
/// files by tests/engine/test_anthropometry.cpp):
/// - de Leva P. (1996) "Adjustments to Zatsiorsky–Seluyanov's segment inertia parameters",
///   J Biomech 29(9):1223–1230 — by sex, the default. Sex::Unknown uses the mean of the female
///   and male values.
/// - Dempster W.T. (1955) as tabulated by Winter D.A. (2009) "Biomechanics and Motor Control of
///   Human Movement", 4th ed., Table 4.1 — one value for both sexes.
///
/// Principal inertia about the COM, in the segment frame (X anterior, Y proximal, Z right):
/// I_axis = m (ρ_axis L)². de Leva's "sagittal" radius is about the antero-posterior (X) axis,
/// "transverse" about the medio-lateral (Z) axis, "longitudinal" about Y. Dempster/Winter give one
/// radius about the COM: it is used for X and Z, and Y takes de Leva's longitudinal radius
/// (Winter has none; documented in docs/body.md).
/// Thread contract: pure functions of their arguments; safe from any thread.

#include "exo/kinematics.hpp"
#include "exo/trial.hpp"

#include <array>
#include <string>

namespace exo {

/// The segments the tables are looked up for.
enum class BspSegment { Pelvis = 0, Thigh, Shank, Foot };

/// One table row, all as fractions (0–1): of body mass, of segment length.
struct BspRow {
  double massFraction = 0;
  double comFromProximal = 0;  ///< COM distance from the proximal end point / segment length
  double rgX = 0;              ///< radius of gyration about the antero-posterior axis / length
  double rgY = 0;              ///< about the longitudinal axis / length
  double rgZ = 0;              ///< about the medio-lateral (flexion) axis / length
  const char* proximal = "";   ///< end point definitions as in the source table
  const char* distal = "";
};

/// Table row for a segment; `sex` matters only for de Leva (Unknown = mean of F and M).
BspRow bspRow(BspTable table, BspSegment segment, Sex sex);
/// Full citation of a table.
const char* bspCitation(BspTable table);
/// Short name: "de Leva 1996" / "Dempster/Winter".
const char* bspName(BspTable table);

/// Segment lengths as fractions of height (Winter 2009, Fig. 4.1; METHOD.md section 5;
/// Paper I Table 1): thigh 0.245 H, shank 0.246 H, foot 0.152 H.
inline constexpr double kThighPerHeight = 0.245;
inline constexpr double kShankPerHeight = 0.246;
inline constexpr double kFootPerHeight = 0.152;
/// Pelvis width (inter-ASIS, marker to marker) and depth (mid-ASIS to mid-PSIS) per height,
/// used when there are no pelvis markers (angle-driven skeleton). Mean of the ten WBDS older
/// adults' raw trials (0.1621 H and 0.1159 H, marker to marker; test_body_wbds.cpp).
inline constexpr double kPelvisWidthPerHeight = 0.162;
inline constexpr double kPelvisDepthPerHeight = 0.116;
/// Pelvis segment length for its inertia (de Leva's MIDA–MIDH "pelvis/lower trunk"): mean
/// segment length in de Leva Table 1, 145.7 mm of 1741 mm stature (M), 181.5 of 1735 (F).
double pelvisLengthPerHeight(Sex sex);
/// Default heel and toe (mid metatarsal heads) positions in the foot frame (origin at the ankle
/// joint centre, X along heel→toe), as fractions of the foot length L: heel at (−0.2 L, −0.12 L),
/// toe at (0.8 L, −0.12 L) — a project assumption for an average adult foot (ankle height
/// 0.039 H ≈ 0.26 L above the floor, heel/MT markers ~3 cm above the floor).
Vec3 defaultHeelInFoot(double footLength);
Vec3 defaultToeInFoot(double footLength);

/// Lengths and geometry a BodyModel is built from. Index [side] = static_cast<int>(Side).
struct SegmentLengths {
  std::array<double, 2> thigh{};  ///< m, HJC–KJC
  std::array<double, 2> shank{};  ///< m, KJC–AJC
  std::array<double, 2> foot{};   ///< m, length the foot table refers to (heel–toe tip)
  std::array<Vec3, 2> heel{Vec3::Zero(), Vec3::Zero()};  ///< heel in the foot frame (m)
  std::array<Vec3, 2> toe{Vec3::Zero(), Vec3::Zero()};   ///< toe in the foot frame (m)
  double pelvisWidth = 0;                                ///< m, inter-ASIS
  double pelvisDepth = 0;                                ///< m, mid-ASIS to mid-PSIS
  double pelvisLength = 0;  ///< m, the length the pelvis table row refers to
  std::string source;       ///< "height" or "trial <name>"
};

/// Lengths from height alone (Paper I Table 1 case). Throws InputError if height is not a
/// positive finite number (a plausible range 0.5–2.5 m is enforced).
SegmentLengths segmentLengthsFromHeight(double height, Sex sex = Sex::Unknown);
/// Lengths measured on a marker-driven Kinematics (means over the trial); the foot length for
/// the table comes from height (0.152 H: the markers stop at the metatarsal heads, the tables
/// measure to the toe tip) and the heel/toe geometry from the markers.
SegmentLengths segmentLengthsFromKinematics(const Kinematics& kin, const SubjectInfo& subject);

/// The anthropometric model: mass, COM (segment frame) and principal inertia per segment.
/// Throws InputError if the subject's mass is not positive finite or a length is not positive.
BodyModel buildBodyModel(const SubjectInfo& subject, const SegmentLengths& lengths,
                         BspTable table = BspTable::DeLeva);

}  // namespace exo
