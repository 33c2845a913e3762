// SPDX-License-Identifier: MIT
#include "core/input_limits.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>

#include "core/error.h"
#include "core/memory_budget.h"

namespace auvplan {
namespace {

std::string message_of(const std::string& text, int max_depth) {
  try {
    check_json_depth(text, "r.json", max_depth);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(InputLimitsTest, JsonNestingIsBoundedWithAPosition) {
  EXPECT_EQ(message_of(R"({"a": [[1], {"b": 2}]})", 3), "");
  EXPECT_EQ(message_of("{\n  \"a\": [[[1]]]}", 3),
            "r.json:2:10: error: nested deeper than 3 levels");
  // Brackets inside strings, escaped quotes included, do not count.
  EXPECT_EQ(message_of(R"(["[[[[", "\"[[[[", "\\"])", 1), "");
  const std::string deep = std::string(70000, '[') + std::string(70000, ']');
  EXPECT_EQ(message_of(deep, kMaxJsonDepth), "r.json:1:65: error: nested deeper than 64 levels");
}

// A 70,000-deep document used to crash `compare` in the JSON serializer's recursion.
TEST(InputLimitsTest, BoundedJsonParsingRefusesDeepAndBrokenDocuments) {
  const auto j = parse_json_bounded<nlohmann::ordered_json>(R"({"a": [1, 2]})", "r.json");
  EXPECT_EQ(j["a"][1], 2);
  const std::string deep = std::string(70000, '[') + std::string(70000, ']');
  try {
    parse_json_bounded<nlohmann::json>(deep, "r.json");
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "r.json:1:65: error: nested deeper than 64 levels");
  }
  try {
    parse_json_bounded<nlohmann::json>("{\"a\": tru" + std::string(5000, 'e') + "}", "r.json");
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("r.json: error: not valid JSON: [json.exception.parse_error.101]", 0),
              0u)
        << message;
    EXPECT_LT(message.size(), 400u);
  }
}

TEST(InputLimitsTest, CsvAboveTheMemoryBudgetIsRefused) {
  const std::string csv = "a,b\n1,2\n";
  EXPECT_GT(csv_memory_estimate(csv), csv.size());
  set_memory_budget_bytes(100);
  try {
    check_csv_size(std::string(1000, ','), "t.csv");
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "t.csv: error: reading 1000 bytes of CSV needs 40 KiB, more than the memory budget "
              "of 100 bytes (set by --max-memory)");
  }
  set_memory_budget_bytes(0);
  EXPECT_NO_THROW(check_csv_size(csv, "t.csv"));
}

TEST(MemoryBudgetTest, DefaultIsHalfOfPhysicalMemoryAndProductsSaturate) {
  EXPECT_GT(physical_memory_bytes(), 0u);
  EXPECT_EQ(memory_budget_bytes(), physical_memory_bytes() / 2);
  set_memory_budget_bytes(12345);
  EXPECT_EQ(memory_budget_bytes(), 12345u);
  set_memory_budget_bytes(0);
  EXPECT_EQ(saturating_product(20000, 20000, 8), std::uint64_t{3200000000});
  EXPECT_EQ(saturating_product(std::uint64_t{1} << 40, std::uint64_t{1} << 40), ~std::uint64_t{0});
  EXPECT_THROW(require_memory("f.tif", "a grid", ~std::uint64_t{0}), InputError);
}

}  // namespace
}  // namespace auvplan
