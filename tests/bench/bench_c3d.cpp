// C3D reader throughput on the largest shared files, from memory (no disk time) and from disk.
// Prints figures only; nothing is asserted.

#include <fstream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "exo/c3d.hpp"

namespace {

const std::string kData = EXO_SHARED_DATA;

std::vector<std::uint8_t> load(const std::string& rel) {
  std::ifstream in(kData + "/" + rel, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
}

void parseRaw(benchmark::State& st, const char* rel) {
  const auto bytes = load(rel);
  for (auto _ : st) {
    exo::C3dFile f = exo::parseC3d(bytes, rel);
    benchmark::DoNotOptimize(f.points.data());
  }
  st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations()) *
                       static_cast<std::int64_t>(bytes.size()));
}

void toTrial(benchmark::State& st, const char* rel) {
  const exo::C3dFile f = exo::parseC3d(load(rel), rel);
  for (auto _ : st) {
    exo::Trial t = exo::c3dToTrial(f);
    benchmark::DoNotOptimize(t.plates.data());
  }
}

void readFile(benchmark::State& st, const char* rel) {
  const std::string path = kData + "/" + rel;
  for (auto _ : st) {
    exo::Trial t = exo::readC3d(path);
    benchmark::DoNotOptimize(t.markers.data());
  }
}

BENCHMARK_CAPTURE(parseRaw, BTS, "c3d/kt_BTS.c3d")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(parseRaw, Gait_DEC, "bmclab/Gait.c3d")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(toTrial, BTS, "c3d/kt_BTS.c3d")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(toTrial, Gait_DEC, "bmclab/Gait.c3d")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(readFile, Qualisys, "c3d/kt_Qualisys.c3d")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
