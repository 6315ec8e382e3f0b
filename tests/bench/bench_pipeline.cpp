// Parse + signal + events time for one WBDS trial (WBDS34: the longest, 581 frames, 4 plates).
// Run: build/tests/bench_pipeline [--benchmark_min_time=0.2]
#include "exo/events.hpp"
#include "exo/io.hpp"
#include "exo/signal.hpp"

#include <benchmark/benchmark.h>

#include <string>

namespace {

const std::string kBase = std::string(EXO_SHARED_DATA) + "/wbds/WBDS34walkO01C";

exo::Trial parse() {
  return exo::readWbdsTrial(kBase + "mkr.txt", kBase + "grf.txt");
}

struct Landmarks {
  exo::Feet feet;
  exo::Track pelvis;
};

Landmarks landmarks(const exo::Trial& f) {
  auto mid = [&](const char* a, const char* b) -> exo::Track {
    return 0.5 * (f.marker(a)->xyz + f.marker(b)->xyz);
  };
  Landmarks l;
  l.feet[0] = {f.marker("R.Heel")->xyz, mid("R.MT1", "R.MT5")};
  l.feet[1] = {f.marker("L.Heel")->xyz, mid("L.MT1", "L.MT5")};
  l.pelvis = mid("R.PSIS", "L.PSIS");
  return l;
}

std::size_t events(const exo::Trial& raw, const exo::Trial& filtered) {
  const Landmarks l = landmarks(filtered);
  const auto contacts = exo::detectContacts(raw, l.feet);
  const auto zeni = exo::zeniEvents(l.feet, l.pelvis, filtered.markerRate, filtered.startTime);
  const exo::EventSet set = exo::combineEvents(contacts, zeni);
  return exo::findStrides(set.events, contacts, exo::Side::Right).size() +
         exo::findStrides(set.events, contacts, exo::Side::Left).size();
}

void BM_Parse(benchmark::State& st) {
  for (auto _ : st) benchmark::DoNotOptimize(parse());
}
BENCHMARK(BM_Parse)->Unit(benchmark::kMicrosecond);

void BM_FilterTrial(benchmark::State& st) {
  const exo::Trial raw = parse();
  for (auto _ : st) benchmark::DoNotOptimize(exo::filterTrial(raw));
  st.SetLabel("22 markers + 5 plates 300 -> 150 Hz");
}
BENCHMARK(BM_FilterTrial)->Unit(benchmark::kMicrosecond);

void BM_Events(benchmark::State& st) {
  const exo::Trial raw = parse();
  const exo::Trial filtered = exo::filterTrial(raw);
  for (auto _ : st) benchmark::DoNotOptimize(events(raw, filtered));
}
BENCHMARK(BM_Events)->Unit(benchmark::kMicrosecond);

void BM_ParseFilterEvents(benchmark::State& st) {
  for (auto _ : st) {
    const exo::Trial raw = parse();
    const exo::Trial filtered = exo::filterTrial(raw);
    benchmark::DoNotOptimize(events(raw, filtered));
  }
  st.SetLabel("WBDS34 end to end");
}
BENCHMARK(BM_ParseFilterEvents)->Unit(benchmark::kMicrosecond);

/// One marker coordinate low-pass (581 samples) — the inner kernel.
void BM_Filtfilt581(benchmark::State& st) {
  const exo::Trial raw = parse();
  const Eigen::VectorXd x = raw.marker("R.Heel")->xyz.col(0);
  const exo::SosFilter f = exo::butterworthLowPass(2, 10, raw.markerRate);
  for (auto _ : st) benchmark::DoNotOptimize(exo::filtfilt(f, x));
}
BENCHMARK(BM_Filtfilt581)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
