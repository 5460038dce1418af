// The falsification (proofs/falsification.h) runs on TBB's threads; its result must not depend
// on how many there are. The Meza example's region, 32 starts and 512 V̇ samples, on one thread
// and on two.

#include "proofs/falsification.h"

#include <tbb/task_arena.h>

#include <gtest/gtest.h>

#include "analysis/bounds_cache.h"
#include "analysis/config.h"
#include "proofs/certificate.h"

namespace robocert::proofs {
namespace {

TEST(Falsification, MezaResultDoesNotDependOnTheThreadCount) {
  const analysis::Config config = analysis::LoadConfig("examples/meza-fuzzy-pid.yaml");
  analysis::BoundsOptions bounds_options;
  bounds_options.rel_gap = config.certify.rel_gap;
  const auto bounds = analysis::CachedJointSpaceBounds(
      config.robot, models::DefaultJointBox(config.robot), bounds_options);
  const ControllerTheorem theorem =
      CheckControllerTheorem(config.controller, config.robot, bounds);
  ASSERT_EQ(theorem.status, Status::kHolds);
  const MezaRegion region = ComputeMezaRegion(*theorem.meza_law, *theorem.meza, bounds,
                                              config.robot, config.task.setpoints);
  ASSERT_TRUE(region.valid);
  FalsificationOptions options;
  options.samples = 32;
  options.vdot_samples = 512;
  const auto falsify = [&](int threads) {
    tbb::task_arena arena(threads);
    FalsificationResult r;
    arena.execute([&] {
      r = FalsifyMeza(*theorem.meza_law, region, config.controller, config.robot,
                      config.task.setpoints, options);
    });
    return r;
  };
  const FalsificationResult one = falsify(1), two = falsify(2);
  EXPECT_EQ(one.samples, 32);
  EXPECT_EQ(one.converged, 32);
  EXPECT_FALSE(one.counterexample);
  EXPECT_EQ(one.samples, two.samples);
  EXPECT_EQ(one.converged, two.converged);
  EXPECT_EQ(one.vdot_samples, two.vdot_samples);
  EXPECT_EQ(one.vdot_max_normalized, two.vdot_max_normalized);  // bit-identical
  EXPECT_LT(one.vdot_max_normalized, 0.0);                         // V̇ < 0 where it was sampled
  EXPECT_EQ(one.counterexample.has_value(), two.counterexample.has_value());
}

}  // namespace
}  // namespace robocert::proofs
