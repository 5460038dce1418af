// `robocert certify examples/meza-fuzzy-pid.yaml` end to end, in-process: cold (the joint-space
// bounds computed, the cache bypassed) and warm (the bounds read from the on-disk cache, as a
// second run of the command does; goal < 0.5 s). The cache lives in a temporary directory.
// Run from the source directory:
//   build/bench/certify_bench

#include <benchmark/benchmark.h>

#include <filesystem>

#include "analysis/bounds_cache.h"
#include "analysis/config.h"
#include "analysis/joint_space_bounds.h"
#include "proofs/certificate.h"

namespace {

using namespace robocert;

analysis::Config MezaExample() { return analysis::LoadConfig("examples/meza-fuzzy-pid.yaml"); }

void BM_CertifyMezaCold(benchmark::State& state) {
  const analysis::Config config = MezaExample();
  analysis::BoundsOptions options;
  options.rel_gap = config.certify.rel_gap;
  analysis::CacheOptions bypass;
  bypass.read = bypass.write = false;
  for (auto _ : state) {
    const auto bounds = analysis::CachedJointSpaceBounds(
        config.robot, models::DefaultJointBox(config.robot), options, bypass);
    const proofs::Certificate c = proofs::Certify(config, bounds);
    benchmark::DoNotOptimize(c.verdict);
  }
}
BENCHMARK(BM_CertifyMezaCold)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_CertifyMezaWarmCache(benchmark::State& state) {
  const analysis::Config config = MezaExample();
  analysis::BoundsOptions options;
  options.rel_gap = config.certify.rel_gap;
  analysis::CacheOptions cache;
  cache.directory = std::filesystem::temp_directory_path() / "robocert_certify_bench_cache";
  analysis::CachedJointSpaceBounds(config.robot, models::DefaultJointBox(config.robot), options,
                                   cache);  // fill the cache
  for (auto _ : state) {
    const auto bounds = analysis::CachedJointSpaceBounds(
        config.robot, models::DefaultJointBox(config.robot), options, cache);
    const proofs::Certificate c = proofs::Certify(config, bounds);
    benchmark::DoNotOptimize(c.verdict);
  }
}
BENCHMARK(BM_CertifyMezaWarmCache)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
