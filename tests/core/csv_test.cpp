// SPDX-License-Identifier: MIT
#include "core/csv.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace auvplan::csv {
namespace {

std::vector<std::vector<std::string>> fields(const std::vector<Record>& records) {
  std::vector<std::vector<std::string>> out;
  for (const auto& r : records) out.push_back(r.fields);
  return out;
}

TEST(Csv, QuotesOnlyFieldsThatNeedIt) {
  EXPECT_EQ(quote("amfa"), "amfa");
  EXPECT_EQ(quote("1.5e-08"), "1.5e-08");
  EXPECT_EQ(quote("a,b"), "\"a,b\"");
  EXPECT_EQ(quote("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(quote("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(row({"x", "a,b", ""}), "x,\"a,b\",\n");
}

TEST(Csv, ReadsWhatItWrites) {
  const std::vector<std::string> in = {"plain", "with, comma", "quote \"q\"", "line\r\nbreak", ""};
  const auto records = parse(row(in) + row({"2"}));
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].fields, in);
  EXPECT_EQ(records[0].line, 1u);
  EXPECT_EQ(records[1].fields, std::vector<std::string>{"2"});
  EXPECT_EQ(records[1].line, 3u);  // the quoted line break moved it down one line
}

TEST(Csv, AcceptsCrlfSkipsEmptyLinesAndKeepsEmptyFields) {
  EXPECT_EQ(fields(parse("a,b\r\n\r\n,c\n\n,\n")),
            (std::vector<std::vector<std::string>>{{"a", "b"}, {"", "c"}, {"", ""}}));
  EXPECT_EQ(parse("a,b\r\n\r\n,c\n")[1].line, 3u);
  EXPECT_EQ(fields(parse("last line without newline")),
            (std::vector<std::vector<std::string>>{{"last line without newline"}}));
  EXPECT_TRUE(parse("").empty());
}

TEST(Csv, LocatesMalformedQuotes) {
  try {
    parse("a,b\nc,\"open\n");
    FAIL() << "expected a ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 2u);
    EXPECT_EQ(e.column(), 3u);
    EXPECT_STREQ(e.what(), "unterminated quoted field");
  }
  try {
    parse("x,\"q\"tail\n");
    FAIL() << "expected a ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 1u);
    EXPECT_EQ(e.column(), 6u);
    EXPECT_STREQ(e.what(), "text after a closing quote");
  }
}

}  // namespace
}  // namespace auvplan::csv
