#pragma once
// The files `vochart simulate` writes: trajectory.csv, events.json, summary.json. Numbers are
// rounded to fixed decimals and formatted without locale, so the same scenario and seed give
// byte-identical files on every machine.

#include <filesystem>
#include <string>
#include <string_view>

#include "vochart/sim/result.hpp"

namespace vochart::io {

/// One row per output interval: time, own state and demands, per-target state and risk figures.
std::string trajectory_csv(const SimResult& result);

/// Manoeuvre, conflict, CPA, violation and empty-set events, and the key frames, as JSON.
std::string events_json(const SimResult& result);

/// Outcome per target, key frames, verdict and the resolved parameters, as JSON.
std::string summary_json(const SimResult& result, std::string_view tool_version);

/// The resolved parameters of a scenario (the "parameters" member of summary.json), as JSON.
std::string parameters_json(const Scenario& scenario);

/// Writes `content` to a temporary file beside `file`, then renames it over `file`, so that a
/// reader never sees half a file. Creates missing folders. Throws InputError on failure.
void write_file_atomic(const std::filesystem::path& file, std::string_view content);

}  // namespace vochart::io
