#pragma once
// Errors at the edges (loading, files, backends): exceptions carrying enough context for one
// clear line on stderr. The numeric core returns values and never throws these.

#include <stdexcept>
#include <string>

namespace vochart {

/// Bad input a user can fix: a scenario file, an option, an output path.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A YAML mistake, located: "file:line:column: key 'targets[1].speed_mps': message".
class ScenarioError : public InputError {
 public:
  ScenarioError(std::string file, int line, int column, std::string key, std::string message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }      ///< 1-based; 0 when unknown
  int column() const { return column_; }  ///< 1-based; 0 when unknown
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string key_;
  std::string message_;
};

}  // namespace vochart
