// shorten_for_message: the one helper that quotes untrusted bytes in
// messages; its output is valid UTF-8 whatever the input.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../../core/json_input.hpp"

namespace {

using optbench::shorten_for_message;

TEST(ShortenForMessage, KeepsPrintableTextAndValidUtf8) {
  EXPECT_EQ(shorten_for_message("plain text {\"a\":1}"), "plain text {\"a\":1}");
  EXPECT_EQ(shorten_for_message("\xc2\xb5s and \xe2\x82\xac and \xf0\x9f\x98\x80"),
            "\xc2\xb5s and \xe2\x82\xac and \xf0\x9f\x98\x80");
}

TEST(ShortenForMessage, EscapesControlBytesAndIllFormedUtf8) {
  EXPECT_EQ(shorten_for_message("a\nb\x1b[0m\x7f"), "a\\x0ab\\x1b[0m\\x7f");
  EXPECT_EQ(shorten_for_message("\xff\xfe"), "\\xff\\xfe");
  EXPECT_EQ(shorten_for_message("\xc0\xaf"), "\\xc0\\xaf");                    // overlong
  EXPECT_EQ(shorten_for_message("\xed\xa0\x80"), "\\xed\\xa0\\x80");           // surrogate
  EXPECT_EQ(shorten_for_message("\xf4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80");  // > U+10FFFF
  EXPECT_EQ(shorten_for_message("\xe2\x82"), "\\xe2\\x82");                    // cut sequence
}

TEST(ShortenForMessage, CutsWithoutSplittingASequence) {
  const std::string text = "ab\xe2\x82\xac";  // a, b, euro sign: 5 bytes
  EXPECT_EQ(shorten_for_message(text, 3), "ab\\xe2... (5 bytes)");
  EXPECT_EQ(shorten_for_message(text, 5), text);
  for (int byte = 0; byte < 256; ++byte) {
    const std::string one(1, static_cast<char>(byte));
    EXPECT_NO_THROW((void)nlohmann::json(shorten_for_message(one + "x" + one)).dump()) << byte;
  }
}

}  // namespace
