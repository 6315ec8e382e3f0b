#pragma once
// Test-only: a PopulationSnapshot built from synthetic kinematics and analytic curves, and a
// ComputeFunction returning it (optionally slowly, polling the cancel token), so the main
// window can be tested independently of the engine's progress.
#include "engine_worker.hpp"
#include "exo/gait.hpp"
#include "snapshot.hpp"
#include "synthetic_gait.hpp"

#include <QThread>

#include <atomic>
#include <chrono>
#include <cmath>
#include <numbers>

namespace exo::guitest {

/// Analytic curve of subject s: a·sin(2π p + φ_s) + b_s, p = 0..1.
inline std::vector<double> analyticCurve(int chart, int entry, int subject) {
  std::vector<double> v(kCycleSamples);
  for (int i = 0; i < kCycleSamples; ++i) {
    const double p = i / 100.0;
    v[static_cast<std::size_t>(i)] =
        (0.5 + 0.2 * chart) * std::sin(2 * std::numbers::pi * p + 0.3 * subject + entry) +
        0.05 * subject;
  }
  return v;
}

inline app::SnapshotPtr makeSyntheticSnapshot(int subjects = 3,
                                              const QString& source = "synthetic") {
  auto snap = std::make_shared<app::PopulationSnapshot>();
  snap->source = source;
  snap->designName = "default design";
  for (int s = 0; s < subjects; ++s) {
    SyntheticGait g;
    g.thigh = 0.40 + 0.02 * s;
    g.shank = 0.40 + 0.015 * s;
    auto kin = std::make_shared<Kinematics>(makeSyntheticKinematics(g));
    auto scene = std::make_shared<widgets::SceneInput>();
    scene->kinematics = kin;
    scene->strideStartFrame = 0;
    scene->strideEndFrame = g.strideTime * g.rate;
    app::SubjectResult r;
    r.row.info.id = std::string("S").append(std::to_string(s + 1));
    r.row.info.sex = s % 2 ? Sex::Female : Sex::Male;
    r.row.info.height = 1.70 + 0.02 * s;
    r.row.info.mass = 70 + s;
    r.row.source = "synthetic";
    r.scene = scene;
    r.strideSeconds = g.strideTime;
    snap->subjects.push_back(r);
  }
  const char* ids[] = {"moment.hip", "moment.knee", "tension.hip"};
  for (int c = 0; c < 3; ++c) {
    app::CurveGroup grp;
    grp.id = ids[c];
    grp.title = QString("Chart %1").arg(c);
    grp.yLabel = "unit";
    for (int e = 0; e < 2; ++e) {
      app::CurveGroup::Entry en;
      en.name = e == 0 ? "right" : "left";
      en.color = widgets::sideColor(e == 0 ? Side::Right : Side::Left);
      en.mean.assign(kCycleSamples, 0.0);
      en.sd.assign(kCycleSamples, 0.0);
      for (int s = 0; s < subjects; ++s) en.perSubject.push_back(analyticCurve(c, e, s));
      for (int i = 0; i < kCycleSamples; ++i) {
        double m = 0, q = 0;
        for (int s = 0; s < subjects; ++s) m += en.perSubject[s][i];
        m /= subjects;
        for (int s = 0; s < subjects; ++s) q += std::pow(en.perSubject[s][i] - m, 2);
        en.mean[i] = m;
        en.sd[i] = subjects > 1 ? std::sqrt(q / (subjects - 1)) : 0;
      }
      grp.entries.push_back(en);
    }
    snap->charts.push_back(grp);
  }
  return snap;
}

/// A compute function that takes `ms` milliseconds (polling cancel every 2 ms) and counts its
/// calls and cancellations.
struct SlowCompute {
  int ms = 0;
  std::shared_ptr<std::atomic<int>> calls = std::make_shared<std::atomic<int>>(0);
  std::shared_ptr<std::atomic<int>> cancels = std::make_shared<std::atomic<int>>(0);
  app::ComputeFunction fn() const {
    const int delay = ms;
    auto c = calls, k = cancels;
    return [delay, c, k](const app::EngineRequest& r, const app::ProgressFn& progress,
                         const app::CancelToken& cancel) -> app::SnapshotPtr {
      ++*c;
      const auto t0 = std::chrono::steady_clock::now();
      while (std::chrono::steady_clock::now() - t0 < std::chrono::milliseconds(delay)) {
        if (cancel.cancelled()) {
          ++*k;
          cancel.check();
        }
        progress(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                         .count() /
                     std::max(1, delay),
                 "working");
        QThread::msleep(2);
      }
      auto base = makeSyntheticSnapshot(3, r.populationDir);
      auto copy = std::make_shared<app::PopulationSnapshot>(*base);
      copy->requestId = r.id;
      return copy;
    };
  }
};

}  // namespace exo::guitest
