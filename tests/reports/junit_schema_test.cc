// `robocert certify --junit` output validates against the common JUnit schema
// (tests/data/reports/junit-common.xsd, see the README there) for a certified, a rejected and
// an inconclusive verdict, checked by xmllint --schema (Debian libxml2-utils).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/reports/report_support.h"

namespace robocert {
namespace {

using ::testing::HasSubstr;
using testing::ReadFile;

const std::string kSchema =
    std::string(ROBOCERT_SOURCE_DIR) + "/tests/data/reports/junit-common.xsd";

// Certifies `config`, checks the exit code, validates the JUnit file, returns its text.
std::string ValidJUnit(const std::string& config, int expected_exit) {
  const auto dir = testing::ScratchDirectory("junit_schema");
  const auto junit = dir / "junit.xml";
  const auto run = testing::RunCli("certify '" + config + "' --junit '" + junit.string() + "'");
  EXPECT_EQ(run.exit_code, expected_exit) << run.out << run.err;
  const auto lint = testing::Xmllint("--schema '" + kSchema + "'", junit);
  EXPECT_NE(lint.exit_code, 127) << "xmllint is missing: install Debian's libxml2-utils";
  EXPECT_EQ(lint.exit_code, 0) << lint.out;
  EXPECT_THAT(lint.out, HasSubstr("validates"));
  return ReadFile(junit);
}

TEST(JUnitSchema, CertifiedRunValidates) {
  const std::string xml = ValidJUnit("tests/data/certify/pd-gravity-positive.yaml", 0);
  EXPECT_THAT(xml, ::testing::Not(HasSubstr("<failure")));
}

TEST(JUnitSchema, RejectedRunValidatesWithAFailure) {
  const std::string xml = ValidJUnit("tests/data/certify/pid-kp-below-gravity.yaml", 1);
  EXPECT_THAT(xml, HasSubstr("<failure"));
}

TEST(JUnitSchema, InconclusiveRunValidatesWithAnError) {
  const std::string xml = ValidJUnit("tests/data/certify/pid-margin-below-gap.yaml", 3);
  EXPECT_THAT(xml, HasSubstr("<error"));
}

// The schema is not vacuous: a testcase without its classname, or with two outcomes, is refused.
TEST(JUnitSchema, SchemaRejectsMalformedJUnit) {
  const auto dir = testing::ScratchDirectory("junit_schema_bad");
  for (const char* body : {"<testcase name=\"a\"/>",
                           "<testcase name=\"a\" classname=\"c\"><failure/><error/></testcase>"}) {
    const auto file = dir / "bad.xml";
    std::ofstream(file) << "<testsuites><testsuite name=\"s\" tests=\"1\" failures=\"0\" "
                           "errors=\"0\">"
                        << body << "</testsuite></testsuites>\n";
    const auto lint = testing::Xmllint("--schema '" + kSchema + "'", file);
    EXPECT_NE(lint.exit_code, 0) << body << "\n" << lint.out;
  }
}

}  // namespace
}  // namespace robocert
