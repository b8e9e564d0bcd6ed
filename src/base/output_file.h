// Writing an output file whole or not at all: to a temporary name beside it, then renamed.
#pragma once

#include <string>
#include <string_view>

namespace pipediff {

// Throws InputError naming the path when it cannot be written.
void write_file_atomically(const std::string& path, std::string_view bytes);

std::string read_file(const std::string& path);  // throws InputError

}  // namespace pipediff
