#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/run_cli.h"

namespace robocert {
namespace {

using ::testing::HasSubstr;
using testing::RunCli;

TEST(BasinCommand, SmallGridAsJson) {
  const auto r = RunCli("basin examples/pd-gravity.yaml --slice 1,2 --grid 5 --range-deg 60 "
                        "--horizon 2 --threads 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["grid"], 5);
  EXPECT_EQ(j["points"], 25);
  EXPECT_EQ(j["slice"], nlohmann::json({1, 2}));
  EXPECT_EQ(j["saturation"], true);
  EXPECT_EQ(j["map"].size(), 5u);
  EXPECT_TRUE(j["certified"].is_null());
  double area = 0.0;
  for (const auto& piece : j["region"]) area += piece["area"].get<double>();
  EXPECT_NEAR(area, j["converged_area"].get<double>(), 1e-12);
}

TEST(BasinCommand, HumanOutputHasTheMapAndTheArea) {
  const auto r = RunCli("basin examples/pd-gravity.yaml --grid 3 --range-deg 30 --horizon 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("converged area"));
  EXPECT_THAT(r.out, HasSubstr("map ("));
}

TEST(BasinCommand, BadArgumentsExit2WithTheReason) {
  auto r = RunCli("basin examples/pd-gravity.yaml --slice 1,3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--slice"));
  EXPECT_THAT(r.err, HasSubstr("1..2"));
  r = RunCli("basin examples/pd-gravity.yaml --slice 2,2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("different"));
  r = RunCli("basin examples/pd-gravity.yaml --slice one,two");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--slice"));
  r = RunCli("basin examples/pd-gravity.yaml --grid 2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--grid"));
  r = RunCli("basin examples/pd-gravity.yaml --range-deg 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--range-deg"));
  r = RunCli("basin examples/pd-gravity.yaml --range-deg -10");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--range-deg"));
  r = RunCli("basin examples/no-such-config.yaml");
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace robocert
