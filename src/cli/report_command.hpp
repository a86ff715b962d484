#pragma once
// `vochart report` (one self-contained page per scenario) and `vochart batch` (pages for many
// scenarios in parallel, plus index.html, summary.json and junit.xml). `vochart` with no
// arguments is a batch of the embedded scenarios into output/.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <optional>
#include <string>

#include "options.hpp"

namespace vochart::cli {

struct ReportOptions {
  InputOptions inputs;
  std::filesystem::path output_dir = "output";
  std::optional<std::filesystem::path> templates;  ///< default: the embedded templates/
  std::string palette = "day";
  std::size_t jobs = 0;       ///< 0: every core
  bool check = false;         ///< batch: exit 1 when any scenario failed
  bool check_colreg = false;  ///< batch: as check, and exit 1 when a COLREG rule check failed
  bool replay = false;        ///< add the replay player (`report` turns it on)
  /// Simulated seconds between player frames; none: 10, widened for a run too long to embed.
  std::optional<double> player_every_s;
  std::string player_size = "640x480";
  std::string player_view = "auto";  ///< auto, fit or follow
  bool frames_beside = false;        ///< player frames in frames/ beside index.html, not embedded
  bool junit_times = false;  ///< batch: wall-clock times in junit.xml (otherwise deterministic)
};

CLI::App* add_report_subcommand(CLI::App& app, ReportOptions& options);
CLI::App* add_batch_subcommand(CLI::App& app, ReportOptions& options);

/// Writes DIR/<name>/index.html with every figure and data file beside it, for each scenario.
int run_report(const ReportOptions& options);

/// The same for every scenario in parallel, then DIR/index.html, summary.json and junit.xml.
int run_batch(const ReportOptions& options);

/// The batch of every embedded scenario into `output_dir` (`vochart [-o DIR]`).
int run_default(const std::filesystem::path& output_dir);

}  // namespace vochart::cli
