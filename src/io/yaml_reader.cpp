#include "yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "overrides_apply.hpp"

namespace vochart::io {

namespace {

const char* type_name(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Scalar:
      return "a scalar";
    case YAML::NodeType::Null:
      return "null";
    default:
      return "nothing";
  }
}

}  // namespace

std::string YamlReader::key_path(const std::string& key) const {
  if (path_.empty()) return key;
  if (key.empty()) return path_;
  return path_ + "." + key;
}

void YamlReader::fail(const std::string& message) const { fail_at(node_, "", message); }

void YamlReader::fail_at(const YAML::Node& at, const std::string& key,
                         const std::string& message) const {
  const std::string path = key_path(key);
  if (overrides_) {
    if (const SetOverride* o = override_for(*overrides_, path))
      throw ScenarioError(file_ + ": " + o->origin, 0, 0, path, message);
  }
  const YAML::Mark mark = at.IsDefined() ? at.Mark() : YAML::Mark::null_mark();
  const bool known = mark.line >= 0 && !mark.is_null();
  throw ScenarioError(file_, known ? mark.line + 1 : 0, known ? mark.column + 1 : 0, path, message);
}

void YamlReader::require(bool ok, const char* key, const std::string& message) const {
  if (ok) return;
  if (node_.IsDefined() && node_.IsMap() && node_[key].IsDefined()) {
    fail_at(node_[key], key, message);
  }
  fail_at(node_, key, message);
}

void YamlReader::expect_map(std::initializer_list<const char*> allowed) const {
  if (!node_.IsMap()) fail(std::string("expected a mapping, found ") + type_name(node_));
  std::set<std::string> seen;
  for (const auto& entry : node_) {
    if (!entry.first.IsScalar()) {
      YAML::Emitter flow;
      flow << YAML::Flow << entry.first;
      fail_at(entry.first, flow.c_str(),
              std::string("a key must be plain text, found ") + type_name(entry.first));
    }
    const std::string key = entry.first.Scalar();  // echoed escaped (InputError)
    const bool known =
        std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; });
    if (!known) {
      std::string list;
      for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      fail_at(entry.first, key, "unknown key (expected one of: " + list + ")");
    }
    if (!seen.insert(key).second) fail_at(entry.first, key, "duplicate key");
  }
}

YamlReader YamlReader::child(const char* key) const {
  return YamlReader(node_[key], file_, key_path(key), overrides_);
}

std::vector<YamlReader> YamlReader::sequence(const char* key) const {
  std::vector<YamlReader> out;
  const YAML::Node value = node_[key];
  if (!value.IsDefined() || value.IsNull()) return out;
  if (!value.IsSequence())
    fail_at(value, key, std::string("expected a list, found ") + type_name(value));
  return child(key).elements();
}

std::vector<YamlReader> YamlReader::elements() const {
  std::vector<YamlReader> out;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    out.emplace_back(node_[i], file_, path_ + "[" + std::to_string(i) + "]", overrides_);
  }
  return out;
}

double YamlReader::as_number(const YAML::Node& value, const std::string& key) const {
  if (!value.IsScalar()) {
    fail_at(value, key, std::string("expected a number, found ") + type_name(value));
  }
  double x = 0.0;
  try {
    x = value.as<double>();
  } catch (const YAML::Exception&) {
    fail_at(value, key, "expected a number, found '" + value.Scalar() + "'");
  }
  if (!std::isfinite(x)) fail_at(value, key, "must be a finite number, found " + value.Scalar());
  return x;
}

double YamlReader::number(const char* key) const {
  const YAML::Node value = node_[key];
  if (!value.IsDefined() || value.IsNull()) fail_at(node_, key, "missing required number");
  return as_number(value, key);
}

double YamlReader::number() const { return as_number(node_, ""); }

double YamlReader::number_or(const char* key, double fallback) const {
  return optional_number(key).value_or(fallback);
}

std::optional<double> YamlReader::optional_number(const char* key) const {
  const YAML::Node value = node_[key];
  if (!value.IsDefined() || value.IsNull()) return std::nullopt;
  return as_number(value, key);
}

std::string YamlReader::as_text(const YAML::Node& value, const std::string& key,
                                bool free_text) const {
  const std::string& s = value.Scalar();
  if (const auto fault = text_fault(s, free_text)) {
    fail_at(value, key,
            (free_text ? "text must be UTF-8 without control characters: "
                       : "a name must be UTF-8 on one line without control characters: ") +
                fault->what + " at byte " + std::to_string(fault->offset + 1) + " of '" + s + "'");
  }
  return s;
}

YAML::Node YamlReader::scalar(const char* key, const char* what) const {
  const YAML::Node value = has(key) ? node_[key] : YAML::Node();
  if (!value.IsDefined() || value.IsNull())
    fail_at(node_, key, std::string("missing required ") + what);
  if (!value.IsScalar())
    fail_at(value, key, std::string("expected ") + what + ", found " + type_name(value));
  return value;
}

std::string YamlReader::text(const char* key) const {
  return as_text(scalar(key, "text"), key, true);
}

std::string YamlReader::name(const char* key) const {
  const YAML::Node value = scalar(key, "name");
  if (value.Scalar().empty()) fail_at(value, key, "must not be empty");
  return as_text(value, key, false);
}

std::string YamlReader::text_or(const char* key, const std::string& fallback) const {
  return has(key) ? text(key) : fallback;
}

unsigned long long YamlReader::whole_or(const char* key, unsigned long long fallback) const {
  const YAML::Node value = node_[key];
  if (!value.IsDefined() || value.IsNull()) return fallback;
  if (!value.IsScalar()) fail_at(value, key, "expected a whole number");
  const std::string& s = value.Scalar();
  if (s.empty() || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }) ||
      s.size() > 19) {
    fail_at(value, key,
            "expected a whole number from 0 to 9999999999999999999 (19 digits), found '" + s + "'");
  }
  return std::stoull(s);
}

std::vector<double> YamlReader::numbers(const char* key) const {
  std::vector<double> out;
  const YAML::Node value = node_[key];
  if (!value.IsDefined() || value.IsNull()) return out;
  if (!value.IsSequence()) fail_at(value, key, "expected a list of numbers");
  for (std::size_t i = 0; i < value.size(); ++i) {
    out.push_back(as_number(value[i], std::string(key) + "[" + std::to_string(i) + "]"));
  }
  return out;
}

double YamlReader::one_of(const char* key, const char* alt_key, double alt_scale) const {
  const bool a = has(key), b = has(alt_key);
  if (a && b)
    fail_at(node_[alt_key], alt_key,
            std::string("give either ") + key + " or " + alt_key + ", not both");
  if (!a && !b) fail_at(node_, key, std::string("missing required number (or ") + alt_key + ")");
  return a ? number(key) : number(alt_key) * alt_scale;
}

namespace {

// Whether `line` is a document marker ("---" or "...", alone or before a space) and, if so, what
// follows it on the line.
std::optional<std::string_view> after_marker(std::string_view line) {
  if (line.size() < 3 || (line.substr(0, 3) != "---" && line.substr(0, 3) != "...")) return {};
  if (line.size() > 3 && line[3] != ' ' && line[3] != '\t' && line[3] != '\r') return {};
  return line.substr(3);
}

// Whether a line holds YAML content: not blank, not only a comment.
bool has_content(std::string_view line) {
  const std::size_t first = line.find_first_not_of(" \t\r");
  return first != std::string_view::npos && line[first] != '#';
}

}  // namespace

YAML::Node load_one_document(std::string_view text, const std::string& file_label) {
  // yaml-cpp's Load reads the first document and drops the rest without a word: a file that
  // holds two (a second scenario after `---`) must not run as the first alone. Found in the
  // text, by the markers at the start of a line: LoadAll can loop for ever on a malformed file.
  bool content = false, ended = false;
  std::size_t line_no = 0, first_content = 0, content_lines = 0;
  bool null_literal = false;  // the only content is `null` or `~`: a null document, not an error
  for (std::size_t at = 0; at < text.size(); ++line_no) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string_view line = text.substr(at, end - at);
    at = end + 1;
    if (const auto rest = after_marker(line)) {
      if (has_content(*rest) && (content || ended)) {
        throw ScenarioError(file_label, static_cast<int>(line_no) + 1, 1, "",
                            "a second YAML document: a file holds one (split it into files)");
      }
      ended = ended || content;  // a marker after content ends the first document
      content = content || has_content(*rest);
      continue;
    }
    if (line.rfind('%', 0) == 0) continue;  // a directive
    if (!has_content(line)) continue;
    if (ended) {
      throw ScenarioError(file_label, static_cast<int>(line_no) + 1, 1, "",
                          "a second YAML document: a file holds one (split it into files)");
    }
    if (!content) {
      first_content = line_no + 1;
      const std::string_view bare = line.substr(0, line.find(" #"));
      const std::size_t from = bare.find_first_not_of(" \t"), to = bare.find_last_not_of(" \t\r");
      const std::string_view word = bare.substr(from, to + 1 - from);
      null_literal = word == "null" || word == "Null" || word == "NULL" || word == "~";
    }
    ++content_lines;
    content = true;
  }
  YAML::Node root = YAML::Load(std::string(text));
  // yaml-cpp reads a file whose first content it cannot parse (a line that begins with ',') as
  // no document at all: that is a syntax error there, not an empty file.
  if (content && (!root.IsDefined() || root.IsNull()) && !(content_lines == 1 && null_literal)) {
    throw ScenarioError(file_label, static_cast<int>(first_content), 1, "",
                        "YAML syntax: no document could be read from this line on");
  }
  return root;
}

YAML::Node parse_yaml_document(std::string_view text, const std::string& file_label) {
  YAML::Node root;
  try {
    root = load_one_document(text, file_label);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(file_label, e.mark.line + 1, e.mark.column + 1, "",
                        "YAML syntax: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull())
    throw ScenarioError(file_label, 0, 0, "", "the file is empty");
  return root;
}

}  // namespace vochart::io
