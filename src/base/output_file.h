// Writing an output file whole or not at all: to a temporary name beside it, then renamed.
#pragma once

#include <string>
#include <string_view>

namespace pipediff {

// Throws InputError naming the path and the system's reason when it cannot be written.
void write_file_atomically(const std::string& path, std::string_view bytes);

// Throws InputError when `path` cannot be an output file: empty, a folder, or in a folder that
// cannot be made (missing folders are made, as every command makes them). Checked before the
// work that makes the output, so a typo fails at once.
void check_output_path(const std::string& path, std::string_view option);

// The same for a PNG output: its name must end in .png (any case), or be "-" for standard
// output. A .jpg is refused rather than filled with PNG bytes.
void check_png_output_path(const std::string& path, std::string_view option);

// A name beside `path` that nothing else uses yet, most likely: path.TAG-xxxxxx (random).
std::string unique_sibling_name(const std::string& path, std::string_view tag);

std::string read_file(const std::string& path);  // throws InputError
// The last non-empty line of a log, printable; empty when the file is missing or empty.
std::string last_line_of(const std::string& path);

}  // namespace pipediff
