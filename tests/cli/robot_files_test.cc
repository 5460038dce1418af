// ROBOT arguments as users give them: URDFs with branches (--base-link, --tip-link, the
// automatic choice), files that are not regular files, names the system refuses, and robot
// mappings in configs. Every bad input exits 2 promptly with a message naming it.

#include <filesystem>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/run_cli.h"

namespace robocert::cli {
namespace {

using ::testing::HasSubstr;
using testing::RunCli;

const std::string kMasslessFrames = "tests/data/urdf/six_axis_massless_frames.urdf";
const std::string kHand = "tests/data/urdf/seven_axis_hand.urdf";

TEST(RobotFiles, MasslessFramesAreSkippedAndModelSaysWhichTipItChose) {
  const auto table = RunCli("model " + kMasslessFrames);
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_THAT(table.out, HasSubstr("chain from base link world to tip link link_6 (tip: the "
                                   "only branch carrying mass)"));
  const auto result = RunCli("model " + kMasslessFrames + " --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json model = nlohmann::json::parse(result.out);
  EXPECT_EQ(model["dof"], 6);
  EXPECT_EQ(model["chain"]["base_link"], "world");
  EXPECT_EQ(model["chain"]["tip_link"], "link_6");
  EXPECT_EQ(model["chain"]["tip_choice"], "the only branch carrying mass");
  EXPECT_EQ(model["tool_rotation"].size(), 3u);
}

TEST(RobotFiles, TipLinkGivesTheToolFrameInJson) {
  const auto result = RunCli("model " + kMasslessFrames + " --tip-link tool0 --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json model = nlohmann::json::parse(result.out);
  EXPECT_EQ(model["chain"]["tip_link"], "tool0");
  EXPECT_EQ(model["chain"]["tip_choice"], "named");
  // tool0 is turned −90° about x: its y axis is the link's −z, so R(2, 1) = −1.
  EXPECT_NEAR(model["tool_rotation"][2][1].get<double>(), -1.0, 1e-15);
  EXPECT_NEAR(model["tool_xyz"][1].get<double>(), 0.081, 1e-15);
}

TEST(RobotFiles, HandWithFingersNeedsATipAndTakesOne) {
  const auto ambiguous = RunCli("model " + kHand);
  EXPECT_EQ(ambiguous.exit_code, 2);
  EXPECT_THAT(ambiguous.err, HasSubstr("--tip-link"));
  EXPECT_THAT(ambiguous.err, HasSubstr("branches at hand into more than one part carrying mass: "
                                       "camera (0.12 kg), finger_left (0.015 kg), "
                                       "finger_right (0.015 kg)"));
  const auto named = RunCli("model " + kHand + " --base-link link_0 --tip-link flange");
  ASSERT_EQ(named.exit_code, 0) << named.err;
  EXPECT_THAT(named.out, HasSubstr("7 joints"));
  const auto dynamics = RunCli("dynamics " + kHand + " --tip-link hand --q 0,0,0,-1,0,1,0 --json");
  EXPECT_EQ(dynamics.exit_code, 0) << dynamics.err;
}

TEST(RobotFiles, BadChainOptionsAreBadInputNamingTheOption) {
  const auto base = RunCli("model " + kMasslessFrames + " --base-link nowhere");
  EXPECT_EQ(base.exit_code, 2);
  EXPECT_THAT(base.err, HasSubstr("--base-link"));
  EXPECT_THAT(base.err, HasSubstr("\"nowhere\""));
  const auto tip = RunCli("bounds " + kMasslessFrames + " --tip-link nowhere");
  EXPECT_EQ(tip.exit_code, 2);
  EXPECT_THAT(tip.err, HasSubstr("--tip-link"));
  const auto yaml = RunCli("model cicese-2dof --tip-link link2");
  EXPECT_EQ(yaml.exit_code, 2);
  EXPECT_THAT(yaml.err, HasSubstr("--tip-link"));
  EXPECT_EQ(RunCli("model " + kMasslessFrames + " --tip-link ''").exit_code, 2);
}

TEST(RobotFiles, ExporterZeroLimitsWarnNamingTheJointsAndShowUnlimited) {
  const auto result = RunCli("model tests/data/urdf/exporter_zero_limits.urdf");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_THAT(result.err, HasSubstr("warning: tests/data/urdf/exporter_zero_limits.urdf: "
                                    "joint[Joint_2].limit: effort = 0"));
  EXPECT_THAT(result.out, HasSubstr("unlimited"));
}

/// A fresh directory for a test's files, removed afterwards.
class OddFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("robocert_odd_files_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

TEST_F(OddFiles, ExtensionsAreCaseInsensitive) {
  std::filesystem::copy_file(std::string(ROBOCERT_SOURCE_DIR) + "/" + kMasslessFrames,
                             Path("ARM.URDF"));
  std::filesystem::copy_file(std::string(ROBOCERT_SOURCE_DIR) + "/data/robots/pendulum.yaml",
                             Path("PENDULUM.YAML"));
  EXPECT_EQ(RunCli("model '" + Path("ARM.URDF") + "'").exit_code, 0);
  EXPECT_EQ(RunCli("model '" + Path("PENDULUM.YAML") + "'").exit_code, 0);
}

// Devices, a FIFO and a directory named like robot and config files: each exits 2 at once (a
// reader that opened the FIFO would block until the test's timeout).
TEST_F(OddFiles, NonRegularFilesExitTwo) {
  std::filesystem::create_symlink("/dev/zero", Path("zero.urdf"));
  std::filesystem::create_symlink("/dev/urandom", Path("random.yaml"));
  ASSERT_EQ(::mkfifo(Path("fifo.urdf").c_str(), 0600), 0);
  ASSERT_EQ(::mkfifo(Path("fifo.yaml").c_str(), 0600), 0);
  std::filesystem::create_directory(Path("folder.urdf"));
  for (const char* name : {"zero.urdf", "random.yaml", "fifo.urdf", "folder.urdf"}) {
    const auto result = RunCli("model '" + Path(name) + "'");
    EXPECT_EQ(result.exit_code, 2) << name << ": " << result.err;
    EXPECT_THAT(result.err, HasSubstr(name));
  }
  const auto config = RunCli("certify '" + Path("fifo.yaml") + "'");
  EXPECT_EQ(config.exit_code, 2) << config.err;
  EXPECT_THAT(config.err, HasSubstr("FIFO"));
  const auto zero = RunCli("certify /dev/zero");
  EXPECT_EQ(zero.exit_code, 2) << zero.err;
}

TEST_F(OddFiles, PathComponentLongerThan255BytesExitsTwo) {
  const std::string name = std::string(300, 'r') + ".urdf";
  const auto result = RunCli("model '" + Path(name) + "'");
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_THAT(result.err, HasSubstr("longest component has 305 bytes"));
  const auto config = RunCli("certify '" + Path(std::string(300, 'c') + ".yaml") + "'");
  EXPECT_EQ(config.exit_code, 2) << config.err;
}

TEST_F(OddFiles, DeepUrdfExitsTwoWithAMessage) {
  std::ofstream out(Path("deep.urdf"));
  out << "<?xml version=\"1.0\"?>\n<robot name=\"deep\">\n";
  for (int k = 0; k < 40000; ++k) out << "<link>";
  out.close();
  const auto result = RunCli("model '" + Path("deep.urdf") + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("nested at most 100 deep"));
}

}  // namespace
}  // namespace robocert::cli
