#include "vochart/generate/encounter_generator.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>

#include "vochart/core/angles.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/model/random.hpp"

namespace vochart {

namespace {

constexpr int kAttempts = 2000;

// Uniform deviates from the top 53 bits of the engine: the same on every platform, unlike
// std::uniform_real_distribution.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : engine_(seed) {}
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double in(const ValueRange& r) { return r.min + (r.max - r.min) * unit(); }
  double in(double lo, double hi) { return lo + (hi - lo) * unit(); }
  std::size_t count(std::size_t lo, std::size_t hi) {
    return lo + static_cast<std::size_t>(unit() * static_cast<double>(hi - lo + 1));
  }
  int side() { return unit() < 0.5 ? -1 : 1; }

 private:
  std::mt19937_64 engine_;
};

// Generated numbers are rounded to what a scenario file would state (0.1 m, 0.01°, 1 mm/s), so
// the files read well; the DCPA and TCPA stay within a metre and a second of the draw. The
// whole number of steps is divided by the steps per unit, not multiplied by the step: 0.1 has
// no exact double, and -39817 * 0.1 is -3981.7000000000003 where -39817 / 10.0 is -3981.7.
double to_step(double x, double step) {
  if (step >= 1.0) return std::round(x / step) * step;
  const double per_unit = std::round(1.0 / step);
  return std::round(x * per_unit) / per_unit;
}

std::string three_digits(std::size_t n) {
  std::string s = std::to_string(n);
  return std::string(s.size() < 3 ? 3 - s.size() : 0, '0') + s;
}

std::string rounded_text(double x) {
  return std::to_string(static_cast<long long>(std::lround(x)));
}

struct Placed {
  TargetSpec target;
  TargetIntent intent;
};

// The collision bearing (of the target from the own bow, where its relative velocity comes
// from) for a type, drawn inside the type's sector with the margin.
double draw_bearing(EncounterType type, const ColregSettings& c, double m, Draw& draw) {
  const double beam = 90.0 + c.overtaking_abaft_beam_deg;
  const double ho = c.head_on_sector_deg;
  switch (type) {
    case EncounterType::HeadOn:
      return draw.in(-(ho - m), ho - m);
    case EncounterType::CrossingGiveWay:
      return draw.in(ho + m, beam - m);
    case EncounterType::CrossingStandOn:
      return -draw.in(ho + m, beam - m);
    case EncounterType::OvertakingGiveWay:
      return draw.in(-60.0, 60.0);
    case EncounterType::OvertakenStandOn:
      return draw.side() * draw.in(beam + m, 180.0);
    case EncounterType::None:
      break;
  }
  return 0.0;
}

double draw_speed(EncounterType type, const GeneratorSpec& spec, double own_speed, Draw& draw) {
  if (type == EncounterType::OvertakingGiveWay)
    return own_speed * draw.in(spec.overtaken_speed_ratio);
  if (type == EncounterType::OvertakenStandOn)
    return own_speed * draw.in(spec.overtaking_speed_ratio);
  return draw.in(spec.target_speed_mps);
}

// A target velocity of `speed` whose velocity relative to the own ship points at it from
// `bearing_deg` off its bow: v_t = v_o − k·û with k > 0 (the closing speed), |v_t| = speed.
std::optional<Eigen::Vector2d> collision_velocity(EncounterType type, const Eigen::Vector2d& own_v,
                                                  double own_course, double bearing_deg,
                                                  double speed, Draw& draw) {
  const Eigen::Vector2d u = course_vector(own_course + bearing_deg);
  const double b = own_v.dot(u);
  const double disc = b * b - own_v.squaredNorm() + speed * speed;
  if (disc < 0.0) return std::nullopt;
  const double root = std::sqrt(disc);
  std::vector<double> ks;
  for (double k : {b + root, b - root}) {
    if (k > 1e-3) ks.push_back(k);
  }
  if (ks.empty()) return std::nullopt;
  double k = ks.front();  // the larger: against the own ship (head-on, overtaken)
  if (type == EncounterType::OvertakingGiveWay) k = ks.back();  // the same way, slower
  if ((type == EncounterType::CrossingGiveWay || type == EncounterType::CrossingStandOn) &&
      ks.size() == 2 && draw.unit() < 0.5) {
    k = ks.back();
  }
  return own_v - k * u;
}

// The type the classifier fixes for straight motion from these starts (nothing if risk never
// arises), and whether it holds for bearings and aspects ± margin.
std::optional<EncounterType> fixed_type(const Scenario& s, const TargetSpec& t, double margin,
                                        double scan_s) {
  EncounterTracker tracker(s.colreg);
  const Eigen::Vector2d own_v = velocity_vector(s.own_ship.speed_mps, s.own_ship.course_deg);
  const Eigen::Vector2d target_v = velocity_vector(t.speed_mps, t.course_deg);
  EncounterObservation o;
  o.own_course_deg = s.own_ship.course_deg;
  o.own_speed_mps = s.own_ship.speed_mps;
  o.target_velocity_mps = target_v;
  o.target_course_deg = t.course_deg;
  o.radius_m = t.radius_m;
  for (double time = 0.0; time <= scan_s; time += 1.0) {
    o.own_position_m = s.own_ship.position_m + time * own_v;
    o.target_position_m = t.position_m + time * target_v;
    const EncounterUpdate u = tracker.update(time, o);
    if (!u.fixed) continue;
    for (double db : {-margin, margin}) {
      for (double da : {-margin, margin}) {
        EncounterGeometry g = u.geometry;
        g.relative_bearing_deg = wrap_180(g.relative_bearing_deg + db);
        g.aspect_deg = wrap_180(g.aspect_deg + da);
        if (classify_sector(g, s.colreg) != u.type) return std::nullopt;
      }
    }
    return u.type;
  }
  return std::nullopt;
}

Placed place_ship(EncounterType type, const GeneratorSpec& spec, const Scenario& s,
                  std::size_t number, Draw& draw) {
  const double radius = spec.radius_m;
  const Eigen::Vector2d own_v = velocity_vector(s.own_ship.speed_mps, s.own_ship.course_deg);
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const double tcpa = draw.in(spec.tcpa_s);
    const double dcpa = draw.in(spec.dcpa_m);
    const int side = draw.side();
    const double bearing = draw_bearing(type, s.colreg, spec.sector_margin_deg, draw);
    const double speed = draw_speed(type, spec, s.own_ship.speed_mps, draw);
    const auto v = collision_velocity(type, own_v, s.own_ship.course_deg, bearing, speed, draw);
    if (!v) continue;
    const Eigen::Vector2d relative_v = *v - own_v;  // of the target, seen from the own ship
    const Eigen::Vector2d normal = Eigen::Vector2d(-relative_v.y(), relative_v.x()).normalized();
    const Eigen::Vector2d start = s.own_ship.position_m + side * dcpa * normal - tcpa * relative_v;
    TargetSpec t;
    t.name = "TS" + std::to_string(number);
    t.position_m = {to_step(start.x(), 0.1), to_step(start.y(), 0.1)};
    t.course_deg = wrap_360(to_step(wrap_360(bearing_deg(*v)), 0.01));
    t.speed_mps = to_step(speed, 0.001);
    t.radius_m = radius;
    const double start_range = (start - s.own_ship.position_m).norm();
    if (start_range < std::max(2.0 * radius, spec.start_range_m.min) ||
        start_range > spec.start_range_m.max) {
      continue;
    }
    if (fixed_type(s, t, spec.sector_margin_deg, tcpa) != type) continue;
    return {t, {type, dcpa, tcpa}};
  }
  throw InputError("cannot place a " + std::string(encounter_name(type)) + " target with DCPA " +
                   rounded_text(spec.dcpa_m.min) + "–" + rounded_text(spec.dcpa_m.max) +
                   " m, TCPA " + rounded_text(spec.tcpa_s.min) + "–" +
                   rounded_text(spec.tcpa_s.max) + " s and a start " +
                   rounded_text(spec.start_range_m.min) + "–" +
                   rounded_text(spec.start_range_m.max) + " m away inside its sector (after " +
                   std::to_string(kAttempts) + " draws); widen the ranges");
}

Placed place_hazard(const GeneratorSpec& spec, const Scenario& s, std::size_t number, Draw& draw) {
  const double tcpa = draw.in(spec.static_tcpa_s);
  const double dcpa = draw.in(spec.static_dcpa_m);
  const double course = s.own_ship.course_deg;
  TargetSpec t;
  t.name = "ST" + std::to_string(number);
  t.is_static = true;
  const Eigen::Vector2d p = s.own_ship.position_m +
                            tcpa * velocity_vector(s.own_ship.speed_mps, course) +
                            draw.side() * dcpa * course_vector(course + 90.0);
  t.position_m = {to_step(p.x(), 0.1), to_step(p.y(), 0.1)};
  t.radius_m = spec.radius_m;
  return {t, {EncounterType::None, dcpa, tcpa}};
}

std::string describe(const std::vector<Placed>& placed) {
  std::string out;
  for (const Placed& p : placed) {
    out += (out.empty() ? "" : "; ") + p.target.name + " " +
           (p.target.is_static ? std::string("static hazard")
                               : std::string(encounter_name(p.intent.type))) +
           ": DCPA " + rounded_text(p.intent.dcpa_m) + " m at TCPA " +
           rounded_text(p.intent.tcpa_s) + " s";
  }
  if (out.empty()) return "No targets: the own ship sails alone.";
  return out + " if nobody manoeuvred.";
}

}  // namespace

Scenario generator_base_scenario() {
  Scenario s;
  s.own_model = *find_ship_model("tian2015");
  s.own_ship.name = "OS";
  s.avoidance.margin_deg = 1.0;
  s.avoidance.action_range_m = 3000.0;
  return s;
}

std::vector<GeneratedScenario> generate_encounters(const GeneratorSpec& spec) {
  std::vector<GeneratedScenario> out;
  if (spec.types.empty() && spec.max_targets > 0)
    throw InputError("no encounter types to generate");
  std::size_t assigned = 0;  // moving targets so far: the next type is types[assigned % n]
  for (std::size_t index = 0; index < spec.count; ++index) {
    Draw draw(stream_seed(spec.seed, index));
    Scenario s = spec.base;
    s.name = spec.name + "-" + three_digits(index + 1);
    s.keyframe_times_s.clear();
    s.view.reset();
    s.targets.clear();
    s.own_ship.position_m = Eigen::Vector2d::Zero();
    s.own_ship.course_deg = wrap_360(to_step(wrap_360(draw.in(spec.own_course_deg)), 0.01));
    s.own_ship.speed_mps = to_step(draw.in(spec.own_speed_mps), 0.001);
    std::vector<Placed> placed;
    const std::size_t ships = draw.count(spec.min_targets, spec.max_targets);
    const std::size_t hazards = draw.count(spec.min_static, spec.max_static);
    std::string types;
    for (std::size_t k = 0; k < ships; ++k) {
      const EncounterType type = spec.types[assigned++ % spec.types.size()];
      placed.push_back(place_ship(type, spec, s, k + 1, draw));
      types += (types.empty() ? "" : " + ") + std::string(encounter_name(type));
    }
    for (std::size_t k = 0; k < hazards; ++k) placed.push_back(place_hazard(spec, s, k + 1, draw));
    GeneratedScenario g;
    double latest = 0.0;
    for (Placed& p : placed) {
      latest = std::max(latest, p.intent.tcpa_s);
      s.targets.push_back(p.target);
      g.intents.push_back(p.intent);
    }
    s.duration_s = spec.duration_s > 0.0 ? spec.duration_s : std::ceil(latest + spec.after_cpa_s);
    s.title = "Generated encounter " + three_digits(index + 1) + ": " +
              (!types.empty() ? types
               : hazards > 0  ? std::string("static hazards")
                              : std::string("no targets"));
    s.description = describe(placed);
    s.source = "vochart generate, spec '" + spec.name + "', seed " + std::to_string(spec.seed);
    g.scenario = std::move(s);
    out.push_back(std::move(g));
  }
  return out;
}

}  // namespace vochart
