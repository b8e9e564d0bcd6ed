// InputError: the one error type for bad input (files, scene values, command-line values).
// It carries the file and line it is about; the CLI prints it as one line and exits with 2.
// Every message is made printable (printable()): bytes from an input file never reach the
// terminal as control characters.
#pragma once

#include <exception>
#include <stdexcept>
#include <string>
#include <string_view>

namespace pipediff {

class InputError : public std::runtime_error {
 public:
  // line 0 means "the whole file" (or no file at all when file is empty).
  InputError(std::string file, int line, const std::string& message);
  explicit InputError(const std::string& message) : InputError("", 0, message) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::string file_;
  int line_ = 0;
};

// An output that could not be written (a full disk, a read-only file system, a FIFO nobody
// reads): an InputError to the CLI (one line, exit 2), and what a suite stops its whole run for,
// where a case's own problem only gives that case its outcome. `error()` is the errno, or 0.
class OutputError : public InputError {
 public:
  OutputError(std::string file, const std::string& message, int error)
      : InputError(std::move(file), 0, message), error_(error) {}
  int error() const { return error_; }

 private:
  int error_ = 0;
};

// `text` with every control character (C0, DEL and C1, newlines and escapes included) and every
// byte that is not valid UTF-8 written as \xHH, so that it prints as one harmless line.
std::string printable(std::string_view text);

// `text` whole when it fits in `limit` bytes, else cut at a character's boundary to at most
// `limit` bytes in all, saying how long it was ("... (4000031 bytes in all)"): a message quotes a
// value or a line of output without growing with it.
std::string clipped(std::string_view text, std::size_t limit);
// The first at most `limit` bytes of `text`, ending at a character's boundary.
std::string_view cut_at_character(std::string_view text, std::size_t limit);

// The one line (after "pipediff: ") the command line prints for an exception that ended a
// command: an InputError's message, a hint when memory ran out, else "internal error: ...".
// compare's --json says the same line.
std::string error_line(const std::exception& e);

// Warnings (a missing texture, a skipped face) go through one sink so the CLI can print them
// and tests can collect them; they are made printable too.
void warn(const std::string& message);

}  // namespace pipediff
