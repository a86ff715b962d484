#pragma once
// A thin reader over yaml-cpp that knows where it is: every error names file, line, column and
// the key path (e.g. targets[1].speed_mps). Private to io/.

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vochart/core/errors.hpp"
#include "vochart/io/overrides.hpp"

namespace vochart::io {

class YamlReader {
 public:
  // YAML::Node has no move constructor (a node is a handle): copied from a reference.
  YamlReader(const YAML::Node& node, std::string file, std::string path,
             const std::vector<SetOverride>* overrides = nullptr)
      : node_(node), file_(std::move(file)), path_(std::move(path)), overrides_(overrides) {}

  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }

  [[noreturn]] void fail(const std::string& message) const;
  [[noreturn]] void fail_at(const YAML::Node& at, const std::string& key,
                            const std::string& message) const;

  /// Requires a mapping whose keys are all in `allowed` and appear once.
  void expect_map(std::initializer_list<const char*> allowed) const;
  /// Whether this is a mapping with a non-null `key` (false for an absent or non-map node).
  bool has(const char* key) const {
    return node_.IsDefined() && node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
  }
  YamlReader child(const char* key) const;
  /// The elements of a sequence at `key` (empty when absent).
  std::vector<YamlReader> sequence(const char* key) const;
  /// The elements of this node, a sequence, each at `path[i]`.
  std::vector<YamlReader> elements() const;

  double number(const char* key) const;  ///< required finite number
  double number() const;                 ///< this node: a required finite number
  double number_or(const char* key, double fallback) const;
  std::optional<double> optional_number(const char* key) const;
  /// Required text: UTF-8 without control characters other than tab and line breaks.
  std::string text(const char* key) const;
  std::string text_or(const char* key, const std::string& fallback) const;
  /// Required name (of a ship or scenario): non-empty text on one line, nothing a terminal would
  /// act on (see one_line).
  std::string name(const char* key) const;
  unsigned long long whole_or(const char* key, unsigned long long fallback) const;
  std::vector<double> numbers(const char* key) const;  ///< optional list of numbers

  /// Exactly one of two keys, converted by `scale` for the second (e.g. x_m or x_nm).
  double one_of(const char* key, const char* alt_key, double alt_scale) const;

  /// Fails at `key` unless `ok`.
  void require(bool ok, const char* key, const std::string& message) const;

 private:
  std::string key_path(const std::string& key) const;
  double as_number(const YAML::Node& value, const std::string& key) const;
  std::string as_text(const YAML::Node& value, const std::string& key, bool free_text) const;
  /// The scalar at `key`, failing when it is missing or not a scalar (`what` names the kind).
  YAML::Node scalar(const char* key, const char* what) const;
  YAML::Node node_;
  std::string file_;
  std::string path_;
  const std::vector<SetOverride>* overrides_;  ///< applied to the tree; errors in them name them
};

/// The YAML document of a spec file (sweep, generator): a ScenarioError at the line and column
/// of a syntax error, or for an empty file.
YAML::Node parse_yaml_document(std::string_view text, const std::string& file_label);

/// The file's one YAML document (undefined when it has none); ScenarioError at a second one.
/// yaml-cpp's ParserException passes through.
YAML::Node load_one_document(std::string_view text, const std::string& file_label);

}  // namespace vochart::io
