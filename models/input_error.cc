#include "models/input_error.h"

namespace robocert {
namespace {

std::string Compose(const std::string& file, const std::string& field, const std::string& expected,
                    const std::string& found) {
  std::string message = file.empty() ? std::string("input") : file;
  if (!field.empty()) message += ": " + field;
  message += ": expected " + expected;
  if (!found.empty()) message += ", got " + found;
  return message;
}

}  // namespace

InputError::InputError(std::string file, std::string field, std::string expected, std::string found)
    : std::runtime_error(Compose(file, field, expected, found)),
      file_(std::move(file)),
      field_(std::move(field)),
      expected_(std::move(expected)),
      found_(std::move(found)) {}

InputError InputError::WithFile(const std::string& file) const {
  return InputError(file, field_, expected_, found_);
}

}  // namespace robocert
