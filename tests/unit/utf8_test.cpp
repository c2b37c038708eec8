// UTF-8 validation against the table of well-formed sequences, and the escaping of what is not.
#include <string>

#include <gtest/gtest.h>

#include "util/utf8.h"

namespace phonglab {
namespace {

TEST(Utf8, WellFormedSequencesAreText) {
    for (const std::string s : {"", "plain.obj", "caf\xC3\xA9", "\xE2\x82\xAC", "\xF0\x9F\x92\xA1",
                                "\xEF\xBF\xBD", "\xF4\x8F\xBF\xBF", "\xED\x9F\xBF"}) {
        EXPECT_TRUE(isUtf8(s)) << escapeNonUtf8(s);
        EXPECT_EQ(escapeNonUtf8(s), s);
    }
}

TEST(Utf8, OtherBytesAreNotAndAreEscapedOneByOne) {
    struct Case {
        std::string bytes, escaped;
    };
    for (const Case& c :
         {Case{"m\xFF.obj", "m\\xFF.obj"}, Case{"\xC0\xAF", "\\xC0\\xAF"},  // overlong '/'
          Case{"\xE0\x80\xAF", "\\xE0\\x80\\xAF"},                          // overlong, 3 bytes
          Case{"\xED\xA0\x80", "\\xED\\xA0\\x80"},                          // a surrogate
          Case{"\xF4\x90\x80\x80", "\\xF4\\x90\\x80\\x80"},                 // past U+10FFFF
          Case{"ab\xC3", "ab\\xC3"},                                        // cut short
          Case{"\x80z\xC3\xA9", "\\x80z\xC3\xA9"}}) {
        EXPECT_FALSE(isUtf8(c.bytes)) << c.escaped;
        EXPECT_EQ(escapeNonUtf8(c.bytes), c.escaped);
    }
}

}  // namespace
}  // namespace phonglab
