// io/message_text.hpp: the UTF-8 check against the byte sequences RFC 3629 (section 4) allows and
// forbids, and one_line() on the bytes the fuzz targets put into messages.
#include "solepath/io/message_text.hpp"

#include <gtest/gtest.h>

namespace solepath::io {
namespace {

TEST(MessageText, Utf8AcceptsWellFormedSequencesOnly) {
  EXPECT_TRUE(is_utf8(""));
  EXPECT_TRUE(is_utf8("paper2014"));
  EXPECT_TRUE(is_utf8("Sohle f\xC3\xBC" "r Schuh"));        // U+00FC, 2 bytes
  EXPECT_TRUE(is_utf8("\xE2\x82\xAC"));                      // U+20AC, 3 bytes
  EXPECT_TRUE(is_utf8("\xF0\x9F\x91\x9F"));                  // U+1F45F, 4 bytes
  EXPECT_TRUE(is_utf8("\xF4\x8F\xBF\xBF"));                  // U+10FFFF, the last code point
  EXPECT_FALSE(is_utf8("paper201\xB8"));                     // a lone continuation byte
  EXPECT_FALSE(is_utf8("\xC3"));                             // a sequence cut short
  EXPECT_FALSE(is_utf8("\xC0\xAF"));                         // overlong '/'
  EXPECT_FALSE(is_utf8("\xE0\x80\xAF"));                     // overlong, 3 bytes
  EXPECT_FALSE(is_utf8("\xED\xA0\x80"));                     // U+D800, a surrogate
  EXPECT_FALSE(is_utf8("\xF4\x90\x80\x80"));                 // U+110000, past the last
  EXPECT_FALSE(is_utf8("\xFF"));
}

TEST(MessageText, OneLineEscapesBreaksControlsAndStrayBytes) {
  EXPECT_EQ(one_line("plain text, tab\tkept"), "plain text, tab\tkept");
  EXPECT_EQ(one_line("a\nb\r\nc"), "a\\nb\\r\\nc");
  EXPECT_EQ(one_line(std::string_view("nul\0esc\x1B del\x7F", 13)), "nul\\x00esc\\x1B del\\x7F");
  EXPECT_EQ(one_line("paper201\xB8\xB8"), "paper201\\xB8\\xB8");
  EXPECT_EQ(one_line("f\xC3\xBC" "r \xE2\x82\xAC"), "f\xC3\xBC" "r \xE2\x82\xAC");
  EXPECT_TRUE(is_utf8(one_line("\xC0\xAF\xED\xA0\x80\xFF x")));
}

}  // namespace
}  // namespace solepath::io
