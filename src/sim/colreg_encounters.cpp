// The COLREG analysis of a run recorded without it (one built instant by instant, as the rule
// tests do): the monitor a simulation feeds as it sails, fed the recorded instants, with the
// actions where the ActionFor events put them.

#include <algorithm>

#include "colreg_monitor.hpp"
#include "vochart/sim/colreg_review.hpp"

namespace vochart {

EncounterObservation observe(const SimResult& r, std::size_t k, std::size_t i) {
  return colreg_detail::observation_of(r.scenario, r.instants[k], i);
}

void derive_colreg(SimResult& r) {
  std::vector<std::vector<colreg_detail::ActionStart>> actions(r.instants.size());
  for (const Event& e : r.events) {
    if (e.kind == EventKind::ActionFor && e.target && !r.instants.empty())
      actions[r.instant_at(e.t_s)].push_back({*e.target, e.value});
  }
  colreg_detail::ColregMonitor monitor(r.scenario);
  for (std::size_t k = 0; k < r.instants.size(); ++k) {
    monitor.observe(r.instants[k], actions[k], {});
    monitor.keep_held();
  }
  r.colreg = monitor.finish();
  r.events.insert(r.events.end(), monitor.events().begin(), monitor.events().end());
  std::stable_sort(r.events.begin(), r.events.end(),
                   [](const Event& a, const Event& b) { return a.t_s < b.t_s; });
}

}  // namespace vochart
