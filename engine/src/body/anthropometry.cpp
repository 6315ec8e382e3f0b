#include "exo/anthropometry.hpp"

#include "exo/error.hpp"

#include <cmath>
#include <sstream>

namespace exo {
namespace {

// de Leva (1996) Table 4, copied from shared/data/bsp/BSP_ZdeLeva.txt (percent). Columns:
// mass F, mass M, CM F, CM M, r_sag F, r_sag M, r_trans F, r_trans M, r_long F, r_long M.
struct DeLevaRow {
  double mass[2], cm[2], sag[2], trans[2], lon[2];
  const char* prox;
  const char* dist;
};
constexpr DeLevaRow kDeLeva[4] = {
    // Pelvis (MIDA–MIDH)
    {{12.47, 11.17}, {50, 50}, {43.3, 61.5}, {40.2, 55.1}, {44.4, 58.7}, "MIDA", "MIDH"},
    // Thigh (HJC–KJC)
    {{14.78, 14.16}, {36.12, 40.95}, {36.9, 32.9}, {36.4, 32.9}, {16.2, 14.9}, "HJC", "KJC"},
    // Shank (KJC–AJC)
    {{4.81, 4.33}, {43.52, 43.95}, {26.7, 25.1}, {26.3, 24.6}, {9.2, 10.2}, "KJC", "AJC"},
    // Foot (HEEL–TTIP)
    {{1.29, 1.37}, {40.14, 44.15}, {29.9, 25.7}, {27.9, 24.5}, {13.9, 12.4}, "HEEL", "TTIP"},
};

// Dempster via Winter (2009) Table 4.1, copied from shared/data/bsp/BSP_DempsterWinter.txt
// (fractions): mass, CM from proximal, Rg about the CM.
struct WinterRow {
  double mass, cm, rg;
  const char* prox;
  const char* dist;
};
constexpr WinterRow kWinter[4] = {
    {0.142, 0.105, NAN, "L4L5", "GTR"},     // Pelvis: Winter gives no radius of gyration
    {0.100, 0.433, 0.323, "GTR", "KJC"},    // Thigh
    {0.0465, 0.433, 0.302, "KJC", "MMAL"},  // Leg (shank)
    {0.0145, 0.50, 0.475, "LMAL", "MT2"},   // Foot
};

double bySex(const double v[2], Sex sex) {
  switch (sex) {
    case Sex::Female:
      return v[0];
    case Sex::Male:
      return v[1];
    case Sex::Unknown:
      break;
  }
  return 0.5 * (v[0] + v[1]);
}

void requirePositive(double v, const std::string& what, const std::string& where) {
  if (!std::isfinite(v) || v <= 0) {
    std::ostringstream os;
    os << what << " must be a positive number (got " << v << ")";
    throw InputError({where, -1, -1, -1, what}, os.str());
  }
}

}  // namespace

BspRow bspRow(BspTable table, BspSegment segment, Sex sex) {
  const int i = static_cast<int>(segment);
  const DeLevaRow& d = kDeLeva[i];
  BspRow r;
  if (table == BspTable::DeLeva) {
    r.massFraction = bySex(d.mass, sex) / 100.0;
    r.comFromProximal = bySex(d.cm, sex) / 100.0;
    r.rgX = bySex(d.sag, sex) / 100.0;
    r.rgZ = bySex(d.trans, sex) / 100.0;
    r.rgY = bySex(d.lon, sex) / 100.0;
    r.proximal = d.prox;
    r.distal = d.dist;
    return r;
  }
  const WinterRow& w = kWinter[i];
  r.massFraction = w.mass;
  r.comFromProximal = w.cm;
  r.proximal = w.prox;
  r.distal = w.dist;
  if (std::isnan(w.rg)) {
    // Winter has no pelvis radii: use de Leva's (documented).
    r.rgX = bySex(d.sag, sex) / 100.0;
    r.rgZ = bySex(d.trans, sex) / 100.0;
  } else {
    r.rgX = r.rgZ = w.rg;
  }
  r.rgY = bySex(d.lon, sex) / 100.0;  // Winter has no longitudinal radius: de Leva's
  return r;
}

const char* bspCitation(BspTable table) {
  return table == BspTable::DeLeva
             ? "de Leva P. (1996) Adjustments to Zatsiorsky-Seluyanov's segment inertia "
               "parameters. J Biomech 29(9):1223-1230"
             : "Dempster W.T. (1955), tabulated in Winter D.A. (2009) Biomechanics and Motor "
               "Control of Human Movement, 4th ed., Table 4.1";
}

const char* bspName(BspTable table) {
  return table == BspTable::DeLeva ? "de Leva 1996" : "Dempster/Winter";
}

double pelvisLengthPerHeight(Sex sex) {
  const double f = 181.5 / 1735.0, m = 145.7 / 1741.0;
  switch (sex) {
    case Sex::Female:
      return f;
    case Sex::Male:
      return m;
    case Sex::Unknown:
      break;
  }
  return 0.5 * (f + m);
}

Vec3 defaultHeelInFoot(double footLength) {
  return {-0.2 * footLength, -0.12 * footLength, 0};
}
Vec3 defaultToeInFoot(double footLength) {
  return {0.8 * footLength, -0.12 * footLength, 0};
}

SegmentLengths segmentLengthsFromHeight(double height, Sex sex) {
  requirePositive(height, "height", "subject");
  if (height < 0.5 || height > 2.5) {
    std::ostringstream os;
    os << "height " << height << " m is outside 0.5-2.5 m (is it in cm or mm?)";
    throw InputError({"subject", -1, -1, -1, "height"}, os.str());
  }
  SegmentLengths L;
  for (int s = 0; s < 2; ++s) {
    L.thigh[s] = kThighPerHeight * height;
    L.shank[s] = kShankPerHeight * height;
    L.foot[s] = kFootPerHeight * height;
    L.heel[s] = defaultHeelInFoot(L.foot[s]);
    L.toe[s] = defaultToeInFoot(L.foot[s]);
  }
  L.pelvisWidth = kPelvisWidthPerHeight * height;
  L.pelvisDepth = kPelvisDepthPerHeight * height;
  L.pelvisLength = pelvisLengthPerHeight(sex) * height;
  L.source = "height";
  return L;
}

SegmentLengths segmentLengthsFromKinematics(const Kinematics& kin, const SubjectInfo& subject) {
  SegmentLengths L = segmentLengthsFromHeight(subject.height, subject.sex);
  for (int s = 0; s < 2; ++s) {
    const Side side = static_cast<Side>(s);
    L.thigh[s] = kin.segment(legSegment(side, LegSegment::Thigh)).length;
    L.shank[s] = kin.segment(legSegment(side, LegSegment::Shank)).length;
    requirePositive(L.thigh[s], std::string(sideName(side)) + " thigh length", kin.description);
    requirePositive(L.shank[s], std::string(sideName(side)) + " shank length", kin.description);
    // Heel and toe in the foot frame, mean over the frames.
    const SegmentTrack& foot = kin.segment(legSegment(side, LegSegment::Foot));
    const LegLandmarks& leg = kin.leg(side);
    Vec3 h = Vec3::Zero(), t = Vec3::Zero();
    int n = 0;
    for (std::size_t f = 0; f < foot.R.size(); ++f) {
      const Vec3 o = foot.origin.row(static_cast<Eigen::Index>(f)).transpose();
      const Vec3 hh =
          foot.R[f].transpose() * (leg.heel.row(static_cast<Eigen::Index>(f)).transpose() - o);
      const Vec3 tt =
          foot.R[f].transpose() * (leg.toe.row(static_cast<Eigen::Index>(f)).transpose() - o);
      if (!hh.allFinite() || !tt.allFinite()) continue;
      h += hh;
      t += tt;
      ++n;
    }
    if (n > 0) {
      L.heel[s] = h / n;
      L.toe[s] = t / n;
    }
  }
  if (kin.pelvisWidth > 0) L.pelvisWidth = kin.pelvisWidth;
  if (kin.pelvisDepth > 0) L.pelvisDepth = kin.pelvisDepth;
  L.source = "trial " + kin.description;
  return L;
}

BodyModel buildBodyModel(const SubjectInfo& subject, const SegmentLengths& L, BspTable table) {
  requirePositive(subject.mass, "mass", subject.id.empty() ? "subject" : subject.id);
  BodyModel model;
  model.subject = subject;
  model.table = table;
  auto fill = [&](SegmentInertia& seg, BspSegment which, double length, const Vec3& com) {
    const BspRow r = bspRow(table, which, subject.sex);
    seg.mass = r.massFraction * subject.mass;
    seg.length = length;
    seg.com = com;
    const double kx = r.rgX * length, ky = r.rgY * length, kz = r.rgZ * length;
    seg.inertia =
        Eigen::Vector3d(seg.mass * kx * kx, seg.mass * ky * ky, seg.mass * kz * kz).asDiagonal();
  };
  const std::string who = subject.id.empty() ? "subject" : subject.id;
  requirePositive(L.pelvisWidth, "pelvis width", who);
  requirePositive(L.pelvisDepth, "pelvis depth", who);
  requirePositive(L.pelvisLength, "pelvis length", who);
  // Pelvis COM: half-way between mid-ASIS (the origin) and the mid-point of the hip joint
  // centres predicted by Harrington et al. (2007) — the middle of the MIDA–MIDH segment.
  {
    const double pw = L.pelvisWidth * 1000, pd = L.pelvisDepth * 1000;
    const Vec3 midHjc(-0.24 * pd - 9.9, -0.30 * pw - 10.9, 0);
    fill(model.segments[static_cast<int>(SegmentId::Pelvis)], BspSegment::Pelvis, L.pelvisLength,
         0.5e-3 * midHjc);
  }
  for (int s = 0; s < 2; ++s) {
    const Side side = static_cast<Side>(s);
    const std::string sn = sideName(side);
    requirePositive(L.thigh[s], sn + " thigh length", who);
    requirePositive(L.shank[s], sn + " shank length", who);
    requirePositive(L.foot[s], sn + " foot length", who);
    const BspRow th = bspRow(table, BspSegment::Thigh, subject.sex);
    const BspRow sh = bspRow(table, BspSegment::Shank, subject.sex);
    const BspRow ft = bspRow(table, BspSegment::Foot, subject.sex);
    fill(model.segments[static_cast<int>(legSegment(side, LegSegment::Thigh))], BspSegment::Thigh,
         L.thigh[s], Vec3(0, -th.comFromProximal * L.thigh[s], 0));
    fill(model.segments[static_cast<int>(legSegment(side, LegSegment::Shank))], BspSegment::Shank,
         L.shank[s], Vec3(0, -sh.comFromProximal * L.shank[s], 0));
    // Foot: de Leva measures from the heel towards the toe tip; Dempster from the lateral
    // malleolus (≈ the ankle centre, the foot origin) to the second metatarsal head (≈ toe).
    Vec3 com;
    if (table == BspTable::DeLeva) {
      Vec3 dir = L.toe[s] - L.heel[s];
      if (dir.norm() < 1e-9) dir = Vec3::UnitX();
      com = L.heel[s] + ft.comFromProximal * L.foot[s] * dir.normalized();
    } else {
      com = ft.comFromProximal * L.toe[s];
    }
    fill(model.segments[static_cast<int>(legSegment(side, LegSegment::Foot))], BspSegment::Foot,
         L.foot[s], com);
  }
  return model;
}

}  // namespace exo
