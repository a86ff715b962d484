#include "vochart/io/output_names.hpp"

#include <algorithm>
#include <cctype>
#include <functional>
#include <set>

namespace vochart::io {

namespace {

bool plain(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
         c == '_';
}

std::string sanitised(const std::string& name, bool allow_dot) {
  std::string out;
  for (char c : name) out += plain(c) || (allow_dot && c == '.') ? c : '_';
  return out;
}

// Gives each base its first free form base, base-2, base-3, …; `key` says when two names are
// the same (e.g. case-insensitively).
std::vector<std::string> made_unique(const std::vector<std::string>& bases,
                                     std::set<std::string> taken,
                                     const std::function<std::string(const std::string&)>& key) {
  std::vector<std::string> out;
  out.reserve(bases.size());
  for (const std::string& base : bases) {
    std::string candidate = base;
    for (int n = 2; taken.count(key(candidate)) > 0; ++n)
      candidate = base + "-" + std::to_string(n);
    taken.insert(key(candidate));
    out.push_back(candidate);
  }
  return out;
}

std::string lower(const std::string& s) {
  std::string out = s;
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string same(const std::string& s) { return s; }

}  // namespace

std::string safe_folder_name(const std::string& scenario_name) {
  std::string out = sanitised(scenario_name, true);
  while (!out.empty() && out.front() == '.') out.front() = '_';
  if (out.empty()) out = "scenario";
  return out.substr(0, 100);
}

std::vector<std::string> unique_folder_names(const std::vector<std::string>& scenario_names) {
  std::vector<std::string> bases;
  bases.reserve(scenario_names.size());
  for (const std::string& name : scenario_names) bases.push_back(safe_folder_name(name));
  return made_unique(bases, {"index.html", "summary.json", "junit.xml"}, lower);
}

std::vector<std::string> unique_column_stems(const std::vector<std::string>& ship_names) {
  std::vector<std::string> bases;
  bases.reserve(ship_names.size());
  for (const std::string& name : ship_names) bases.push_back(sanitised(name, false));
  return made_unique(bases, {}, same);
}

bool is_scenario_output_name(const std::string& name) {
  static const std::set<std::string> files{"index.html",     "summary.json",  "events.json",
                                           "trajectory.csv", "spacetime.png", "replay.mp4",
                                           "replay.png",     "replay.html",   "frames"};
  if (files.count(name) > 0) return true;
  const auto starts = [&](const std::string& p) { return name.rfind(p, 0) == 0; };
  const auto ends = [&](const std::string& e) {
    return name.size() > e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0;
  };
  if (starts("frames/")) {
    const std::string rest = name.substr(7);
    return ends(".png") && rest.size() > 4 &&
           std::all_of(rest.begin(), rest.end() - 4, [](char c) { return c >= '0' && c <= '9'; });
  }
  const bool figure = starts("frame-") || starts("plot-") || starts("composite.");
  return figure && (ends(".png") || ends(".svg") || ends(".pdf"));
}

}  // namespace vochart::io
