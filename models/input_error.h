#pragma once
/// @file
/// The one exception a user should ever see: bad input, with where it is and what was expected.

#include <stdexcept>
#include <string>

namespace robocert {

/// Bad input (a config, a robot description, a command-line value). The message reads
/// "FILE: FIELD: expected EXPECTED, got FOUND". The CLI catches it once and exits with code 2.
class InputError : public std::runtime_error {
 public:
  /// @param file the file or other source (e.g. "--q", "catalog:cicese-2dof")
  /// @param field the element or key path, e.g. "links[1].mass"
  /// @param expected what a valid value looks like
  /// @param found what was there instead (may be empty)
  InputError(std::string file, std::string field, std::string expected, std::string found = "");

  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  const std::string& expected() const { return expected_; }
  const std::string& found() const { return found_; }

  /// The same error attributed to another file (loaders add the file name of a string source).
  InputError WithFile(const std::string& file) const;

 private:
  std::string file_, field_, expected_, found_;
};

}  // namespace robocert
