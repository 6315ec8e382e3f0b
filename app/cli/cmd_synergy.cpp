// `exosuit synergy`: PCA synergies of a population (cable extensions, joint or segment angles),
// the VAF table, and for cable extensions the pulley train (radii, windings, motor profile).
#include "commands.hpp"

#include "exo/cable.hpp"
#include "exo/design.hpp"
#include "exo/error.hpp"
#include "exo/population.hpp"
#include "exo/pulley.hpp"
#include "exo/synergy.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <string>

namespace exo::cli {
namespace {

void help(std::ostream& os) {
  os << "usage: exosuit synergy [--design FILE] --population DIR\n"
        "                       [--variables cables|joints|segments|all] [--nstar N]\n"
        "                       [--height M] [--max-radius M] [--min-radius M] [--C VALUE]\n"
        "                       [--pulleys-csv FILE] [--pulleys-json FILE] [--motor-csv FILE]\n"
        "                       [--threads N]\n"
        "Runs the PCA of the population's six cable extensions (default, Δl/H), joint flexion\n"
        "angles or segment elevation angles (one right stride per subject, both legs on the same\n"
        "instants), prints cumulative VAF pooled and per subject (mean ± SD), and for cable\n"
        "extensions the pulley radii r = C·e·σ for the wearer height (default: mean height),\n"
        "C solved from --max-radius (default 19 mm) unless --C is given, the winding\n"
        "directions, the largest motor rotation and the motor torque check.\n";
}

double number(const Args& a, std::size_t& i, const std::string& flag) {
  if (i + 1 >= a.size()) throw std::invalid_argument(flag + " needs a value");
  const std::string& v = a[++i];
  std::size_t used = 0;
  double x = 0;
  try {
    x = std::stod(v, &used);
  } catch (...) {
    used = 0;
  }
  if (used != v.size() || !std::isfinite(x))
    throw std::invalid_argument(flag + ": not a number ('" + v + "')");
  return x;
}
void printPulleys(const PulleyDesign& d) {
  char buf[200];
  std::printf("\npulleys (wearer %.3f m, C = %.6g, max |r| %.1f mm, cycle %.3f s)\n",
              d.wearerHeight, d.C, 1000 * d.radius.cwiseAbs().maxCoeff(), d.cycleDuration);
  std::printf("%-8s %5s %10s %4s %10s %7s\n", "DOF", "motor", "r (mm)", "dir", "travel(mm)",
              "turns");
  for (const Pulley& p : d.pulleys) {
    std::snprintf(buf, sizeof buf, "%-8s %5d %10.2f %4s %10.1f %7.2f%s\n", p.dofName.c_str(),
                  p.motor + 1, 1000 * p.radius, p.direction > 0 ? "+" : "-", 1000 * p.travel,
                  p.turns, p.belowMinimum ? "  (below minimum radius)" : "");
    std::fputs(buf, stdout);
  }
  for (std::size_t k = 0; k < d.swings.size(); ++k)
    std::printf("motor %zu: largest rotation %.1f deg over %.1f %% of the cycle (%d..%d %%)\n",
                k + 1, d.swings[k].range * 180 / std::numbers::pi, 100 * d.swings[k].cycleFraction,
                d.swings[k].fromSample, d.swings[k].toSample);
  if (d.torque) {
    for (Eigen::Index k = 0; k < d.torque->peakMotorTorque.size(); ++k)
      std::printf(
          "motor %d: peak torque %.1f mN·m at the motor shaft (%.1f without the "
          "opposite-winding cancellation), %zu overload interval(s)\n",
          static_cast<int>(k + 1), 1000 * d.torque->peakMotorTorque(k),
          1000 * d.torque->peakMotorTorqueNoCancel(k), d.torque->overload[k].size());
  }
  for (const auto& f : d.feasibility) {
    std::printf("%-8s lengthening (cable would be pushed) %.0f %% of the cycle:",
                d.pulleys[f.dof].dofName.c_str(), 100 * f.lengtheningFraction);
    for (const auto& iv : f.lengthening)
      std::printf(" [%.0f–%.0f]", iv.startPercent, iv.endPercent);
    std::printf("\n");
  }
  for (const auto& w : d.warnings) std::printf("warning: %s\n", w.c_str());
}

int run(const Args& a) {
  std::string designFile, populationDir, variables = "cables";
  std::string pulleysCsv, pulleysJson, motorCsv;
  PulleyOptions po;
  int threads = 0;
  try {
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string& f = a[i];
      auto text = [&]() -> std::string {
        if (i + 1 >= a.size()) throw std::invalid_argument(f + " needs a value");
        return a[++i];
      };
      if (f == "--help" || f == "-h") {
        help(std::cout);
        return 0;
      } else if (f == "--design") {
        designFile = text();
      } else if (f == "--population") {
        populationDir = text();
      } else if (f == "--variables") {
        variables = text();
      } else if (f == "--nstar") {
        const double v = number(a, i, f);
        if (v != std::floor(v) || v < 1 || v > 6)
          throw std::invalid_argument("--nstar must be an integer 1..6");
        po.nstar = static_cast<int>(v);
      } else if (f == "--height") {
        po.wearerHeight = number(a, i, f);
      } else if (f == "--max-radius") {
        po.maxRadius = number(a, i, f);
      } else if (f == "--min-radius") {
        po.minRadius = number(a, i, f);
      } else if (f == "--C") {
        po.C = number(a, i, f);
      } else if (f == "--pulleys-csv") {
        pulleysCsv = text();
      } else if (f == "--pulleys-json") {
        pulleysJson = text();
      } else if (f == "--motor-csv") {
        motorCsv = text();
      } else if (f == "--threads") {
        threads = static_cast<int>(number(a, i, f));
      } else {
        throw std::invalid_argument("unknown option '" + f + "'");
      }
    }
    if (populationDir.empty()) throw std::invalid_argument("--population DIR is required");
    if (variables != "cables" && variables != "joints" && variables != "segments" &&
        variables != "all")
      throw std::invalid_argument("--variables must be cables, joints, segments or all");
  } catch (const std::invalid_argument& e) {
    std::cerr << "exosuit synergy: " << e.what() << "\n";
    help(std::cerr);
    return 2;
  }

  const Design design = designFile.empty() ? defaultDesign() : loadDesign(designFile);
  const Population folder = loadPopulation(populationDir);
  PopulationOptions popt;
  popt.threads = threads;
  const SynergyPopulation pop = synergyPopulation(computePopulation(folder, popt));
  for (const auto& n : pop.notes) std::cerr << "note: " << n << "\n";
  std::printf("design '%s', %zu subjects\n", design.name.c_str(), pop.cables->subjects.size());

  const SynergyOptions so{.nstar = po.nstar, .perSubject = true};
  std::optional<SynergyInput> cableInput;
  if (variables == "cables" || variables == "all") {
    CableEvaluator ev(pop.cables);
    const auto cr = ev.evaluate(design);
    cableInput = cableSynergyInput(*cr, pop.cables.get());
    const SynergyResult r = analyzeSynergies(*cableInput, so);
    std::printf("\n%s", formatVafTable(r).c_str());
    const PulleyDesign d = designPulleys(*cableInput, r, po);
    printPulleys(d);
    if (!pulleysCsv.empty()) writePulleyTableCsv(pulleysCsv, d);
    if (!pulleysJson.empty()) writePulleyTableJson(pulleysJson, d);
    if (!motorCsv.empty()) writeMotorProfileCsv(motorCsv, d, po.motor);
  } else if (!pulleysCsv.empty() || !pulleysJson.empty() || !motorCsv.empty()) {
    std::cerr << "note: pulley exports need --variables cables\n";
  }
  for (const char* v : {"joints", "segments"}) {
    if (variables != v && variables != "all") continue;
    const SynergyInput in = angleSynergyInput(
        pop.kinematics, std::string(v) == "joints" ? SynergyVariables::JointAngles
                                                   : SynergyVariables::SegmentAngles);
    std::printf("\n%s", formatVafTable(analyzeSynergies(in, so)).c_str());
  }
  return 0;
}

const bool registered = registerCommand(
    {"synergy", "PCA synergies, VAF table, pulley radii and motor profiles", &run, 60});

}  // namespace
}  // namespace exo::cli
