// pipediff-view: the CPU and GL views of one scene side by side, live, in a window.
// Exit codes: 0 success, 2 an error (bad options, no display, no GL, a script that fails).
#include <cstdio>
#include <new>

#include <CLI/CLI.hpp>

#include "base/error.h"
#include "base/frame_memory.h"
#include "view/view_app.h"

int main(int argc, char** argv) {
  pipediff::keep_freed_frames_for_reuse();
  CLI::App app{
      "pipediff-view: one scene through two pipelines under one camera, side by side with "
      "their difference, live. Orbit, flip rules, inspect a pixel, explain the view, save it "
      "as a scene file and a diff folder."};
  app.set_version_flag("--version", "pipediff-view 0.1");
  app.footer(std::string("Keys:\n") + pipediff::view_keys_text);
  pipediff::ViewOptions o;
  pipediff::add_render_options(app, o.render, false);
  o.render.scene = "cornell";  // the window opens on the Cornell box unless told otherwise
  app.get_option("--scene")->required(false)->capture_default_str();
  app.add_option("--a", o.a, "the first pipeline (the reference)")->capture_default_str();
  app.add_option("--b", o.b, "the second pipeline")->capture_default_str();
  app.add_option("--a-rules", o.a_rules, "rules for A only (default: --rules)");
  app.add_option("--b-rules", o.b_rules, "rules for B only (default: --rules)");
  app.add_option("--a-context", o.a_context, "GL context for A only (default: --context)");
  app.add_option("--b-context", o.b_context, "GL context for B only (default: --context)");
  pipediff::add_policy_options(app, o.policy);
  app.add_option("--script", o.script,
                 "drive the window from a file of commands (orbit, set, view, hover, click, "
                 "key, screenshot, inspect, figures, stats, quit...; see the README)");
  app.add_option("--window", o.window, "the window's size WxH")->capture_default_str();
  app.add_option("--out", o.out, "folder for saves and screenshots")->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "pipediff-view: %s (try --help)\n", pipediff::printable(e.what()).c_str());
    return 2;
  }
  try {
    pipediff::ViewApp view(o);
    return view.run();
  } catch (const pipediff::InputError& e) {
    std::fprintf(stderr, "pipediff-view: error: %s\n", e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "pipediff-view: error: out of memory\n");
    return 2;
  }
}
