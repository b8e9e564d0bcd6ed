// Bytes in: a file read whole, and the text encodings of the files this renderer reads.
#pragma once

#include <string>
#include <string_view>

namespace gl33 {

// Throws Failure naming the path when it cannot be read.
std::string read_file(const std::string& path);

// OBJ text as UTF-8: a UTF-8 byte-order mark dropped, UTF-16 (either byte order, by its mark)
// decoded, anything else as it is.
std::string as_utf8(const std::string& bytes);

// A name as the export writes it (its names are text; OBJ names are bytes): well-formed UTF-8
// as it is, each other byte as the character of its number, U+0080 to U+00FF (Latin-1).
std::string as_export_text(std::string_view bytes);

}  // namespace gl33
