#pragma once
// The one way a report writes a time (docs/reports.md "Times"): instants of a run,
// durations, horizons and TCPAs alike. Plain text with ordinary spaces; the HTML pages keep each
// number with its unit (html_text.hpp).

#include <string>
#include <string_view>

namespace vochart::report {

/// Seconds as report text, rounded to whole seconds (one decimal below 10 s when not whole):
/// "0 s", "2.5 s", "45 s", "2 min 03 s (123 s)", "1 h 00 min 00 s (3600 s)"; negative values
/// with a minus sign on both numbers ("−2 min 03 s (−123 s)"); "–" for NaN and infinities.
std::string time_text(double t_s);

/// A sentence written with plain seconds ("at 742 s", "TCPA 118.4 s", "≥ 600 s") with every
/// "<number> s" rewritten by time_text. Only for such sentences: text already holding
/// time_text output would be rewritten a second time.
std::string with_time_text(std::string_view sentence);

}  // namespace vochart::report
