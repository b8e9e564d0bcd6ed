// The subcommands of the pipediff CLI. Each registers its options on the app and returns the
// subcommand with the function that runs it; a run returns the process exit code.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace pipediff {

struct Command {
  CLI::App* options = nullptr;  // the subcommand, to ask whether it was given
  std::function<int()> run;
};

Command add_render_command(CLI::App& app);
Command add_info_command(CLI::App& app);
Command add_compare_command(CLI::App& app);
Command add_diff_command(CLI::App& app);
Command add_explain_command(CLI::App& app);
Command add_lesson_command(CLI::App& app);
Command add_sweep_command(CLI::App& app);
Command add_export_command(CLI::App& app);
Command add_suite_command(CLI::App& app);

}  // namespace pipediff
