// `exosuit inspect FILE...`: what a gait file holds — format, labels, rates, frames, duration,
// plates with their loaded intervals (Fy > 20 N), events stated by the file, and for marker
// trials the detected contacts (with their foot), gait events and strides per leg.
#include "commands.hpp"

#include "exo/error.hpp"
#include "exo/io.hpp"
#include "exo/trial_events.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

namespace exo::cli {
namespace {

constexpr double kLoadedN = 20.0;  ///< METHOD.md section 2: loaded while Fy > 20 N

std::string fmt(double v, int digits = 3) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

struct Interval {
  int first, last;  // 0-based rows, inclusive
  double peak;
};

std::vector<Interval> loadedIntervals(const ForcePlate& p) {
  std::vector<Interval> out;
  for (int r = 0; r < p.force.rows(); ++r) {
    const double fy = p.force(r, 1);
    if (!(fy > kLoadedN)) continue;
    if (out.empty() || out.back().last != r - 1)
      out.push_back({r, r, fy});
    else
      out.back().last = r, out.back().peak = std::max(out.back().peak, fy);
  }
  return out;
}

void printLabels(std::ostream& os, const std::vector<std::string>& labels, const char* what) {
  os << what << " (" << labels.size() << "):";
  std::size_t col = 4 + std::string(what).size();
  for (const auto& l : labels) {
    if (col + l.size() + 1 > 96) os << "\n   ", col = 3;
    os << ' ' << l;
    col += l.size() + 1;
  }
  os << "\n";
}

void printPlates(std::ostream& os, const std::vector<ForcePlate>& plates) {
  os << "plates: " << plates.size() << "\n";
  for (const auto& p : plates) {
    const double dur = p.rate > 0 ? p.force.rows() / p.rate : 0;
    os << "  " << p.name << ": " << fmt(p.rate, 1) << " Hz, " << p.force.rows() << " rows, "
       << fmt(dur) << " s from t = " << fmt(p.startTime) << " s";
    if (!p.corners.empty()) {
      double cx = 0, cz = 0;
      for (const auto& c : p.corners) cx += c.x(), cz += c.z();
      os << ", centre (" << fmt(cx / p.corners.size()) << ", " << fmt(cz / p.corners.size())
         << ") m";
    }
    if (p.type) os << ", type " << p.type;
    os << "\n";
    const auto iv = loadedIntervals(p);
    if (iv.empty()) {
      os << "    loaded (Fy > 20 N): never\n";
      continue;
    }
    os << "    loaded (Fy > 20 N):";
    for (std::size_t i = 0; i < iv.size(); ++i) {
      const auto& v = iv[i];
      os << (i ? ";" : "") << " rows " << v.first + 1 << "-" << v.last + 1 << " ("
         << fmt(p.startTime + v.first / p.rate) << "-" << fmt(p.startTime + v.last / p.rate)
         << " s, max " << fmt(v.peak, 0) << " N)";
    }
    os << "\n";
  }
}

const char* kindName(GaitEvent::Kind k) {
  return k == GaitEvent::Kind::InitialContact ? "initial contact" : "toe off";
}

/// Detected contacts, events and strides (events stage, exo::detectTrialEvents): each plate
/// contact with its assigned foot, plate ICs / toe-offs and Zeni events, strides per leg.
void printDetected(std::ostream& os, const Trial& t) {
  if (t.markers.empty() || t.frameCount < 4) return;
  TrialEvents ev;
  try {
    ev = detectTrialEvents(t);
  } catch (const InputError& e) {
    os << "detected events: not available (" << e.what() << ")\n";
    return;
  }
  if (!ev.feetFound) {
    os << "foot assignment: not possible (" << ev.whyNot << ")\n";
    os << "contacts (Fy > 20 N, foot unknown):";
    int n = 0;
    for (const auto& p : t.plates)
      for (const auto& v : loadedIntervals(p)) {
        os << "\n  " << p.name << ": " << fmt(p.startTime + v.first / p.rate) << "-"
           << fmt(p.startTime + v.last / p.rate) << " s, max " << fmt(v.peak, 0) << " N";
        ++n;
      }
    os << (n ? "\n" : " none\n");
    os << "detected events: none (no heel / toe landmarks)\n";
    return;
  }
  os << "events stage: marker set " << ev.markerSet->name << " (";
  for (std::size_t i = 0; i < ev.landmarks.used.size(); ++i)
    os << (i ? "; " : "") << ev.landmarks.used[i];
  os << ")\n";
  os << "contacts: " << ev.contacts.size() << "\n";
  for (const auto& c : ev.contacts) {
    os << "  " << c.plateName << ": " << fmt(c.start) << "-" << fmt(c.end) << " s, "
       << sideName(c.side) << " foot, max " << fmt(c.peakForce, 0) << " N, COP distance "
       << fmt(c.footDistance) << " m (other foot " << fmt(c.otherFootDistance) << " m)";
    if (c.clean)
      os << ", clean";
    else
      os << ", not clean" << (c.cleanStart ? "" : " (no IC)") << (c.cleanEnd ? "" : " (no TO)");
    if (!c.note.empty()) os << ": " << c.note;
    os << "\n";
  }
  os << "detected events: " << ev.events.events.size()
     << " (Zeni 2008 from markers: " << ev.zeni.size()
     << ", matched to plate events: " << ev.events.matches.size() << ", Zeni bias IC "
     << fmt(ev.events.icBias * 1000, 1) << " ms, TO " << fmt(ev.events.toBias * 1000, 1)
     << " ms)\n";
  for (const auto& e : ev.events.events)
    os << "  " << fmt(e.time) << " s  " << sideName(e.side) << ' ' << kindName(e.kind) << "  ("
       << e.source << ")\n";
  for (Side side : {Side::Right, Side::Left}) {
    const auto& st = ev.strides[static_cast<int>(side)];
    os << "strides " << sideName(side) << ": " << st.size() << "\n";
    for (const auto& s : st) {
      os << "  " << fmt(s.start) << "-" << fmt(s.end) << " s (" << fmt(s.end - s.start) << " s)";
      if (s.toeOff >= 0)
        os << ", toe off " << fmt(s.toeOff) << " s ("
           << fmt(100 * (s.toeOff - s.start) / (s.end - s.start), 1) << " %)";
      if (s.stanceOnPlate && s.plate >= 0 && s.plate < static_cast<int>(t.plates.size()))
        os << ", stance on " << t.plates[s.plate].name;
      os << "\n";
    }
  }
  for (const auto& w : ev.warnings) os << "events note: " << w << "\n";
  if (!ev.signalWarnings.empty())
    os << "events note: low-pass of the markers: " << ev.signalWarnings.size()
       << " note(s), first: " << ev.signalWarnings.front() << "\n";
}

/// Contacts and events: the events the file states, then what the events stage detects.
void printContactsAndEvents(std::ostream& os, const Trial& t) {
  os << "events (from the file): ";
  if (t.events.empty()) {
    os << "none\n";
  } else {
    os << t.events.size() << "\n";
    for (const auto& e : t.events)
      os << "  " << fmt(e.time) << " s  " << sideName(e.side) << ' ' << kindName(e.kind) << "  ("
         << e.source << ")\n";
  }
  printDetected(os, t);
}

void printTrial(std::ostream& os, const Trial& t) {
  os << "format: " << t.format << "\n";
  os << "name: " << t.name << "\n";
  os << "files:";
  for (const auto& f : t.files) os << ' ' << f;
  os << "\n";
  const double dur = t.markerRate > 0 ? (t.frameCount - 1) / t.markerRate : 0;
  os << "markers: " << t.markers.size() << " at " << fmt(t.markerRate, 2) << " Hz, " << t.frameCount
     << " frames, " << fmt(dur) << " s (t = " << fmt(t.startTime) << " .. "
     << fmt(t.startTime + dur) << " s)\n";
  std::vector<std::string> labels;
  for (const auto& m : t.markers) labels.push_back(m.label);
  printLabels(os, labels, "labels");
  std::ostringstream gaps;
  for (const auto& m : t.markers) {
    int missing = 0;
    for (int r = 0; r < m.xyz.rows(); ++r) missing += std::isnan(m.xyz(r, 0)) ? 1 : 0;
    if (missing) gaps << ' ' << m.label << " (" << missing << ")";
  }
  os << "missing samples (frames):" << (gaps.str().empty() ? " none" : gaps.str()) << "\n";
  printPlates(os, t.plates);
  printContactsAndEvents(os, t);
  if (t.subject)
    os << "subject: " << t.subject->id << ", height " << fmt(t.subject->height) << " m, mass "
       << fmt(t.subject->mass, 2) << " kg\n";
  for (const auto& c : t.curves)
    os << "curves: " << c.source << " (" << c.columns.size() << " columns, " << c.abscissa.size()
       << " rows)\n";
  for (const auto& w : t.warnings) os << "note: " << w << "\n";
}

void printCurves(std::ostream& os, const CurveTable& c, const std::string& kind) {
  os << "format: " << kind << "\n";
  const Eigen::Index n = c.abscissa.size();
  os << "rows: " << n << ", " << c.abscissaName << " " << fmt(c.abscissa(0), 4) << " .. "
     << fmt(c.abscissa(n - 1), 4);
  if (c.abscissaName == "time" && n > 1)
    os << " s, " << fmt((n - 1) / (c.abscissa(n - 1) - c.abscissa(0)), 2) << " Hz";
  os << (c.inDegrees ? ", angles in degrees" : "") << "\n";
  printLabels(os, c.columns, "columns");
  std::ostringstream nan;
  for (std::size_t k = 0; k < c.columns.size(); ++k) {
    const auto cnt = c.values.col(static_cast<Eigen::Index>(k)).array().isNaN().count();
    if (cnt) nan << ' ' << c.columns[k] << " (" << cnt << ")";
  }
  os << "NaN fields:" << (nan.str().empty() ? " none" : nan.str()) << "\n";
}

std::string detectFormatOrEmpty(const std::string& path) {
  try {
    return detectFormat(path);
  } catch (const InputError&) {
    return {};
  }
}

int inspectOne(const std::vector<std::string>& files) {
  std::ostream& os = std::cout;
  const std::string kind = files.size() == 1 ? detectFormat(files[0]) : std::string("trial");
  os << "== " << files[0];
  for (std::size_t i = 1; i < files.size(); ++i) os << " + " << files[i];
  os << "\n";
  if (kind == "WBDS-curves") {
    printCurves(os, readWbdsCurves(files[0]), "WBDS mean curves (per cent of stride)");
  } else if (kind == "subjects-csv") {
    const auto subs = readSubjectsCsv(files[0]);
    os << "format: subjects table\nsubjects: " << subs.size() << "\n";
    for (const auto& s : subs)
      os << "  " << s.id << ": "
         << (s.sex == Sex::Male     ? "M"
             : s.sex == Sex::Female ? "F"
                                    : "?")
         << ", age " << fmt(s.age, 0) << ", height " << fmt(s.height) << " m, mass "
         << fmt(s.mass, 2) << " kg\n";
  } else if (kind == "external-loads-xml") {
    const auto loads = readExternalLoadsXml(files[0]);
    os << "format: OpenSim ExternalLoads\nloads: " << loads.size() << "\n";
    for (const auto& l : loads)
      os << "  " << l.name << ": body " << l.appliedToBody << ", force " << l.forceIdentifier
         << "xyz, point " << l.pointIdentifier << "xyz, torque "
         << (l.torqueIdentifier.empty() ? "-" : l.torqueIdentifier + "xyz") << "\n";
  } else if (kind == "mot") {
    const CurveTable c = readMotSto(files[0]);
    printCurves(os, c, "OpenSim .mot/.sto");
    // A GRF table: show its reactions as plates (loads from the .xml beside it or the columns).
    std::vector<ExternalLoad> loads;
    const std::string dot = files[0].substr(0, files[0].find_last_of('.'));
    if (detectFormatOrEmpty(dot + ".xml") == "external-loads-xml") {
      loads = readExternalLoadsXml(dot + ".xml");
      os << "external loads: " << dot << ".xml\n";
    } else {
      loads = externalLoadsFromColumns(c);
    }
    if (!loads.empty()) {
      Trial t;
      addGroundReactionsFromMot(c, loads, t);
      printPlates(os, t.plates);
    }
  } else if (kind == "forces") {
    Trial t;
    readBmclabForces(files[0], t);
    os << "format: BMClab .forces\n";
    printPlates(os, t.plates);
    for (const auto& w : t.warnings) os << "note: " << w << "\n";
  } else {
    printTrial(os, loadTrial(files));
  }
  return 0;
}

int run(const Args& args) {
  std::vector<std::string> files;
  bool together = false;
  for (const auto& a : args) {
    if (a == "--help" || a == "-h") {
      std::cout
          << "usage: exosuit inspect [--together] FILE...\n\n"
             "Prints what each file holds: format, labels, marker rate, frames, duration,\n"
             "plates with their loaded intervals (Fy > 20 N), the events the file states and,\n"
             "for marker trials, the detected plate contacts with their foot, gait events\n"
             "(plate ICs / toe-offs, Zeni 2008 from the markers) and strides per leg.\n"
             "Companion files (WBDS grf beside its mkr, .forces/.mot beside a .trc) are found\n"
             "automatically. --together: all FILEs form one trial (e.g. a .trc, a GRF .mot and\n"
             "its ExternalLoads .xml).\n";
      return 0;
    }
    if (a == "--together")
      together = true;
    else if (!a.empty() && a[0] == '-') {
      std::cerr << "exosuit inspect: unknown option '" << a << "'\n";
      return 2;
    } else
      files.push_back(a);
  }
  if (files.empty()) {
    std::cerr << "usage: exosuit inspect [--together] FILE...\n";
    return 2;
  }
  if (together) return inspectOne(files);
  int rc = 0;
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (i) std::cout << "\n";
    try {
      inspectOne({files[i]});
    } catch (const InputError& e) {
      std::cerr << "exosuit inspect: " << e.what() << "\n";
      rc = 1;
    }
  }
  return rc;
}

const bool registered = registerCommand(
    {"inspect", "describe gait files: format, markers, rates, plates and loaded intervals", &run,
     10});

}  // namespace
}  // namespace exo::cli
