#include "controllers/yaml_values.h"

#include <cmath>
#include <sstream>

#include "models/input_error.h"

namespace robocert::controllers {
namespace {

std::string JoinChoices(const std::vector<std::string>& choices) {
  std::string out;
  for (const std::string& c : choices) out += (out.empty() ? "" : ", ") + c;
  return out;
}

}  // namespace

Eigen::VectorXd ReadVector(const models::YamlField& field, int n, const std::string& what) {
  const std::string expected = "a list of " + std::to_string(n) + " " + what + " (one per joint)";
  const std::vector<models::YamlField> elements = field.Elements();
  if (static_cast<int>(elements.size()) != n) field.Fail(expected, field.Describe());
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = elements[i].Number(what);
  return v;
}

Eigen::VectorXd ReadGains(const models::YamlField& field, int n, const std::string& what,
                          bool strictly_positive) {
  Eigen::VectorXd v = ReadVector(field, n, what);
  const std::vector<models::YamlField> elements = field.Elements();
  for (int i = 0; i < n; ++i) {
    if (strictly_positive ? !(v[i] > 0.0) : !(v[i] >= 0.0)) {
      elements[i].Fail(std::string(strictly_positive ? "a positive " : "a non-negative ") + what,
                       elements[i].Describe());
    }
  }
  return v;
}

double ReadNonNegative(const models::YamlField& field, const std::string& what,
                       bool strictly_positive) {
  const double x = field.Number(what);
  if (strictly_positive ? !(x > 0.0) : !(x >= 0.0)) {
    field.Fail(std::string(strictly_positive ? "a positive " : "a non-negative ") + what,
               field.Describe());
  }
  return x;
}

bool ReadBool(const models::YamlField& field) {
  const std::string text = field.String("true or false");
  if (text == "true") return true;
  if (text == "false") return false;
  field.Fail("true or false", field.Describe());
}

std::string ReadChoice(const models::YamlField& field, const std::vector<std::string>& choices) {
  const std::string expected = "one of " + JoinChoices(choices);
  const std::string text = field.String(expected);
  for (const std::string& c : choices) {
    if (c == text) return text;
  }
  field.Fail(expected, "\"" + text + "\"");
}

long ReadInteger(const models::YamlField& field, long lower, long upper, const std::string& what) {
  const double x = field.Number(what);
  if (x != std::floor(x) || x < static_cast<double>(lower) || x > static_cast<double>(upper)) {
    field.Fail(what + " (a whole number from " + std::to_string(lower) + " to " +
                   std::to_string(upper) + ")",
               field.Describe());
  }
  return static_cast<long>(x);
}

void ThrowIfInvalid(const std::string& message, const std::string& source) {
  if (message.empty()) return;
  const std::size_t colon = message.find(": ");
  const std::string head = message.substr(0, colon);
  const std::string rule = colon == std::string::npos ? message : message.substr(colon + 2);
  const std::size_t equals = head.find(" = ");
  if (equals == std::string::npos) throw InputError(source, head, rule);
  throw InputError(source, head.substr(0, equals), rule, head.substr(equals + 3));
}

}  // namespace robocert::controllers
