#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/run_cli.h"

namespace robocert {
namespace {

using ::testing::HasSubstr;
using testing::RunCli;
using ::testing::StartsWith;

constexpr double kDeg = std::numbers::pi / 180.0;
const std::string kData = "tests/data/simlimits/";

nlohmann::json SimulateJson(const std::string& config, int expected_exit) {
  const auto r = RunCli("simulate " + kData + config + " --json");
  EXPECT_EQ(r.exit_code, expected_exit) << r.out << r.err;
  return r.exit_code == 0 || r.exit_code == 1 ? nlohmann::json::parse(r.out) : nlohmann::json();
}

// units: deg names angles only: the lift's set-point 0.1 is 0.1 m, its gains N/m.
TEST(SimulateCommand, PrismaticSetpointIsInMetresUnderDegrees) {
  const auto j = SimulateJson("lift-setpoint.yaml", 0);
  ASSERT_FALSE(j.is_null());
  ASSERT_EQ(j["metrics"].size(), 2u);
  EXPECT_EQ(j["metrics"][0]["joint"], 0);
  EXPECT_DOUBLE_EQ(j["metrics"][0]["setpoint"].get<double>(), 0.1);          // m
  EXPECT_NEAR(j["metrics"][1]["setpoint"].get<double>(), 30 * kDeg, 1e-15);  // rad
  // 2 % of a 0.1 m step: the lift settles within 2 mm (kp = 1000 N/m, not 57 296 N/m).
  EXPECT_LT(std::abs(j["metrics"][0]["steady_state_error"].get<double>()), 2e-3);
  EXPECT_TRUE(j["converged"].get<bool>());
}

TEST(SimulateCommand, HumanOutputPrintsPrismaticErrorsInMetresAndJointsFromOne) {
  const auto r = RunCli("simulate " + kData + "lift-setpoint.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("positions in deg (revolute joints) and m (prismatic joints)"));
  EXPECT_THAT(r.out, HasSubstr("\n1    1     "));  // step 1, joint 1
  EXPECT_THAT(r.out, HasSubstr("\n1    2     "));
  EXPECT_THAT(r.out, ::testing::Not(HasSubstr("\n0    0     ")));
  EXPECT_THAT(r.out, ::testing::ContainsRegex("per joint: [-0-9.e]+ m [-0-9.e]+ deg\n"));
}

TEST(SimulateCommand, SetpointOutsideTheJointLimitsIsBadInput) {
  for (const std::string command : {"simulate", "certify", "basin"}) {
    const auto r = RunCli(command + " " + kData + "lift-setpoint-outside.yaml");
    EXPECT_EQ(r.exit_code, 2) << command << r.out << r.err;
    EXPECT_THAT(r.err, HasSubstr("task.setpoint[0]")) << command;
    EXPECT_THAT(r.err, HasSubstr("0 .. 0.5 m")) << command;
    EXPECT_THAT(r.err, HasSubstr("0.6 m")) << command;
  }
}

TEST(SimulateCommand, InitialPositionOutsideTheJointLimitsIsBadInputInDegrees) {
  const auto r = RunCli("simulate " + kData + "lift-initial-outside.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_THAT(r.err, HasSubstr("task.initial_q[1]"));
  EXPECT_THAT(r.err, HasSubstr("-150 .. 150 deg"));
  EXPECT_THAT(r.err, HasSubstr("200 deg"));
}

// The arm overshoots 145° past its 150° limit: reported with the time and joint, not converged.
TEST(SimulateCommand, TrajectoryLeavingTheLimitsIsReported) {
  const auto j = SimulateJson("lift-overshoot.yaml", 1);
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["joint_limits"], "report");
  ASSERT_TRUE(j["left_limits"].is_object());
  EXPECT_EQ(j["left_limits"]["joint"], 1);
  EXPECT_FALSE(j["left_limits"]["hard_stop"].get<bool>());
  EXPECT_GT(j["left_limits"]["t"].get<double>(), 0.0);
  EXPECT_LT(j["left_limits"]["t"].get<double>(), 2.0);
  EXPECT_FALSE(j["converged"].get<bool>());
  EXPECT_FALSE(j["metrics"][1]["converged"].get<bool>());

  const auto human = RunCli("simulate " + kData + "lift-overshoot.yaml");
  EXPECT_EQ(human.exit_code, 1);
  EXPECT_THAT(human.out, HasSubstr("left the joint limits: joint 2 (shoulder) at t = "));
}

// Each of these once ended in exit 4 (an internal error); bad input is exit 2 naming the key.
TEST(SimulateCommand, TaskShorterThanAControlPeriodIsBadInput) {
  const struct {
    const char* config;
    const char* key;
  } cases[] = {{"short-duration.yaml", "task.duration"},
               {"short-hold.yaml", "task.hold"},
               {"huge-period.yaml", "simulation.control_period"}};
  for (const auto& c : cases) {
    const auto r = RunCli(std::string("simulate ") + kData + c.config);
    EXPECT_EQ(r.exit_code, 2) << c.config << r.out << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.key)) << c.config;
    EXPECT_THAT(r.err, HasSubstr("at least one control period long")) << c.config;
  }
}

// Divergence is a verdict: exit 1 with the reason, never exit 4.
TEST(SimulateCommand, DivergingRunsAreAVerdict) {
  for (const char* config : {"huge-gains.yaml", "huge-coulomb.yaml"}) {
    const auto j = SimulateJson(config, 1);
    ASSERT_FALSE(j.is_null()) << config;
    ASSERT_TRUE(j["stopped"].is_string()) << config << j.dump();
    EXPECT_THAT(j["stopped"].get<std::string>(), StartsWith("diverged")) << config;
    EXPECT_FALSE(j["converged"].get<bool>()) << config;
  }
  // The unstable sampled loop's torque grows to 1e8 N·m within 0.1 s; the adaptive steps that
  // follow it meet the step limit first.
  const auto j = SimulateJson("sampled-diverging.yaml", 1);
  ASSERT_FALSE(j.is_null());
  EXPECT_THAT(j["stopped"].get<std::string>(), StartsWith("step limit"));
  EXPECT_FALSE(j["converged"].get<bool>());
}

// Runs that once took minutes stop at the work bound, max_steps_per_second (1e5) · duration
// integrator steps, with the reason.
TEST(SimulateCommand, ChattyOrStiffRunsStopAtTheStepLimit) {
  for (const char* config : {"coulomb-sign.yaml", "stiff-gains.yaml"}) {
    const auto j = SimulateJson(config, 1);
    ASSERT_FALSE(j.is_null()) << config;
    ASSERT_TRUE(j["stopped"].is_string()) << config << j.dump();
    EXPECT_THAT(j["stopped"].get<std::string>(), StartsWith("step limit")) << config;
    EXPECT_THAT(j["stopped"].get<std::string>(), HasSubstr("simulation.max_steps_per_second"));
    EXPECT_LE(j["integrator_steps"].get<long>(), 100000 * 3 + 100) << config;
    EXPECT_GE(j["integrator_steps"].get<long>(), 100000 * 3) << config;
  }
}

// Certify: a falsification start the simulator cannot follow within the step limit makes the
// verdict inconclusive (exit 3), not refuted and not an internal error.
TEST(CertifyFalsification, StartStoppedByTheStepLimitIsInconclusive) {
  const auto r = RunCli("certify " + kData + "certify-huge-gains.yaml");
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_THAT(r.out, StartsWith("INCONCLUSIVE"));
  EXPECT_THAT(r.out.substr(0, r.out.find('\n')),
              HasSubstr("the falsification could not simulate a start within the step limit"));
}

// 5000 set-points of 1 ms: the work grows linearly with their number (it grew quadratically).
TEST(SimulateCommand, ManySetpointsRunInLinearWork) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "robocert_many_setpoints.yaml";
  {
    std::ofstream out(path);
    out << "robot: cicese-2dof\nunits: deg\n"
        << "controller: {type: pd-gravity, kp: [3.0, 0.5], kv: [0.5, 0.05]}\n"
        << "task:\n  hold: 0.001\n  setpoints:\n";
    for (int k = 0; k < 5000; ++k) out << "    - [" << 40 + k % 10 << ", " << 80 + k % 7 << "]\n";
    out << "simulation: {control_period: 0.001}\n";
  }
  const auto r = RunCli("simulate '" + path.string() + "' --json");
  std::filesystem::remove(path);
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["stopped"].is_null());
  EXPECT_EQ(j["metrics"].size(), 2u * 5000u);
  EXPECT_EQ(j["samples"], 5001);
}

}  // namespace
}  // namespace robocert
