// Format detection and the loadTrial dispatcher.
#include "exo/io.hpp"
#include "io/text_util.hpp"

#include <filesystem>
#include <fstream>

#include "exo/c3d.hpp"

namespace exo {
namespace {

namespace fs = std::filesystem;

std::string head(const std::string& path, std::size_t bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, -1, -1, -1, ""}, "cannot open the file");
  std::string s(bytes, '\0');
  in.read(s.data(), static_cast<std::streamsize>(bytes));
  s.resize(static_cast<std::size_t>(in.gcount()));
  return s;
}

std::string extension(const std::string& path) {
  return io::lower(fs::path(path).extension().string());
}

std::string firstLine(const std::string& h, bool skipHash) {
  io::LineCursor cur(h);
  std::string_view l;
  while (cur.nextNonBlank(l)) {
    if (skipHash && io::startsWith(io::trim(l), "#")) continue;
    return std::string(io::trim(l));
  }
  return {};
}

bool exists(const std::string& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

std::string sibling(const std::string& path, const std::string& newName) {
  return (fs::path(path).parent_path() / newName).string();
}

}  // namespace

std::string detectFormat(const std::string& path) {
  const std::string h = head(path, 8192);
  const std::string ext = extension(path);
  if (ext == ".c3d") return "c3d";
  if (ext == ".trc" || io::startsWith(h, "PathFileType")) return "trc";
  if (ext == ".forces" || io::startsWith(io::trim(h), "[Force Data]")) return "forces";
  if (ext == ".mot" || ext == ".sto") return "mot";
  if (ext == ".xml")
    return h.find("<ExternalLoads") != std::string::npos ? "external-loads-xml" : "";
  if (ext == ".txt") {
    const std::string l = firstLine(h, false);
    if (io::startsWith(l, "Time\t") || io::startsWith(l, "Time ")) {
      if (l.find("Fx1") != std::string::npos && l.find("COPx1") != std::string::npos)
        return "WBDS-grf";
      if (l.find("Moment") != std::string::npos || l.find("Angle") != std::string::npos ||
          l.find("GRF") != std::string::npos)
        return "WBDS-curves";
      if (l.find("X\t") != std::string::npos) return "WBDS-mkr";
    }
    if (io::startsWith(l, "'FRAME'")) return "winter-2d";
    if (h.find("endheader") != std::string::npos) return "mot";
    return "";
  }
  if (ext == ".csv") {
    const std::string l = io::lower(firstLine(h, true));
    if (io::startsWith(l, "time,") || l == "time") return "csv-trial";
    if ((io::startsWith(l, "subject") || io::startsWith(l, "id")) &&
        l.find("mass") != std::string::npos)
      return "subjects-csv";
    return "";
  }
  // Unknown extension: a few content signatures.
  if (h.size() >= 2 && static_cast<unsigned char>(h[1]) == 0x50) return "c3d";
  if (h.find("endheader") != std::string::npos) return "mot";
  return "";
}

Trial loadTrial(const std::vector<std::string>& files) {
  if (files.empty()) throw InputError({"", -1, -1, -1, ""}, "no input file given");
  std::vector<std::string> kinds;
  for (const auto& f : files) {
    const std::string k = detectFormat(f);
    if (k.empty())
      throw InputError(
          {f, -1, -1, -1, ""},
          "unknown file format (expected WBDS *mkr.txt/*grf.txt, .trc, .forces, .mot/.sto, "
          "ExternalLoads .xml, .c3d or the project's .csv)");
    kinds.push_back(k);
  }
  auto take = [&](const std::string& kind) {
    std::vector<std::string> r;
    for (std::size_t i = 0; i < files.size(); ++i)
      if (kinds[i] == kind) r.push_back(files[i]);
    return r;
  };
  auto tooMany = [&](const std::vector<std::string>& v, const char* what) {
    if (v.size() > 1)
      throw InputError({v[1], -1, -1, -1, ""},
                       std::string("more than one ") + what + " file given");
  };
  const auto c3d = take("c3d"), mkr = take("WBDS-mkr"), grf = take("WBDS-grf"), trc = take("trc"),
             forces = take("forces"), mot = take("mot"), xml = take("external-loads-xml"),
             csv = take("csv-trial"), winter = take("winter-2d"), curves = take("WBDS-curves"),
             subjects = take("subjects-csv");
  for (auto* v : {&c3d, &mkr, &grf, &trc, &forces, &mot, &xml, &csv, &winter}) tooMany(*v, "such");
  const int primaries = static_cast<int>(!c3d.empty()) +
                        static_cast<int>(!mkr.empty() || !grf.empty()) +
                        static_cast<int>(!trc.empty()) + static_cast<int>(!csv.empty()) +
                        static_cast<int>(!winter.empty());
  if (primaries > 1)
    throw InputError({files[1], -1, -1, -1, ""}, "files of different trial formats given together");

  Trial t;
  if (!c3d.empty()) {
    if (files.size() > 1)
      throw InputError({files[1], -1, -1, -1, ""}, "a .c3d trial takes no other file");
    t = readC3d(c3d[0]);
  } else if (!mkr.empty() || !grf.empty()) {
    std::string m = mkr.empty() ? "" : mkr[0], g = grf.empty() ? "" : grf[0];
    if (m.empty()) {
      const std::string b = io::baseName(g);
      const std::string guess =
          io::endsWith(b, "grf.txt") ? sibling(g, b.substr(0, b.size() - 7) + "mkr.txt") : "";
      if (guess.empty() || !exists(guess))
        throw InputError({g, -1, -1, -1, ""},
                         "a WBDS grf file needs its mkr file (not found beside it)");
      m = guess;
    }
    if (g.empty()) {
      const std::string b = io::baseName(m);
      if (io::endsWith(b, "mkr.txt")) {
        const std::string guess = sibling(m, b.substr(0, b.size() - 7) + "grf.txt");
        if (exists(guess)) g = guess;
      }
    }
    if (!forces.empty() || !mot.empty() || !xml.empty())
      throw InputError({files[1], -1, -1, -1, ""}, "a WBDS trial takes only its grf file");
    t = readWbdsTrial(m, g);
  } else if (!trc.empty()) {
    t = readTrc(trc[0]);
    if (!forces.empty() && !mot.empty())
      throw InputError({mot[0], -1, -1, -1, ""}, "give either a .forces or a GRF .mot, not both");
    std::string fo = forces.empty() ? "" : forces[0], mo = mot.empty() ? "" : mot[0];
    std::string x = xml.empty() ? "" : xml[0];
    if (fo.empty() && mo.empty()) {
      const std::string s = sibling(trc[0], io::stem(trc[0]));
      if (exists(s + ".forces"))
        fo = s + ".forces";
      else if (exists(s + ".mot"))
        mo = s + ".mot";
    }
    if (!fo.empty()) {
      if (!x.empty())
        throw InputError({x, -1, -1, -1, ""},
                         "an ExternalLoads .xml goes with a .mot, not a .forces");
      readBmclabForces(fo, t);
    } else if (!mo.empty()) {
      const CurveTable table = readMotSto(mo);
      if (x.empty()) {
        const std::string s = sibling(mo, io::stem(mo)) + ".xml";
        if (exists(s)) x = s;
      }
      std::vector<ExternalLoad> loads;
      if (!x.empty()) {
        loads = readExternalLoadsXml(x);
        t.files.push_back(x);
      } else {
        loads = externalLoadsFromColumns(table);
        if (loads.empty())
          throw InputError(
              {mo, -1, -1, -1, ""},
              "no ground-reaction columns (<id>vx/vy/vz, <id>px/py/pz) and no ExternalLoads .xml");
        t.warnings.push_back(mo + ": no ExternalLoads .xml; loads inferred from the column names");
      }
      addGroundReactionsFromMot(table, loads, t);
    } else if (!x.empty()) {
      throw InputError({x, -1, -1, -1, ""}, "an ExternalLoads .xml needs its GRF .mot");
    }
  } else if (!csv.empty()) {
    if (!forces.empty() || !mot.empty() || !xml.empty())
      throw InputError({files[1], -1, -1, -1, ""}, "a .csv trial takes no other trial file");
    t = readCsvTrial(csv[0]);
  } else if (!winter.empty()) {
    if (files.size() > 1)
      throw InputError({files[1], -1, -1, -1, ""}, "a Winter table takes no other file");
    t = readWinterTable(winter[0]);
  } else {
    throw InputError(
        {files[0], -1, -1, -1, ""},
        "no trial file among the inputs (a marker file: WBDS *mkr.txt, .trc, .c3d or .csv)");
  }
  for (const auto& c : curves) {
    t.curves.push_back(readWbdsCurves(c));
    t.files.push_back(c);
  }
  if (!subjects.empty()) {
    tooMany(subjects, "subjects");
    const auto subs = readSubjectsCsv(subjects[0]);
    // WBDS names carry the subject number: WBDS<nn>walk...
    std::string id;
    if (io::startsWith(t.name, "WBDS")) {
      std::size_t i = 4;
      while (i < t.name.size() && t.name[i] >= '0' && t.name[i] <= '9') id += t.name[i++];
    }
    for (const auto& s : subs)
      if (s.id == id || (subs.size() == 1)) t.subject = s;
    if (!t.subject)
      throw InputError({subjects[0], -1, -1, -1, "Subject"},
                       "no row for the trial's subject '" + id + "'");
    t.files.push_back(subjects[0]);
  }
  return t;
}

}  // namespace exo
