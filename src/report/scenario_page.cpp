#include "vochart/report/scenario_page.hpp"

#include <fmt/format.h>

#include "colreg_section.hpp"
#include "figure_data.hpp"
#include "mustache.hpp"
#include "vochart/avoidance/policy.hpp"
#include "vochart/core/units.hpp"
#include "vochart/io/result_writer.hpp"
#include "vochart/report/narrative.hpp"
#include "vochart/report/page_safety.hpp"
#include "vochart/report/time_text.hpp"

namespace vochart::report {

namespace {

std::string fixed(double x, int decimals) { return fmt::format("{:.{}f}", x, decimals); }

Data ship_row(const std::string& name, const std::string& kind, const ShipSpec& s,
              const std::string& radius) {
  Data row;
  row.set("name", name);
  row.set("kind", kind);
  row.set("x_m", fixed(s.position_m.x(), 2));
  row.set("y_m", fixed(s.position_m.y(), 2));
  row.set("course_deg", fixed(s.course_deg, 2));
  row.set("speed_mps", fixed(s.speed_mps, 2));
  row.set("speed_kn", fixed(mps_to_knots(s.speed_mps), 1));
  row.set("radius_m", radius);
  return row;
}

Data parameter(const std::string& name, const std::string& value, const std::string& unit,
               const std::string& meaning) {
  Data row;
  row.set("name", name);
  row.set("value", value);
  row.set("unit", unit);
  row.set("meaning", meaning);
  return row;
}

Data parameters(const Scenario& s) {
  const ShipDynamics& d = s.own_model.dynamics;
  const AutopilotGains& g = s.own_model.autopilot;
  const AvoidanceSettings& a = s.avoidance;
  Data list{Data::type::list};
  list.push_back(parameter("own-ship model", s.own_model.preset, "", s.own_model.description));
  list.push_back(parameter("K", fixed(d.nomoto_gain_per_s, 3), "1/s", "Nomoto turning ability"));
  list.push_back(parameter("T", fixed(d.nomoto_time_constant_s, 3), "s", "Nomoto turning lag"));
  list.push_back(
      parameter("τ", fixed(d.steering_time_constant_s, 2), "s", "steering gear time constant"));
  list.push_back(
      parameter("rudder limit", fixed(d.rudder_limit_deg, 1), "°", "|δ| and |δd| bound"));
  list.push_back(parameter("KP / KI / KD", fmt::format("{} / {} / {}", g.kp, g.ki, g.kd), "°/°",
                           "incremental PID autopilot (paper eq. 2)"));
  const bool colreg = a.policy == PolicyKind::Colreg;
  list.push_back(parameter("policy", std::string(policy_name(a.policy)), "",
                           colreg ? "COLREG-aware: starboard for head-on and give-way ships, stand "
                                    "on until Rule 17 allows, then back to the route"
                                  : "keep speed, steer the admissible course nearest the "
                                    "reference (paper)"));
  list.push_back(
      parameter("reference course",
                a.reference == AvoidanceSettings::Reference::SetCourse ? "set" : "current", "",
                a.reference == AvoidanceSettings::Reference::SetCourse
                    ? "the autopilot's set course (ours: a free ship holds its course)"
                    : "the heading ψ (the paper read literally)"));
  list.push_back(parameter("margin", fixed(a.margin_deg, 2), "°", "kept from every forbidden arc"));
  list.push_back(parameter("action range", a.action_range_m ? fixed(*a.action_range_m, 0) : "off",
                           "m", "targets farther away are ignored"));
  list.push_back(parameter("TCPA horizon", a.tcpa_horizon_s ? time_text(*a.tcpa_horizon_s) : "off",
                           "", "truncated VO: conflict only if TCPA ≤ horizon"));
  if (colreg) {
    list.push_back(parameter("clearance buffer", fixed(a.clearance_buffer, 2), "",
                             "cones planned for R·(1 + buffer)"));
    list.push_back(parameter("least alteration", fixed(a.min_alteration_deg, 1), "°",
                             "an avoiding turn is at least this (Rule 8: readily apparent)"));
    list.push_back(parameter("stand-on alteration", fixed(a.stand_on_alteration_deg, 1), "°",
                             "a stand-on ship that must act turns this far"));
    list.push_back(parameter("hysteresis", fixed(a.hysteresis_deg, 1), "°",
                             "beyond a cone edge, and clear of every cone to take up the route"));
    list.push_back(parameter("route lookahead", fixed(a.route_lookahead_m, 0), "m",
                             "line-of-sight guidance back to the route"));
  }
  list.push_back(parameter("h / Δc", fmt::format("{} / {}", s.step_s, s.control_period_s), "s",
                           "RK4 step / control period"));
  list.push_back(parameter("duration", time_text(s.duration_s), "", "simulated time"));
  return list;
}

std::string optional_fixed(const std::optional<double>& x, int decimals) {
  return x ? fixed(*x, decimals) : "–";
}

std::string optional_time(const std::optional<double>& t_s) { return t_s ? time_text(*t_s) : "–"; }

}  // namespace

Data figure_data(const Figure& f, const std::string& id) {
  Data d;
  d.set("id", id);
  d.set("src", f.data_uri);
  d.set("caption", f.caption);
  return d;
}

std::string data_uri(std::string_view mime, std::string_view bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out = "data:" + std::string(mime) + ";base64,";
  const std::size_t head = out.size();
  // Sized once and written through a pointer: a page embeds megabytes of figures.
  out.resize(head + (bytes.size() + 2) / 3 * 4);
  char* o = out.data() + head;
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(bytes[k]); };
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = byte(i) << 16 | byte(i + 1) << 8 | byte(i + 2);
    *o++ = kAlphabet[(v >> 18) & 63];
    *o++ = kAlphabet[(v >> 12) & 63];
    *o++ = kAlphabet[(v >> 6) & 63];
    *o++ = kAlphabet[v & 63];
  }
  if (i < bytes.size()) {
    unsigned v = byte(i) << 16;
    if (i + 1 < bytes.size()) v |= byte(i + 1) << 8;
    *o++ = kAlphabet[(v >> 18) & 63];
    *o++ = kAlphabet[(v >> 12) & 63];
    *o++ = i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    *o++ = '=';
  }
  return out;
}

std::string render_scenario_page(const ScenarioPage& page, const Templates& templates) {
  const SimResult& r = *page.result;
  const Scenario& s = r.scenario;
  const bool pass = r.verdict.pass();
  const std::string verdict = verdict_text(r);
  Data data;
  data.set("style", templates.style);
  data.set("tool_version", page.tool_version);
  data.set("title", s.title);
  data.set("description", s.description);
  data.set("source", s.source);
  data.set("verdict", verdict);
  data.set("verdict_class", pass ? "pass" : "fail");
  data.set("seed", std::to_string(s.seed));
  data.set("origin", page.origin);
  data.set("noise_mean_deg", fmt::format("{}", s.noise.mean_deg));
  data.set("noise_std_deg", fmt::format("{}", s.noise.stddev_deg));
  data.set("instants", std::to_string(r.instants.size()));
  data.set("control_period", time_text(s.control_period_s));

  Data ships{Data::type::list};
  ships.push_back(ship_row(s.own_ship.name, "own ship", s.own_ship, "–"));
  for (const TargetSpec& t : s.targets) {
    ships.push_back(
        ship_row(t.name, t.is_static ? "static target" : "target ship", t, fixed(t.radius_m, 0)));
  }
  data.set("ships", ships);
  data.set("parameters", parameters(s));

  Data keyframes{Data::type::list};
  for (std::size_t i = 0; i < r.keyframes.size() && i < page.keyframes.size(); ++i) {
    Data k = figure_data(page.keyframes[i], std::string("frame-") + r.keyframes[i].label);
    k.set("label", std::string(1, r.keyframes[i].label));
    keyframes.push_back(k);
  }
  data.set("keyframes", keyframes);
  if (page.composite) data.set("composite", figure_data(*page.composite, "figure-composite"));
  Data plots{Data::type::list};
  for (std::size_t i = 0; i < page.plots.size(); ++i)
    plots.push_back(figure_data(page.plots[i], fmt::format("figure-plot-{}", i + 1)));
  data.set("plots", plots);
  if (page.spacetime) data.set("spacetime", figure_data(*page.spacetime, "figure-spacetime"));
  if (page.replay) data.set("replay", render_player(*page.replay, r, templates));
  data.set("img_src_extra", page.replay ? player_image_sources(*page.replay) : "");

  data.set("timeline", list_of(timeline(r), [](const TimelineEntry& e) {
             Data d;
             d.set("t", time_text(e.t_s));
             d.set("kind", e.kind);
             d.set("text", e.text);
             return d;
           }));
  Data outcomes{Data::type::list};
  for (std::size_t i = 0; i < r.outcomes.size(); ++i) {
    const TargetOutcome& o = r.outcomes[i];
    Data d;
    d.set("name", s.targets[i].name);
    d.set("min_distance_m", fixed(o.min_distance_m, 0));
    d.set("t_min_distance", time_text(o.t_min_distance_s));
    d.set("cpa_time", optional_time(o.cpa_time_s));
    d.set("cpa_distance_m", optional_fixed(o.cpa_distance_m, 0));
    d.set("radius_m", fixed(s.targets[i].radius_m, 0));
    d.set("violated", o.violated ? "yes" : "no");
    d.set("row_class", o.violated ? "violated" : "");
    outcomes.push_back(d);
  }
  data.set("outcomes", outcomes);
  add_colreg_section(data, r);
  data.set("files", list_of(page.files, [](const Link& l) {
             Data d;
             d.set("label", l.label);
             d.set("href", l.href);
             return d;
           }));
  data.set("parameters_json", io::parameters_json(s));
  return with_script_hashes(
      render_template(templates.scenario_page, data, "scenario.html.mustache"));
}

}  // namespace vochart::report
