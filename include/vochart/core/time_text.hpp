#pragma once
// The one way vochart writes a time (docs/reports.md "Times", docs/chart-conventions.md "Times"):
// instants of a run, durations, horizons and TCPAs, in reports and in figures alike. Plain text
// with ordinary spaces and the typographic minus (U+2212). It lives in core, the lowest layer that
// both chart and report use, so that the two cannot drift apart.

#include <string>

namespace vochart {

/// Seconds as text, rounded to whole seconds (one decimal below 10 s when not whole):
/// "0 s", "2.5 s", "45 s", "2 min 03 s (123 s)", "1 h 00 min 00 s (3600 s)"; negative values
/// with a minus sign on both numbers ("−2 min 03 s (−123 s)"); "–" for NaN and infinities.
std::string time_text(double t_s);

/// The same rule for a tight figure cell: time_text without the whole seconds in brackets
/// ("2 min 03 s", "1 h 00 min 00 s", "45 s", "2.5 s"); identical to time_text below 60 s.
std::string compact_time_text(double t_s);

}  // namespace vochart
