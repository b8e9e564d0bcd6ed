// Reading JSON input (scene files, manifests, shards, the workers' cases): nlohmann's parser with
// the depth of nesting limited, so that a file nested tens of thousands of levels deep is refused
// in one line naming where, never walked by recursive code until the stack runs out.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace pipediff {

// Deep enough for every file pipediff reads (a manifest's policy is 4 levels down) with room to
// spare; far below what a recursive walk of the value could overflow the stack with.
constexpr int max_json_depth = 64;

// Parses `text`. Throws InputError(file, line, "not valid JSON: ...") with nlohmann's reason for
// malformed text, and InputError(file, line, ...) naming the key path ("groups[0].policy.kind...")
// where objects and arrays nest deeper than `max_depth`.
nlohmann::json parse_json(std::string_view text, const std::string& file,
                          int max_depth = max_json_depth);

// A value as an error message quotes it: its JSON, cut to at most `limit` bytes.
std::string json_excerpt(const nlohmann::json& value, std::size_t limit = 60);

}  // namespace pipediff
