#pragma once
// Names derived from scenario and ship names for files and columns: safe (nothing climbs out of
// the output folder or breaks a CSV header), unique (names that sanitise alike get "-2", "-3", …
// in input order, so the result is deterministic) and clear of the files a batch writes itself.

#include <string>
#include <vector>

namespace vochart::io {

/// A folder name for a scenario name that cannot climb out of the output folder: letters,
/// digits, '.', '-' and '_' kept, anything else '_', no leading dot, at most 100 characters.
std::string safe_folder_name(const std::string& scenario_name);

/// One folder name per scenario, in order: safe_folder_name made unique among them
/// (case-insensitively, for case-insensitive filesystems) and never one of the batch's own
/// files (index.html, summary.json, junit.xml).
std::vector<std::string> unique_folder_names(const std::vector<std::string>& scenario_names);

/// Whether `name` (a file, or "frames/NNNN.png" inside the player's frames folder) is one that
/// simulate, render, report or animate write in a scenario's folder.
bool is_scenario_output_name(const std::string& name);

/// One CSV column stem per ship name, in order: letters, digits, '-' and '_' kept, anything else
/// '_', made unique among them.
std::vector<std::string> unique_column_stems(const std::vector<std::string>& ship_names);

}  // namespace vochart::io
