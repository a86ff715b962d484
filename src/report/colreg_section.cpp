#include "colreg_section.hpp"

#include <fmt/format.h>

#include <map>

#include "vochart/report/batch_outputs.hpp"
#include "vochart/report/colreg_text.hpp"
#include "vochart/report/narrative.hpp"
#include "vochart/report/time_text.hpp"

namespace vochart::report {

namespace {

Data encounter_row(const std::string& target, const EncounterEpisode& e) {
  Data d;
  d.set("target", target);
  d.set("encounter", std::string(encounter_name(e.type)));
  d.set("fixed", time_text(e.fixed_s));
  d.set("passed", e.passed_s ? time_text(*e.passed_s) : "not in the run");
  d.set("geometry", fmt::format("range {:.0f} m, bearing {:+.1f}°, DCPA {:.0f} m, TCPA {}",
                                e.at_fix.range_m, e.at_fix.relative_bearing_deg,
                                e.at_fix.cpa.dcpa_m, time_text(e.at_fix.cpa.tcpa_s)));
  return d;
}

// "passed for TS1; failed for TS2 and TS3": the targets by verdict (the table has the evidence).
std::string rule_sentence(const std::vector<std::pair<std::string, const RuleCheck*>>& checks) {
  std::vector<std::string> passed, failed;
  for (const auto& [target, c] : checks) (c->pass ? passed : failed).push_back(target);
  const auto names = [](const std::vector<std::string>& list) {
    std::string out;
    for (std::size_t i = 0; i < list.size(); ++i) {
      out += (i == 0 ? "" : i + 1 == list.size() ? " and " : ", ") + list[i];
    }
    return out;
  };
  std::string text;
  if (!passed.empty()) text = "passed for " + names(passed);
  if (!failed.empty())
    text += (text.empty() ? "" : "; ") + std::string("failed for ") + names(failed);
  return text + ".";
}

}  // namespace

void add_colreg_section(Data& data, const SimResult& r) {
  data.set("colreg_summary", colreg_summary(r));
  Data encounters{Data::type::list};
  Data checks{Data::type::list};
  std::map<int, std::vector<std::pair<std::string, const RuleCheck*>>> by_rule;
  for (std::size_t i = 0; i < r.colreg.targets.size(); ++i) {
    const TargetColreg& t = r.colreg.targets[i];
    const std::string& name = r.scenario.targets[i].name;
    for (const EncounterEpisode& e : t.episodes) encounters.push_back(encounter_row(name, e));
    for (const RuleCheck& c : t.checks) {
      Data d;
      d.set("target", name);
      d.set("encounter", std::string(encounter_name(t.episodes[c.episode].type)));
      d.set("rule", c.rule);
      d.set("verdict", c.pass ? "pass" : "fail");
      d.set("score", fmt::format("{:.2f}", c.score));
      d.set("t_s", time_text(c.t_s));
      d.set("text", with_time_text(c.text));  // the review's sentences count plain seconds
      checks.push_back(d);
      by_rule[std::stoi(c.rule)].push_back({name, &c});
    }
  }
  data.set("has_colreg_encounters", !encounters.is_empty_list());
  data.set("has_colreg_checks", !checks.is_empty_list());
  data.set("colreg_encounters", encounters);
  data.set("colreg_checks", checks);
  Data rules{Data::type::list};
  for (const auto& [rule, list] : by_rule) {
    Data d;
    d.set("rule", std::to_string(rule));
    d.set("meaning", std::string(rule_meaning(std::to_string(rule))));
    d.set("sentence", rule_sentence(list));
    rules.push_back(d);
  }
  data.set("colreg_rules", rules);
}

std::string colreg_junit_properties(const SimResult& r) {
  std::string out = fmt::format(
      "      <properties>\n        <property name=\"colreg.checks\" value=\"{}\"/>\n"
      "        <property name=\"colreg.failed\" value=\"{}\"/>\n",
      r.colreg.checks(), r.colreg.failures());
  for (std::size_t i = 0; i < r.colreg.targets.size(); ++i) {
    const TargetColreg& t = r.colreg.targets[i];
    for (const RuleCheck& c : t.checks) {
      const std::string name =
          fmt::format("colreg.{}.{}.rule{}{}", r.scenario.targets[i].name,
                      encounter_name(t.episodes[c.episode].type), c.rule,
                      c.episode == 0 ? std::string() : fmt::format("#{}", c.episode + 1));
      out += fmt::format("        <property name=\"{}\" value=\"{} {:.2f}: {}\"/>\n",
                         xml_escape(name), c.pass ? "pass" : "fail", c.score, xml_escape(c.text));
    }
  }
  return out + "      </properties>\n";
}

}  // namespace vochart::report
