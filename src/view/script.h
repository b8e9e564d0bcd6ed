// --script FILE: the window driven by a file of commands, one a line, through the same input
// handlers that GLFW's mouse and key callbacks call, each waiting for the picture it changes
// before the next runs. For tests under Xvfb, for the README's screenshot and for the
// benchmark's frame times.
//
//   orbit DX DY [STEPS]   drag the camera by DX, DY window pixels (in STEPS moves)
//   pan DX DY             the same with the right button: the camera moves sideways
//   dolly FACTOR          the camera's distance to its target times FACTOR
//   zoom FACTOR           the picture's zoom times FACTOR, about the view's centre
//   reset                 the scene's camera again (the Home key)
//   set RULE=VALUE        a rule on both sides; set a.RULE=VALUE or b.RULE=VALUE for one
//   set a|b PIPELINE      set preset notes|gl    set shading MODE    set size WxH
//   set wireframe on|off  set shadows on|off     set context-a|context-b egl|osmesa
//   view MODE             side, a, b, diff, mask, blink or wipe
//   hover X Y             the pointer over pixel (X, Y) of the pictures
//   click X Y             the same, and pin the inspector there
//   key NAME              one key press: a letter, a digit, left, right, up, down, home, space
//   explain               run the explain panel and wait for its steps
//   step N                show explain's step N (0: the live view again; start: its start)
//   set measure M         rank explain's rules by pixels, abs or max (abs, as pipediff explain)
//   tab NAME              show a tab: inspector, controls, explain, predict, save or keys
//   predict               a round of predict mode (predict.h): explain, then a pixel to guess
//   answer brighter a|b|same, answer cause coverage|visibility|shading, answer rule RULE|none
//   reveal                the right answers, B and the trace; the round's score
//   worst N               the worst of N random views, then stay there
//   screenshot PATH       the window as a PNG, and PATH.json: where each panel lies in it
//   inspect PATH          the inspector's values as JSON
//   figures PATH          the current view's figures as JSON
//   save-scene PATH       save-diff DIR
//   stats PATH            frame times so far (median, 95th percentile) as JSON, also printed
//   sleep MS              let the window run on its own, taking real input, for MS milliseconds
//   quit
#pragma once

#include <string>
#include <vector>

namespace pipediff {

struct ScriptCommand {
  int line = 0;
  std::string name;
  std::vector<std::string> args;
};

// Throws InputError naming FILE:LINE for an unknown command or a wrong number of arguments.
std::vector<ScriptCommand> load_script(const std::string& path);

// Parses a number argument; throws InputError naming the script line.
double script_number(const std::string& path, const ScriptCommand& command, std::size_t index);

}  // namespace pipediff
