// pipediff: renders one scene through several graphics pipelines and reports where they differ.
// Exit codes: 0 success, 1 images differ beyond the policy (compare, diff), 2 an error.
#include <cstdio>

#include "base/error.h"
#include "base/frame_memory.h"
#include "base/version.h"
#include "base/warnings.h"
#include "commands.h"

int main(int argc, char** argv) {
  pipediff::keep_freed_frames_for_reuse();
  CLI::App app{
      "pipediff: render one scene through several graphics pipelines and measure, pixel "
      "by pixel, where their images differ and why."};
  app.require_subcommand(1);
  // --quiet anywhere on the line (before or after the command): for scripts.
  bool quiet = false;
  app.add_flag(
      "-q,--quiet", quiet,
      "for scripts: no notes, no progress lines and no 'wrote' lines (warnings, errors and "
      "results still print)");
  app.fallthrough();
  app.set_version_flag("--version", pipediff::pipediff_version);
  const pipediff::Command commands[] = {
      pipediff::add_render_command(app), pipediff::add_compare_command(app),
      pipediff::add_diff_command(app),   pipediff::add_explain_command(app),
      pipediff::add_info_command(app),   pipediff::add_sweep_command(app),
      pipediff::add_export_command(app), pipediff::add_suite_command(app),
      pipediff::add_lesson_command(app),
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "pipediff: %s (try --help)\n", pipediff::printable(e.what()).c_str());
    return 2;
  }

  pipediff::set_quiet(quiet);
  try {
    for (const pipediff::Command& command : commands) {
      if (command.options->parsed()) return command.run();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pipediff: %s\n", pipediff::error_line(e).c_str());
    return 2;
  }
  return 2;
}
