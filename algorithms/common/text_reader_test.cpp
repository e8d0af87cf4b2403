#include "text_reader.h"

#include <gtest/gtest.h>

#include "error.h"

namespace umvr::io {
namespace {

TEST(TextReader, SkipsAUtf8ByteOrderMark) {
  TextReader r("\xEF\xBB\xBF" "OFF\n3 1\n", "bom.off");
  EXPECT_EQ(r.token("keyword"), "OFF");
  EXPECT_EQ(r.integer("count", 0, 10), 3);
  EXPECT_EQ(r.lineNumber(), 2u);
}

TEST(TextReader, ReadsAnUnderflowAsZeroAndRefusesAnOverflow) {
  TextReader r("1e-400 -1e-400 4.9e-324 1e400", "tiny.off");
  EXPECT_EQ(r.real("x"), 0.0);
  EXPECT_EQ(r.real("y"), 0.0);
  EXPECT_GT(r.real("z"), 0.0);  // the smallest denormal, as strtod reads it
  EXPECT_THROW(r.real("w"), InputError);
}

TEST(TextReader, EscapesTheFilesBytesInItsMessages) {
  TextReader r(std::string_view("\x1b]0;title\x07\0x 1", 14), "evil.vtk");
  try {
    r.real("x");
    ADD_FAILURE();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.find('\x1b'), std::string::npos) << m;
    EXPECT_NE(m.find("\\x1b]0;title\\x07\\x00x"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace umvr::io
