// `robocert certify examples/meza-fuzzy-pid.yaml` end to end, in-process: cold (the joint-space
// bounds computed) and warm (the bounds computed once outside the loop, standing for a cache hit
// until analysis/bounds_cache.h is committed; goal < 0.5 s). Run from the source directory:
//   build/bench/certify_bench

#include <benchmark/benchmark.h>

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
  for (auto _ : state) {
    const auto bounds =
        analysis::ComputeJointSpaceBounds(config.robot, models::DefaultJointBox(config.robot), options);
    const proofs::Certificate c = proofs::Certify(config, bounds);
    benchmark::DoNotOptimize(c.verdict);
  }
}
BENCHMARK(BM_CertifyMezaCold)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_CertifyMezaWarmBounds(benchmark::State& state) {
  const analysis::Config config = MezaExample();
  analysis::BoundsOptions options;
  options.rel_gap = config.certify.rel_gap;
  const auto bounds =
      analysis::ComputeJointSpaceBounds(config.robot, models::DefaultJointBox(config.robot), options);
  for (auto _ : state) {
    const proofs::Certificate c = proofs::Certify(config, bounds);
    benchmark::DoNotOptimize(c.verdict);
  }
}
BENCHMARK(BM_CertifyMezaWarmBounds)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
