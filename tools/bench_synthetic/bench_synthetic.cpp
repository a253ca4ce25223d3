// Wall-clock cost of the synthetic actor (its skin textures already built, as in any
// process after its first render):
//   BM_TrueView/size        one true render (RenderTrueView) at size by size pixels
//   BM_BuiltinActor/cached  the 22 default photos, read from a warm photo cache
//   BM_BuiltinActor/render  the same photos rendered (OMOKAGE_CACHE_DIR=off)
#include <benchmark/benchmark.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "synthetic/synthetic_actor.h"

namespace {

void BM_TrueView(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  omokage::RenderTrueView({10, 5, 0}, {{"smiling", 0.5}, {"neutral", 0.5}}, size);  // textures
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        omokage::RenderTrueView({10, 5, 0}, {{"smiling", 0.5}, {"neutral", 0.5}}, size));
  }
}
BENCHMARK(BM_TrueView)->Arg(256)->Arg(512)->Arg(1024)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_BuiltinActor(benchmark::State& state) {
  const bool cached = state.range(0) != 0;
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("omokage-bench-cache-" + std::to_string(getpid()));
  setenv("OMOKAGE_CACHE_DIR", cached ? dir.c_str() : "off", 1);
  omokage::MakeSyntheticActor();  // warms the cache (and the textures)
  for (auto _ : state) benchmark::DoNotOptimize(omokage::MakeSyntheticActor());
  std::filesystem::remove_all(dir);
  unsetenv("OMOKAGE_CACHE_DIR");
}
BENCHMARK(BM_BuiltinActor)
    ->ArgName("cached")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
