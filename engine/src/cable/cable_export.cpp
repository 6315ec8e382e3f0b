// CSV and text exports of cable results and sweeps.
#include "exo/cable.hpp"
#include "exo/sweep.hpp"

#include <cstdio>
#include <ostream>

namespace exo {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

}  // namespace

void writeCableCsv(const CableResult& r, std::ostream& out) {
  out << "# Exosuit Workbench cable results; design '" << r.design.name
      << "'; SI units; moment arms per unit tension on the distal segment's axes\n";
  out << "subject,subsystem,joint,leg,cycle_pct,length_m,extension_m,extension_per_height,"
         "demand_Nm,tension_N,motor_torque_Nm,reel_speed_m_s,motor_speed_rad_s,power_W,"
         "elongation_m,motor_position_m";
  for (const char* j : {"hip", "knee", "ankle"})
    for (const char* a : {"x", "y", "z"}) out << ",arm_" << j << "_" << a << "_m";
  for (const char* j : {"hip", "knee", "ankle"})
    for (const char* a : {"x", "y", "z"}) out << ",moment_" << j << "_" << a << "_Nm";
  out << ",flags\n";
  for (const auto& sp : r.subsystems) {
    if (!sp) continue;
    const SubsystemResult& s = *sp;
    const CurveSet* curves[] = {&s.length,  &s.extension,   &s.extensionPerHeight, &s.demand,
                                &s.tension, &s.motorTorque, &s.reelSpeed,          &s.motorSpeed,
                                &s.power,   &s.elongation,  &s.motorPosition};
    const int ns = static_cast<int>(r.subjectIds.size());
    for (int subj = -2; subj < ns; ++subj) {  // -2 mean, -1 sd, then subjects
      for (int i = 0; i < kCycleSamples; ++i) {
        auto value = [&](const CurveSet& c) {
          return subj == -2 ? c.mean[i] : subj == -1 ? c.sd[i] : c.perSubject(i, subj);
        };
        out << (subj == -2   ? std::string("mean")
                : subj == -1 ? std::string("sd")
                             : r.subjectIds[static_cast<std::size_t>(subj)])
            << ',' << s.subsystem.name << ',' << jointName(s.subsystem.joint) << ','
            << sideName(s.subsystem.side) << ',' << i;
        for (const CurveSet* c : curves) out << ',' << num(value(*c));
        for (const auto& jm : s.momentArm)
          for (const auto& a : jm) out << ',' << num(value(a));
        for (const auto& jm : s.cableMoment)
          for (const auto& a : jm) out << ',' << num(value(a));
        out << ',' << (subj >= 0 ? static_cast<int>(s.flags(i, subj)) : 0) << '\n';
      }
    }
  }
}

void writeCableSummary(const CableResult& r, std::ostream& out) {
  char line[256];
  std::snprintf(line, sizeof line, "%-10s %-8s %9s %7s %11s %14s %12s %9s\n", "subject", "cable",
                "Tmax (N)", "at (%)", "τm (mN·m)", "idle (%)", "short (cm)", "overload");
  out << line;
  for (const auto& sp : r.subsystems) {
    if (!sp) continue;
    for (std::size_t k = 0; k < sp->summary.size(); ++k) {
      const CableSubjectSummary& s = sp->summary[k];
      char idle[32];
      if (s.idle.empty())
        std::snprintf(idle, sizeof idle, "none");
      else
        std::snprintf(idle, sizeof idle, "%.0f–%.0f", s.longestIdle.start, s.longestIdle.end);
      std::snprintf(line, sizeof line, "%-10s %-8s %9.1f %7.0f %11.1f %14s %12.1f %9s\n",
                    r.subjectIds[k].c_str(), sp->subsystem.name.c_str(), s.peakTension,
                    s.peakTensionPhase, 1e3 * s.peakMotorTorque, idle, 100 * s.maxShortening,
                    s.overload.empty() ? "no" : "yes");
      out << line;
    }
  }
}

void writeSweepCsv(const SweepResult& r, const Design& d, std::ostream& out) {
  out << "# Exosuit Workbench sweep; x = c of point " << r.x.point << " of subsystem "
      << r.x.subsystem << ", y = c of point " << r.y.point << " of subsystem " << r.y.subsystem
      << (r.cancelled ? "; CANCELLED (NaN cells not computed)" : "") << "\n";
  out << "subsystem,x_c,y_c,flexion_arm_hip_m,flexion_arm_knee_m,flexion_arm_ankle_m,"
         "peak_tension_N,peak_side_moment_Nm\n";
  for (const SweepOutput& o : r.outputs)
    for (int iy = 0; iy < r.ys.size(); ++iy)
      for (int ix = 0; ix < r.xs.size(); ++ix)
        out << d.subsystems[static_cast<std::size_t>(o.subsystem)].name << ',' << num(r.xs[ix])
            << ',' << num(r.ys[iy]) << ',' << num(o.flexionArm[0](iy, ix)) << ','
            << num(o.flexionArm[1](iy, ix)) << ',' << num(o.flexionArm[2](iy, ix)) << ','
            << num(o.peakTension(iy, ix)) << ',' << num(o.peakSideMoment(iy, ix)) << '\n';
}

}  // namespace exo
