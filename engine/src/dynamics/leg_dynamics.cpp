// Leg inverse dynamics over a whole trial: derivatives of the segment kinematics, the plate
// wrench, and the chain recursion frame by frame.
#include "exo/dynamics.hpp"
#include "exo/error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace exo {

namespace {

/// First derivative of each column: central differences, second-order one-sided at the ends.
Track differentiate(const Track& x, double rate) {
  const Eigen::Index n = x.rows();
  Track d(n, 3);
  if (n < 3) {
    d.setZero();
    return d;
  }
  const double h = 1.0 / rate;
  for (Eigen::Index i = 1; i + 1 < n; ++i) d.row(i) = (x.row(i + 1) - x.row(i - 1)) / (2 * h);
  d.row(0) = (-3 * x.row(0) + 4 * x.row(1) - x.row(2)) / (2 * h);
  d.row(n - 1) = (3 * x.row(n - 1) - 4 * x.row(n - 2) + x.row(n - 3)) / (2 * h);
  return d;
}

/// Second derivative: central second difference, second-order one-sided at the ends.
Track differentiate2(const Track& x, double rate) {
  const Eigen::Index n = x.rows();
  Track d(n, 3);
  if (n < 4) {
    d.setZero();
    return d;
  }
  const double h2 = 1.0 / (rate * rate);
  for (Eigen::Index i = 1; i + 1 < n; ++i)
    d.row(i) = (x.row(i + 1) - 2 * x.row(i) + x.row(i - 1)) / h2;
  d.row(0) = (2 * x.row(0) - 5 * x.row(1) + 4 * x.row(2) - x.row(3)) / h2;
  d.row(n - 1) = (2 * x.row(n - 1) - 5 * x.row(n - 2) + 4 * x.row(n - 3) - x.row(n - 4)) / h2;
  return d;
}

Vec3 vee(const Eigen::Matrix3d& W) {
  // skew part of W: ω such that [ω]× = (W − Wᵀ)/2
  return Vec3(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) * 0.5;
}

}  // namespace

SegmentMotion segmentMotion(const SegmentTrack& seg, const SegmentInertia& inertia, double rate) {
  const Eigen::Index n = seg.origin.rows();
  if (static_cast<Eigen::Index>(seg.R.size()) != n)
    throw InputError({"kinematics", -1, -1, -1, "segment R"},
                     "rotation count " + std::to_string(seg.R.size()) +
                         " differs from origin count " + std::to_string(n));
  if (!(rate > 0))
    throw InputError({"kinematics", -1, -1, -1, "rate"}, "sampling rate must be > 0");
  SegmentMotion m;
  m.com.resize(n, 3);
  for (Eigen::Index i = 0; i < n; ++i)
    m.com.row(i) = (seg.origin.row(i).transpose() + seg.R[i] * inertia.com).transpose();
  m.comVel = differentiate(m.com, rate);
  m.comAcc = differentiate2(m.com, rate);
  m.omega.resize(n, 3);
  if (n >= 3) {
    const double h = 1.0 / rate;
    for (Eigen::Index i = 0; i < n; ++i) {
      Eigen::Matrix3d dR;
      if (i == 0)
        dR = (-3 * seg.R[0] + 4 * seg.R[1] - seg.R[2]) / (2 * h);
      else if (i == n - 1)
        dR = (3 * seg.R[n - 1] - 4 * seg.R[n - 2] + seg.R[n - 3]) / (2 * h);
      else {
        // interior: rotation vector of the relative rotation over ±h (exact for a constant
        // body angular velocity, unlike the matrix difference which shrinks it by sin(wh)/wh)
        const Eigen::AngleAxisd rel(seg.R[i - 1].transpose() * seg.R[i + 1]);
        m.omega.row(i) = (seg.R[i] * (rel.axis() * (rel.angle() / (2 * h)))).transpose();
        continue;
      }
      m.omega.row(i) = vee(dR * seg.R[i].transpose()).transpose();
    }
  } else {
    m.omega.setZero();
  }
  m.alpha = differentiate(m.omega, rate);
  return m;
}

LegLoads computeLegLoads(const Kinematics& kin, const BodyModel& body, Side side,
                         const FootLoadTrack& foot, const DynamicsOptions& options) {
  const int n = kin.frameCount;
  const std::string where = kin.description.empty() ? std::string("kinematics") : kin.description;
  if (foot.force.rows() != n || foot.cop.rows() != n || foot.freeMoment.rows() != n)
    throw InputError({where, -1, -1, -1, std::string(sideName(side)) + " foot load"},
                     "ground load has " + std::to_string(foot.force.rows()) +
                         " frames, kinematics " + std::to_string(n));
  if (n < 4)
    throw InputError({where, -1, -1, -1, "frames"},
                     "inverse dynamics needs at least 4 frames, got " + std::to_string(n));

  // Chain order distal → proximal: foot, shank, thigh; the proximal segment of the hip is the
  // pelvis.
  constexpr int kSeg = 3;
  std::array<SegmentId, kSeg> ids{};
  std::array<ChainSegment, kSeg> model{};
  std::array<SegmentMotion, kSeg> motion;
  for (int j = 0; j < kSeg; ++j) {
    ids[j] = legSegment(side, static_cast<LegSegment>(j));
    const SegmentInertia& in = body.segments[static_cast<int>(ids[j])];
    if (!(in.mass > 0))
      throw InputError({where, -1, -1, -1, segmentName(ids[j])},
                       "segment mass must be > 0 (body model not built?)");
    model[j] = {in.mass, in.com, in.inertia};
    const SegmentTrack& trk = kin.segment(ids[j]);
    if (trk.origin.rows() != n)
      throw InputError({where, -1, -1, -1, segmentName(ids[j])},
                       "segment track has " + std::to_string(trk.origin.rows()) +
                           " frames, expected " + std::to_string(n));
    motion[j] = segmentMotion(trk, in, kin.rate);
    if (!options.gyroscopic) motion[j].omega.setZero();  // α stays: it is differentiated above
  }
  const SegmentTrack& pelvis = kin.segment(SegmentId::Pelvis);
  const bool havePelvis = static_cast<int>(pelvis.R.size()) == n;

  LegLoads out;
  for (int k = 0; k < kJointCount; ++k) {
    out.force[k].resize(n, 3);
    out.moment[k].resize(n, 3);
    out.momentDistal[k].resize(n, 3);
    out.momentProximal[k].resize(n, 3);
    out.forceDistal[k].resize(n, 3);
  }
  // Chain index j ↔ joint: 0 ankle, 1 knee, 2 hip.
  constexpr std::array<Joint, kSeg> jointOf{Joint::Ankle, Joint::Knee, Joint::Hip};

  std::array<SegmentState, kSeg> state;
  std::array<JointLoad, kSeg> loads;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < kSeg; ++j) {
      const SegmentTrack& trk = kin.segment(ids[j]);
      SegmentState& s = state[j];
      s.R = trk.R[i];
      s.com = motion[j].com.row(i).transpose();
      s.comAcc = motion[j].comAcc.row(i).transpose();
      s.omega = motion[j].omega.row(i).transpose();
      s.alpha = motion[j].alpha.row(i).transpose();
      s.proximal = trk.origin.row(i).transpose();
    }
    ExternalWrench ext;
    if (foot.loaded.size() == n && foot.loaded(i)) {
      ext.force = foot.force.row(i).transpose();
      ext.cop = foot.cop.row(i).transpose();
      ext.freeMoment = foot.freeMoment.row(i).transpose();
    } else {
      ext.cop = state[0].com;  // no load: any point
    }
    solveChain(model, state, ext, loads);
    for (int j = 0; j < kSeg; ++j) {
      const int k = static_cast<int>(jointOf[j]);
      const Eigen::Matrix3d& Rd = state[j].R;
      out.force[k].row(i) = loads[j].force.transpose();
      out.moment[k].row(i) = loads[j].moment.transpose();
      out.momentDistal[k].row(i) = (Rd.transpose() * loads[j].moment).transpose();
      out.forceDistal[k].row(i) = (Rd.transpose() * loads[j].force).transpose();
      const Eigen::Matrix3d& Rp = j + 1 < kSeg ? state[j + 1].R : (havePelvis ? pelvis.R[i] : Rd);
      out.momentProximal[k].row(i) = (Rp.transpose() * loads[j].moment).transpose();
    }
  }
  return out;
}

const CycleCurves& StrideDynamics::moment(Joint j, MomentFrame f) const {
  const int k = static_cast<int>(j);
  switch (f) {
    case MomentFrame::Lab:
      return momentLab[k];
    case MomentFrame::Proximal:
      return momentProximal[k];
    case MomentFrame::Distal:
      break;
  }
  return momentDistal[k];
}

CycleCurves normalizeTrack(const Track& track, double startTime, double rate, double t0,
                           double t1) {
  const double last = startTime + (track.rows() - 1) / rate;
  const double tol = 1e-9;
  if (!(t1 > t0) || t0 < startTime - tol || t1 > last + tol)
    throw InputError({"cycle", -1, -1, -1, "stride"},
                     "interval " + std::to_string(t0) + "–" + std::to_string(t1) +
                         " s is outside the data (" + std::to_string(startTime) + "–" +
                         std::to_string(last) + " s) or empty");
  CycleCurves c(kCycleSamples, track.cols());
  for (int s = 0; s < kCycleSamples; ++s) {
    const double t = t0 + (t1 - t0) * s / (kCycleSamples - 1);
    double f = (t - startTime) * rate;
    f = std::clamp(f, 0.0, static_cast<double>(track.rows() - 1));
    const Eigen::Index i0 = std::min<Eigen::Index>(static_cast<Eigen::Index>(f), track.rows() - 2);
    const double w = f - i0;
    c.row(s) = (1 - w) * track.row(i0) + w * track.row(i0 + 1);
  }
  return c;
}

CurveStats curveStats(const std::vector<const CycleCurves*>& curves) {
  CurveStats s;
  s.n = static_cast<int>(curves.size());
  if (curves.empty()) return s;
  const Eigen::Index cols = curves.front()->cols();
  s.mean = CycleCurves::Zero(kCycleSamples, cols);
  s.sd = CycleCurves::Zero(kCycleSamples, cols);
  for (const CycleCurves* c : curves) s.mean += *c;
  s.mean /= static_cast<double>(s.n);
  if (s.n > 1) {
    for (const CycleCurves* c : curves) s.sd.array() += (*c - s.mean).array().square();
    s.sd = (s.sd / (s.n - 1)).array().sqrt();
  }
  return s;
}

Agreement agreement(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  Agreement g;
  if (a.size() != b.size() || a.size() < 2) return g;
  const Eigen::VectorXd da = a.array() - a.mean();
  const Eigen::VectorXd db = b.array() - b.mean();
  const double den = std::sqrt(da.squaredNorm() * db.squaredNorm());
  g.r = den > 0 ? da.dot(db) / den : 0.0;
  g.rms = std::sqrt((a - b).squaredNorm() / static_cast<double>(a.size()));
  return g;
}

}  // namespace exo
