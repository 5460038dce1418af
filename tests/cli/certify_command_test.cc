// `robocert certify` end to end (issue 5): verdicts, exit codes, the JSON record and JUnit.
// The configs are in tests/data/certify/ (each says what it is built to violate).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "tests/support/run_cli.h"

namespace robocert {
namespace {

using ::testing::HasSubstr;
using testing::ReadFile;
using testing::RunCli;

const std::filesystem::path kTemp =
    std::filesystem::temp_directory_path() / ("robocert_certify_" + std::to_string(::getpid()));

nlohmann::json Certify(const std::string& config, int* exit_code, std::string* out = nullptr,
                       const std::string& options = "") {
  std::filesystem::create_directories(kTemp);
  const auto json = kTemp / "record.json";
  const auto result = RunCli("certify '" + config + "' --json '" + json.string() + "' " + options);
  *exit_code = result.exit_code;
  if (out) *out = result.out + result.err;
  if (!std::filesystem::exists(json)) return nullptr;
  return nlohmann::json::parse(ReadFile(json));
}

const nlohmann::json& Find(const nlohmann::json& record, const std::string& name, int joint,
                           const std::string& reading = "") {
  for (const auto& o : record["obligations"]) {
    if (o["name"] == name && (joint < 0 ? o["joint"].is_null() : o["joint"] == joint) &&
        (reading.empty() ? o["reading"].is_null() : o["reading"] == reading))
      return o;
  }
  throw std::runtime_error("no obligation " + name);
}

TEST(CertifyCommand, MezaExampleCertifiesWithTheHandComputedAlphaIntervals) {
  // The example with fewer falsification samples (CI time).
  std::filesystem::create_directories(kTemp);
  const auto config = kTemp / "meza.yaml";
  std::ofstream(config) << ReadFile(std::string(ROBOCERT_SOURCE_DIR) + "/examples/meza-fuzzy-pid.yaml")
                        << "certify: {samples: 24, vdot_samples: 512, horizon: 20}\n";
  int code = -1;
  std::string out;
  const nlohmann::json r = Certify(config.string(), &code, &out);
  ASSERT_FALSE(r.is_null()) << out;
  EXPECT_EQ(code, 0) << out;
  EXPECT_EQ(r["verdict"], "certified") << out;
  // By hand from the closed forms (tests/proofs/meza_proposition1_test.cc): upper end
  // k_vl,2 / Σ_j max|M_2j| = 0.041·57.296/0.2877 = 8.166; literal lower end
  // k_il,1/(k_pl,1 − (a + 2b)) = 89.95/(170.2 − 42.12) = 0.7025; sound k_iu,1/(...) = 135.2/128.0 =
  // 1.056. The sound sides of the enclosures (gap 1e-3) move them inward by at most ~0.2 %
  // (k_c's 14 % gap affects η only).
  EXPECT_NEAR(r["alpha"]["upper"].get<double>(), 8.166, 0.02);
  EXPECT_NEAR(r["alpha"]["literal"]["lower"].get<double>(), 0.7025, 0.003);
  EXPECT_NEAR(r["alpha"]["lower"].get<double>(), 1.056, 0.004);
  EXPECT_EQ(r["alpha"]["chosen"].get<double>(), 2.0);
  EXPECT_GT(r["eta"].get<double>(), 0.0);
  EXPECT_GT(r["region_of_attraction"]["level"].get<double>(), 0.0);
  EXPECT_GT(r["region_of_attraction"]["ball_radius"].get<double>(), 0.0);
  // Every sampled state in Ω_c converges.
  EXPECT_EQ(r["falsification"]["samples"], 24);
  EXPECT_EQ(r["falsification"]["converged"], 24);
  EXPECT_TRUE(r["falsification"]["counterexample"].is_null());
  EXPECT_FALSE(r["git_commit"].get<std::string>().empty());
  EXPECT_THAT(out, HasSubstr("CERTIFIED"));
}

TEST(CertifyCommand, ViolatingOnlyTheSoundReadingOfElevenIsRejectedWithLiteralHolding) {
  int code = -1;
  const nlohmann::json r = Certify("tests/data/certify/meza-sound-reading-only.yaml", &code);
  ASSERT_FALSE(r.is_null());
  EXPECT_EQ(code, 1);
  EXPECT_EQ(r["verdict"], "rejected");
  const auto& sound = Find(r, "meza.condition_11.lower", 1, "sound");
  const auto& literal = Find(r, "meza.condition_11.lower", 1, "literal");
  EXPECT_EQ(sound["status"], "fails");
  EXPECT_LT(sound["margin"].get<double>(), 0.0);
  EXPECT_EQ(literal["status"], "holds");
  EXPECT_GT(literal["margin"].get<double>(), 0.0);
}

TEST(CertifyCommand, AssumptionTwoAloneFailsWhenPOneIsZero) {
  int code = -1;
  const nlohmann::json r = Certify("tests/data/certify/meza-no-constant-ki.yaml", &code);
  ASSERT_FALSE(r.is_null());
  EXPECT_EQ(code, 1);
  for (const auto& o : r["obligations"]) {
    if (!o["decides"].get<bool>()) continue;
    const bool target = o["name"] == "meza.assumption_2" && o["joint"] == 2;
    EXPECT_EQ(o["status"], target ? "fails" : "holds") << o["name"] << " " << o["joint"];
  }
}

TEST(CertifyCommand, ProportionalGainBelowGravitySlopeIsRejectedOnTen) {
  int code = -1;
  const nlohmann::json r = Certify("tests/data/certify/pid-kp-below-gravity.yaml", &code);
  ASSERT_FALSE(r.is_null());
  EXPECT_EQ(code, 1);
  const auto& ten = Find(r, "meza.condition_10", 1);
  EXPECT_EQ(ten["status"], "fails");
  EXPECT_LT(ten["margin"].get<double>(), 0.0);
  EXPECT_EQ(Find(r, "meza.condition_10", 2)["status"], "holds");
}

TEST(CertifyCommand, MarginSmallerThanTheEnclosureGapIsInconclusive) {
  int code = -1;
  const nlohmann::json r = Certify("tests/data/certify/pid-margin-below-gap.yaml", &code);
  ASSERT_FALSE(r.is_null());
  EXPECT_EQ(code, 3);
  EXPECT_EQ(r["verdict"], "inconclusive");
  EXPECT_EQ(Find(r, "meza.condition_10", 1)["status"], "inconclusive");
}

TEST(CertifyCommand, PdGravityWithPositiveGainsCertifies) {
  int code = -1;
  std::string out;
  const nlohmann::json r = Certify("tests/data/certify/pd-gravity-positive.yaml", &code, &out);
  ASSERT_FALSE(r.is_null()) << out;
  EXPECT_EQ(code, 0) << out;
  EXPECT_EQ(r["verdict"], "certified");
  EXPECT_THAT(r["theorem"].get<std::string>(), HasSubstr("Takegaki"));
  EXPECT_EQ(r["falsification"]["converged"], r["falsification"]["samples"]);
}

TEST(CertifyCommand, RecordCarriesTheProvenanceOfTheRun) {
  int code = -1;
  const std::string config = "tests/data/certify/pd-gravity-positive.yaml";
  const nlohmann::json r = Certify(config, &code);
  ASSERT_FALSE(r.is_null());
  EXPECT_EQ(r["config"], config);
  // FNV-1a 64 of the file: 16 hex digits, the same on every run.
  EXPECT_EQ(r["config_hash"].get<std::string>().size(), 16u);
  EXPECT_EQ(Certify(config, &code)["config_hash"], r["config_hash"]);
  EXPECT_THAT(r["command_line"].get<std::string>(), HasSubstr("robocert certify " + config));
  EXPECT_THAT(r["date"].get<std::string>(),
              ::testing::MatchesRegex("[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9]{2}:[0-9]{2}:[0-9]{2}Z"));
  EXPECT_FALSE(r["robocert_version"].get<std::string>().empty());
}

TEST(CertifyCommand, TanhLawAboveTheTorqueLimitSaysSo) {
  int code = -1;
  std::string out;
  const nlohmann::json r = Certify("tests/data/certify/tanh-over-limit.yaml", &code, &out);
  ASSERT_FALSE(r.is_null()) << out;
  const auto& limit = Find(r, "reyes.torque_within_limits", 1);
  EXPECT_NE(limit["status"], "holds");
  EXPECT_LT(limit["margin"].get<double>(), 0.0);
  EXPECT_EQ(Find(r, "reyes.torque_within_limits", 2)["status"], "holds");
  EXPECT_THAT(out, HasSubstr("may saturate"));
}

TEST(CertifyCommand, LawWithoutATheoremIsInconclusive) {
  int code = -1;
  std::string out;
  Certify("tests/data/certify/switching.yaml", &code, &out);
  EXPECT_EQ(code, 3);
  EXPECT_THAT(out, HasSubstr("no theorem in robocert covers this law yet"));
}

TEST(CertifyCommand, BadCertifyKeyExitsTwoNamingTheKey) {
  const auto result = RunCli("certify tests/data/certify/bad-certify-key.yaml");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("certify.samples"));
}

// Bounds that had 0.2 s on seven joints. Since the rotational-energy floor gives λ_min a
// positive sound side, iiwa14's PID gets a region, and falsification samples starts in its
// 21-dimensional state (which hung until BallPoint stopped rejection-sampling the ball from the
// cube: about 1.5e8 Halton points a start). Looser bounds on a slower machine may leave the
// verdict inconclusive: never a crash, a hang or a failure.
TEST(CertifyCommand, SevenJointRobotWithinATinyTimeLimitEndsCertifiedOrInconclusive) {
  int code = -1;
  std::string out;
  const nlohmann::json r = Certify("tests/data/certify/iiwa-time-limit.yaml", &code, &out, "--threads 2");
  EXPECT_TRUE(code == 0 || code == 3) << out;
  ASSERT_FALSE(r.is_null()) << out;
  EXPECT_TRUE(r["verdict"] == "certified" || r["verdict"] == "inconclusive") << r["verdict"];
  if (r["verdict"] == "certified") {
    EXPECT_GT(r["region_of_attraction"]["level"].get<double>(), 0.0);
    EXPECT_EQ(r["falsification"]["converged"], r["falsification"]["samples"]);
    EXPECT_GT(r["bounds"]["inertia_eigen_min"]["lower"].get<double>(), 0.0);
  }
}

TEST(CertifyCommand, ZeroThreadsExitsTwoNamingTheField) {
  const auto result = RunCli("certify examples/meza-fuzzy-pid.yaml --threads 0");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("--threads"));
}

// `--json "$OUT"` with OUT unset: a CI gate must not pass without the record it asked for.
TEST(CertifyCommand, EmptyOutputPathExitsTwoNamingTheOption) {
  for (const std::string option : {"--json", "--junit", "--report"}) {
    SCOPED_TRACE(option);
    const auto result = RunCli("certify examples/meza-fuzzy-pid.yaml " + option + " ''");
    EXPECT_EQ(result.exit_code, 2);
    EXPECT_THAT(result.err, HasSubstr(option + ": expected a value"));
  }
}

TEST(CertifyCommand, JUnitHasOneTestcasePerObligation) {
  std::filesystem::create_directories(kTemp);
  const auto junit = kTemp / "junit.xml";
  const auto result =
      RunCli("certify tests/data/certify/pid-kp-below-gravity.yaml --junit '" + junit.string() + "'");
  EXPECT_EQ(result.exit_code, 1);
  const std::string xml = ReadFile(junit);
  EXPECT_THAT(xml, HasSubstr("meza.condition_10"));
  EXPECT_THAT(xml, HasSubstr("<failure"));
}

}  // namespace
}  // namespace robocert
