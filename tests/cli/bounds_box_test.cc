#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/run_cli.h"

namespace robocert {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using testing::RunCli;

// A --box past a joint's limits is computed on as given, with a warning on stderr naming the
// joint (from 1) and its limits; a box within the limits gets none.
TEST(BoundsBox, OutsideTheJointLimitsWarns) {
  const std::string robot = "tests/data/simlimits/lift_arm.yaml";
  const auto outside = RunCli("bounds " + robot + " --box '0,0.6;-1,1' --no-cache --json");
  EXPECT_EQ(outside.exit_code, 0) << outside.err;
  EXPECT_THAT(outside.err, HasSubstr("warning: --box joint 1 (lift) [0, 0.6] reaches outside its "
                                     "limits [0, 0.5] m"));
  EXPECT_THAT(outside.err, Not(HasSubstr("joint 2")));
  const auto inside = RunCli("bounds " + robot + " --box '0,0.5;-1,1' --no-cache --json");
  EXPECT_EQ(inside.exit_code, 0) << inside.err;
  EXPECT_THAT(inside.err, Not(HasSubstr("warning")));
}

}  // namespace
}  // namespace robocert
