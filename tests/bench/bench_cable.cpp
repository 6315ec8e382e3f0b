// Cable stage timings (figures only, no assertions): one point moved → the population re-run of
// that subsystem; every cable of the design; a 50 × 50 sweep on 2 threads. Uses the WBDS
// thesis population when the population stage can load it, else a synthetic ten-subject one.
#include "../engine/test_cable_fixture.hpp"
#include "exo/cable.hpp"
#include "exo/pulley.hpp"
#include "exo/sweep.hpp"
#include "exo/synergy.hpp"

#include <benchmark/benchmark.h>

#include <cstdio>

using namespace exo;

namespace {

std::shared_ptr<const CablePopulation> population() {
  static std::shared_ptr<const CablePopulation> pop =
      []() -> std::shared_ptr<const CablePopulation> {
    if (cablePopulationAvailable()) {
      try {
        auto real = loadCablePopulation(std::string(EXO_SHARED_DATA) + "/wbds");
        std::fprintf(stderr, "population: WBDS thesis population, %zu subjects\n",
                     real->subjects.size());
        return real;
      } catch (const std::exception& e) {
        std::fprintf(stderr, "WBDS population not loaded (%s): synthetic population\n", e.what());
      }
    }
    auto p = std::make_shared<CablePopulation>();
    for (int k = 0; k < 10; ++k) {
      const double scale = 0.9 + 0.03 * k;
      CableSubject s = testing::makeSubject(
          [&](Side side, int i) {
            const double phi = i < kCycleSamples ? i / 100.0 : (side == Side::Right ? 0.0 : 0.5);
            testing::LegConfig c = testing::gaitConfig(side, phi);
            c.hipFlex *= scale;
            return testing::poseOf(side, c);
          },
          1.55 + 0.03 * k, 1.0 + 0.02 * k);
      char id[16];
      std::snprintf(id, sizeof id, "S%d", k);
      s.id = std::string(id);
      for (auto& leg : s.legs)
        for (int j = 0; j < 3; ++j) {
          for (int i = 0; i < kCycleSamples; ++i)
            leg.moment[static_cast<std::size_t>(j)][i] = 50 * std::sin(2 * M_PI * i / 100.0 + j);
          leg.momentSmoothed[static_cast<std::size_t>(j)] = leg.moment[static_cast<std::size_t>(j)];
        }
      p->subjects.push_back(std::move(s));
    }
    return p;
  }();
  return pop;
}

void BM_OnePointMoved(benchmark::State& st) {
  CableEvaluator ev(population());
  Design d = defaultDesign();
  ev.evaluate(d);
  const int k = d.find(Joint::Hip, Side::Right);
  int n = 0;
  for (auto _ : st) {
    d.subsystems[static_cast<std::size_t>(k)].anchor.c = 0.5 + 0.001 * (n++ % 100);
    auto r = ev.evaluate(d, k);
    benchmark::DoNotOptimize(r);
  }
  st.SetLabel("10 subjects, hip R cable: geometry + tension + motor + mean/SD");
}
BENCHMARK(BM_OnePointMoved)->Unit(benchmark::kMicrosecond);

// The whole drag update: one point moved → that cable for the population, then the pooled and
// per-subject PCA of the six cable extensions and the pulley radii (what the GUI redraws).
void BM_OnePointMovedWithSynergy(benchmark::State& st) {
  auto pop = population();
  CableEvaluator ev(pop);
  Design d = defaultDesign();
  ev.evaluate(d);
  const int k = d.find(Joint::Hip, Side::Right);
  SynergyAnalyzer analyzer;
  PulleyOptions po;
  int n = 0;
  for (auto _ : st) {
    d.subsystems[static_cast<std::size_t>(k)].anchor.c = 0.5 + 0.001 * (n++ % 100);
    auto r = ev.evaluate(d, k);
    const SynergyInput in = cableSynergyInput(*r, pop.get());
    const SynergyResult& syn = analyzer.run(in, SynergyOptions{});
    PulleyDesign pulleys = designPulleys(in, syn, po);
    benchmark::DoNotOptimize(pulleys);
  }
  st.SetLabel("10 subjects: hip R cable + PCA (pooled + per subject) + pulley radii");
}
BENCHMARK(BM_OnePointMovedWithSynergy)->Unit(benchmark::kMicrosecond);

void BM_OnePointMovedAnkle(benchmark::State& st) {
  CableEvaluator ev(population());
  Design d = defaultDesign();
  ev.evaluate(d);
  const int k = d.find(Joint::Ankle, Side::Left);
  int n = 0;
  for (auto _ : st) {
    d.subsystems[static_cast<std::size_t>(k)].via[0].c = 0.7 + 0.001 * (n++ % 100);
    auto r = ev.evaluate(d, k);
    benchmark::DoNotOptimize(r);
  }
  st.SetLabel("10 subjects, ankle L cable (4 points)");
}
BENCHMARK(BM_OnePointMovedAnkle)->Unit(benchmark::kMicrosecond);

void BM_KernelOnly(benchmark::State& st) {
  auto pop = population();
  auto ws = makeCableWorkspace();
  const Design d = defaultDesign();
  for (auto _ : st)
    for (const auto& c : d.subsystems)
      for (const auto& s : pop->subjects) benchmark::DoNotOptimize(evaluateCable(s, c, *ws));
  st.SetLabel("kernel only: 6 cables × 10 subjects");
}
BENCHMARK(BM_KernelOnly)->Unit(benchmark::kMicrosecond);

void BM_AllCables(benchmark::State& st) {
  CableEvaluator ev(population());
  const Design d = defaultDesign();
  for (auto _ : st) {
    auto r = ev.evaluate(d, -1);
    benchmark::DoNotOptimize(r);
  }
  st.SetLabel("6 cables × 10 subjects, full results");
}
BENCHMARK(BM_AllCables)->Unit(benchmark::kMicrosecond);

void BM_Sweep50x50(benchmark::State& st) {
  auto pop = population();
  SweepRequest req;
  req.design = defaultDesign();
  req.x = {req.design.find(Joint::Hip, Side::Right), -1, 0.05, 1.0, 50};
  req.y = {req.design.find(Joint::Knee, Side::Right), 0, 0.05, 1.0, 50};
  req.threads = static_cast<int>(st.range(0));
  for (auto _ : st) {
    auto r = runSweep(*pop, req);
    benchmark::DoNotOptimize(r);
  }
  st.SetLabel("hip anchor × knee via, 10 subjects");
}
BENCHMARK(BM_Sweep50x50)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
