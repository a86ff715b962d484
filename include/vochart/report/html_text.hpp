#pragma once
// Text into a report page: HTML-escaped, with every number kept on one line with its unit
// (docs/reports.md "Numbers and units"). The template engine calls html_text for every
// {{value}}; bind_units serves text a page's own script puts in (the replay player's labels).

#include <string>
#include <string_view>

namespace vochart::report {

/// The units a number is kept with: m, km, NM, s, min, h, kn, %, °, R, m/s, mm, px, dpi.
bool is_unit(std::string_view word);

/// `plain` with a no-break space (U+00A0) instead of each space that would let a line break
/// inside a quantity: between a number and its unit ("500 m", "95 %", "0.95 R"), around the
/// slash of "2205 / 500", between a unit and the number that continues it ("2 min 03 s",
/// "03 s (123 s)", "505 m (1.01 R)"), and around "=" after a short symbol ("t = 118 s").
std::string bind_units(std::string_view plain);

/// `text` with & < > " ' as &amp; &lt; &gt; &quot; &apos;: safe in HTML and XML text and
/// attribute values.
std::string markup_escaped(std::string_view text);

/// bind_units, then & < > " ' escaped as the template engine does (&amp; &lt; &gt; &quot; &apos;).
std::string html_text(std::string_view plain);

}  // namespace vochart::report
