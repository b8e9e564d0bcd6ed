// Reading a --script file: commands and their argument counts checked before the window opens.
#include "view/script.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "base/error.h"
#include "base/input_file.h"

namespace pipediff {
namespace {

struct Arity {
  const char* name;
  int min_args, max_args;
};

constexpr Arity commands[] = {
    {"orbit", 2, 3},      {"pan", 2, 2},        {"dolly", 1, 1},   {"zoom", 1, 1},
    {"reset", 0, 0},      {"set", 1, 2},        {"view", 1, 1},    {"hover", 2, 2},
    {"click", 2, 2},      {"key", 1, 1},        {"explain", 0, 0}, {"step", 1, 1},
    {"worst", 1, 1},      {"screenshot", 1, 1}, {"inspect", 1, 1}, {"figures", 1, 1},
    {"save-scene", 1, 1}, {"save-diff", 1, 1},  {"stats", 1, 1},   {"sleep", 1, 1},
    {"tab", 1, 1},        {"predict", 0, 0},    {"answer", 2, 2},  {"reveal", 0, 0},
    {"quit", 0, 0},
};

std::string command_list() {
  std::string list;
  for (const Arity& c : commands) list += (list.empty() ? "" : ", ") + std::string(c.name);
  return list;
}

}  // namespace

std::vector<ScriptCommand> load_script(const std::string& path) {
  std::istringstream in(read_input_file(path, "a window script"));
  std::vector<ScriptCommand> script;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    if (const auto hash = text.find('#'); hash != std::string::npos) text.erase(hash);
    std::istringstream words(text);
    ScriptCommand command{line, {}, {}};
    if (!(words >> command.name)) continue;
    for (std::string word; words >> word;) command.args.push_back(word);
    const Arity* arity = nullptr;
    for (const Arity& c : commands) {
      if (command.name == c.name) arity = &c;
    }
    if (!arity) {
      throw InputError(path, line,
                       "unknown command '" + command.name + "'; commands: " + command_list());
    }
    const int n = int(command.args.size());
    if (n < arity->min_args || n > arity->max_args) {
      throw InputError(
          path, line,
          "'" + command.name + "' takes " + std::to_string(arity->min_args) +
              (arity->max_args > arity->min_args ? " to " + std::to_string(arity->max_args)
                                                 : std::string()) +
              " arguments, not " + std::to_string(n));
    }
    script.push_back(std::move(command));
  }
  return script;
}

double script_number(const std::string& path, const ScriptCommand& command, std::size_t index) {
  const std::string& word = command.args.at(index);
  double value = 0;
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (error != std::errc() || end != word.data() + word.size() || !std::isfinite(value)) {
    throw InputError(path, command.line, "'" + command.name + "': '" + word + "' is not a number");
  }
  return value;
}

}  // namespace pipediff
