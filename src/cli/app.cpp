#include "app.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <new>

#include "animate_command.hpp"
#include "generate_command.hpp"
#include "render_command.hpp"
#include "report_command.hpp"
#include "simulate_command.hpp"
#include "sweep_command.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/pipeline/progress.hpp"

namespace vochart::cli {

int run(int argc, char** argv) {
  CLI::App app{
      "vochart: velocity-obstacle ship encounters as ECDIS-like figures and reports.\n"
      "With no arguments: reports for every embedded scenario (the paper's two and the Imazu "
      "set)\nin output/ (or -o DIR), with output/index.html."};
  app.set_version_flag("--version", std::string("vochart ") + pipeline::tool_version());
  app.footer(
      "Exit codes: 0 done; 1 an outcome check failed (--check); 2 usage or input error (a bad\n"
      "option or scenario file: nothing is written); 3 internal error (a bug in vochart).");
  app.require_subcommand(0, 1);
  std::filesystem::path default_output = "output";
  CLI::Option* default_output_option = app.add_option(
      "-o,--output", default_output,
      "With no subcommand: the folder of the reports (default: output). A subcommand takes its "
      "own -o, after its name");

  SimulateOptions simulate_options;
  auto* simulate_cmd = add_simulate_subcommand(app, simulate_options);
  InputOptions validate_options;
  auto* validate_cmd = add_validate_subcommand(app, validate_options);
  RenderCommandOptions render_options;
  auto* render_cmd = add_render_subcommand(app, render_options);
  ReportOptions report_options;
  auto* report_cmd = add_report_subcommand(app, report_options);
  ReportOptions batch_options;
  auto* batch_cmd = add_batch_subcommand(app, batch_options);
  AnimateOptions animate_options;
  auto* animate_cmd = add_animate_subcommand(app, animate_options);
  GenerateOptions generate_options;
  auto* generate_cmd = add_generate_subcommand(app, generate_options);
  SweepOptions sweep_options;
  auto* sweep_cmd = add_sweep_subcommand(app, sweep_options);
  SweepOptions merge_options;
  auto* merge_cmd = add_merge_subcommand(app, merge_options);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "vochart: error: " << e.what() << " (see vochart --help)\n";
    return kExitUsage;
  }

  if (default_output_option->count() > 0 && !app.get_subcommands().empty()) {
    std::cerr << "vochart: error: -o before " << app.get_subcommands().front()->get_name()
              << " names the folder of the default job; put it after the subcommand (see "
                 "vochart --help)\n";
    return kExitUsage;
  }

  try {
    if (simulate_cmd->parsed()) return run_simulate(simulate_options);
    if (validate_cmd->parsed()) return run_validate(validate_options);
    if (render_cmd->parsed()) return run_render(render_options);
    if (report_cmd->parsed()) return run_report(report_options);
    if (animate_cmd->parsed()) return run_animate(animate_options);
    if (batch_cmd->parsed()) return run_batch(batch_options);
    if (generate_cmd->parsed()) return run_generate(generate_options);
    if (sweep_cmd->parsed()) return run_sweep(sweep_options);
    if (merge_cmd->parsed()) return run_merge(merge_options);
    return run_default(default_output);
  } catch (const InputErrors& e) {
    for (const std::string& line : e.lines()) std::cerr << "vochart: error: " << line << "\n";
    std::cerr << "vochart: error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const InputError& e) {
    std::cerr << "vochart: error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "vochart: error: " << one_line(e.what()) << "\n";
    return kExitUsage;
  } catch (const std::bad_alloc&) {
    // Not a fault of vochart's: the runs asked for hold more than the machine gives (a run keeps
    // every control instant of every ship, for the figures drawn from it). A folder not finished is
    // not written.
    std::cerr << "vochart: error: out of memory: the runs hold more than this machine gives "
                 "(a run keeps every control instant of every ship); shorten duration_s, "
                 "lengthen control_period_s, take fewer targets or run fewer scenarios at once "
                 "(--jobs)\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "vochart: internal error: " << one_line(e.what()) << "\n";
    return kExitInternal;
  }
}

}  // namespace vochart::cli
