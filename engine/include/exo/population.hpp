#pragma once
/// \file population.hpp
/// A population of subjects loaded from a folder, computed on all cores, with kinematics and
/// dynamics cached so that later design edits never recompute them.
///
/// Folder layout (docs/dynamics.md, "Population folders"):
/// - `subjects.csv` with the columns (case-insensitive, any order, extra columns ignored)
///   `id` (or `Subject`), `sex` (F/M), `age` (years), `height` (m; `Height_m`, or `height_cm`),
///   `mass` (kg; `Mass_kg`) and `Files`: the subject's trials, relative to the folder, separated
///   by `;`; the files of one trial joined by `+` (e.g. `walk1.trc+walk1.mot;walk2.c3d`). A
///   trial given by one file finds its partner files beside it (loadTrial).
///   Optional `Reference` column: `ang.txt+knt.txt` style WBDS curve files for the angle-driven
///   source and the reference comparison.
/// - Without a `Files` column (the WBDS folder as published), files are found by the WBDS naming
///   pattern: `WBDS<id>walkO01Cmkr.txt` (+ `grf`) as the trial and `WBDS<id>walkOCang.txt` /
///   `WBDS<id>walkOCknt.txt` as reference curves (ids as in the Subject column, e.g. 27).
/// Thread contract: `Population` is a plain value. `computePopulation` runs subjects on a pool of
/// std::thread workers; `DynamicsCache` is internally locked and may be shared by threads.

#include "exo/pipeline.hpp"

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace exo {

/// One subject of a population folder.
struct PopulationSubject {
  SubjectInfo info;
  std::vector<std::vector<std::string>> trials;  ///< absolute paths, one list per trial
  std::string angFile, kntFile;                  ///< reference curves (may be empty)
};

struct Population {
  std::string folder;
  std::vector<PopulationSubject> subjects;
  std::vector<std::string> warnings;  ///< missing files, unusable rows
};

/// Reads `<folder>/subjects.csv` and locates every subject's files. Subjects whose files are
/// missing are kept with a warning (their computation then reports the error). Throws
/// InputError if the folder has no subjects.csv or the table has no usable row.
Population loadPopulation(const std::string& folder);

/// Which kinematic source to compute.
enum class PopulationSource { MarkerDriven, AngleDriven };

/// One subject's outcome: a result, or the error that stopped it (the others still compute).
struct SubjectOutcome {
  SubjectInfo subject;
  std::shared_ptr<const SubjectResult> result;  ///< null when `error` is set
  std::string error;
  double seconds = 0;  ///< wall time of this subject's computation (0 when cached)
  bool fromCache = false;
};

/// Population mean ± SD over subjects (each subject enters with its stride-mean curve), per
/// side and joint, for every moment frame: [frame][side][joint], N·m/kg.
struct PopulationResult {
  PopulationSource source = PopulationSource::MarkerDriven;
  std::vector<SubjectOutcome> subjects;
  std::array<std::array<std::array<CurveStats, kJointCount>, 2>, 3> moment;
  const CurveStats& meanMoment(Side s, Joint j, MomentFrame f = MomentFrame::Distal) const {
    return moment[static_cast<int>(f)][static_cast<int>(s)][static_cast<int>(j)];
  }
  int strideCount() const;
};

/// In-memory cache of subject results keyed by source, files (path, size, modification time),
/// subject fields and options. Design edits (cable, synergy) never touch these inputs, so their
/// recomputation reuses every entry.
class DynamicsCache {
 public:
  std::shared_ptr<const SubjectResult> find(const std::string& key) const;
  void store(const std::string& key, std::shared_ptr<const SubjectResult> r);
  std::size_t size() const;
  void clear();

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const SubjectResult>> entries_;
};

struct PopulationOptions {
  PipelineOptions pipeline;
  PopulationSource source = PopulationSource::MarkerDriven;
  int threads = 0;  ///< worker threads; ≤ 0 = std::thread::hardware_concurrency()
};

/// Computes every subject (marker-driven: its first trial; angle-driven: its reference curves,
/// with the marker-driven result of its trial for lengths, stride time and phase when it has
/// one). Errors are caught per subject. `cache` may be null.
PopulationResult computePopulation(const Population& pop, const PopulationOptions& options,
                                   DynamicsCache* cache = nullptr);

/// The mean ± SD over subjects of a finished result (recomputed from `subjects`).
void summarizePopulation(PopulationResult& r);

}  // namespace exo
