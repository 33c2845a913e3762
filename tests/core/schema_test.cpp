// SPDX-License-Identifier: MIT
#include "core/schema.h"

#include <gtest/gtest.h>

#include <string>

namespace auvplan::schema {
namespace {

enum class Colour { kRed, kGreen };
const Spellings<Colour> kColours = {{"red", Colour::kRed}, {"green", Colour::kGreen}};

struct Inner {
  double weight = 0.5;
  int count = 3;
};

struct Outer {
  std::uint64_t seed = 7;
  bool on = true;
  Colour colour = Colour::kGreen;
  std::string label = "x";
  Inner inner;
};

Table<Inner> inner_table() {
  return {"inner",
          {number("weight", &Inner::weight, left_open(0, 1), "a weight").with_note("1 = all"),
           number("count", &Inner::count, closed(1, 10), "a count").in_files(closed(1, 5))}};
}

Table<Outer> outer_table() {
  std::vector<Field<Outer>> fields = {number("seed", &Outer::seed, kAny, "a seed"),
                                      flag("on", &Outer::on, "a switch"),
                                      choice("colour", &Outer::colour, kColours, "a colour"),
                                      text("label", &Outer::label, "a label")};
  return {"", join(fields, rebase(inner_table().fields, &Outer::inner, "inner."))};
}

std::string message_of(const Outer& o) {
  try {
    validate(outer_table(), o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Schema, RangesWordTheirRule) {
  EXPECT_EQ(closed(0, 1).rule(), "in [0, 1]");
  EXPECT_EQ(open(0, 1).rule(), "in (0, 1)");
  EXPECT_EQ(left_open(0, 1e6).rule(), "in (0, 1000000]");
  EXPECT_EQ(at_least(0).rule(), ">= 0");
  EXPECT_EQ(above(0.5).rule(), "> 0.5");
  EXPECT_EQ(kAny.rule(), "");
  EXPECT_TRUE(left_open(0, 1).contains(1));
  EXPECT_FALSE(left_open(0, 1).contains(0));
  EXPECT_FALSE(closed(0, 1).contains(std::nan("")));
}

TEST(Schema, FieldsReadAndWriteTheirMembers) {
  const Table<Outer> t = outer_table();
  Outer o;
  EXPECT_EQ(format_value(t.at("seed").get(o)), "7");
  EXPECT_EQ(format_value(t.at("colour").get(o)), "green");
  EXPECT_EQ(format_value(t.at("inner.weight").get(o)), "0.5");
  t.at("colour").set(o, std::string("red"));
  t.at("inner.count").set(o, std::int64_t{4});
  EXPECT_EQ(o.colour, Colour::kRed);
  EXPECT_EQ(o.inner.count, 4);
  EXPECT_EQ(t.at("inner.count").kind, Kind::kInt);
  EXPECT_EQ(t.at("seed").kind, Kind::kUint);
  EXPECT_EQ(t.at("colour").choices, (std::vector<std::string>{"red", "green"}));
  EXPECT_EQ(t.at("inner.count").accepted(), closed(1, 5));
  EXPECT_EQ(t.at("inner.weight").accepted(), left_open(0, 1));
  EXPECT_THROW(t.at("nothing"), std::logic_error);
  EXPECT_EQ(t.without({"seed", "on"}).fields.front().key, "colour");
  EXPECT_EQ(format_value(std::vector<std::string>{"a", "b"}), "[a, b]");
}

TEST(Schema, ValidateNamesTheFieldTheRuleAndTheValue) {
  Outer o;
  EXPECT_EQ(message_of(o), "");
  o.inner.weight = 0;
  EXPECT_EQ(message_of(o), "inner.weight must be in (0, 1] (1 = all), got 0");
  o.inner.weight = std::nan("");
  EXPECT_EQ(message_of(o), "inner.weight must be a finite number, got nan");
  o.inner.weight = 1;
  o.inner.count = 11;  // validate() holds the member to `range`, not to the file's
  EXPECT_EQ(message_of(o), "inner.count must be in [1, 10], got 11");
  o.inner.count = 7;
  EXPECT_EQ(message_of(o), "");
  try {
    validate(inner_table(), Inner{.weight = 2.0});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "inner.weight must be in (0, 1] (1 = all), got 2");
  }
}

}  // namespace
}  // namespace auvplan::schema
