// JSON input is nested at most max_json_depth deep: deeper is refused in one line that names the
// line and the key path, counted here by hand.
#include <gtest/gtest.h>

#include "base/error.h"
#include "base/json_input.h"

using namespace pipediff;

namespace {

std::string error_of(const std::string& text, int depth = max_json_depth) {
  try {
    parse_json(text, "m.json", depth);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string nested(int levels) {
  return std::string(std::size_t(levels), '[') + std::string(std::size_t(levels), ']');
}

}  // namespace

TEST(JsonInput, NestingToTheLimitParsesAndPastItIsRefused) {
  EXPECT_EQ(error_of(nested(max_json_depth)), "");
  EXPECT_EQ(parse_json(nested(3), "m.json"), nlohmann::json::parse("[[[]]]"));
  EXPECT_EQ(error_of(nested(max_json_depth + 1)),
            "m.json:1: nested deeper than 64 levels at [0][0][0][0][0][0][0][0]...; no pipediff "
            "file nests that deep");
  // Nested far past the stack's reach of a recursive walk: refused all the same, at once.
  EXPECT_NE(error_of(nested(1000000)).find("nested deeper than 64 levels"), std::string::npos);
}

TEST(JsonInput, TheKeyPathNamesKeysAndIndicesAndTheLine) {
  // The top object is level 1, groups 2, its element 3, policy 4, kind's object 5.
  const std::string text =
      "{\"description\": \"[{ not brackets \\\" [\",\n"
      " \"groups\": [1, {\"name\": \"g\"},\n"
      "   {\"policy\": {\"kind\": {}}}]}";
  EXPECT_EQ(error_of(text, 5), "");
  EXPECT_EQ(error_of(text, 3),
            "m.json:3: nested deeper than 3 levels at groups[2].policy; no pipediff file nests "
            "that deep");
  EXPECT_EQ(error_of("{\"a\": [[{}]]}", 2),
            "m.json:1: nested deeper than 2 levels at a[0]; no pipediff file nests that deep");
}

TEST(JsonInput, MalformedTextNamesItsLine) {
  EXPECT_EQ(error_of("{\n\"a\": 1,\n}"),
            "m.json:3: not valid JSON: syntax error while parsing object key - unexpected '}'; "
            "expected string literal");
  EXPECT_NE(error_of("[1e400]").find("m.json: not valid JSON"), std::string::npos);
}

TEST(JsonInput, AnExcerptIsCutShort) {
  EXPECT_EQ(json_excerpt(nlohmann::json("ab")), "\"ab\"");
  EXPECT_EQ(json_excerpt(nlohmann::json(std::string(100, 'x')), 26), "\"xxx... (102 bytes in all)");
}
