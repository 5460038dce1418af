#pragma once
/// @file
/// Internal: strict, field-path-aware access to a YAML document for the loaders. Every failure
/// is an InputError naming the source, the path of the field ("joints[1].link.mass"), what was
/// expected and what was found (with its line), so the loaders read like the schema they check.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

namespace robocert::models {

/// One node of a YAML document with the path that leads to it from the root.
class YamlField {
 public:
  /// Parses `text`; a syntax error becomes an InputError with yaml-cpp's line and column.
  static YamlField Parse(const std::string& text, const std::string& source);

  /// The field path from the root, e.g. "joints[1].link.mass"; empty for the root.
  const std::string& path() const { return path_; }
  /// The file or other source the document came from, as errors name it.
  const std::string& source() const { return source_; }

  /// Requires a mapping whose keys are all in `allowed` (and none repeated); else throws naming
  /// the key and listing the allowed ones.
  void ExpectMap(const std::vector<std::string>& allowed) const;
  /// The value under `key`, which must be present (and not null).
  YamlField Required(const std::string& key) const;
  /// The value under `key`, or nothing when the key is absent.
  std::optional<YamlField> Optional(const std::string& key) const;
  /// True when `key` is present.
  bool Has(const std::string& key) const { return Optional(key).has_value(); }

  /// True when the node is a mapping.
  bool IsMap() const { return node_.IsMap(); }
  /// Requires a mapping with scalar keys, each once; its entries in the order written, named
  /// "path.key".
  std::vector<std::pair<std::string, YamlField>> Entries() const;
  /// Requires a sequence of at least `min_size` elements, named "path[i]".
  std::vector<YamlField> Elements(std::size_t min_size = 0) const;
  /// A plain (unquoted) finite number; `expected` says what it means ("a mass in kg").
  double Number(const std::string& expected) const;
  /// A plain number, where `.inf` and `-.inf` are allowed (but not `.nan`).
  double NumberOrInfinity(const std::string& expected) const;
  /// A scalar read as text; non-empty unless `allow_empty`.
  std::string String(const std::string& expected, bool allow_empty = false) const;
  /// A sequence of exactly three finite numbers.
  Eigen::Vector3d Vector3(const std::string& expected) const;

  /// Throws InputError(source, path, expected, found), adding the node's line to `found`.
  [[noreturn]] void Fail(const std::string& expected, const std::string& found) const;
  /// The node as the user wrote it, for the "got ..." part of a message.
  std::string Describe() const;

 private:
  YamlField(YAML::Node node, std::string path, std::string source)
      : node_(std::move(node)), path_(std::move(path)), source_(std::move(source)) {}
  YamlField Child(const YAML::Node& node, const std::string& key) const;
  double RawNumber(const std::string& expected, bool allow_infinity) const;

  YAML::Node node_;
  std::string path_;
  std::string source_;
};

}  // namespace robocert::models
