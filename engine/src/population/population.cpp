// Population folders (subjects.csv + trials), the result cache and the worker pool.
#include "exo/population.hpp"

#include "exo/error.hpp"
#include "exo/io.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace exo {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return {};
  const auto b = s.find_last_not_of(" \t\r\n");
  return s.substr(a, b - a + 1);
}

/// One CSV line split on commas, double quotes honoured ("" inside quotes = ").
std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
        out.back() += '"', ++i;
      else if (c == '"')
        quoted = false;
      else
        out.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  for (auto& f : out) f = trim(f);
  return out;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::stringstream ss(s);
  while (std::getline(ss, cur, sep))
    if (!trim(cur).empty()) out.push_back(trim(cur));
  return out;
}

/// Files and Reference columns of subjects.csv by subject id (empty map when absent).
struct FileColumns {
  bool hasFiles = false;
  std::map<std::string, std::string> files, reference;
};

FileColumns readFileColumns(const std::string& path) {
  FileColumns fc;
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    header = splitCsvLine(line);
    break;
  }
  int cId = -1, cFiles = -1, cRef = -1;
  for (std::size_t i = 0; i < header.size(); ++i) {
    const std::string l = lower(header[i]);
    if (l == "subject" || l == "id" || l == "subject_id") cId = static_cast<int>(i);
    if (l == "files" || l == "trials") cFiles = static_cast<int>(i);
    if (l == "reference" || l == "references") cRef = static_cast<int>(i);
  }
  fc.hasFiles = cFiles >= 0;
  if (cId < 0) return fc;
  while (std::getline(in, line)) {
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    const auto f = splitCsvLine(line);
    if (cId >= static_cast<int>(f.size())) continue;
    if (cFiles >= 0 && cFiles < static_cast<int>(f.size())) fc.files[f[cId]] = f[cFiles];
    if (cRef >= 0 && cRef < static_cast<int>(f.size())) fc.reference[f[cId]] = f[cRef];
  }
  return fc;
}

std::string fileStamp(const std::string& path) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  std::string out = path;
  if (ec) {
    out += "@missing";
    return out;
  }
  const auto t = fs::last_write_time(path, ec).time_since_epoch().count();
  out += '@';
  out += std::to_string(size);
  out += ':';
  out += std::to_string(t);
  return out;
}

std::string optionsKey(const PipelineOptions& o) {
  std::ostringstream k;
  k.precision(17);
  k << o.signal.markers.order << '/' << o.signal.markers.cutoff << '/' << o.signal.markers.padding
    << '|' << o.signal.plates.order << '/' << o.signal.plates.cutoff << '/'
    << o.signal.plates.padding << '|' << o.signal.maxGap << '/' << o.signal.copThreshold << '/'
    << o.signal.resamplePlates << '|' << o.events.forceThreshold << '/' << o.events.maxDip << '/'
    << o.events.minContact << '/' << o.events.abruptDropForce << '/' << o.events.partialFraction
    << '|' << static_cast<int>(o.table) << '|' << o.dynamics.gyroscopic << '|' << o.markerSet << '|'
    << o.defaultCycleDuration << '/' << o.defaultSpeed << '/' << o.massTolerance;
  return k.str();
}

std::string subjectKey(const SubjectInfo& s) {
  std::ostringstream k;
  k.precision(17);
  k << s.id << '/' << static_cast<int>(s.sex) << '/' << s.age << '/' << s.height << '/' << s.mass;
  return k.str();
}

}  // namespace

Population loadPopulation(const std::string& folder) {
  const fs::path dir(folder);
  const fs::path csv = dir / "subjects.csv";
  if (!fs::is_regular_file(csv))
    throw InputError({folder, -1, -1, -1, "subjects.csv"},
                     "population folder has no subjects.csv (documented in docs/dynamics.md)");
  Population pop;
  pop.folder = folder;
  const std::vector<SubjectInfo> infos = readSubjectsCsv(csv.string());
  if (infos.empty())
    throw InputError({csv.string(), -1, -1, -1, "subjects"}, "the subjects table has no rows");
  const FileColumns fc = readFileColumns(csv.string());
  for (const SubjectInfo& info : infos) {
    PopulationSubject ps;
    ps.info = info;
    auto abs = [&](const std::string& f) { return (dir / f).lexically_normal().string(); };
    if (fc.hasFiles) {
      auto it = fc.files.find(info.id);
      if (it != fc.files.end())
        for (const auto& trial : split(it->second, ';')) {
          std::vector<std::string> files;
          for (const auto& f : split(trial, '+')) files.push_back(abs(f));
          ps.trials.push_back(files);
        }
      auto rt = fc.reference.find(info.id);
      if (rt != fc.reference.end())
        for (const auto& f : split(rt->second, '+')) {
          const std::string p = abs(f);
          if (lower(p).find("ang") != std::string::npos)
            ps.angFile = p;
          else
            ps.kntFile = p;
        }
    } else {
      // WBDS naming pattern.
      const std::string stem = "WBDS" + info.id;
      const std::string mkr = abs(stem + "walkO01Cmkr.txt"), grf = abs(stem + "walkO01Cgrf.txt");
      if (fs::is_regular_file(mkr))
        ps.trials.push_back(fs::is_regular_file(grf) ? std::vector<std::string>{mkr, grf}
                                                     : std::vector<std::string>{mkr});
      if (fs::is_regular_file(abs(stem + "walkOCang.txt")))
        ps.angFile = abs(stem + "walkOCang.txt");
      if (fs::is_regular_file(abs(stem + "walkOCknt.txt")))
        ps.kntFile = abs(stem + "walkOCknt.txt");
    }
    for (const auto& trial : ps.trials)
      for (const auto& f : trial)
        if (!fs::is_regular_file(f))
          pop.warnings.push_back("subject " + info.id + ": trial file " + f + " not found");
    if (ps.trials.empty() && ps.angFile.empty())
      pop.warnings.push_back("subject " + info.id + ": no trial files and no reference curves");
    pop.subjects.push_back(std::move(ps));
  }
  return pop;
}

std::shared_ptr<const SubjectResult> DynamicsCache::find(const std::string& key) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = entries_.find(key);
  return it == entries_.end() ? nullptr : it->second;
}

void DynamicsCache::store(const std::string& key, std::shared_ptr<const SubjectResult> r) {
  std::lock_guard<std::mutex> lock(mutex_);
  entries_[key] = std::move(r);
}

std::size_t DynamicsCache::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return entries_.size();
}

void DynamicsCache::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  entries_.clear();
}

int PopulationResult::strideCount() const {
  int n = 0;
  for (const auto& s : subjects)
    if (s.result)
      for (const auto& leg : s.result->legs) n += static_cast<int>(leg.used.size());
  return n;
}

void summarizePopulation(PopulationResult& r) {
  for (int f = 0; f < 3; ++f)
    for (int side = 0; side < 2; ++side)
      for (int j = 0; j < kJointCount; ++j) {
        std::vector<const CycleCurves*> c;
        for (const auto& s : r.subjects) {
          if (!s.result) continue;
          const LegResult& leg = s.result->legs[side];
          if (!leg.hasStrides()) continue;
          c.push_back(&leg.meanMoment(static_cast<Joint>(j), static_cast<MomentFrame>(f)).mean);
        }
        r.moment[f][side][j] = curveStats(c);
      }
}

namespace {

std::shared_ptr<const SubjectResult> markerDrivenCached(const PopulationSubject& ps,
                                                        const PipelineOptions& opt,
                                                        DynamicsCache* cache, bool& hit) {
  if (ps.trials.empty())
    throw InputError({ps.info.id, -1, -1, -1, "Files"}, "subject has no trial files");
  std::string key = "marker|";
  key += subjectKey(ps.info);
  key += '|';
  key += optionsKey(opt);
  for (const auto& f : ps.trials.front()) {
    key += '|';
    key += fileStamp(f);
  }
  if (cache)
    if (auto r = cache->find(key)) {
      hit = true;
      return r;
    }
  Trial raw = loadTrial(ps.trials.front());
  auto r = runMarkerDriven(raw, ps.info, opt);
  if (cache) cache->store(key, r);
  return r;
}

SubjectOutcome computeOne(const PopulationSubject& ps, const PopulationOptions& o,
                          DynamicsCache* cache) {
  SubjectOutcome out;
  out.subject = ps.info;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    bool hit = false;
    if (o.source == PopulationSource::MarkerDriven) {
      out.result = markerDrivenCached(ps, o.pipeline, cache, hit);
    } else {
      if (ps.angFile.empty() || ps.kntFile.empty())
        throw InputError({ps.info.id, -1, -1, -1, "Reference"},
                         "angle-driven source needs the subject's ang and knt curve files");
      std::string key = "angle|";
      for (const std::string& part : {subjectKey(ps.info), optionsKey(o.pipeline),
                                      fileStamp(ps.angFile), fileStamp(ps.kntFile)}) {
        key += part;
        key += '|';
      }
      if (cache) {
        if (auto r = cache->find(key)) out.result = r, hit = true;
      }
      if (!out.result) {
        AngleDrivenInput in;
        in.ang = readWbdsCurves(ps.angFile);
        in.knt = readWbdsCurves(ps.kntFile);
        std::string note;
        if (!ps.trials.empty()) {
          try {
            bool h2 = false;
            in.measured = markerDrivenCached(ps, o.pipeline, cache, h2);
          } catch (const std::exception& e) {
            note = std::string("raw trial not usable for lengths and timing: ") + e.what();
          }
        }
        auto r = runAngleDriven(in, ps.info, o.pipeline);
        if (!note.empty()) {
          auto copy = std::make_shared<SubjectResult>(*r);
          copy->warnings.push_back(note);
          r = copy;
        }
        if (in.measured) key += "measured";
        if (cache) cache->store(key, r);
        out.result = r;
      }
    }
    out.fromCache = hit;
  } catch (const std::exception& e) {
    out.error = e.what();
    out.result = nullptr;
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace

PopulationResult computePopulation(const Population& pop, const PopulationOptions& o,
                                   DynamicsCache* cache) {
  PopulationResult r;
  r.source = o.source;
  r.subjects.resize(pop.subjects.size());
  int threads = o.threads > 0 ? o.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, std::max(1, static_cast<int>(pop.subjects.size())));
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < pop.subjects.size(); i = next++)
      r.subjects[i] = computeOne(pop.subjects[i], o, cache);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  summarizePopulation(r);
  return r;
}

}  // namespace exo
