// Reading an input file whole, the one way every loader reads one (models, materials, textures,
// scene files, manifests, shards, baselines, images to compare). The file is opened without
// blocking and read only when it is a regular file: a FIFO, a device or a folder is refused in one
// line naming what it is, so that `mkfifo f.obj` or `/dev/zero` as a texture cannot hang or fool
// a loader.
#pragma once

#include <string>
#include <string_view>

namespace pipediff {

// The largest file any loader reads: read whole, and an index or a size past it would not fit
// the int that holds it.
constexpr long long max_input_file_bytes = 2ll << 30;

// The whole file as bytes. Throws InputError(path, 0, ...) saying what happened: no such file, a
// symbolic link loop, no permission, not a regular file (naming what it is: a folder, a FIFO, a
// character device...), too large, or a read error. `kind` names what was expected ("an image",
// "an OBJ file") in the message.
std::string read_input_file(const std::string& path, std::string_view kind);

// What a file system object is, in words ("a FIFO (named pipe)", "a character device"), from
// its st_mode.
std::string_view file_type_name(unsigned mode);

// The last non-empty line of a log, printable and at most `limit` characters (a longer one is
// cut, saying how long it was); empty when the file is missing or empty.
std::string last_line_of(const std::string& path, std::size_t limit = 200);

}  // namespace pipediff
