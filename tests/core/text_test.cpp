// SPDX-License-Identifier: MIT
#include "core/text.h"

#include <gtest/gtest.h>

#include <string>

namespace auvplan {
namespace {

TEST(TextTest, ExcerptsAreShortAndPrintable) {
  EXPECT_EQ(excerpt("plain"), "plain");
  EXPECT_EQ(excerpt("a\nb\x7f"), "a\\x0ab\\x7f");
  EXPECT_EQ(excerpt(std::string(900000, '9')), std::string(60, '9') + "...");
  EXPECT_EQ(quoted_excerpt("abcdef", 3), "'abc...'");
}

TEST(TextTest, AnExcerptNeverCutsAUtf8Sequence) {
  // "é" is two bytes: a cut after byte 3 of "aéé" falls inside the second one.
  EXPECT_EQ(excerpt("a\xc3\xa9\xc3\xa9", 4), "a\xc3\xa9...");
  EXPECT_EQ(excerpt("a\xc3\xa9\xc3\xa9", 3), "a\xc3\xa9...");
  EXPECT_EQ(excerpt("a\xc3\xa9\xc3\xa9", 2), "a...");
}

TEST(TextTest, ByteSizesInBinaryUnits) {
  EXPECT_EQ(fmt_byte_size(17), "17 bytes");
  EXPECT_EQ(fmt_byte_size(1536), "1.5 KiB");
  EXPECT_EQ(fmt_byte_size(std::uint64_t{6871947674}), "6.4 GiB");
  EXPECT_EQ(fmt_byte_size(std::uint64_t{300} << 20), "300 MiB");
}

}  // namespace
}  // namespace auvplan
