#include <fmt/format.h>

#include <charconv>
#include <fstream>

#include "sweep_outputs.hpp"
#include "sweep_plan.hpp"
#include "sweep_rows.hpp"
#include "sweep_tally.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/core/parallel.hpp"
#include "vochart/io/safe_write.hpp"
#include "vochart/pipeline/runs.hpp"
#include "vochart/pipeline/sweep.hpp"
#include "vochart/sim/simulator.hpp"

namespace vochart::pipeline {

namespace fs = std::filesystem;

namespace {

// Runs handed to the threads at once: enough that the idle tail of a block is short, few enough
// that the bookkeeping of the ordered consumer stays small whatever the number of runs.
constexpr std::size_t kRunsPerBlockPerThread = 512;

std::size_t shard_runs(std::size_t total, Shard shard) {
  return total > shard.index ? (total - shard.index + shard.count - 1) / shard.count : 0;
}

}  // namespace

Shard parse_shard(std::string_view text) {
  const std::size_t slash = text.find('/');
  auto whole = [](std::string_view s, std::size_t& out) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return !s.empty() && ec == std::errc() && end == s.data() + s.size();
  };
  Shard shard;
  if (slash == std::string_view::npos || !whole(text.substr(0, slash), shard.index) ||
      !whole(text.substr(slash + 1), shard.count) || shard.count == 0 || shard.count > 100000 ||
      shard.index >= shard.count) {
    throw InputError(
        "--shard " + std::string(text) +
        ": want K/N with 0 <= K < N <= 100000, e.g. --shard 0/4 (shards count from 0)");
  }
  return shard;
}

SweepOutcome run_sweep(const std::string& spec_file, const SweepSettings& settings,
                       const report::Templates& templates, const ProgressFn& progress) {
  const SweepPlan plan = plan_sweep(io::load_sweep_spec_file(spec_file));
  check_sweep_output_folder(settings.output_dir);
  io::StagedFolder folder(settings.output_dir);

  const Shard shard = settings.shard;
  const std::size_t total = plan.runs_total();
  const std::size_t n = shard_runs(total, shard);
  const std::size_t threads = settings.jobs == 0 ? default_threads() : settings.jobs;
  const fs::path csv_path = folder.path() / "runs.csv";
  std::ofstream csv(csv_path, std::ios::binary);
  if (!csv) throw InputError(csv_path.string() + ": cannot write");
  csv << runs_csv_header(plan);

  SweepTally tally(plan);
  const std::size_t parameters = plan.spec.parameters.size();
  const std::size_t block = kRunsPerBlockPerThread * threads;
  for (std::size_t first = 0; first < n; first += block) {
    const std::size_t count = std::min(block, n - first);
    run_ordered<std::string>(
        count, threads,
        [&](std::size_t i, std::string& row) {
          const std::size_t run = (first + i) * shard.count + shard.index;
          SimOptions options;
          options.record_instants = false;  // a row needs only the facts worked out as it sails
          row = run_row(plan, run, simulate(plan.scenario_of(run), options));
        },
        [&](std::size_t i, std::string& row) {
          csv << row;
          const std::string where = fmt::format("runs.csv row {}", first + i + 1);
          const RunFacts facts =
              run_facts(split_csv_line(std::string_view(row).substr(0, row.size() - 1), where),
                        parameters, where);
          tally.add(facts);
          if (progress) {
            progress(n, fmt::format("{} seed {}: {}", facts.scenario, facts.seed, facts.verdict));
          }
        });
  }
  csv.close();
  if (!csv) throw InputError(csv_path.string() + ": writing failed");
  SweepOutcome outcome =
      write_sweep_outputs(plan, tally, folder.path(), shard, settings, templates);
  folder.commit();
  outcome.folder = settings.output_dir;
  return outcome;
}

}  // namespace vochart::pipeline
