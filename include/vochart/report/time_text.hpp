#pragma once
// Sentences of a report with their times in the one time format (docs/reports.md "Times"). The
// format itself is core's time_text (vochart/core/time_text.hpp), shared with the figures; the
// HTML pages keep each number with its unit (html_text.hpp).

#include <string>
#include <string_view>

#include "vochart/core/time_text.hpp"

namespace vochart::report {

/// A sentence written with plain seconds ("at 742 s", "TCPA 118.4 s", "≥ 600 s") with every
/// "<number> s" rewritten by time_text. Only for such sentences: text already holding
/// time_text output would be rewritten a second time.
std::string with_time_text(std::string_view sentence);

}  // namespace vochart::report
