// The real engine pipeline behind the workbench: reads a population folder (WBDS layout:
// subjects.csv + WBDS<id>walk…mkr.txt / grf.txt) or trial files, runs the engine stages that
// exist in this build and translates their results into the GUI snapshot. Runs on the engine
// thread. The translation only copies and reshapes engine results; it computes no biomechanics.
#include "engine_worker.hpp"

#include "exo/anthropometry.hpp"
#include "exo/body.hpp"
#include "exo/c3d.hpp"
#include "exo/error.hpp"
#include "exo/events.hpp"
#include "exo/io.hpp"
#include "exo/markerset.hpp"
#include "exo/signal.hpp"
#if __has_include("exo/pipeline.hpp")
#include "exo/pipeline.hpp"
#define EXO_GUI_HAS_PIPELINE 1
#endif

#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QRegularExpression>

#include <map>

namespace exo::app {

namespace {

struct TrialFiles {
  std::string id;                  ///< subject id ("27")
  std::vector<std::string> files;  ///< what loadTrial gets
};

/// The first raw walking trial of every WBDS subject in `dir`, by subject id.
std::vector<TrialFiles> scanWbds(const QString& dir) {
  const QStringList mkr = QDir(dir).entryList({"WBDS*mkr.txt"}, QDir::Files, QDir::Name);
  static const QRegularExpression re("^WBDS(\\d+)walk.*mkr\\.txt$");
  std::map<std::string, TrialFiles> byId;
  for (const QString& f : mkr) {
    const auto m = re.match(f);
    if (!m.hasMatch()) continue;
    const std::string id = m.captured(1).toStdString();
    if (byId.count(id)) continue;
    TrialFiles t;
    t.id = id;
    t.files.push_back(QDir(dir).filePath(f).toStdString());
    byId[id] = t;
  }
  std::vector<TrialFiles> out;
  for (auto& [id, t] : byId) out.push_back(t);
  return out;
}

const SubjectInfo* findSubject(const std::vector<SubjectInfo>& all, const std::string& id) {
  for (const SubjectInfo& s : all) {
    if (s.id == id) return &s;
    // WBDS subjects.csv spells ids as "WBDS27" or "27"
    if (s.id.size() > id.size() && s.id.compare(s.id.size() - id.size(), id.size(), id) == 0 &&
        !std::isdigit(static_cast<unsigned char>(s.id[s.id.size() - id.size() - 1])))
      return &s;
  }
  return nullptr;
}

/// Samples a per-frame plate track onto the kinematic frames (nearest row on the trial clock).
Track onKinematicClock(const Track& t, double tStart, double rate, const Kinematics& k) {
  Track out = Track::Zero(k.frameCount, 3);
  for (int f = 0; f < k.frameCount; ++f) {
    const long row = std::lround((k.timeOf(f) - tStart) * rate);
    if (row >= 0 && row < t.rows()) out.row(f) = t.row(row);
    else out.row(f).setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  return out;
}

std::vector<widgets::SegmentRow> segmentRows(const Kinematics& k, const BodyModel* body) {
  std::vector<widgets::SegmentRow> rows;
  for (int i = 0; i < kSegmentCount; ++i) {
    widgets::SegmentRow r;
    const auto s = static_cast<SegmentId>(i);
    r.segment = QString::fromUtf8(segmentName(s));
    r.length = k.segment(s).length;
    r.mass = body ? body->segments[static_cast<std::size_t>(i)].mass
                  : std::numeric_limits<double>::quiet_NaN();
    const double L = body ? body->segments[static_cast<std::size_t>(i)].length : 0;
    r.comFraction = body && L > 0 ? body->segments[static_cast<std::size_t>(i)].com.norm() / L
                                  : std::numeric_limits<double>::quiet_NaN();
    rows.push_back(r);
  }
  return rows;
}

/// Reads one trial: WBDS (`*mkr.txt`, with the `*grf.txt` beside it) or C3D.
Trial readTrialFiles(const std::vector<std::string>& files) {
  if (files.empty()) throw std::runtime_error("no trial file given");
  const QString first = QString::fromStdString(files.front());
  if (first.endsWith("mkr.txt")) {
    QString grf = first;
    grf.replace(grf.size() - 7, 3, "grf");
    return readWbdsTrial(files.front(), QFileInfo::exists(grf) ? grf.toStdString() : "");
  }
  if (first.endsWith(".c3d", Qt::CaseInsensitive)) return readC3d(files.front());
  throw std::runtime_error("cannot open " + files.front() +
                           " in this build (readers: WBDS *mkr.txt, C3D)");
}

QStringList toQt(const std::vector<std::string>& v) {
  QStringList out;
  for (const auto& s : v) out << QString::fromStdString(s);
  return out;
}

struct Computed {
  SubjectResult gui;
#ifdef EXO_GUI_HAS_PIPELINE
  std::shared_ptr<const exo::SubjectResult> engine;
#endif
};

/// One subject through the engine stages available in this build.
Computed computeSubject(const Trial& raw, const SubjectInfo& info) {
  Computed c;
  SubjectResult& r = c.gui;
  r.row.info = info;
  r.row.trial = QString::fromStdString(raw.name);
  r.row.warnings = toQt(raw.warnings);
  auto scene = std::make_shared<widgets::SceneInput>();
  std::shared_ptr<const Kinematics> kin;
  const BodyModel* body = nullptr;
  BodyModel ownBody;
#ifdef EXO_GUI_HAS_PIPELINE
  c.engine = runMarkerDriven(raw, info);
  kin = c.engine->kinematics;
  body = &c.engine->body;
  r.row.warnings << toQt(c.engine->warnings);
  r.row.source = QString::fromStdString(c.engine->description);
  const LegResult& right = c.engine->leg(Side::Right);
  if (right.hasStrides()) {
    const Stride& st = right.used.front().stride;
    scene->strideStartFrame = (st.start - kin->startTime) * kin->rate;
    scene->strideEndFrame = (st.end - kin->startTime) * kin->rate;
    r.strideSeconds = st.end - st.start;
  }
  for (Side s : {Side::Right, Side::Left}) {
    widgets::SceneForce f;
    f.side = s;
    f.force = c.engine->leg(s).foot.force;
    f.cop = c.engine->leg(s).foot.cop;
    scene->forces.push_back(std::move(f));
  }
#else
  const Trial filtered = filterTrial(raw);
  r.row.warnings << toQt(filtered.warnings);
  const MarkerSet& set = chooseMarkerSet(filtered);
  kin = std::make_shared<const Kinematics>(computeKinematics(filtered, set, info));
  r.row.source = QString::fromStdString(kin->description);
  try {
    ownBody = buildBodyModel(info, segmentLengthsFromKinematics(*kin, info));
    body = &ownBody;
  } catch (const std::exception& e) {
    r.row.warnings << QString::fromUtf8(e.what());
  }
  // Gait events (engine events stage): plate contacts + Zeni, the first right stride, ideally
  // one whose stance is on a plate.
  Feet feet;
  for (Side sd : {Side::Right, Side::Left}) {
    feet[static_cast<std::size_t>(sd)].heel = kin->leg(sd).heel;
    feet[static_cast<std::size_t>(sd)].toe = kin->leg(sd).toe;
  }
  std::vector<std::string> evWarnings;
  std::vector<PlateContact> contacts;
  try {
    contacts = detectContacts(filtered, feet, {}, &evWarnings);
    const std::vector<GaitEvent> zeni =
        zeniEvents(feet, kin->segment(SegmentId::Pelvis).origin, kin->rate, kin->startTime);
    const EventSet events = combineEvents(contacts, zeni);
    for (const auto& w : events.warnings) evWarnings.push_back(w);
    const std::vector<Stride> strides = findStrides(events.events, contacts, Side::Right);
    const Stride* pick = nullptr;
    for (const Stride& st : strides)
      if (st.stanceOnPlate && !pick) pick = &st;
    if (!pick && !strides.empty()) pick = &strides.front();
    if (pick) {
      scene->strideStartFrame = (pick->start - kin->startTime) * kin->rate;
      scene->strideEndFrame = (pick->end - kin->startTime) * kin->rate;
      r.strideSeconds = pick->end - pick->start;
      scene->label = QString::fromStdString(pick->stanceOnPlate ? "right stride, stance on plate"
                                                                : "right stride");
    } else {
      evWarnings.push_back("no complete right stride found: the timeline spans the whole trial");
    }
  } catch (const std::exception& e) {
    evWarnings.push_back(std::string("gait events: ") + e.what());
  }
  r.row.warnings << toQt(evWarnings);
  for (std::size_t i = 0; i < filtered.plates.size(); ++i) {
    const ForcePlate& p = filtered.plates[i];
    widgets::SceneForce f;
    f.side = Side::Right;
    for (const PlateContact& pc : contacts)
      if (pc.plate == static_cast<int>(i)) f.side = pc.side;
    f.force = onKinematicClock(p.force, p.startTime, p.rate, *kin);
    f.cop = onKinematicClock(p.cop, p.startTime, p.rate, *kin);
    scene->forces.push_back(std::move(f));
  }
#endif
  if (scene->strideEndFrame <= scene->strideStartFrame) {
    scene->strideStartFrame = 0;
    scene->strideEndFrame = std::max(0, kin->frameCount - 1);
    r.strideSeconds = kin->frameCount > 1 ? (kin->frameCount - 1) / kin->rate : 1.0;
  }
  for (const std::string& n : kin->notes) r.row.warnings << QString::fromStdString(n);
  for (std::size_t i = 0; i < raw.plates.size(); ++i) {
    const ForcePlate& p = raw.plates[i];
    if (p.corners.size() != 4) continue;
    widgets::ScenePlate sp;
    sp.name = p.name;
    for (int k = 0; k < 4; ++k) sp.corners[static_cast<std::size_t>(k)] = p.corners[static_cast<std::size_t>(k)];
    scene->plates.push_back(sp);
  }
  scene->kinematics = kin;
  scene->label = QString("%1 · %2%3")
                     .arg(QString::fromStdString(info.id), r.row.trial,
                          scene->label.isEmpty() ? QString() : " · " + scene->label);
  r.segments = segmentRows(*kin, body);
  r.scene = scene;
  return c;
}

#ifdef EXO_GUI_HAS_PIPELINE
/// Joint-moment charts: per joint, right and left flexion (Z, distal axes, N·m/kg), each subject's
/// stride mean and the population mean ± SD (engine curveStats over subjects).
void addMomentCharts(PopulationSnapshot& snap, const std::vector<Computed>& all) {
  for (Joint j : {Joint::Hip, Joint::Knee, Joint::Ankle}) {
    CurveGroup g;
    g.id = QString("moment.%1").arg(jointName(j));
    const QString jn = QString::fromUtf8(jointName(j));
    g.title = QString("%1 moment (sagittal, biological)").arg(jn.left(1).toUpper() + jn.mid(1));
    g.yLabel = "N·m/kg";
    for (Side s : {Side::Right, Side::Left}) {
      CurveGroup::Entry e;
      e.name = QString::fromUtf8(sideName(s));
      e.color = widgets::sideColor(s);
      std::vector<const CycleCurves*> curves;
      for (const Computed& c : all) {
        const LegResult& leg = c.engine->leg(s);
        if (!leg.hasStrides()) {
          e.perSubject.emplace_back();
          continue;
        }
        const CycleCurves& m = leg.meanMoment(j).mean;
        curves.push_back(&m);
        e.perSubject.emplace_back(m.col(2).data(), m.col(2).data() + kCycleSamples);
      }
      if (!curves.empty()) {
        const CurveStats st = curveStats(curves);
        e.mean.assign(st.mean.col(2).data(), st.mean.col(2).data() + kCycleSamples);
        e.sd.assign(st.sd.col(2).data(), st.sd.col(2).data() + kCycleSamples);
      }
      g.entries.push_back(std::move(e));
    }
    snap.charts.push_back(std::move(g));
  }
}
#endif

}  // namespace

ComputeFunction makeEngineCompute() {
  return [](const EngineRequest& req, const ProgressFn& progress,
            const CancelToken& cancel) -> SnapshotPtr {
    QElapsedTimer timer;
    timer.start();
    auto snap = std::make_shared<PopulationSnapshot>();
    snap->requestId = req.id;
    snap->designName = req.designFile.isEmpty() ? QStringLiteral("default design")
                                                : QFileInfo(req.designFile).fileName();
    if (!req.designFile.isEmpty())
      snap->warnings << QStringLiteral("design files are not read by this build yet; "
                                       "the default design is shown");
    std::vector<TrialFiles> trials;
    std::vector<SubjectInfo> infos;
    if (!req.populationDir.isEmpty()) {
      snap->source = req.populationDir;
      if (!QFileInfo(req.populationDir).isDir())
        throw std::runtime_error("population folder not found: " + req.populationDir.toStdString());
      const QString csv = QDir(req.populationDir).filePath("subjects.csv");
      if (QFileInfo::exists(csv)) infos = readSubjectsCsv(csv.toStdString());
      trials = scanWbds(req.populationDir);
      if (trials.empty())
        throw std::runtime_error("no WBDS trials (WBDS<id>walk…mkr.txt) in " +
                                 req.populationDir.toStdString());
    } else {
      snap->source = req.trialFiles.join(", ");
      TrialFiles t;
      for (const QString& f : req.trialFiles) t.files.push_back(f.toStdString());
      trials.push_back(t);
    }
    std::vector<Computed> computed;
    std::vector<SubjectResult> failedRows;
    const int n = static_cast<int>(trials.size());
    for (int i = 0; i < n; ++i) {
      cancel.check();
      const TrialFiles& t = trials[static_cast<std::size_t>(i)];
      progress(static_cast<double>(i) / n,
               QString("Computing subject %1 (%2 of %3)…")
                   .arg(QString::fromStdString(t.id.empty() ? t.files.front() : t.id))
                   .arg(i + 1)
                   .arg(n));
      try {
        const Trial raw = readTrialFiles(t.files);
        SubjectInfo info;
        if (const SubjectInfo* s = findSubject(infos, t.id)) info = *s;
        else if (raw.subject) info = *raw.subject;
        if (info.id.empty()) info.id = t.id.empty() ? raw.name : t.id;
        computed.push_back(computeSubject(raw, info));
      } catch (const std::exception& e) {
        // Keep the subject in the list, without a body, with the reason.
        const QString why = QString::fromUtf8(e.what());
        snap->warnings << QString("%1: %2").arg(QString::fromStdString(t.id), why);
        Computed failed;
        if (const SubjectInfo* s = findSubject(infos, t.id)) failed.gui.row.info = *s;
        if (failed.gui.row.info.id.empty()) failed.gui.row.info.id = t.id;
        failed.gui.row.warnings << QStringLiteral("not computed: ") + why;
        failedRows.push_back(std::move(failed.gui));
      }
    }
    cancel.check();
    if (computed.empty())
      throw std::runtime_error(
          ("no subject could be computed" +
           (snap->warnings.isEmpty() ? QString() : QString(": ") + snap->warnings.join("; ")))
              .toStdString());
#ifdef EXO_GUI_HAS_PIPELINE
    addMomentCharts(*snap, computed);
#endif
    for (Computed& c : computed) snap->subjects.push_back(std::move(c.gui));
    // Subjects that failed go last, so chart per-subject indices (computed ones) stay aligned.
    for (SubjectResult& f : failedRows) snap->subjects.push_back(std::move(f));
    progress(1.0, QStringLiteral("Done"));
    snap->computeMs = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
    return snap;
  };
}

}  // namespace exo::app
