// Parse time and throughput (MB/s) of the text readers on the real shared files.
// Run: build/tests/bench_io [--benchmark_min_time=0.2]
#include "exo/io.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

namespace {

const std::string kData = std::string(EXO_SHARED_DATA) + "/";

std::int64_t bytesOf(std::initializer_list<std::string> files) {
  std::int64_t b = 0;
  for (const auto& f : files) b += static_cast<std::int64_t>(std::filesystem::file_size(f));
  return b;
}

/// WBDS marker file alone (42: the largest mkr, 304 kB).
void BM_WbdsMkr(benchmark::State& st) {
  const std::string m = kData + "wbds/WBDS42walkO01Cmkr.txt";
  for (auto _ : st) benchmark::DoNotOptimize(exo::readWbdsTrial(m, ""));
  st.SetBytesProcessed(st.iterations() * bytesOf({m}));
  st.SetLabel("WBDS42 mkr");
}
BENCHMARK(BM_WbdsMkr)->Unit(benchmark::kMicrosecond);

/// WBDS marker + plate files together; the grf share is this minus BM_WbdsMkr.
void BM_WbdsMkrGrf(benchmark::State& st) {
  const std::string m = kData + "wbds/WBDS42walkO01Cmkr.txt",
                    g = kData + "wbds/WBDS42walkO01Cgrf.txt";
  for (auto _ : st) benchmark::DoNotOptimize(exo::readWbdsTrial(m, g));
  st.SetBytesProcessed(st.iterations() * bytesOf({m, g}));
  st.SetLabel("WBDS42 mkr+grf");
}
BENCHMARK(BM_WbdsMkrGrf)->Unit(benchmark::kMicrosecond);

void BM_WbdsCurves(benchmark::State& st) {
  const std::string c = kData + "wbds/WBDS42walkOCang.txt";
  for (auto _ : st) benchmark::DoNotOptimize(exo::readWbdsCurves(c));
  st.SetBytesProcessed(st.iterations() * bytesOf({c}));
}
BENCHMARK(BM_WbdsCurves)->Unit(benchmark::kMicrosecond);

void BM_TrcForces(benchmark::State& st) {
  const std::string t = kData + "bmclab/walk1.trc", f = kData + "bmclab/walk1.forces";
  for (auto _ : st) {
    exo::Trial tr = exo::readTrc(t);
    exo::readBmclabForces(f, tr);
    benchmark::DoNotOptimize(tr);
  }
  st.SetBytesProcessed(st.iterations() * bytesOf({t, f}));
}
BENCHMARK(BM_TrcForces)->Unit(benchmark::kMicrosecond);

void BM_GrfMot(benchmark::State& st) {
  const std::string m = kData + "opensim-rajagopal/grf_walk.mot";
  for (auto _ : st) benchmark::DoNotOptimize(exo::readMotSto(m));
  st.SetBytesProcessed(st.iterations() * bytesOf({m}));
}
BENCHMARK(BM_GrfMot)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
