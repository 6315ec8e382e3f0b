// `exosuit cables`: cable paths, extensions, tensions and motor demands of a design over a
// population, as CSV (every curve per subject plus mean and SD) and a per-subject summary.
#include "commands.hpp"

#include "exo/cable.hpp"
#include "exo/design.hpp"

#include <fstream>
#include <iostream>
#include <sstream>

namespace exo::cli {
namespace {

void help(std::ostream& os) {
  os << "usage: exosuit cables [--design FILE] --population DIR --csv OUT [--subjects ID,ID]\n"
        "                      [--print-design]\n"
        "  --design FILE     design JSON (docs/design-format.md); default: METHOD.md section 8\n"
        "  --population DIR  population folder (subjects.csv + trials, e.g. shared/data/wbds)\n"
        "  --csv OUT         every curve per subject and subsystem, with mean and sd rows\n"
        "  --subjects LIST   only these subject ids (comma separated)\n"
        "  --print-design    write the design used as JSON to stdout and exit\n";
}

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

int run(const Args& args) {
  std::string designFile, dir, csv;
  std::vector<std::string> ids;
  bool printDesign = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string* {
      if (i + 1 >= args.size()) return nullptr;
      return &args[++i];
    };
    const std::string* v = nullptr;
    if (a == "--help" || a == "-h") {
      help(std::cout);
      return 0;
    } else if (a == "--print-design") {
      printDesign = true;
    } else if ((a == "--design" || a == "--population" || a == "--csv" || a == "--subjects") &&
               (v = value()) != nullptr) {
      if (a == "--design") designFile = *v;
      if (a == "--population") dir = *v;
      if (a == "--csv") csv = *v;
      if (a == "--subjects") ids = splitList(*v);
    } else {
      std::cerr << "exosuit cables: bad argument '" << a << "'\n";
      help(std::cerr);
      return 2;
    }
  }
  const Design design = designFile.empty() ? defaultDesign() : loadDesign(designFile);
  if (printDesign) {
    std::cout << toJson(design);
    return 0;
  }
  if (dir.empty() || csv.empty()) {
    help(std::cerr);
    return 2;
  }
  const auto pop = loadCablePopulation(dir, ids, 10);
  CableEvaluator ev(pop);
  const auto res = ev.evaluate(design);
  std::ofstream out(csv);
  if (!out) {
    std::cerr << "exosuit cables: cannot write " << csv << "\n";
    return 1;
  }
  writeCableCsv(*res, out);
  std::cout << "design: " << design.name << (designFile.empty() ? " (built-in)" : "") << "\n";
  for (const CableSubject& s : pop->subjects)
    for (const std::string& n : s.notes) std::cout << "note: subject " << s.id << ": " << n << "\n";
  writeCableSummary(*res, std::cout);
  std::cout << "wrote " << csv << "\n";
  return 0;
}

const bool registered = registerCommand(
    {"cables", "cable extensions, tensions and motor demands of a design (CSV)", &run, 40});

}  // namespace
}  // namespace exo::cli
