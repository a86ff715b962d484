// The caption of a "clear of" key frame states the closest distance the target came by then, not
// the run's closest, which the own ship may reach later when it closes the target again on its
// way back to the route.
#include <catch2/catch.hpp>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "support/generated_encounters.hpp"
#include "support/shipped_scenarios.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/report/narrative.hpp"
#include "vochart/sim/simulator.hpp"

using namespace vochart;

namespace {

// Shipped and generated runs under both policies, and crowded encounters (five targets) under
// the colreg policy, whose return to the route closes some targets again.
std::vector<SimResult> runs() {
  std::vector<Scenario> scenarios;
  for (const auto& f : test::shipped_scenario_files())
    scenarios.push_back(io::load_scenario_file(f));
  for (const GeneratedScenario& g : test::generated_encounters()) scenarios.push_back(g.scenario);
  GeneratorSpec crowded;
  crowded.name = "crowded";
  crowded.seed = 13;
  crowded.count = 6;
  crowded.min_targets = crowded.max_targets = 5;
  crowded.own_course_deg = {0.0, 360.0};
  crowded.tcpa_s = {900.0, 1500.0};
  for (const GeneratedScenario& g : generate_encounters(crowded)) scenarios.push_back(g.scenario);
  std::vector<SimResult> out;
  for (Scenario s : scenarios) {
    for (const PolicyKind policy : {PolicyKind::NearestCurrent, PolicyKind::Colreg}) {
      s.avoidance.policy = policy;
      out.push_back(simulate(s));
    }
  }
  return out;
}

}  // namespace

TEST_CASE("a 'clear of' caption states the closest distance reached by its frame") {
  // "… clear of TS1 (closest 1234 m) …" read back with find (std::regex trips GCC 12's
  // maybe-uninitialized warning in the sanitizer build).
  const auto stated_of = [](const std::string& caption) -> std::optional<double> {
    const std::size_t clear = caption.find("clear of ");
    const std::size_t open = caption.find(" (closest ", clear);
    if (clear == std::string::npos || open == std::string::npos) return std::nullopt;
    const std::size_t digits = open + 10, end = caption.find(" m)", digits);
    if (end == std::string::npos || end == digits) return std::nullopt;
    const std::string number = caption.substr(digits, end - digits);
    if (number.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
    return std::stod(number);
  };
  int frames = 0, closer_later = 0;
  for (const SimResult& r : runs()) {
    for (const KeyFrame& k : r.keyframes) {
      if (k.kind != KeyFrameKind::ClearOfFirst) continue;
      const std::string caption = report::keyframe_caption(r, k);
      INFO(r.scenario.name << " (" << static_cast<int>(r.scenario.avoidance.policy) << ") frame "
                           << k.label << ": " << caption);
      const std::optional<double> read = stated_of(caption);
      REQUIRE(read);
      const double stated = *read;
      // The oracle: the least range at the recorded instants up to the frame. The caption may be
      // rounded; between instants the distance dips by at most the closing speed times Δc.
      const std::size_t i = *k.target;
      double least = INFINITY;
      for (std::size_t j = 0; j <= k.instant; ++j)
        least = std::min(least, r.instants[j].decision.targets[i].range_m);
      const double dip = 2 * 30.0 * r.scenario.control_period_s;
      CHECK(stated >= least - dip - 0.5);
      CHECK(stated <= least + 0.5);
      ++frames;
      closer_later += r.outcomes[i].min_distance_m < least - 1.0 ? 1 : 0;
    }
  }
  // The set holds such frames, and some of their targets come closer after them.
  CHECK(frames >= 5);
  CHECK(closer_later >= 1);
}
