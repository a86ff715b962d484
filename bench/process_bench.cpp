// Whole processes of the vochart binary, as a user starts them: the default job (24 embedded
// scenarios to reports; goal ≤ 3 s on 2 cores) and a report of scenario 1 without its replay
// (goal ≤ 0.3 s). Each repetition removes the last output, then waits `Arg` seconds before it
// starts the process: right after a run (1 s) the freed memory is still the guest's; after a
// pause this kind of virtual machine has handed it back to its host, and every fresh page costs
// more (README, "Benchmarks"). The time is the process's wall time; the counters are its CPU
// time (user and system) and its peak resident memory.
//
// Run: build/release/bench/vochart_bench --benchmark_filter=Process
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;

struct ProcessTimes {
  double wall_s = 0.0;
  double cpu_s = 0.0;  ///< user and system
  double peak_mb = 0.0;
};

// What `binary args...` took, its output thrown away; empty when it did not exit with 0.
std::optional<ProcessTimes> run_process(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&files, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (spawned != 0) return std::nullopt;
  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0) {
    if (errno != EINTR) return std::nullopt;
  }
  const auto end = std::chrono::steady_clock::now();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
  const auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  return ProcessTimes{std::chrono::duration<double>(end - start).count(),
                      seconds(usage.ru_utime) + seconds(usage.ru_stime),
                      static_cast<double>(usage.ru_maxrss) / 1024.0};
}

fs::path output_folder() {
  return fs::temp_directory_path() / ("vochart-bench-" + std::to_string(::getpid()));
}

void time_process(benchmark::State& state, std::vector<std::string> args) {
  const fs::path out = output_folder();
  args.insert(args.begin(), VOCHART_BINARY);
  args.push_back("-o");
  args.push_back(out.string());
  for (auto _ : state) {
    fs::remove_all(out);
    ::sync();
    std::this_thread::sleep_for(std::chrono::seconds(state.range(0)));
    const std::optional<ProcessTimes> times = run_process(args);
    if (!times) {
      state.SkipWithError("vochart did not exit with 0");
      break;
    }
    state.SetIterationTime(times->wall_s);
    state.counters["cpu_s"] = times->cpu_s;
    state.counters["peak_MB"] = times->peak_mb;
  }
  fs::remove_all(out);
}

void BM_ProcessDefaultJob(benchmark::State& state) { time_process(state, {}); }

void BM_ProcessReportScenario1(benchmark::State& state) {
  time_process(state,
               {"report", VOCHART_SOURCE_DIR "/scenarios/tian2015-scenario1.yaml", "--no-replay"});
}

double fastest(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

// Five runs each, right after the last and after a pause; the median and the fastest reported.
void five_runs(benchmark::internal::Benchmark* b) {
  b->ArgName("pause_s")
      ->Arg(1)
      ->Arg(6)
      ->Iterations(1)
      ->Repetitions(5)
      ->ComputeStatistics("min", fastest)
      ->ReportAggregatesOnly()
      ->UseManualTime();
}

BENCHMARK(BM_ProcessDefaultJob)->Apply(five_runs)->Unit(benchmark::kSecond);
BENCHMARK(BM_ProcessReportScenario1)->Apply(five_runs)->Unit(benchmark::kMillisecond);

}  // namespace
