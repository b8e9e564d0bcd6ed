// pipediff render: one scene through one pipeline to a PNG.
#include <cstdio>
#include <memory>

#include "base/error.h"
#include "base/output_file.h"
#include "base/warnings.h"
#include "commands.h"
#include "image/png_encoder.h"
#include "session/phase_clock.h"
#include "session/progress_line.h"
#include "session/render_options.h"

namespace pipediff {

Command add_render_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand("render", "Render a scene through one pipeline to a PNG");
  auto options = std::make_shared<RenderOptions>();
  add_render_options(*command, *options);
  auto output = std::make_shared<std::string>();
  command->add_option("-o,--output", *output, "PNG file to write (.png), or - for standard output")
      ->required();

  return {command, [options, output]() {
            PhaseClock clock(options->verbose);
            check_render_options(*options);
            check_png_output_path(*output, "-o");
            ProgressLine progress("render");
            progress.phase("loading " + options->scene);
            const Scene scene = load_render_scene(*options);
            clock.lap("scene load");
            PreparedSide side = prepare_side(*options, scene);
            side.renderer.one_frame = true;
            progress.phase("drawing through " + options->pipeline);
            Renderers renderers;
            const Frame frame =
                render_side(renderers, side, scene, options->verbose, &clock, &progress);
            progress.phase("writing " + *output);
            const double ms = clock.total("drawn");
            const ImageView image(frame.width, frame.height, frame.colour);
            save_png(*output, image);
            progress.finish();
            clock.lap("write " + *output);
            if (!quiet() && !is_standard_output(*output)) {
              std::printf("wrote %s: %s, %s, %s, %dx%d in %.0f ms\n", output->c_str(),
                          options->scene.c_str(), options->pipeline.c_str(),
                          shading_name(side.request.shading), frame.width, frame.height, ms);
            }
            clock.total();
            return 0;
          }};
}

}  // namespace pipediff
