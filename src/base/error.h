// InputError: the one error type for bad input (files, scene values, command-line values).
// It carries the file and line it is about; the CLI prints it as one line and exits with 2.
#pragma once

#include <stdexcept>
#include <string>

namespace pipediff {

class InputError : public std::runtime_error {
 public:
  // line 0 means "the whole file" (or no file at all when file is empty).
  InputError(std::string file, int line, const std::string& message)
      : std::runtime_error(format(file, line, message)), file_(std::move(file)), line_(line) {}
  explicit InputError(const std::string& message) : InputError("", 0, message) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  static std::string format(const std::string& file, int line, const std::string& message) {
    if (file.empty()) return message;
    if (line <= 0) return file + ": " + message;
    return file + ":" + std::to_string(line) + ": " + message;
  }
  std::string file_;
  int line_ = 0;
};

// Warnings (a missing texture, a skipped face) go through one sink so the CLI can print them
// and tests can collect them.
void warn(const std::string& message);

}  // namespace pipediff
