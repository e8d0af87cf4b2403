#include "diagnostics.h"

#include <gtest/gtest.h>

#include "error.h"

namespace umvr {
namespace {

TEST(PrintableText, EscapesControlBytesAndKeepsUtf8) {
  EXPECT_EQ(printableText("a\x1b]0;owned\x07z"), "a\\x1b]0;owned\\x07z");
  EXPECT_EQ(printableText(std::string_view("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(printableText("\xc2\x9b" "2J"), "\\xc2\\x9b2J");  // C1 CSI in UTF-8
  EXPECT_EQ(printableText("\xff\xfe"), "\\xff\\xfe");          // not UTF-8
  EXPECT_EQ(printableText("512\xc2\xb2 \xe2\x80\x94 ok"), "512\xc2\xb2 \xe2\x80\x94 ok");
  EXPECT_EQ(printableText(printableText("\x1b")), "\\x1b");     // escaping twice changes nothing
  EXPECT_EQ(printableText("abcdef", 3), "abc...");
}

TEST(PrintableText, InputErrorKeepsEverythingAfterANul) {
  const InputError e = inputError("f.vtk", 1, std::string("title \0 and \x1b[2J after", 22));
  EXPECT_STREQ(e.what(), "f.vtk:1: title \\x00 and \\x1b[2J after");
}

TEST(ByteOrderMark, IsSkipped) {
  EXPECT_EQ(withoutByteOrderMark("\xEF\xBB\xBFOFF"), "OFF");
  EXPECT_EQ(withoutByteOrderMark("OFF"), "OFF");
}

}  // namespace
}  // namespace umvr
