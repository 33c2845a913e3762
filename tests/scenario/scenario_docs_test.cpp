// SPDX-License-Identifier: MIT
// docs/scenario-format.md lists every key of every field table with the table's default and range:
// the doc's tables are parsed (a heading names each table's mapping, one key per row, columns
// key | type | default | range | meaning) and compared with scenario_schema().
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace auvplan::scenario {
namespace {

struct DocRow {
  std::string type, default_value, range;
  int line = 0;
  bool shared = false;  // one row for several keys ("`u`, `v`"): allowed for mappings only
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

/// The backticked words of a cell, in order.
std::vector<std::string> code_spans(const std::string& cell) {
  std::vector<std::string> out;
  static const std::regex kCode("`([^`]*)`");
  for (auto it = std::sregex_iterator(cell.begin(), cell.end(), kCode);
       it != std::sregex_iterator(); ++it) {
    out.push_back((*it)[1]);
  }
  return out;
}

std::string without_backticks(std::string s) {
  s.erase(std::remove(s.begin(), s.end(), '`'), s.end());
  return trim(s);
}

/// The doc's mathematical signs in ASCII.
std::string ascii(std::string s) {
  for (const auto& [from, to] :
       std::vector<std::pair<std::string, std::string>>{{"−", "-"}, {"≥", ">="}, {"≤", "<="}}) {
    for (auto pos = s.find(from); pos != std::string::npos; pos = s.find(from, pos)) {
      s.replace(pos, from.size(), to);
    }
  }
  return s;
}

/// Cells of a table row "| a | b |" (a "\|" stays inside its cell).
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  for (std::size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
      cell += '|';
      ++i;
    } else if (line[i] == '|') {
      out.push_back(trim(cell));
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  return out;
}

/// Every row of every table in the doc, by full key path ("planner.amfa.beta0"). A table belongs
/// to the mappings the backticked words of the heading above it name ("### `start`, `goal`").
std::map<std::string, DocRow> doc_rows() {
  std::ifstream in(std::string(AUVPLAN_SOURCE_DIR) + "/docs/scenario-format.md");
  EXPECT_TRUE(in) << "cannot read docs/scenario-format.md";
  std::map<std::string, DocRow> rows;
  std::vector<std::string> sections;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.rfind("#", 0) == 0) {
      sections = code_spans(line.substr(0, line.find(" — ")));
      continue;
    }
    const std::string t = trim(line);
    if (t.rfind("|", 0) != 0) continue;
    const auto c = cells(t);
    if (c.size() != 5 || c[0] == "key" || c[0].rfind("---", 0) == 0) continue;
    const auto keys = code_spans(c[0]);
    for (const auto& section : sections) {
      for (const auto& key : keys) {
        rows[section + "." + key] = {c[1], c[2], c[3], number, keys.size() > 1};
      }
    }
  }
  return rows;
}

/// "[a, b]", "(a, b]", ">= a", "> a", "<= b", "< b" as a Range; nullopt for anything else.
std::optional<schema::Range> parse_range(const std::string& text) {
  static const std::regex kInterval(R"(^([\[(])\s*(\S+),\s*(\S+)\s*([\])])$)");
  static const std::regex kHalf(R"(^(>=|>|<=|<)\s*(\S+)$)");
  std::smatch m;
  try {
    if (std::regex_match(text, m, kInterval)) {
      return schema::Range{std::stod(m[2]), std::stod(m[3]), m[1] == "(", m[4] == ")"};
    }
    if (std::regex_match(text, m, kHalf)) {
      const double x = std::stod(m[2]);
      if (m[1] == ">=") return schema::at_least(x);
      if (m[1] == ">") return schema::above(x);
      schema::Range r;
      r.hi = x;
      r.hi_open = m[1] == "<";
      return r;
    }
  } catch (const std::exception&) {
    return std::nullopt;  // a word where a number belongs
  }
  return std::nullopt;
}

/// The default as the doc states it: strings quoted, a required key in bold.
std::string default_text(const schema::FieldInfo& f, const schema::Value& v) {
  if (f.required) return "**required**";
  if (f.kind == schema::Kind::kString) return "\"" + std::get<std::string>(v) + "\"";
  return schema::format_value(v);
}

/// What is wrong with the doc's range of `f`, or "".
std::string range_problem(const schema::FieldInfo& f, const std::string& doc) {
  const std::string text = ascii(without_backticks(doc));
  if (!f.range_doc.empty()) {
    return text == f.range_doc ? "" : "range '" + text + "', table says '" + f.range_doc + "'";
  }
  switch (f.kind) {
    case schema::Kind::kInt:
    case schema::Kind::kUint:
    case schema::Kind::kDouble: {
      const schema::Range& r = f.accepted();
      if (!r.bounded()) return text.empty() ? "" : "range '" + text + "', table says none";
      const auto parsed = parse_range(text);
      if (parsed && *parsed == r) return "";
      return "range '" + text + "', table says " + r.rule();
    }
    case schema::Kind::kEnum:
    case schema::Kind::kList: {
      const auto ids = code_spans(doc);
      if (ids == f.choices) return "";
      std::string listed;
      for (const auto& c : f.choices) listed += (listed.empty() ? "" : ", ") + c;
      return "range '" + doc + "', table says " + listed;
    }
    case schema::Kind::kBool:
    case schema::Kind::kString:
      return text.empty() ? "" : "range '" + text + "', table says none";
  }
  return "unknown kind";
}

TEST(ScenarioDocs, ListEveryKeyWithItsDefaultAndRange) {
  std::vector<std::string> problems;
  const auto rows = doc_rows();
  std::vector<std::string> sections;
  for (const auto& section : scenario_schema()) {
    sections.push_back(section.path);
    for (std::size_t i = 0; i < section.fields.size(); ++i) {
      const schema::FieldInfo& f = section.fields[i];
      const std::string key = section.path + "." + f.key;
      const auto row = rows.find(key);
      if (row == rows.end()) {
        problems.push_back(key + ": not listed");
        continue;
      }
      const std::string where = "line " + std::to_string(row->second.line) + ": " + key + ": ";
      const std::string expected = default_text(f, section.defaults[i]);
      if (without_backticks(row->second.default_value) != expected) {
        problems.push_back(where + "default '" + row->second.default_value + "', table says '" +
                           expected + "'");
      }
      if (const auto p = range_problem(f, row->second.range); !p.empty()) {
        problems.push_back(where + p);
      }
    }
  }
  // Rows of a tabled mapping that no table has (nested mappings aside) are stale.
  for (const auto& [key, row] : rows) {
    const std::string section = key.substr(0, key.rfind('.'));
    if (std::find(sections.begin(), sections.end(), section) == sections.end()) continue;
    if (row.type.find("mapping") != std::string::npos) continue;
    if (row.shared) {
      problems.push_back("line " + std::to_string(row.line) + ": " + key + ": one key per row");
    }
    bool known = false;
    for (const auto& s : scenario_schema()) {
      for (const auto& f : s.fields) known = known || s.path + "." + f.key == key;
    }
    if (!known)
      problems.push_back("line " + std::to_string(row.line) + ": " + key + ": no such key");
  }
  std::string all;
  for (const auto& p : problems) all += p + "\n";
  EXPECT_TRUE(problems.empty()) << all;
}

TEST(ScenarioDocs, FuzzDictionaryHasEveryKeyAndId) {
  // tests/fuzz/scenario.dict steers the fuzzer to every key and id of every table.
  std::ifstream in(std::string(AUVPLAN_SOURCE_DIR) + "/tests/fuzz/scenario.dict");
  ASSERT_TRUE(in);
  std::vector<std::string> words;
  std::string line;
  while (std::getline(in, line)) {
    if (line.size() > 2 && line.front() == '"' && line.back() == '"') {
      words.push_back(line.substr(1, line.size() - 2));
    }
  }
  auto listed = [&words](const std::string& w) {
    return std::find(words.begin(), words.end(), w) != words.end();
  };
  for (const auto& section : scenario_schema()) {
    const std::string last = section.path.substr(section.path.rfind('.') + 1);
    EXPECT_TRUE(listed(last)) << last;
    for (const auto& f : section.fields) {
      EXPECT_TRUE(listed(f.key)) << section.path << "." << f.key;
      for (const auto& id : f.choices)
        EXPECT_TRUE(listed(id)) << section.path << "." << f.key << ": " << id;
    }
  }
}

TEST(ScenarioDocs, TheCheckCanFail) {
  // The comparisons the test makes, on values that must not pass.
  schema::FieldInfo f;
  f.kind = schema::Kind::kDouble;
  f.range = schema::closed(0, 1);
  EXPECT_EQ(range_problem(f, "[0, 1]"), "");
  EXPECT_NE(range_problem(f, "(0, 1]"), "");
  EXPECT_NE(range_problem(f, "[0, 10]"), "");
  f.file_range = schema::left_open(0, 1e6);
  EXPECT_EQ(range_problem(f, "(0, 1e6]"), "");
  f.file_range.reset();
  f.range = schema::at_least(0);
  EXPECT_EQ(range_problem(f, "≥ 0"), "");
  EXPECT_NE(range_problem(f, "> 0"), "");
  f.kind = schema::Kind::kEnum;
  f.choices = {"raw", "normalized"};
  EXPECT_EQ(range_problem(f, "`raw`, `normalized`"), "");
  EXPECT_NE(range_problem(f, "`raw`"), "");
  EXPECT_EQ(default_text(f, std::string("raw")), "raw");
  f.kind = schema::Kind::kString;
  EXPECT_EQ(default_text(f, std::string()), "\"\"");
}

}  // namespace
}  // namespace auvplan::scenario
