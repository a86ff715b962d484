#pragma once
// What a batch writes beside the scenario pages: index.html, summary.json and junit.xml.

#include <string>
#include <vector>

#include "vochart/report/templates.hpp"
#include "vochart/sim/result.hpp"

namespace vochart::report {

struct BatchEntry {
  const SimResult* result = nullptr;
  std::string origin;  ///< scenario file
  std::string folder;  ///< output folder of the scenario, relative to the index
  /// The chart of the run's last key frame; empty for none. Clicked, it opens that frame at
  /// full size, <folder>/frame-<label>.png.
  std::string thumbnail_data_uri;
  double run_time_s = 0.0;  ///< wall time to simulate and render (junit.xml with times only)
};

/// The index page: one row per scenario (targets, closest distance / R, violations, verdict,
/// COLREG rule checks, thumbnail opening its figure at full size, link to <folder>/index.html).
std::string render_index_page(const std::vector<BatchEntry>& entries, const Templates& templates,
                              const std::string& title, const std::string& tool_version);

/// JUnit XML, one testcase per scenario; a failure when a distance fell below R or no
/// admissible course existed; the COLREG review as the testcase's properties
/// (colreg.checks, colreg.failed, colreg.<target>.<encounter>.rule<N> = "pass 1.00: …").
/// Deterministic unless `with_times` adds the wall-clock times.
std::string junit_xml(const std::vector<BatchEntry>& entries, bool with_times = false);

/// Per scenario: name, file, verdict, closest distance per target; deterministic.
std::string batch_summary_json(const std::vector<BatchEntry>& entries,
                               const std::string& tool_version);

/// Escapes & < > " ' for XML text and attributes, and replaces what XML 1.0 cannot hold (control
/// characters other than tab and line breaks, U+FFFE, U+FFFF, bytes that are not UTF-8) by
/// U+FFFD, so any name gives a well-formed document.
std::string xml_escape(std::string_view raw);

}  // namespace vochart::report
