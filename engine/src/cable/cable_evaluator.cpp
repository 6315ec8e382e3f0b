// CableEvaluator: design → immutable population result, recomputing only changed subsystems.
#include "exo/cable.hpp"
#include "exo/error.hpp"

#include <cmath>

namespace exo {

const SubsystemResult* CableResult::find(Joint j, Side s) const {
  for (const auto& r : subsystems)
    if (r && r->subsystem.joint == j && r->subsystem.side == s) return r.get();
  return nullptr;
}

namespace {
Eigen::MatrixXd stacked(const CableResult& r, CurveSet SubsystemResult::*curve) {
  int cols = 0;
  for (const auto& s : r.subsystems) cols += s ? 1 : 0;
  const auto ns = static_cast<Eigen::Index>(r.subjectIds.size());
  Eigen::MatrixXd q(ns * kCycleSamples, cols);
  int k = 0;
  for (const auto& s : r.subsystems) {
    if (!s) continue;
    const CycleCurves& c = ((*s).*curve).perSubject;
    for (Eigen::Index j = 0; j < ns; ++j)
      q.block(j * kCycleSamples, k, kCycleSamples, 1) = c.col(j);
    ++k;
  }
  return q;
}
}  // namespace

Eigen::MatrixXd extensionMatrix(const CableResult& r) {
  return stacked(r, &SubsystemResult::extensionPerHeight);
}
Eigen::MatrixXd tensionMatrix(const CableResult& r) {
  return stacked(r, &SubsystemResult::tension);
}

CableEvaluator::CableEvaluator(std::shared_ptr<const CablePopulation> population)
    : population_(std::move(population)), ws_(makeCableWorkspace()) {
  if (!population_ || population_->subjects.empty()) {
    ErrorLocation w;
    w.field = "population";
    throw InputError(w, "a cable evaluation needs at least one subject");
  }
}

CableEvaluator::~CableEvaluator() = default;

namespace {

void initCurve(CurveSet& c, int n) {
  c.perSubject.resize(kCycleSamples, n);
}

void finishCurve(CurveSet& c) {
  using Col = Eigen::Array<double, kCycleSamples, 1>;
  const int n = static_cast<int>(c.perSubject.cols());
  const double* x = c.perSubject.data();  // column-major: one contiguous column per subject
  Col sum = Col::Zero();
  for (int s = 0; s < n; ++s) sum += Eigen::Map<const Col>(x + s * kCycleSamples);
  const Col mean = sum / n;
  Col ss = Col::Zero();
  for (int s = 0; s < n; ++s) ss += (Eigen::Map<const Col>(x + s * kCycleSamples) - mean).square();
  c.mean = mean.matrix();
  if (n > 1)
    c.sd = (ss / (n - 1)).sqrt().matrix();
  else
    c.sd.setZero();
}

/// A curve that is zero for every subject (a joint the cable does not cross).
void zeroCurve(CurveSet& c) {
  c.perSubject.setZero();
  c.mean.setZero();
  c.sd.setZero();
}

template <class Pred>
std::vector<PhaseInterval> runs(Pred pred) {
  std::vector<PhaseInterval> out;
  int start = -1;
  for (int i = 0; i <= kCycleSamples; ++i) {
    const bool on = i < kCycleSamples && pred(i);
    if (on && start < 0) start = i;
    if (!on && start >= 0) {
      out.push_back({static_cast<double>(start), static_cast<double>(i - 1)});
      start = -1;
    }
  }
  return out;
}

/// Second-order derivative over the cycle samples (central inside, one-sided at the ends).
void differentiate(const double* x, double dt, double* v) {
  const int n = kCycleSamples;
  for (int i = 1; i + 1 < n; ++i) v[i] = (x[i + 1] - x[i - 1]) / (2 * dt);
  v[0] = (-3 * x[0] + 4 * x[1] - x[2]) / (2 * dt);
  v[n - 1] = (3 * x[n - 1] - 4 * x[n - 2] + x[n - 3]) / (2 * dt);
}

}  // namespace

std::shared_ptr<const SubsystemResult> CableEvaluator::compute(const Design& d, int index) {
  const CableSubsystem& c = d.subsystems[static_cast<std::size_t>(index)];
  if (!c.enabled) return nullptr;
  const auto& subjects = population_->subjects;
  const int ns = static_cast<int>(subjects.size());
  auto r = std::make_shared<SubsystemResult>();
  r->index = index;
  r->subsystem = c;
  r->pointCount = c.pointCount();
  for (CurveSet* cs :
       {&r->length, &r->extension, &r->extensionPerHeight, &r->demand, &r->tension, &r->motorTorque,
        &r->reelSpeed, &r->motorSpeed, &r->power, &r->elongation, &r->motorPosition})
    initCurve(*cs, ns);
  for (auto& jm : r->momentArm)
    for (auto& a : jm) initCurve(a, ns);
  for (auto& jm : r->cableMoment)
    for (auto& a : jm) initCurve(a, ns);
  r->flags.resize(kCycleSamples, ns);
  r->summary.resize(static_cast<std::size_t>(ns));
  r->path.resize(static_cast<std::size_t>(ns) * kCycleSamples *
                 static_cast<std::size_t>(r->pointCount));

  const std::string field = "subsystems[" + std::to_string(index) + "] (" + c.name + ")";
  const Actuator& act = c.actuator;
  const double torquePerTension = act.pulleyRadius / (act.gearRatio * act.efficiency);
  const double speedPerReel = act.gearRatio / act.pulleyRadius;
  const int j = static_cast<int>(c.joint);
  const int ref = d.reference == ExtensionReference::OwnContact ? kReferenceSample : 0;
  // Joints the cable crosses: a point on a segment distal to the joint (same for every subject).
  std::array<bool, kJointCount> crosses{};
  auto level = [](PointSegment p) { return p == PointSegment::Heel ? 3 : static_cast<int>(p) + 1; };
  for (int jj = 0; jj < kJointCount; ++jj) {
    bool x = level(c.anchor.segment) >= jj + 1;
    for (const CablePoint& p : c.via) x = x || level(p.segment) >= jj + 1;
    crosses[static_cast<std::size_t>(jj)] = x;
  }

  for (int s = 0; s < ns; ++s) {
    const CableSubject& subj = subjects[static_cast<std::size_t>(s)];
    const CableFrameData fd = evaluateCable(subj, c, *ws_, field);
    const PoseSamples& L = *fd.length;
    const double L0 = L[ref];
    const double dt = subj.duration / (kCycleSamples - 1);
    auto col = [s](CurveSet& cs) { return cs.perSubject.col(s).data(); };
    double* len = col(r->length);
    double* ext = col(r->extension);
    double* extH = col(r->extensionPerHeight);
    double* dem = col(r->demand);
    double* ten = col(r->tension);
    double* tm = col(r->motorTorque);
    double* vr = col(r->reelSpeed);
    double* wm = col(r->motorSpeed);
    double* pw = col(r->power);
    double* el = col(r->elongation);
    double* mp = col(r->motorPosition);
    for (int i = 0; i < kCycleSamples; ++i) {
      len[i] = L[i];
      ext[i] = L[i] - L0;
      extH[i] = ext[i] / subj.height;
      dem[i] = (*fd.demand)[i];
      ten[i] = (*fd.tension)[i];
    }
    differentiate(ext, dt, vr);
    CableSubjectSummary& sum = r->summary[static_cast<std::size_t>(s)];
    double peakSide = 0;
    for (int jj = 0; jj < kJointCount; ++jj)
      for (int a = 0; a < 3 && fd.crosses[static_cast<std::size_t>(jj)]; ++a) {
        const PoseSamples& arm = fd.arm[3 * jj + a];
        double* ma = col(r->momentArm[static_cast<std::size_t>(jj)][static_cast<std::size_t>(a)]);
        double* cm = col(r->cableMoment[static_cast<std::size_t>(jj)][static_cast<std::size_t>(a)]);
        for (int i = 0; i < kCycleSamples; ++i) {
          ma[i] = arm[i];
          cm[i] = ten[i] * arm[i];
        }
      }
    {
      const double* sx = col(r->cableMoment[static_cast<std::size_t>(j)][0]);
      const double* sy = col(r->cableMoment[static_cast<std::size_t>(j)][1]);
      for (int i = 0; i < kCycleSamples; ++i)
        peakSide = std::max(peakSide, std::sqrt(sx[i] * sx[i] + sy[i] * sy[i]));
    }
    int idleCount = 0;
    {
      using Col = Eigen::Array<double, kCycleSamples, 1>;
      const Eigen::Map<const Col> T(ten), v(vr), x(ext);
      Col::Map(tm) = T * torquePerTension;
      Col::Map(wm) = speedPerReel * v;
      Col::Map(pw) = T * v;
      // e(T) = T / k_c + x_b(T), x_b = 2T / (b + √(b² + 4aT)) (see bodyCompression)
      const double a = c.body.a, b = c.body.b;
      if (c.body.enabled)
        Col::Map(el) =
            (T > 0).select(T / c.cableStiffness + 2 * T / (b + (b * b + 4 * a * T).sqrt()), 0.0);
      else
        Col::Map(el) = T / c.cableStiffness;
      Col::Map(mp) = x - Eigen::Map<const Col>(el);
    }
    for (int i = 0; i < kCycleSamples; ++i) {
      const double T = ten[i];
      std::uint8_t f = fd.flags[i];
      if (std::abs(tm[i]) > act.continuousTorque) f |= kFlagOverTorque;
      if (T * act.pulleyRadius > act.gearboxContinuousTorque) f |= kFlagOverGearbox;
      if (T > 0 && std::abs(wm[i]) > act.maxSpeed) f |= kFlagOverSpeed;
      r->flags(i, s) = f;
      if (T > sum.peakTension) {
        sum.peakTension = T;
        sum.peakTensionPhase = i;
      }
      if (T == 0) ++idleCount;
      sum.peakMotorTorque = std::max(sum.peakMotorTorque, tm[i]);
      sum.peakMotorSpeed = std::max(sum.peakMotorSpeed, std::abs(wm[i]));
      sum.peakPower = std::max(sum.peakPower, std::abs(pw[i]));
      sum.maxShortening = std::max(sum.maxShortening, -ext[i]);
      sum.maxLengthening = std::max(sum.maxLengthening, ext[i]);
      sum.maxElongation = std::max(sum.maxElongation, el[i]);
    }
    sum.peakSideMoment = peakSide;
    sum.idleFraction = static_cast<double>(idleCount) / kCycleSamples;
    sum.idle = runs([&](int i) { return ten[i] == 0; });
    sum.push = runs([&](int i) { return (r->flags(i, s) & kFlagPush) != 0; });
    sum.overload = runs([&](int i) { return (r->flags(i, s) & kFlagOverload) != 0; });
    for (std::size_t k = 0; k < sum.idle.size(); ++k)
      if (k == 0 ||
          sum.idle[k].end - sum.idle[k].start > sum.longestIdle.end - sum.longestIdle.start)
        sum.longestIdle = sum.idle[k];
    const int np = r->pointCount;
    for (int i = 0; i < kCycleSamples; ++i)
      for (int p = 0; p < np; ++p)
        r->path[(static_cast<std::size_t>(s) * kCycleSamples + static_cast<std::size_t>(i)) *
                    static_cast<std::size_t>(np) +
                static_cast<std::size_t>(p)] =
            Vec3(fd.pos[3 * p][i], fd.pos[3 * p + 1][i], fd.pos[3 * p + 2][i]);
  }

  for (CurveSet* cs :
       {&r->length, &r->extension, &r->extensionPerHeight, &r->demand, &r->tension, &r->motorTorque,
        &r->reelSpeed, &r->motorSpeed, &r->power, &r->elongation, &r->motorPosition})
    finishCurve(*cs);
  for (int jj = 0; jj < kJointCount; ++jj)
    for (int a = 0; a < 3; ++a) {
      CurveSet& ma = r->momentArm[static_cast<std::size_t>(jj)][static_cast<std::size_t>(a)];
      CurveSet& cm = r->cableMoment[static_cast<std::size_t>(jj)][static_cast<std::size_t>(a)];
      if (crosses[static_cast<std::size_t>(jj)]) {
        finishCurve(ma);
        finishCurve(cm);
      } else {
        zeroCurve(ma);
        zeroCurve(cm);
      }
    }
  return r;
}

std::shared_ptr<const CableResult> CableEvaluator::evaluate(const Design& d) {
  validateDesign(d);
  auto out = std::make_shared<CableResult>();
  out->revision = ++revision_;
  out->design = d;
  for (const CableSubject& s : population_->subjects) {
    out->subjectIds.push_back(s.id);
    out->heights.push_back(s.height);
  }
  const bool comparable = last_ && last_->design.reference == d.reference;
  out->subsystems.resize(d.subsystems.size());
  for (std::size_t i = 0; i < d.subsystems.size(); ++i) {
    if (comparable && i < last_->design.subsystems.size() &&
        last_->design.subsystems[i] == d.subsystems[i]) {
      out->subsystems[i] = last_->subsystems[i];
    } else {
      out->subsystems[i] = compute(d, static_cast<int>(i));
    }
  }
  last_ = out;
  return out;
}

std::shared_ptr<const CableResult> CableEvaluator::evaluate(const Design& d, int changed) {
  const bool usable = changed >= 0 && last_ && last_->design.reference == d.reference &&
                      last_->design.subsystems.size() == d.subsystems.size() &&
                      changed < static_cast<int>(d.subsystems.size());
  if (!usable) {
    last_.reset();
    return evaluate(d);
  }
  validateDesign(d);
  auto out = std::make_shared<CableResult>();
  out->revision = ++revision_;
  out->design = d;
  out->subjectIds = last_->subjectIds;
  out->heights = last_->heights;
  out->subsystems = last_->subsystems;
  out->subsystems[static_cast<std::size_t>(changed)] = compute(d, changed);
  last_ = out;
  return out;
}

}  // namespace exo
