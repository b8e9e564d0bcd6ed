// MTL material libraries (the Kd, Ks, Ns and map_Kd that the notes' lighting uses), and the
// Wavefront text helpers the OBJ loader shares: statements, tokens, numbers and paths.
#pragma once

#include <string>
#include <string_view>
#include <unordered_map>

#include "scene/scene.h"

namespace pipediff {

// Parses the MTL file at `path`, appending each `newmtl` to scene.materials and each texture to
// scene.textures (one Texture per resolved path in the scene). materials_by_name maps a name to
// its index in scene.materials; a name defined again points at the later definition.
// Throws InputError when the file is missing or unreadable (the OBJ loader turns that into a
// warning) and, with file and line, when a number is malformed. A texture that cannot be
// loaded is a warning: the material renders without it (diffuse_texture stays -1).
void load_mtl(const std::string& path, Scene& scene,
              std::unordered_map<std::string, int>& materials_by_name);

// The same on MTL text in memory; `name` is used in messages, textures resolve against base_dir.
void load_mtl_from_string(std::string_view text, const std::string& name,
                          const std::string& base_dir, Scene& scene,
                          std::unordered_map<std::string, int>& materials_by_name);

namespace wavefront {

// Text with a UTF-16 byte-order mark (FE FF or FF FE) decoded to UTF-8 into `storage`; a UTF-8
// mark dropped; anything else returned as it is.
std::string_view decode_text(std::string_view bytes, std::string& storage);

// Statements of a Wavefront text file, one per call to next(): a line (LF or CRLF, the last one
// may lack its newline) with trailing-backslash continuations joined, whitespace trimmed.
// Blank lines and `#` comment lines are skipped.
class StatementReader {
 public:
  explicit StatementReader(std::string_view text) : text_(text) {}
  bool next();
  std::string_view statement() const { return statement_; }
  int line() const { return line_; }  // the line the statement starts on, from 1

 private:
  std::string_view take_line();
  std::string_view text_;
  std::size_t pos_ = 0;
  int next_line_ = 1;
  int line_ = 0;
  std::string_view statement_;
  std::string joined_;  // backing store for a statement built from continued lines
};

std::string_view trim(std::string_view text);

// The next whitespace-separated token of `rest`, which is advanced past it; empty at the end.
std::string_view next_token(std::string_view& rest);

// A decimal float as written in C (std::from_chars: no locale), a leading '+' allowed.
// Throws InputError(file, line, ...) naming `what` when it is malformed, NaN or infinite.
// A token as a finite float. With warned_trailing, a number followed by other characters
// (`3.1+e2`) is read up to them, with one warning per file; without it, that is an error.
float parse_float(std::string_view token, const std::string& file, int line, std::string_view what,
                  bool* warned_trailing = nullptr);

// OBJ and MTL files are text: a NUL byte means the wrong file (an error naming its line).
void reject_binary(std::string_view text, const std::string& file, std::string_view kind);

// A file name from an OBJ or MTL statement: backslashes become '/', a relative name is taken
// relative to base_dir, and the result is lexically normalised.
std::string resolve_path(std::string_view file_name, const std::string& base_dir);

}  // namespace wavefront

}  // namespace pipediff
