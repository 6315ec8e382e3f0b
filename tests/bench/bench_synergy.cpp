// Timing of the synergy stage as it re-runs on every drag of a cable point: pooled PCA, the
// per-subject PCAs, the reconstruction and the pulley design for a population of
// 10 subjects × 101 samples × 6 DOFs. Prints figures; asserts nothing.
#include "exo/cable.hpp"
#include "exo/design.hpp"
#include "exo/population.hpp"
#include "exo/pulley.hpp"
#include "exo/synergy.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>

namespace {

exo::SynergyInput population(int subjects) {
  std::mt19937 rng(42);
  std::normal_distribution<double> gauss(0.0, 0.002);
  const double pi = std::numbers::pi;
  exo::SynergyInput in;
  in.variables = exo::SynergyVariables::CableExtensions;
  in.heightNormalized = true;
  const char* names[6] = {"hip R", "knee R", "ankle R", "hip L", "knee L", "ankle L"};
  for (int j = 0; j < 6; ++j) in.dofs.push_back({names[j], j % 3, j / 3});
  in.Q.resize(subjects * 101, 6);
  in.tension = Eigen::MatrixXd::Zero(subjects * 101, 6);
  for (int s = 0; s < subjects; ++s) {
    in.subjectRowStart.push_back(s * 101);
    in.subjectHeights.push_back(1.6 + 0.01 * s);
    in.strideDurations.push_back(1.1);
    for (int i = 0; i < 101; ++i)
      for (int j = 0; j < 6; ++j) {
        const double p = i / 100.0 + (j >= 3 ? 0.5 : 0.0);
        in.Q(s * 101 + i, j) =
            0.05 * std::sin(2 * pi * p + 0.2 * j) + 0.01 * std::sin(4 * pi * p) + gauss(rng);
        in.tension(s * 101 + i, j) = std::max(0.0, 80 * std::sin(2 * pi * p));
      }
  }
  return in;
}

void BM_PooledPca(benchmark::State& state) {
  const auto in = population(10);
  exo::PcaResult out;
  for (auto _ : state) {
    exo::computePca(in.Q, out);
    benchmark::DoNotOptimize(out.eigenvalues.data());
  }
}
BENCHMARK(BM_PooledPca)->Unit(benchmark::kMicrosecond);

void BM_SynergyAnalysis(benchmark::State& state) {
  const auto in = population(10);
  exo::SynergyAnalyzer an;
  for (auto _ : state) {
    const auto& r = an.run(in, {.nstar = 1, .perSubject = true});
    benchmark::DoNotOptimize(r.subjectCumulativeVaf.mean.data());
  }
}
BENCHMARK(BM_SynergyAnalysis)->Unit(benchmark::kMicrosecond);

void BM_SynergyAndPulleys(benchmark::State& state) {
  const auto in = population(10);
  exo::SynergyAnalyzer an;
  exo::PulleyOptions po;
  po.nstar = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const auto& r = an.run(in, {.nstar = po.nstar, .perSubject = true});
    const auto d = exo::designPulleys(in, r, po);
    benchmark::DoNotOptimize(d.radius.data());
  }
}
BENCHMARK(BM_SynergyAndPulleys)->Arg(1)->Arg(3)->Unit(benchmark::kMicrosecond);

/// The ten WBDS older adults with the default design (kinematics and dynamics computed once).
const exo::SynergyInput& wbdsCables() {
  static const exo::SynergyInput in = [] {
    const auto folder = exo::loadPopulation(std::string(EXO_SHARED_DATA) + "/wbds");
    static const exo::SynergyPopulation pop =
        exo::synergyPopulation(exo::computePopulation(folder, {}));
    exo::CableEvaluator ev(pop.cables);
    return exo::cableSynergyInput(*ev.evaluate(exo::defaultDesign()), pop.cables.get());
  }();
  return in;
}

void BM_WbdsPcaAndRadii(benchmark::State& state) {
  const auto& in = wbdsCables();
  exo::SynergyAnalyzer an;
  exo::PulleyOptions po;
  for (auto _ : state) {
    const auto& r = an.run(in, {.nstar = 1, .perSubject = true});
    const auto d = exo::designPulleys(in, r, po);
    benchmark::DoNotOptimize(d.radius.data());
  }
  state.counters["subjects"] = in.subjectCount();
}
BENCHMARK(BM_WbdsPcaAndRadii)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
