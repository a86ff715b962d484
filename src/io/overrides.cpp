#include "vochart/io/overrides.hpp"

#include "overrides_apply.hpp"
#include "vochart/core/errors.hpp"

namespace vochart::io {

namespace {

bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

// Where in VALUE a YAML syntax error is, as a 1-based character (line and column when the
// value spans lines); nothing when yaml-cpp gives no position.
std::string where_in_value(const YAML::Mark& mark) {
  if (mark.is_null() || mark.column < 0) return "";
  if (mark.line > 0) {
    return " (line " + std::to_string(mark.line + 1) + ", column " +
           std::to_string(mark.column + 1) + ")";
  }
  return " (at character " + std::to_string(mark.column + 1) + ")";
}

}  // namespace

std::vector<PathStep> parse_key_path(std::string_view path, const std::string& origin) {
  std::vector<PathStep> steps;
  std::size_t i = 0;
  auto bad = [&](const std::string& why) -> InputError {
    return InputError(origin + ": bad key path '" + std::string(path) + "': " + why);
  };
  while (true) {
    const std::size_t start = i;
    while (i < path.size() && is_name_char(path[i])) ++i;
    if (i == start) throw bad("expected a key name at position " + std::to_string(start + 1));
    PathStep step{std::string(path.substr(start, i - start)), std::nullopt};
    if (i < path.size() && path[i] == '[') {
      const std::size_t digits = ++i;
      while (i < path.size() && path[i] >= '0' && path[i] <= '9') ++i;
      if (i == digits || i >= path.size() || path[i] != ']' || i - digits > 6)
        throw bad("expected [index] with a whole number");
      step.index = std::stoul(std::string(path.substr(digits, i - digits)));
      ++i;
    }
    steps.push_back(std::move(step));
    if (i == path.size()) return steps;
    if (path[i] != '.') throw bad("expected '.' or '[' at position " + std::to_string(i + 1));
    ++i;
  }
}

SetOverride parse_set_override(std::string_view text, std::string_view option) {
  const std::string origin = std::string(option) + " " + std::string(text);
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos)
    throw InputError(origin + ": want KEY=VALUE, e.g. --set avoidance.policy=colreg");
  SetOverride o{std::string(text.substr(0, eq)), std::string(text.substr(eq + 1)), origin};
  parse_key_path(o.path, origin);  // refuses a bad path now, before any file is read
  return o;
}

void apply_overrides(YAML::Node& root, const std::vector<SetOverride>& overrides) {
  for (const SetOverride& o : overrides) {
    const std::vector<PathStep> steps = parse_key_path(o.path, o.origin);
    YAML::Node value;
    try {
      value = YAML::Load(o.value);
    } catch (const YAML::Exception& e) {
      throw InputError(o.origin + ": key '" + o.path + "': the value is not YAML" +
                       where_in_value(e.mark) + ": " + e.msg);
    }
    if (!root.IsMap()) throw InputError(o.origin + ": the scenario is not a mapping");
    YAML::Node node;
    node.reset(root);  // reset() rebinds; operator= would copy content into root
    for (std::size_t k = 0; k < steps.size(); ++k) {
      const PathStep& step = steps[k];
      const bool last = k + 1 == steps.size();
      if (!node.IsMap()) {
        throw InputError(o.origin + ": '" + steps[k - 1].name + "' is not a mapping, so it has " +
                         "no key '" + step.name + "'");
      }
      if (!step.index) {
        if (last) {
          node[step.name] = value;
        } else {
          if (!node[step.name].IsDefined() || node[step.name].IsNull())
            node[step.name] = YAML::Node(YAML::NodeType::Map);
          YAML::Node next = node[step.name];
          node.reset(next);
        }
        continue;
      }
      const YAML::Node list = node[step.name];
      if (!list.IsDefined() || !list.IsSequence() || *step.index >= list.size()) {
        const std::size_t n = list.IsDefined() && list.IsSequence() ? list.size() : 0;
        throw InputError(o.origin + ": there is no " + step.name + "[" +
                         std::to_string(*step.index) + "] (the scenario has " + std::to_string(n) +
                         ")");
      }
      YAML::Node element = list[*step.index];
      if (last) {
        element = value;  // assigns content: replaces the element in place
      } else {
        node.reset(element);
      }
    }
  }
}

const SetOverride* override_for(const std::vector<SetOverride>& overrides,
                                const std::string& key_path) {
  // The last override that set this key or one of its parents wins, as it does when applied;
  // an override below the key made it (an unknown block that `--set a.b=1` adds is its fault).
  const auto below = [](const std::string& path, const std::string& parent) {
    return path.size() > parent.size() && path.compare(0, parent.size(), parent) == 0 &&
           (path[parent.size()] == '.' || path[parent.size()] == '[');
  };
  for (auto it = overrides.rbegin(); it != overrides.rend(); ++it) {
    const std::string& p = it->path;
    if (key_path == p || below(key_path, p) || below(p, key_path)) return &*it;
  }
  return nullptr;
}

}  // namespace vochart::io
