// Pictures of a comparison: the error heatmap (viridis, with its scale), the cause mask (one
// colour per cause, with a key), and the composite [A | B | heatmap] with labels and figures.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "compare/compare.h"
#include "image/image.h"

namespace pipediff {

// Where `error` lies on the heatmap's scale, from 0 to 1: log(1 + error) / log(1 + top), so that
// one step of 255 stays visible next to an error of 200 (the window draws its key with it).
float heat(int error, int top);

// Each pixel's largest channel difference on viridis, on a log scale from 0 to the result's
// largest error: the picture alone, pixel for pixel over A and B (the window shows it).
Image error_map(const CompareResult& result);
// The same with the scale drawn under it.
Image error_heatmap(const CompareResult& result);

// The colour of each cause in the mask: coverage red, visibility yellow, shading cyan, equal
// pixels (Cause::none) dark grey.
Rgba8 cause_colour(Cause cause);

// Each pixel in its cause's colour, pixel for pixel over A and B. Without primitive ids every
// differing pixel is white ("differs").
Image cause_map_picture(const CompareResult& result);
// The same with a key under it.
Image cause_mask(const CompareResult& result);

struct Panel {
  ImageView image;
  std::string label;  // drawn over the panel

  Panel(ImageView panel_image, std::string panel_label)
      : image(panel_image), label(std::move(panel_label)) {}
  Panel(const Image* panel_image, std::string panel_label)
      : Panel(ImageView(*panel_image), std::move(panel_label)) {}
};

// Panels side by side, each label over its panel, `figures` (lines) under all of them.
Image composite(const std::vector<Panel>& panels, const std::string& figures);

}  // namespace pipediff
