// Specification sheet (JSON / CSV) and the pulley geometry table (exo/spec_sheet.hpp).
#include "exo/spec_sheet.hpp"

#include "exo/error.hpp"
#include "exo/kinematics.hpp"
#include "exo/trial.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <numbers>
#include <sstream>

namespace exo {
using nlohmann::ordered_json;

namespace {

std::string jointText(int joint, const std::string& fallback) {
  if (joint >= 0 && joint < kJointCount) return jointName(static_cast<Joint>(joint));
  return fallback;
}
std::string legText(int side) {
  if (side == 0 || side == 1) return sideName(static_cast<Side>(side));
  return "";
}

std::string num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

void check(const SpecSheetSources& s) {
  const char* missing = !s.input       ? "input"
                        : !s.synergy   ? "synergy"
                        : !s.design    ? "design"
                        : !s.train     ? "train"
                        : !s.gears     ? "gears"
                        : !s.catalogue ? "catalogue"
                                       : nullptr;
  if (missing) throw InputError({"spec sheet", -1, -1, -1, missing}, "source missing");
}

ordered_json geometryJson(const PulleyGeometry& g) {
  ordered_json j;
  j["name"] = g.name;
  j["pitch_radius_m"] = g.pitchRadius;
  j["root_radius_m"] = g.rootRadius;
  j["outer_radius_m"] = g.outerRadius;
  j["groove_depth_m"] = g.grooveDepth;
  j["groove_width_bottom_m"] = g.grooveWidthBottom;
  j["groove_width_top_m"] = g.grooveWidthTop;
  j["pitch_m"] = g.pitch;
  j["stored_turns"] = g.storedTurns;
  j["stored_cable_m"] = g.storedCable;
  j["width_m"] = g.width;
  j["flange_thickness_m"] = g.flangeThickness;
  j["bore_radius_m"] = g.boreRadius;
  j["axial_position_m"] = g.axialPosition;
  return j;
}

const PulleyGeometry* geometryOf(const PulleyTrain& t, const Pulley& p) {
  for (const auto& g : t.pulleys)
    if (g.dof == p.dof && g.motor == p.motor) return &g;
  return nullptr;
}

/// One row of the CSV sheet.
struct Row {
  std::string section, item, field, value, unit;
};

std::vector<Row> rows(const SpecSheetSources& s) {
  const PulleyDesign& d = *s.design;
  const PulleyTrain& t = *s.train;
  const GearCheck& g = *s.gears;
  const Catalogue& cat = *s.catalogue;
  std::vector<Row> r;
  auto add = [&](std::string sec, std::string item, std::string field, std::string value,
                 std::string unit) {
    r.push_back(
        {std::move(sec), std::move(item), std::move(field), std::move(value), std::move(unit)});
  };
  add("design", "", "name", s.designName, "");
  add("design", "", "population", s.population, "");
  add("design", "", "variables", synergyVariablesName(s.synergy->variables), "");
  add("design", "", "subjects", std::to_string(s.input->subjectCount()), "");
  add("design", "", "nstar", std::to_string(d.nstar), "");
  add("design", "", "C", num(d.C), "");
  add("design", "", "wearer_height", num(d.wearerHeight), "m");
  add("design", "", "cycle_duration", num(d.cycleDuration), "s");
  add("design", "", "cable_diameter", num(t.options.cableDiameter), "m");
  add("design", "", "bore_diameter", num(t.options.boreDiameter), "m");
  const int n = static_cast<int>(s.synergy->pooled.cumulativeVaf.size());
  for (int k = 0; k < n; ++k)
    add("vaf", "n*=" + std::to_string(k + 1), "cumulative_vaf",
        num(s.synergy->pooled.cumulativeVaf[k]), "1");
  for (std::size_t k = 0; k < d.Ck.size(); ++k)
    add("cascade", "motor " + std::to_string(k + 1), "C_k", num(d.Ck[k]), "1");
  for (const Pulley& p : d.pulleys) {
    const std::string item = pulleyFileStem(p);
    add("pulley", item, "joint", jointText(p.joint, p.dofName), "");
    add("pulley", item, "leg", legText(p.side), "");
    add("pulley", item, "motor", std::to_string(p.motor + 1), "");
    add("pulley", item, "radius", num(p.radius), "m");
    add("pulley", item, "direction", std::to_string(p.direction), "");
    add("pulley", item, "travel", num(p.travel), "m");
    add("pulley", item, "turns", num(p.turns), "1");
    add("pulley", item, "angle_offset", num(p.angleOffset), "rad");
    add("pulley", item, "below_minimum", p.belowMinimum ? "1" : "0", "");
    if (const PulleyGeometry* pg = geometryOf(t, p)) {
      add("pulley", item, "outer_radius", num(pg->outerRadius), "m");
      add("pulley", item, "root_radius", num(pg->rootRadius), "m");
      add("pulley", item, "groove_depth", num(pg->grooveDepth), "m");
      add("pulley", item, "groove_width_bottom", num(pg->grooveWidthBottom), "m");
      add("pulley", item, "width", num(pg->width), "m");
      add("pulley", item, "bore_radius", num(pg->boreRadius), "m");
      add("pulley", item, "stored_turns", std::to_string(pg->storedTurns), "1");
      add("pulley", item, "axial_position", num(pg->axialPosition), "m");
    }
  }
  for (const ShaftLayout& sh : t.shafts) {
    const std::string item = "motor " + std::to_string(sh.motor + 1);
    add("shaft", item, "pulleys", std::to_string(sh.pulleys.size()), "");
    add("shaft", item, "stack_length", num(sh.length), "m");
  }
  for (const MotorGearCheck& mc : g.motors) {
    const std::string item = "motor " + std::to_string(mc.demand.motor + 1);
    const MotorDemand& md = mc.demand;
    add("gear", item, "output_torque_peak", num(md.peakOutputTorque), "N·m");
    add("gear", item, "output_torque_rms", num(md.rmsOutputTorque), "N·m");
    add("gear", item, "output_speed_peak", num(md.peakOutputSpeed), "rad/s");
    add("gear", item, "output_speed_rms", num(md.rmsOutputSpeed), "rad/s");
    add("gear", item, "power_peak", num(md.peakPower), "W");
    if (mc.suggested >= 0) {
      const GearCandidate& c = mc.candidates[static_cast<std::size_t>(mc.suggested)];
      add("gear", item, "gearhead", cat.gearheads[static_cast<std::size_t>(c.gearhead)].id, "");
      add("gear", item, "motor", cat.motors[static_cast<std::size_t>(c.motor)].id, "");
      add("gear", item, "ratio", num(c.ratio), "1");
      add("gear", item, "efficiency", num(c.efficiency), "1");
      add("gear", item, "motor_torque_continuous_required", num(c.rmsMotorTorque), "N·m");
      add("gear", item, "motor_torque_peak_required", num(c.peakMotorTorque), "N·m");
      add("gear", item, "motor_speed_peak", num(c.peakMotorSpeed), "rad/s");
      add("gear", item, "motor_speed_rms", num(c.rmsMotorSpeed), "rad/s");
      add("gear", item, "utilisation", num(c.utilisation), "1");
      add("gear", item, "passes", c.passes ? "1" : "0", "");
    }
  }
  if (g.cable) {
    add("cable", cat.cables[static_cast<std::size_t>(g.cable->cable)].id, "peak_tension",
        num(g.cable->peakTension), "N");
    add("cable", cat.cables[static_cast<std::size_t>(g.cable->cable)].id, "safe_working_load",
        num(g.cable->safeWorkingLoad), "N");
    add("cable", cat.cables[static_cast<std::size_t>(g.cable->cable)].id, "passes",
        g.cable->passes ? "1" : "0", "");
  }
  int w = 0;
  for (const auto& msg : d.warnings) add("warning", std::to_string(++w), "design", msg, "");
  for (const auto& msg : t.warnings) add("warning", std::to_string(++w), "geometry", msg, "");
  for (const auto& msg : g.warnings) add("warning", std::to_string(++w), "gear", msg, "");
  return r;
}

}  // namespace

std::string specSheetJson(const SpecSheetSources& s) {
  check(s);
  const PulleyDesign& d = *s.design;
  const PulleyTrain& t = *s.train;
  const GearCheck& g = *s.gears;
  const Catalogue& cat = *s.catalogue;
  ordered_json root;
  root["schema"] = 1;
  root["generator"] = s.generator;
  root["design"] = s.designName;
  root["population"] = s.population;
  root["variables"] = synergyVariablesName(s.synergy->variables);
  root["subjects"] = s.input->subjectIds;
  root["nstar"] = d.nstar;
  root["C"] = d.C;
  root["wearer_height_m"] = d.wearerHeight;
  root["cycle_duration_s"] = d.cycleDuration;
  root["cascade_coefficients"] = d.Ck;
  {
    std::vector<double> cum(static_cast<std::size_t>(s.synergy->pooled.cumulativeVaf.size()));
    for (std::size_t k = 0; k < cum.size(); ++k)
      cum[k] = s.synergy->pooled.cumulativeVaf[static_cast<Eigen::Index>(k)];
    root["cumulative_vaf"] = cum;
  }
  ordered_json geo;
  geo["cable_diameter_m"] = t.options.cableDiameter;
  geo["pitch_factor"] = t.options.pitchFactor;
  geo["groove_depth_factor"] = t.options.grooveDepthFactor;
  geo["flank_angle_deg"] = t.options.flankAngle;
  geo["flange_thickness_m"] = t.options.flangeThickness;
  geo["bore_diameter_m"] = t.options.boreDiameter;
  geo["extra_turns"] = t.options.extraTurns;
  geo["spacer_m"] = t.options.spacer;
  root["geometry_options"] = geo;
  ordered_json pulleys = ordered_json::array();
  for (const Pulley& p : d.pulleys) {
    ordered_json j;
    j["name"] = pulleyFileStem(p);
    j["joint"] = jointText(p.joint, p.dofName);
    j["leg"] = legText(p.side);
    j["dof"] = p.dofName;
    j["motor"] = p.motor + 1;
    j["radius_m"] = p.radius;
    j["direction"] = p.direction;
    j["travel_m"] = p.travel;
    j["turns"] = p.turns;
    j["cascade_coefficient"] = p.cascadeCoefficient;
    j["angle_offset_rad"] = p.angleOffset;
    j["below_minimum"] = p.belowMinimum;
    if (const PulleyGeometry* pg = geometryOf(t, p)) j["geometry"] = geometryJson(*pg);
    pulleys.push_back(std::move(j));
  }
  root["pulleys"] = std::move(pulleys);
  ordered_json shafts = ordered_json::array();
  for (const ShaftLayout& sh : t.shafts) {
    ordered_json j;
    j["motor"] = sh.motor + 1;
    ordered_json names = ordered_json::array();
    for (int i : sh.pulleys) names.push_back(t.pulleys[static_cast<std::size_t>(i)].name);
    j["pulleys"] = std::move(names);
    j["stack_length_m"] = sh.length;
    shafts.push_back(std::move(j));
  }
  root["shafts"] = std::move(shafts);
  ordered_json trans = ordered_json::array();
  for (const JointTransmission& jt : d.transmission) {
    ordered_json j;
    j["dof"] = jt.dofName;
    ordered_json nodes = ordered_json::array();
    for (const TransmissionNode& nd : jt.nodes) {
      ordered_json o;
      o["kind"] = nd.kind == TransmissionNode::Kind::MotorPulley ? "motor_pulley" : "moving_pulley";
      if (nd.kind == TransmissionNode::Kind::MotorPulley) {
        o["motor"] = nd.motor + 1;
        o["radius_m"] = nd.radius;
      } else {
        o["stage"] = nd.stage;
        o["inputs"] = {nd.inputs[0], nd.inputs[1]};
      }
      o["output"] = nd.output;
      o["gain_to_joint"] = nd.gainToJoint;
      nodes.push_back(std::move(o));
    }
    j["nodes"] = std::move(nodes);
    trans.push_back(std::move(j));
  }
  root["cascade"] = std::move(trans);
  ordered_json gear;
  gear["torque_known"] = g.hasTorque;
  ordered_json motors = ordered_json::array();
  for (const MotorGearCheck& mc : g.motors) {
    const MotorDemand& md = mc.demand;
    ordered_json j;
    j["motor"] = md.motor + 1;
    j["output_torque_peak_Nm"] = md.peakOutputTorque;
    j["output_torque_rms_Nm"] = md.rmsOutputTorque;
    j["output_speed_peak_rad_s"] = md.peakOutputSpeed;
    j["output_speed_rms_rad_s"] = md.rmsOutputSpeed;
    j["power_peak_W"] = md.peakPower;
    ordered_json cands = ordered_json::array();
    for (const GearCandidate& c : mc.candidates) {
      ordered_json o;
      o["gearhead"] = cat.gearheads[static_cast<std::size_t>(c.gearhead)].id;
      o["motor"] = cat.motors[static_cast<std::size_t>(c.motor)].id;
      o["ratio"] = c.ratio;
      o["efficiency"] = c.efficiency;
      o["motor_torque_continuous_required_Nm"] = c.rmsMotorTorque;
      o["motor_torque_peak_required_Nm"] = c.peakMotorTorque;
      o["motor_speed_peak_rad_s"] = c.peakMotorSpeed;
      o["motor_speed_rms_rad_s"] = c.rmsMotorSpeed;
      o["utilisation"] = c.utilisation;
      o["passes"] = c.passes;
      o["failures"] = c.failures;
      cands.push_back(std::move(o));
    }
    j["candidates"] = std::move(cands);
    j["suggested"] = mc.suggested >= 0 ? ordered_json(mc.suggested) : ordered_json(nullptr);
    motors.push_back(std::move(j));
  }
  gear["motors"] = std::move(motors);
  if (g.cable) {
    ordered_json c;
    c["cable"] = cat.cables[static_cast<std::size_t>(g.cable->cable)].id;
    c["peak_tension_N"] = g.cable->peakTension;
    c["peak_dof"] = g.cable->peakDof;
    c["safe_working_load_N"] = g.cable->safeWorkingLoad;
    c["passes"] = g.cable->passes;
    gear["cable"] = std::move(c);
  }
  gear["catalogue"] = cat.source;
  root["gear"] = std::move(gear);
  std::vector<std::string> warnings = d.warnings;
  warnings.insert(warnings.end(), t.warnings.begin(), t.warnings.end());
  warnings.insert(warnings.end(), g.warnings.begin(), g.warnings.end());
  root["warnings"] = warnings;
  return root.dump(2) + "\n";
}

std::string specSheetCsv(const SpecSheetSources& s) {
  check(s);
  std::ostringstream os;
  os << "section,item,field,value,unit\n";
  for (const Row& r : rows(s))
    os << csvField(r.section) << ',' << csvField(r.item) << ',' << csvField(r.field) << ','
       << csvField(r.value) << ',' << csvField(r.unit) << '\n';
  return os.str();
}

std::string pulleyGeometryCsv(const PulleyTrain& train) {
  std::ostringstream os;
  os << "name,joint,leg,motor,direction,pitch_radius_mm,root_radius_mm,outer_radius_mm,"
        "groove_depth_mm,groove_width_bottom_mm,groove_width_top_mm,pitch_mm,stored_turns,"
        "stored_cable_mm,width_mm,flange_thickness_mm,bore_radius_mm,axial_position_mm\n";
  auto mm = [](double v) { return num(v * 1e3); };
  for (const PulleyGeometry& g : train.pulleys)
    os << g.name << ',' << jointText(g.joint, "") << ',' << legText(g.side) << ',' << g.motor + 1
       << ',' << g.direction << ',' << mm(g.pitchRadius) << ',' << mm(g.rootRadius) << ','
       << mm(g.outerRadius) << ',' << mm(g.grooveDepth) << ',' << mm(g.grooveWidthBottom) << ','
       << mm(g.grooveWidthTop) << ',' << mm(g.pitch) << ',' << g.storedTurns << ','
       << mm(g.storedCable) << ',' << mm(g.width) << ',' << mm(g.flangeThickness) << ','
       << mm(g.boreRadius) << ',' << mm(g.axialPosition) << '\n';
  return os.str();
}

}  // namespace exo
