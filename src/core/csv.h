// SPDX-License-Identifier: MIT
// CSV as RFC 4180 defines it, for every CSV file the tool writes and reads back: fields holding a
// comma, a double quote or a line break are quoted, with quotes doubled. Today's files hold only
// ids and numbers, which are never quoted, so they read the same in any CSV tool either way.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace auvplan::csv {

/// One field as RFC 4180 writes it: as is, or in double quotes (each '"' doubled) when it holds
/// ',', '"', '\r' or '\n'.
std::string quote(std::string_view field);

/// One record: the fields quoted as needed, joined by ',', ended by '\n'.
std::string row(std::initializer_list<std::string_view> fields);
std::string row(const std::vector<std::string>& fields);

/// One record read back, with the 1-based line on which it starts (for located errors).
struct Record {
  std::vector<std::string> fields;
  std::size_t line = 0;
};

/// A malformed CSV text: an unterminated quoted field, or text after a closing quote.
class ParseError : public std::runtime_error {
 public:
  ParseError(std::size_t line, std::size_t column, const std::string& what)
      : std::runtime_error(what), line_(line), column_(column) {}
  std::size_t line() const { return line_; }      // 1-based
  std::size_t column() const { return column_; }  // 1-based, in bytes
 private:
  std::size_t line_;
  std::size_t column_;
};

/// Parses RFC 4180 text: records end at LF or CRLF; quoted fields may hold commas, line breaks and
/// doubled quotes. Empty lines are skipped (they hold no record). Throws ParseError.
std::vector<Record> parse(std::string_view text);

}  // namespace auvplan::csv
