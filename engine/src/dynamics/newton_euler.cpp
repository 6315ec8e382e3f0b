// The Newton–Euler chain recursion (Paper II eqs 1–8) and the planar model of Paper I.
#include "exo/dynamics.hpp"

#include <stdexcept>

namespace exo {

void solveChain(std::span<const ChainSegment> model, std::span<const SegmentState> state,
                const ExternalWrench& ext, std::span<JointLoad> out) {
  if (model.size() != state.size() || model.size() != out.size())
    throw std::invalid_argument("solveChain: model, state and output sizes differ");
  // Distal load on the current segment: force Fd applied at point D, pure moment Md.
  Vec3 Fd = ext.force;
  Vec3 D = ext.cop;
  Vec3 Md = ext.freeMoment;
  for (std::size_t j = 0; j < model.size(); ++j) {
    const ChainSegment& m = model[j];
    const SegmentState& s = state[j];
    const Eigen::Matrix3d I = s.R * m.inertia * s.R.transpose();
    // Newton: F_p + F_d + m g = m a
    const Vec3 Fp = m.mass * (s.comAcc - kGravity) - Fd;
    // Euler about the COM: M_p + M_d + r_cP × F_p + r_cD × F_d = I α + ω × (I ω)
    const Vec3 Iw = I * s.omega;
    const Vec3 Mp = I * s.alpha + s.omega.cross(Iw) - (s.proximal - s.com).cross(Fp) -
                    (D - s.com).cross(Fd) - Md;
    out[j].force = Fp;
    out[j].moment = Mp;
    // Action–reaction: the distal segment pushes back on the next one at this joint.
    Fd = -Fp;
    Md = -Mp;
    D = s.proximal;
  }
}

namespace {
double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}
}  // namespace

std::array<PlanarLoad, 3> solvePlanarPaperI(const std::array<PlanarSegment, 3>& model,
                                            const std::array<PlanarState, 3>& st,
                                            const Eigen::Vector2d& grf, const Eigen::Vector2d& cop,
                                            double tz) {
  const Eigen::Vector2d g(0.0, -9.81);
  std::array<PlanarLoad, 3> r;
  // Segment 1, foot (Paper I eqs 4–5): F_a = m1 (a1 − g) − F_r;
  // n_a = I1 θ̈1 − r_ga,P × F_r − r_ga,A × F_a (− free moment).
  const Eigen::Vector2d Fa = model[0].mass * (st[0].comAcc - g) - grf;
  const double na = model[0].Iz * st[0].thetaDdot - cross2(cop - st[0].com, grf) -
                    cross2(st[0].proximal - st[0].com, Fa) - tz;
  // Segment 2, shank (eqs 6–7): F_k = m2 (a2 − g) + F_a;
  // n_k = I2 θ̈2 − r_gk,k × F_k + r_gk,A × F_a + n_a.
  const Eigen::Vector2d Fk = model[1].mass * (st[1].comAcc - g) + Fa;
  const double nk = model[1].Iz * st[1].thetaDdot - cross2(st[1].proximal - st[1].com, Fk) +
                    cross2(st[0].proximal - st[1].com, Fa) + na;
  // Segment 3, thigh (eqs 8–9): F_h = m3 (a3 − g) + F_k;
  // n_h = I3 θ̈3 − r_gh,h × F_h + r_gh,k × F_k + n_k.
  const Eigen::Vector2d Fh = model[2].mass * (st[2].comAcc - g) + Fk;
  const double nh = model[2].Iz * st[2].thetaDdot - cross2(st[2].proximal - st[2].com, Fh) +
                    cross2(st[1].proximal - st[2].com, Fk) + nk;
  r[0] = {Fa, na};
  r[1] = {Fk, nk};
  r[2] = {Fh, nh};
  return r;
}

}  // namespace exo
