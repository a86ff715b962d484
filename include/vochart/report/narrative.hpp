#pragma once
// The words of a report, generated from the recorded events: key-frame captions, the timeline,
// the verdict. Plain text (HTML escaping happens in the templates).

#include <string>
#include <vector>

#include "vochart/report/time_text.hpp"
#include "vochart/sim/result.hpp"

namespace vochart::report {

/// "(b) t = 1 min 58 s (118 s): the own ship starts to alter course to starboard for TS1".
std::string keyframe_caption(const SimResult& result, const KeyFrame& keyframe);

struct TimelineEntry {
  double t_s = 0.0;
  std::string kind;  ///< events.json kind, e.g. "cpa"
  std::string text;  ///< a sentence, e.g. "passes TS1 at 978 m (CPA)"
};

/// One entry per event, in time order.
std::vector<TimelineEntry> timeline(const SimResult& result);

/// The run's verdict (SimResult::verdict) in words, e.g. "pass: every target passed outside its
/// safety circle; closest TS2 505 m (R 500 m)".
std::string verdict_text(const SimResult& result);

/// "%03.1f°" course text, e.g. "053.2°".
std::string course_text(double course_deg);

}  // namespace vochart::report
