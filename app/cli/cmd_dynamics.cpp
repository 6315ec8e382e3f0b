// `exosuit dynamics`: 3D Newton–Euler inverse dynamics of both legs for a population folder or
// a single trial, written as CSV curves (N·m/kg over 0..100 % of the stride).
#include "commands.hpp"

#include "exo/error.hpp"
#include "exo/io.hpp"
#include "exo/population.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

namespace exo::cli {
namespace {

void help(std::ostream& os) {
  os << "usage:\n"
        "  exosuit dynamics --population DIR --csv OUT [--angle-driven] [--compare-reference]\n"
        "                   [--threads N] [--table deleva|dempster]\n"
        "  exosuit dynamics --trial FILE [--forces FILE] --mass KG --height M --sex F|M --csv OUT\n"
        "\n"
        "Joint moments of the proximal on the distal segment, hip/knee/ankle of both legs, per\n"
        "stride normalized to 101 samples and to body mass (N·m/kg). CSV columns:\n"
        "  subject,source,side,joint,frame,stride,percent,x,y,z\n"
        "frame = distal (distal segment axes: X anterior, Y proximal, Z right; +Z = hip flexor,\n"
        "knee extensor, ankle dorsiflexor) or lab (X forward, Y up, Z right). stride = index,\n"
        "'mean' or 'sd' (over strides for a subject; subject 'population' = mean/sd over "
        "subjects).\n"
        "--compare-reference prints r and RMS against each subject's WBDS knt curves.\n"
        "Population folders: subjects.csv (id, sex, age, height, mass, Files) — "
        "docs/dynamics.md.\n";
}

struct Writer {
  std::ofstream out;
  explicit Writer(const std::string& path) : out(path) {
    if (!out) throw InputError({path, -1, -1, -1, "--csv"}, "cannot write the output file");
    out << "subject,source,side,joint,frame,stride,percent,x,y,z\n";
  }
  void curve(const std::string& subject, const char* source, Side side, Joint joint,
             const char* frame, const std::string& stride, const CycleCurves& c) {
    char buf[160];
    for (int i = 0; i < c.rows(); ++i) {
      std::snprintf(buf, sizeof buf, "%d,%.6g,%.6g,%.6g\n", i, c(i, 0), c(i, 1), c(i, 2));
      out << subject << ',' << source << ',' << sideName(side) << ',' << jointName(joint) << ','
          << frame << ',' << stride << ',' << buf;
    }
  }
};

const char* sourceName(KinematicSource s) {
  return s == KinematicSource::MarkerDriven ? "marker" : "angle";
}

void writeSubject(Writer& w, const SubjectResult& r) {
  const char* src = sourceName(r.source);
  for (int s = 0; s < 2; ++s) {
    const LegResult& leg = r.legs[s];
    for (int j = 0; j < kJointCount; ++j) {
      const Joint joint = static_cast<Joint>(j);
      for (auto [frame, name] :
           {std::pair{MomentFrame::Distal, "distal"}, std::pair{MomentFrame::Lab, "lab"}}) {
        for (std::size_t k = 0; k < leg.used.size(); ++k)
          w.curve(r.subject.id, src, static_cast<Side>(s), joint, name, std::to_string(k),
                  leg.used[k].moment(joint, frame));
        if (leg.hasStrides()) {
          w.curve(r.subject.id, src, static_cast<Side>(s), joint, name, "mean",
                  leg.meanMoment(joint, frame).mean);
          w.curve(r.subject.id, src, static_cast<Side>(s), joint, name, "sd",
                  leg.meanMoment(joint, frame).sd);
        }
      }
    }
  }
}

std::string value(const Args& a, std::size_t& i) {
  if (i + 1 >= a.size()) throw std::invalid_argument(a[i] + " needs a value");
  return a[++i];
}

double number(const std::string& opt, const std::string& v) {
  try {
    std::size_t pos = 0;
    const double d = std::stod(v, &pos);
    if (pos != v.size() || !std::isfinite(d)) throw std::invalid_argument(v);
    return d;
  } catch (const std::exception&) {
    throw InputError({"command line", -1, -1, -1, opt}, "not a number (\"" + v + "\")");
  }
}

void compareReference(const Population& pop, const PopulationResult& res) {
  std::printf("%-8s %-5s %-6s %-4s %7s %9s   (sagittal and out-of-plane moments vs knt)\n",
              "subject", "side", "joint", "axis", "r", "RMS");
  std::array<std::array<double, 3>, 3> sr{}, se{};
  std::array<std::array<int, 3>, 3> n{};
  for (std::size_t i = 0; i < res.subjects.size(); ++i) {
    const SubjectOutcome& o = res.subjects[i];
    if (!o.result || pop.subjects[i].kntFile.empty()) continue;
    const CurveTable knt = readWbdsCurves(pop.subjects[i].kntFile);
    for (int s = 0; s < 2; ++s) {
      const LegResult& leg = o.result->legs[s];
      if (!leg.hasStrides()) continue;
      for (int j = 0; j < kJointCount; ++j)
        for (int a = 0; a < 3; ++a) {
          const ReferenceColumn c =
              wbdsMomentColumn(static_cast<Side>(s), static_cast<Joint>(j), a);
          const int col = knt.column(c.name);
          if (col < 0) continue;
          Eigen::VectorXd ours =
              c.factor * leg.meanMoment(static_cast<Joint>(j), c.frame).mean.col(a);
          Eigen::VectorXd ref = knt.values.col(col);
          std::vector<double> x, y;
          for (int k = 0; k < ref.size(); ++k)
            if (std::isfinite(ref(k))) x.push_back(ours(k)), y.push_back(ref(k));
          const Agreement g = agreement(Eigen::Map<Eigen::VectorXd>(x.data(), x.size()),
                                        Eigen::Map<Eigen::VectorXd>(y.data(), y.size()));
          std::printf("%-8s %-5s %-6s %-4c %7.3f %9.3f\n", o.subject.id.c_str(),
                      sideName(static_cast<Side>(s)), jointName(static_cast<Joint>(j)), "XYZ"[a],
                      g.r, g.rms);
          sr[j][a] += g.r;
          se[j][a] += g.rms;
          ++n[j][a];
        }
    }
  }
  for (int j = 0; j < 3; ++j)
    for (int a = 0; a < 3; ++a)
      if (n[j][a])
        std::printf("mean     %-5s %-6s %-4c %7.3f %9.3f  (%d legs)\n", "both",
                    jointName(static_cast<Joint>(j)), "XYZ"[a], sr[j][a] / n[j][a],
                    se[j][a] / n[j][a], n[j][a]);
}

int run(const Args& a) {
  std::string population, trial, forces, csv, sex;
  double mass = NAN, height = NAN;
  bool angle = false, compare = false;
  PopulationOptions po;
  try {
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string& o = a[i];
      if (o == "--help" || o == "-h") {
        help(std::cout);
        return 0;
      } else if (o == "--population")
        population = value(a, i);
      else if (o == "--trial")
        trial = value(a, i);
      else if (o == "--forces")
        forces = value(a, i);
      else if (o == "--csv")
        csv = value(a, i);
      else if (o == "--mass")
        mass = number(o, value(a, i));
      else if (o == "--height")
        height = number(o, value(a, i));
      else if (o == "--sex")
        sex = value(a, i);
      else if (o == "--angle-driven")
        angle = true;
      else if (o == "--compare-reference")
        compare = true;
      else if (o == "--threads")
        po.threads = static_cast<int>(number(o, value(a, i)));
      else if (o == "--table") {
        const std::string t = value(a, i);
        if (t == "deleva")
          po.pipeline.table = BspTable::DeLeva;
        else if (t == "dempster")
          po.pipeline.table = BspTable::DempsterWinter;
        else
          throw std::invalid_argument("--table must be deleva or dempster");
      } else
        throw std::invalid_argument("unknown option " + o);
    }
    if (population.empty() == trial.empty())
      throw std::invalid_argument("give either --population DIR or --trial FILE");
    if (csv.empty() && !compare) throw std::invalid_argument("--csv OUT is required");
  } catch (const std::invalid_argument& e) {
    std::cerr << "exosuit dynamics: " << e.what() << "\n\n";
    help(std::cerr);
    return 2;
  }

  if (!population.empty()) {
    const Population pop = loadPopulation(population);
    for (const auto& w : pop.warnings) std::cerr << "warning: " << w << "\n";
    po.source = angle ? PopulationSource::AngleDriven : PopulationSource::MarkerDriven;
    const auto t0 = std::chrono::steady_clock::now();
    const PopulationResult res = computePopulation(pop, po);
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    int ok = 0;
    for (const auto& s : res.subjects) {
      if (!s.result) {
        std::cerr << "subject " << s.subject.id << ": error: " << s.error << "\n";
        continue;
      }
      ++ok;
      for (const auto& w : s.result->warnings)
        std::cerr << "subject " << s.subject.id << ": " << w << "\n";
    }
    std::cerr << ok << " of " << res.subjects.size() << " subjects, " << res.strideCount()
              << " strides, " << dt << " s\n";
    if (!csv.empty()) {
      Writer w(csv);
      for (const auto& s : res.subjects)
        if (s.result) writeSubject(w, *s.result);
      for (int s = 0; s < 2; ++s)
        for (int j = 0; j < kJointCount; ++j)
          for (auto [frame, name] :
               {std::pair{MomentFrame::Distal, "distal"}, std::pair{MomentFrame::Lab, "lab"}}) {
            const CurveStats& st =
                res.meanMoment(static_cast<Side>(s), static_cast<Joint>(j), frame);
            if (st.n == 0) continue;
            const char* src = angle ? "angle" : "marker";
            w.curve("population", src, static_cast<Side>(s), static_cast<Joint>(j), name, "mean",
                    st.mean);
            w.curve("population", src, static_cast<Side>(s), static_cast<Joint>(j), name, "sd",
                    st.sd);
          }
    }
    if (compare) compareReference(pop, res);
    return ok > 0 ? 0 : 1;
  }

  SubjectInfo subject;
  subject.id = "subject";
  subject.mass = mass;
  subject.height = height;
  if (sex == "F" || sex == "f")
    subject.sex = Sex::Female;
  else if (sex == "M" || sex == "m")
    subject.sex = Sex::Male;
  else if (!sex.empty()) {
    std::cerr << "exosuit dynamics: --sex must be F or M\n";
    return 2;
  }
  if (!(mass > 0) || !(height > 0)) {
    std::cerr
        << "exosuit dynamics: --mass KG and --height M (both > 0) are required with --trial\n";
    return 2;
  }
  std::vector<std::string> files{trial};
  if (!forces.empty()) files.push_back(forces);
  const Trial raw = loadTrial(files);
  subject.id = raw.name.empty() ? "subject" : raw.name;
  const auto res = runMarkerDriven(raw, subject, po.pipeline);
  for (const auto& w : res->warnings) std::cerr << "warning: " << w << "\n";
  int strides = 0;
  for (const auto& leg : res->legs) strides += static_cast<int>(leg.used.size());
  std::cerr << strides << " strides computed\n";
  Writer w(csv);
  writeSubject(w, *res);
  return strides > 0 ? 0 : 1;
}

const bool registered = registerCommand(
    {"dynamics", "3D inverse dynamics of both legs (population folder or single trial)", &run, 40});

}  // namespace
}  // namespace exo::cli
