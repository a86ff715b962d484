#pragma once
// Runs of control instants where a flag holds, merged across gaps up to the scenario's
// episode_gap_s, so that chattering at a cone edge makes one episode, not hundreds: the events
// (events.cpp) and the COLREG monitor's action starts (simulator.cpp) are cut the same way.
// Private to sim/.

#include <cstddef>
#include <vector>

namespace vochart::sim_detail {

/// Instants first..last (indices) of one episode.
struct Span {
  std::size_t first;
  std::size_t last;
};

/// Fed the instants where the flag holds, in time order.
class Spans {
 public:
  explicit Spans(double gap_s) : gap_s_(gap_s) {}
  /// Instant k at t_s; true when it starts a new episode.
  bool add(std::size_t k, double t_s) {
    const bool starts = spans_.empty() || !(t_s - last_t_s_ <= gap_s_);
    if (starts) {
      spans_.push_back({k, k});
    } else {
      spans_.back().last = k;
    }
    last_t_s_ = t_s;
    return starts;
  }
  const std::vector<Span>& spans() const { return spans_; }

 private:
  double gap_s_;
  double last_t_s_ = 0.0;
  std::vector<Span> spans_;
};

}  // namespace vochart::sim_detail
