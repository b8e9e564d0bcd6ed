// Writing an output file. Whole or not at all where it can be (a temporary file beside it,
// renamed over it, so a reader never sees half a file and a failed write leaves the old one);
// in place where it must be (a device, a FIFO, a pipe named through /proc: none of them is ever
// replaced by a regular file); through a symbolic link to the file the link names, the link kept.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace pipediff {

// Writes `bytes` to the output `path`:
//   "-"                             standard output;
//   a regular file, or nothing yet  a temporary file beside it, renamed over it;
//   a symbolic link                 the file it points to, as above (made when missing);
//   a device, a FIFO, /proc/self/fd/N to a pipe or terminal   written in place; a FIFO nobody
//                                   reads is refused rather than waited on.
// A folder or a socket is refused. Throws OutputError naming `shown_as` (default `path`: an
// output folder names the file the user will see, not its staging copy) and what happened,
// the system's reason included ("the disk is full (No space left on device)").
void write_output_file(const std::string& path, std::string_view bytes,
                       const std::string& shown_as = {});

// Throws InputError when `path` cannot be an output file, before the work that makes it, so a
// typo or a read-only folder fails at once: empty, a folder or a socket, a symbolic link loop,
// or a file that cannot be made in its folder (tried: a file is made there and removed). Missing
// folders are made, as every command makes them. "-" (standard output) passes.
void check_output_path(const std::string& path, std::string_view option);

// The same for a PNG output: its name must end in .png (any case), or be "-" for standard
// output, or name a device, a FIFO or a /proc link to a pipe. A .jpg is refused rather than
// filled with PNG bytes.
void check_png_output_path(const std::string& path, std::string_view option);

// Makes `folder` and the folders it is in, unless they are there. Throws OutputError naming
// `shown` and the reason (the file system is read-only, ...).
void make_folder(const std::filesystem::path& folder, const std::string& shown);

// Why an output could not be written, in words a user can act on, from an errno: "the disk is
// full (No space left on device); free some space and run again".
std::string output_error_reason(int error);

// Whether `path` is standard output: "-", or what fd 1 is (a pipe or a terminal) named another
// way (/dev/stdout, /proc/self/fd/1). A command then keeps its own lines off standard output.
bool is_standard_output(const std::string& path);

// As a run starts, the output an earlier run wrote at `path` (the file a symbolic link names
// too) is removed, so that an interrupted run cannot leave a report that passes for its own;
// a device or a FIFO is left as it is. Returns whether there was one.
bool remove_earlier_output(const std::string& path);

// `path` with the symbolic links it ends in followed to the path they finally name, which may
// not exist yet; `path` itself when it is no link. Throws InputError for a loop.
std::string without_symbolic_links(const std::string& path);

// A name beside `path` that nothing else uses yet, most likely: path.TAG-xxxxxx (random).
std::string unique_sibling_name(const std::string& path, std::string_view tag);

// Whether `name` is one that unique_sibling_name(x, tag) gives for some x.
bool is_sibling_name(std::string_view name, std::string_view tag);

}  // namespace pipediff
