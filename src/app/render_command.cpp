// pipediff render: one scene through one pipeline to a PNG.
#include <chrono>
#include <cstdio>
#include <memory>

#include "base/error.h"
#include "commands.h"
#include "registry/registry.h"
#include "render_options.h"
#include "scene/scene_file.h"

namespace pipediff {

Command add_render_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand("render", "Render a scene through one pipeline to a PNG");
  auto options = std::make_shared<RenderOptions>();
  add_render_options(*command, *options);
  auto output = std::make_shared<std::string>();
  command->add_option("-o,--output", *output, "PNG file to write")->required();

  return {command, [options, output]() {
            const auto started = std::chrono::steady_clock::now();
            const PreparedRender prepared = prepare_render(*options);
            const PreparedSide& side = prepared.side;
            const Frame frame = side.pipeline->render(prepared.scene, side.request);
            const double ms = std::chrono::duration<double, std::milli>(
                                  std::chrono::steady_clock::now() - started)
                                  .count();
            if (options->verbose && !frame.device.renderer.empty()) {
              std::fprintf(stderr, "gl %s: %s | %s | %s\n", frame.device.platform.c_str(),
                           frame.device.vendor.c_str(), frame.device.renderer.c_str(),
                           frame.device.version.c_str());
            }
            save_png(*output, frame.image());
            std::printf("wrote %s: %s, %s, %s, %dx%d in %.0f ms\n", output->c_str(),
                        options->scene.c_str(), side.pipeline->name.c_str(),
                        shading_name(side.request.shading), frame.width, frame.height, ms);
            return 0;
          }};
}

}  // namespace pipediff
