// Dynamics timings: the whole WBDS population (all strides, io → dynamics, no cache) and the
// Newton–Euler recursion per frame.
#include "exo/io.hpp"
#include "exo/population.hpp"

#include <benchmark/benchmark.h>

#include <string>

using namespace exo;

namespace {
const std::string kWbds = std::string(EXO_SHARED_DATA) + "/wbds";

void BM_PopulationMarkerDriven(benchmark::State& state) {
  const Population pop = loadPopulation(kWbds);
  PopulationOptions o;
  o.threads = static_cast<int>(state.range(0));
  int strides = 0;
  for (auto _ : state) {
    const PopulationResult r = computePopulation(pop, o);
    strides = r.strideCount();
    benchmark::DoNotOptimize(r.subjects.data());
  }
  state.counters["strides"] = strides;
  state.counters["subjects"] = static_cast<double>(pop.subjects.size());
}
BENCHMARK(BM_PopulationMarkerDriven)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(2);

/// computeLegLoads alone (derivatives + recursion) over every frame of one subject's trial.
void BM_LegDynamicsPerFrame(benchmark::State& state) {
  const Population pop = loadPopulation(kWbds);
  const auto r = runMarkerDriven(loadTrial(pop.subjects[0].trials[0]), pop.subjects[0].info);
  const int frames = r->kinematics->frameCount;
  for (auto _ : state) {
    for (int s = 0; s < 2; ++s) {
      LegLoads l = computeLegLoads(*r->kinematics, r->body, static_cast<Side>(s), r->legs[s].foot);
      benchmark::DoNotOptimize(l.moment[0].data());
    }
  }
  state.SetItemsProcessed(state.iterations() * frames * 2);  // leg-frames
  state.counters["frames"] = frames;
}
BENCHMARK(BM_LegDynamicsPerFrame)->Unit(benchmark::kMicrosecond);

/// One call of the chain recursion (three segments, one frame).
void BM_SolveChainOneFrame(benchmark::State& state) {
  std::array<ChainSegment, 3> model{};
  std::array<SegmentState, 3> st{};
  for (int j = 0; j < 3; ++j) {
    model[j] = {3.0 + j, Vec3(0, -0.2, 0), Vec3(0.05, 0.01, 0.05).asDiagonal()};
    st[j].omega = Vec3(0.1 * j, 0.2, 3.0);
    st[j].alpha = Vec3(1, 2, 3);
    st[j].proximal = Vec3(0, 0.1 + 0.4 * j, 0.1);
    st[j].com = st[j].proximal + Vec3(0, -0.2, 0);
  }
  ExternalWrench ext{Vec3(10, 700, 5), Vec3(0.1, 0, 0.1), Vec3(0, 2, 0)};
  std::array<JointLoad, 3> out;
  for (auto _ : state) {
    solveChain(model, st, ext, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SolveChainOneFrame);
}  // namespace

BENCHMARK_MAIN();
