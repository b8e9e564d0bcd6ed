// Messages from input are printable: control characters and bytes that are not UTF-8 escaped.
#include <gtest/gtest.h>

#include "base/error.h"
#include "base/warnings.h"

using namespace pipediff;

TEST(Printable, ControlCharactersAreEscapedAndTextIsKept) {
  EXPECT_EQ(printable("plain text, 3.5 mm"), "plain text, 3.5 mm");
  EXPECT_EQ(printable("\x1b[31mred\x07"), "\\x1B[31mred\\x07");
  EXPECT_EQ(printable("a\rb\nc\td"), "a\\x0Db\\x0Ac\\x09d");
  EXPECT_EQ(printable(std::string("nul\0here", 8)), "nul\\x00here");
  EXPECT_EQ(printable("del\x7f"), "del\\x7F");
  // UTF-8 is kept (e, with an acute accent; the euro sign); C1 controls in UTF-8 (U+009B, the
  // one-byte CSI) and bytes that are not UTF-8 are escaped byte by byte.
  EXPECT_EQ(printable("caf\xc3\xa9 \xe2\x82\xac"), "caf\xc3\xa9 \xe2\x82\xac");
  EXPECT_EQ(printable("\xc2\x9b"
                      "2J"),
            "\\xC2\\x9B2J");
  EXPECT_EQ(printable("\x9b\xff\xc3"), "\\x9B\\xFF\\xC3");
  EXPECT_EQ(printable("\xc0\xaf"), "\\xC0\\xAF");           // an overlong '/'
  EXPECT_EQ(printable("\xed\xa0\x80"), "\\xED\\xA0\\x80");  // a UTF-16 surrogate
}

TEST(Printable, ErrorsAndWarningsArePrintable) {
  const InputError error("model\x1b.obj", 3, "usemtl '\x1b]0;x\x07'");
  EXPECT_STREQ(error.what(), "model\\x1B.obj:3: usemtl '\\x1B]0;x\\x07'");
  EXPECT_EQ(error.file(), "model\x1b.obj");  // the file itself, for a caller that opens it
  WarningCapture capture;
  warn("bell\x07");
  ASSERT_EQ(capture.messages.size(), 1u);
  EXPECT_EQ(capture.messages[0], "bell\\x07");
}
