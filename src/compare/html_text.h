// Text for the self-contained HTML pages (diff's report.html, the suite's summary): escaping,
// and files embedded as data: URIs so that a page opens from disk with nothing beside it.
#pragma once

#include <string>
#include <string_view>

namespace pipediff {

// RFC 4648 base64, padded.
std::string base64(std::string_view bytes);

// `text` safe in HTML text and in a double-quoted attribute.
std::string escape_html(std::string_view text);

// "data:image/png;base64,..." of a PNG file; throws InputError when it cannot be read.
std::string png_data_uri(const std::string& path);

}  // namespace pipediff
