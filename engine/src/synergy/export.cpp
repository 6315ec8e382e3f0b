// Exports of the pulley design: pulley table (CSV, JSON) and motor position profile (CSV).
// All writes are atomic: a temporary file next to the target, then a rename.
#include "exo/error.hpp"
#include "exo/kinematics.hpp"
#include "exo/pulley.hpp"

#include <nlohmann/json.hpp>

#include <unistd.h>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

namespace exo {

namespace {

std::string jointText(const Pulley& p) {
  if (p.joint >= 0 && p.joint < kJointCount) return jointName(static_cast<Joint>(p.joint));
  return p.dofName;
}

std::string legText(const Pulley& p) {
  if (p.side == 0 || p.side == 1) return sideName(static_cast<Side>(p.side));
  return "";
}

std::string num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  static std::atomic<unsigned> counter{0};
  const fs::path target(path);
  fs::path tmp = target;
  tmp += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  ErrorLocation loc;
  loc.file = path;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(loc, "cannot create the temporary file " + tmp.string());
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw InputError(loc, "writing failed");
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    std::error_code ec2;
    fs::remove(tmp, ec2);
    throw InputError(loc, "cannot rename the temporary file into place: " + ec.message());
  }
}

void writePulleyTableCsv(const std::string& path, const PulleyDesign& design) {
  std::ostringstream os;
  os << "joint,leg,motor,radius_m,direction,travel_m,turns,cascade_coefficient,"
        "angle_offset_rad,below_minimum\n";
  for (const Pulley& p : design.pulleys) {
    os << jointText(p) << ',' << legText(p) << ',' << p.motor + 1 << ',' << num(p.radius) << ','
       << p.direction << ',' << num(p.travel) << ',' << num(p.turns) << ','
       << num(p.cascadeCoefficient) << ',' << num(p.angleOffset) << ',' << (p.belowMinimum ? 1 : 0)
       << '\n';
  }
  writeFileAtomically(path, os.str());
}

void writePulleyTableJson(const std::string& path, const PulleyDesign& design) {
  nlohmann::json j;
  j["nstar"] = design.nstar;
  j["C"] = design.C;
  j["wearerHeight_m"] = design.wearerHeight;
  j["cycleDuration_s"] = design.cycleDuration;
  j["cascadeCoefficients"] = design.Ck;
  auto& arr = j["pulleys"] = nlohmann::json::array();
  for (const Pulley& p : design.pulleys) {
    arr.push_back({{"dof", p.dofName},
                   {"joint", jointText(p)},
                   {"leg", legText(p)},
                   {"motor", p.motor + 1},
                   {"radius_m", p.radius},
                   {"direction", p.direction},
                   {"travel_m", p.travel},
                   {"turns", p.turns},
                   {"cascadeCoefficient", p.cascadeCoefficient},
                   {"angleOffset_rad", p.angleOffset},
                   {"belowMinimum", p.belowMinimum}});
  }
  auto& sw = j["motors"] = nlohmann::json::array();
  for (std::size_t k = 0; k < design.swings.size(); ++k) {
    nlohmann::json m = {{"motor", k + 1},
                        {"rotationRange_rad", design.swings[k].range},
                        {"rotationRange_deg", design.swings[k].range * 180 / std::numbers::pi},
                        {"cycleFraction", design.swings[k].cycleFraction}};
    if (design.torque) m["peakMotorTorque_Nm"] = design.torque->peakMotorTorque(k);
    sw.push_back(m);
  }
  auto& tr = j["transmission"] = nlohmann::json::array();
  for (const JointTransmission& t : design.transmission) {
    nlohmann::json nodes = nlohmann::json::array();
    for (const TransmissionNode& n : t.nodes) {
      nlohmann::json x = {
          {"kind", n.kind == TransmissionNode::Kind::MotorPulley ? "motorPulley" : "movingPulley"},
          {"output", n.output},
          {"gainToJoint", n.gainToJoint}};
      if (n.kind == TransmissionNode::Kind::MotorPulley) {
        x["motor"] = n.motor + 1;
        x["radius_m"] = n.radius;
      } else {
        x["stage"] = n.stage;
        x["inputs"] = {n.inputs[0], n.inputs[1]};
      }
      nodes.push_back(x);
    }
    tr.push_back({{"dof", t.dofName}, {"outputNode", t.outputNode}, {"nodes", nodes}});
  }
  j["warnings"] = design.warnings;
  writeFileAtomically(path, j.dump(2) + "\n");
}

void writeMotorProfileCsv(const std::string& path, const PulleyDesign& design,
                          const MotorLimits& motor) {
  std::ostringstream os;
  os << "time_s,cycle_pct";
  const int ns = static_cast<int>(design.motorAngle.cols());
  for (int k = 1; k <= ns; ++k)
    os << ",motor" << k << "_angle_rad,motor" << k << "_speed_rad_s,motor" << k << "_rpm";
  os << '\n';
  const double rpm = motor.gearRatio * 60.0 / (2 * std::numbers::pi);
  for (Eigen::Index i = 0; i < design.time.size(); ++i) {
    os << num(design.time(i)) << ',' << num(design.cyclePercent(i));
    for (int k = 0; k < ns; ++k)
      os << ',' << num(design.motorAngle(i, k)) << ',' << num(design.motorSpeed(i, k)) << ','
         << num(design.motorSpeed(i, k) * rpm);
    os << '\n';
  }
  writeFileAtomically(path, os.str());
}

}  // namespace exo
