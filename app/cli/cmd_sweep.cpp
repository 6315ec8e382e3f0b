// `exosuit sweep`: grid over two cable point fractions (Paper III Fig. 5) → CSV.
#include "commands.hpp"

#include "exo/cable.hpp"
#include "exo/design.hpp"
#include "exo/error.hpp"
#include "exo/sweep.hpp"

#include <fstream>
#include <iostream>
#include <sstream>

namespace exo::cli {
namespace {

void help(std::ostream& os) {
  os << "usage: exosuit sweep [--design FILE] --population DIR --csv OUT\n"
        "                     [--x AXIS] [--y AXIS] [--threads N] [--subjects ID,ID]\n"
        "  AXIS = SUBSYSTEM:POINT[:FROM:TO:STEPS], SUBSYSTEM a name ('hip R') or index, POINT\n"
        "         'anchor' or a via-point index; FROM/TO fractions in [0, 1]; STEPS ≥ 2\n"
        "  defaults: --x 'hip R:anchor:0.05:1:50' --y 'knee R:0:0.05:1:50' (Paper III Fig. 5)\n";
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep)) out.push_back(item);
  return out;
}

SweepAxis parseAxis(const std::string& text, const Design& d, const char* name) {
  const auto f = split(text, ':');
  ErrorLocation w;
  w.file = "command line";
  w.field = std::string("--") + name;
  if (f.size() != 2 && f.size() != 5)
    throw InputError(w, "expected SUBSYSTEM:POINT[:FROM:TO:STEPS], got '" + text + "'");
  SweepAxis a;
  a.subsystem = -1;
  for (std::size_t k = 0; k < d.subsystems.size(); ++k)
    if (d.subsystems[k].name == f[0]) a.subsystem = static_cast<int>(k);
  try {
    if (a.subsystem < 0) a.subsystem = std::stoi(f[0]);
    a.point = f[1] == "anchor" ? -1 : std::stoi(f[1]);
    if (f.size() == 5) {
      a.from = std::stod(f[2]);
      a.to = std::stod(f[3]);
      a.steps = std::stoi(f[4]);
    }
  } catch (const std::exception&) {
    throw InputError(w, "not a subsystem/point/number in '" + text + "'");
  }
  return a;
}

int run(const Args& args) {
  std::string designFile, dir, csv, xs = "hip R:anchor:0.05:1:50", ys = "knee R:0:0.05:1:50";
  std::vector<std::string> ids;
  int threads = 2;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      help(std::cout);
      return 0;
    }
    if (i + 1 >= args.size()) {
      std::cerr << "exosuit sweep: bad argument '" << a << "'\n";
      help(std::cerr);
      return 2;
    }
    const std::string& v = args[++i];
    if (a == "--design")
      designFile = v;
    else if (a == "--population")
      dir = v;
    else if (a == "--csv")
      csv = v;
    else if (a == "--x")
      xs = v;
    else if (a == "--y")
      ys = v;
    else if (a == "--threads")
      threads = std::max(1, std::atoi(v.c_str()));
    else if (a == "--subjects") {
      for (const auto& s : split(v, ','))
        if (!s.empty()) ids.push_back(s);
    } else {
      std::cerr << "exosuit sweep: bad argument '" << a << "'\n";
      help(std::cerr);
      return 2;
    }
  }
  if (dir.empty() || csv.empty()) {
    help(std::cerr);
    return 2;
  }
  SweepRequest req;
  req.design = designFile.empty() ? defaultDesign() : loadDesign(designFile);
  req.x = parseAxis(xs, req.design, "x");
  req.y = parseAxis(ys, req.design, "y");
  req.threads = threads;
  const auto pop = loadCablePopulation(dir, ids, 10);
  int lastPct = -1;
  const auto res = runSweep(*pop, req, nullptr, [&](int done, int total) {
    const int pct = 100 * done / total;
    if (pct / 10 != lastPct / 10) std::cerr << "sweep: " << pct << " %\n";
    lastPct = pct;
  });
  std::ofstream out(csv);
  if (!out) {
    std::cerr << "exosuit sweep: cannot write " << csv << "\n";
    return 1;
  }
  writeSweepCsv(*res, req.design, out);
  for (const auto& p : res->problems) std::cerr << "sweep: " << p << "\n";
  std::cout << "swept " << res->completed << " cells over " << pop->subjects.size()
            << " subjects; wrote " << csv << "\n";
  return 0;
}

const bool registered =
    registerCommand({"sweep", "grid over two cable point fractions (Paper III Fig. 5)", &run, 41});

}  // namespace
}  // namespace exo::cli
