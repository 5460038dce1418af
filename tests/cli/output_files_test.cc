// What the commands write and how they fail: output paths checked before any work, failed
// writes (/dev/full) are exit 2 naming the file, a refused input creates nothing, JSON stays
// valid for a robot name that is not UTF-8, options are named as typed, and the bounds cache's
// options (--cache-dir, --cache-read-only, --no-cache) and its refusal of a tampered entry.

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/run_cli.h"

namespace robocert {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::ReadFile;
using testing::RunCli;

const std::string kRejected = "tests/data/certify/pid-kp-below-gravity.yaml";
const std::string kCertified = "tests/data/certify/pd-gravity-positive.yaml";

class OutputFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("robocert_outputs_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(OutputFiles, BadJUnitPathFailsBeforeAnyWorkAndWritesNoJson) {
  const auto result = RunCli("certify " + kCertified + " --json '" + Path("ok.json") +
                             "' --junit /nonexistent/x.xml");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("--junit"));
  EXPECT_THAT(result.err, HasSubstr("/nonexistent/x.xml"));
  EXPECT_THAT(result.out, Not(HasSubstr("CERTIFIED")));
  EXPECT_FALSE(fs::exists(Path("ok.json")));
}

TEST_F(OutputFiles, FullDeviceIsExitTwoNamingTheFile) {
  for (const std::string& args : {"certify " + kCertified + " --json /dev/full",
                                  "certify " + kCertified + " --junit /dev/full",
                                  "simulate " + kCertified + " --csv /dev/full"}) {
    SCOPED_TRACE(args);
    const auto result = RunCli(args);
    EXPECT_EQ(result.exit_code, 2);
    EXPECT_THAT(result.err, HasSubstr("/dev/full"));
    EXPECT_THAT(result.err, HasSubstr("No space left on device"));
  }
  EXPECT_TRUE(fs::exists("/dev/full") && !fs::is_regular_file("/dev/full"));  // not renamed over
}

TEST_F(OutputFiles, FullStandardOutputIsExitTwo) {
  const std::string command = std::string("'") + ROBOCERT_CLI +
                              "' model pendulum --json >/dev/full 2>'" + Path("err") + "'";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_THAT(ReadFile(Path("err")), HasSubstr("standard output"));
}

TEST_F(OutputFiles, MissingDirectoryIsExitTwoForEveryOutput) {
  for (const std::string& args : {"certify " + kCertified + " --json /nonexistent/r.json",
                                  "simulate " + kCertified + " --csv /nonexistent/t.csv",
                                  "certify " + kCertified + " --json '" + Path("") + "'"}) {
    SCOPED_TRACE(args);
    const auto result = RunCli(args);
    EXPECT_EQ(result.exit_code, 2);
    EXPECT_THAT(result.err, HasSubstr("expected a writable file"));
  }
}

TEST_F(OutputFiles, OutputsAreWholeFilesAndNoTemporaryIsLeft) {
  const auto result = RunCli("certify " + kCertified + " --json '" + Path("r.json") +
                             "' --junit '" + Path("j.xml") + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(nlohmann::json::parse(ReadFile(Path("r.json")))["verdict"], "certified");
  EXPECT_THAT(ReadFile(Path("j.xml")), HasSubstr("</testsuites>"));
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_THAT(entry.path().filename().string(), Not(HasSubstr(".tmp")));
    ++files;
  }
  EXPECT_EQ(files, 2);
}

TEST_F(OutputFiles, RefusedInputCreatesNoReportDirectory) {
  const std::string report = Path("new/report");
  const auto result =
      RunCli("certify tests/data/certify/bad-certify-key.yaml --report '" + report + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_FALSE(fs::exists(Path("new")));
  const auto not_a_directory = RunCli("certify " + kCertified + " --report /dev/full/x");
  EXPECT_EQ(not_a_directory.exit_code, 2);
  EXPECT_THAT(not_a_directory.err, HasSubstr("--report"));
}

// --json and --junit may name files in the report directory that the run creates.
TEST_F(OutputFiles, FilesInsideANewReportDirectoryAreWritten) {
  const std::string report = Path("new-report");
  const auto result =
      RunCli("certify " + kCertified + " --report '" + report + "/' --json '" + report +
             "/r.json' --junit '" + report + "/j.xml' --report-grid 3 --report-horizon 1");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(nlohmann::json::parse(ReadFile(report + "/r.json"))["verdict"], "certified");
  EXPECT_THAT(ReadFile(report + "/j.xml"), HasSubstr("</testsuites>"));
  EXPECT_TRUE(fs::exists(report + "/report.html"));
}

// A robot name with bytes that are not UTF-8 (0xFF, a lone continuation byte 0x80): every JSON
// output stays valid JSON, the bytes replaced by U+FFFD.
TEST_F(OutputFiles, InvalidUtf8InTheRobotNameGivesValidJson) {
  std::string robot = ReadFile(std::string(ROBOCERT_SOURCE_DIR) + "/data/robots/pendulum.yaml");
  robot.replace(robot.find("name: pendulum"), 14, "name: pend\xff\x80ulum");
  std::ofstream(Path("robot.yaml")) << robot;
  std::ofstream(Path("config.yaml")) << "robot: robot.yaml\nunits: rad\n"
                                        "controller: {type: pd-gravity, kp: [5.0], kv: [1.0]}\n"
                                        "task: {setpoint: [0.5], duration: 1.0}\n"
                                        "certify: {samples: 2, horizon: 2}\n";
  const auto model = RunCli("model '" + Path("robot.yaml") + "' --json");
  ASSERT_EQ(model.exit_code, 0) << model.err;
  EXPECT_EQ(nlohmann::json::parse(model.out)["name"], "pend\xEF\xBF\xBD\xEF\xBF\xBDulum");
  const auto simulate = RunCli("simulate '" + Path("config.yaml") + "' --json");
  EXPECT_NE(simulate.exit_code, 4) << simulate.err;
  EXPECT_NO_THROW(nlohmann::json::parse(simulate.out));
  const auto certify = RunCli("certify '" + Path("config.yaml") + "' --no-cache --json '" +
                              Path("r.json") + "' --report '" + Path("report") + "'");
  EXPECT_EQ(certify.exit_code, 0) << certify.err;
  EXPECT_EQ(nlohmann::json::parse(ReadFile(Path("r.json")))["robot"],
            "pend\xEF\xBF\xBD\xEF\xBF\xBDulum");
  EXPECT_NO_THROW(nlohmann::json::parse(ReadFile(Path("report/record.json"))));
}

TEST_F(OutputFiles, OptionsAreNamedAsTyped) {
  const auto certify = RunCli("certify " + kCertified + " --time-limit 0");
  EXPECT_EQ(certify.exit_code, 2);
  EXPECT_THAT(certify.err, HasSubstr("--time-limit: expected > 0 seconds, got 0"));
  const auto gap = RunCli("certify " + kCertified + " --rel-gap 2");
  EXPECT_EQ(gap.exit_code, 2);
  EXPECT_THAT(gap.err, HasSubstr("--rel-gap"));
  const auto bounds = RunCli("bounds pendulum --time-limit 0");
  EXPECT_EQ(bounds.exit_code, 2);
  EXPECT_THAT(bounds.err, HasSubstr("--time-limit"));
  EXPECT_THAT(bounds.err, Not(HasSubstr("bounds.time_limit")));
  const auto grid =
      RunCli("certify " + kCertified + " --report '" + Path("r") + "' --report-grid 2");
  EXPECT_EQ(grid.exit_code, 2);
  EXPECT_THAT(grid.err, HasSubstr("--report-grid: expected in 3..401, got 2"));
}

// The shared-cache attack end to end: (10) fails for joint 1 of this config (K_p1 = 40.1 <
// Σ_j max|∂g_1/∂q_j| = 42.1 N·m/rad); halving that sum in the cache would certify it.
TEST_F(OutputFiles, TamperedCacheEntryCannotTurnARejectionIntoACertificate) {
  const std::string cache = Path("cache");
  const std::string args =
      "certify " + kRejected + " --cache-dir '" + cache + "' --json '" + Path("r.json") + "'";
  const auto first = RunCli(args);
  ASSERT_EQ(first.exit_code, 1) << first.err;
  ASSERT_EQ(std::distance(fs::directory_iterator(cache), fs::directory_iterator()), 1);
  const fs::path entry = fs::directory_iterator(cache)->path();
  const nlohmann::json written = nlohmann::json::parse(ReadFile(Path("r.json")))["bounds_source"];
  EXPECT_TRUE(written["computed_now"].get<bool>());
  EXPECT_EQ(written["cache_file"], entry.string());
  nlohmann::json j = nlohmann::json::parse(ReadFile(entry));
  std::string upper = j["gravity_jacobian_row_sum"][0]["upper"];
  upper.replace(upper.find("p+5"), 3, "p+4");  // 42.1 → 21.0
  j["gravity_jacobian_row_sum"][0]["upper"] = upper;
  std::ofstream(entry) << j.dump(1);
  const auto second = RunCli(args);
  EXPECT_EQ(second.exit_code, 1) << second.out;
  EXPECT_THAT(second.err, HasSubstr("refused"));
  EXPECT_THAT(second.err, HasSubstr("digest"));
  const nlohmann::json source = nlohmann::json::parse(ReadFile(Path("r.json")))["bounds_source"];
  EXPECT_TRUE(source["computed_now"].get<bool>());
  EXPECT_THAT(source["refused_entry"].get<std::string>(), HasSubstr("digest"));
  const auto third = RunCli(args);  // the recomputed entry was written back: a verified hit
  EXPECT_EQ(third.exit_code, 1);
  EXPECT_THAT(third.out, HasSubstr("bounds: read from the cache file " + entry.string()));
  const nlohmann::json hit = nlohmann::json::parse(ReadFile(Path("r.json")))["bounds_source"];
  EXPECT_FALSE(hit["computed_now"].get<bool>());
  EXPECT_EQ(hit["digest"], nlohmann::json::parse(ReadFile(entry))["digest"]);
}

TEST_F(OutputFiles, ReadOnlyAndNoCacheWriteNothing) {
  const std::string cache = Path("cache");
  const auto read_only =
      RunCli("certify " + kCertified + " --cache-dir '" + cache + "' --cache-read-only");
  EXPECT_EQ(read_only.exit_code, 0) << read_only.err;
  EXPECT_FALSE(fs::exists(cache));
  EXPECT_THAT(read_only.out, HasSubstr("bounds: computed now"));
  const auto fill = RunCli("bounds cicese-2dof --cache-dir '" + cache + "' --rel-gap 1e-2");
  ASSERT_EQ(fill.exit_code, 0) << fill.err;
  const auto hit = RunCli("bounds cicese-2dof --cache-dir '" + cache +
                          "' --rel-gap 1e-2 --cache-read-only --json");
  ASSERT_EQ(hit.exit_code, 0) << hit.err;
  EXPECT_TRUE(nlohmann::json::parse(hit.out)["from_cache"].get<bool>());
  const auto both = RunCli("certify " + kCertified + " --no-cache --cache-read-only");
  EXPECT_EQ(both.exit_code, 2);
  const auto no_cache =
      RunCli("certify " + kCertified + " --no-cache --json '" + Path("r.json") + "'");
  EXPECT_EQ(no_cache.exit_code, 0);
  const nlohmann::json source = nlohmann::json::parse(ReadFile(Path("r.json")))["bounds_source"];
  EXPECT_TRUE(source["computed_now"].get<bool>());
  EXPECT_TRUE(source["cache_file"].is_null());
}

}  // namespace
}  // namespace robocert
