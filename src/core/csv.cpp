// SPDX-License-Identifier: MIT
#include "core/csv.h"

namespace auvplan::csv {

std::string quote(std::string_view field) {
  if (field.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(field);
  std::string out = "\"";
  for (const char c : field) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

namespace {

template <typename Fields>
std::string join_row(const Fields& fields) {
  std::string out;
  bool first = true;
  for (const auto& f : fields) {
    if (!first) out += ',';
    out += quote(f);
    first = false;
  }
  out += '\n';
  return out;
}

}  // namespace

std::string row(std::initializer_list<std::string_view> fields) { return join_row(fields); }
std::string row(const std::vector<std::string>& fields) { return join_row(fields); }

std::vector<Record> parse(std::string_view text) {
  std::vector<Record> records;
  std::size_t i = 0;
  std::size_t line = 1;
  std::size_t line_start = 0;  // offset of the current line's first byte
  auto column = [&](std::size_t at) { return at - line_start + 1; };
  while (i < text.size()) {
    // An empty line (LF or CRLF) holds no record.
    if (text[i] == '\n' || (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n')) {
      i += text[i] == '\r' ? 2 : 1;
      ++line;
      line_start = i;
      continue;
    }
    Record rec;
    rec.line = line;
    std::string field;
    for (;;) {
      if (i < text.size() && text[i] == '"') {
        const std::size_t open_line = line, open_col = column(i);
        ++i;
        for (;;) {
          if (i >= text.size()) throw ParseError(open_line, open_col, "unterminated quoted field");
          const char c = text[i++];
          if (c == '"') {
            if (i < text.size() && text[i] == '"') {
              field += '"';
              ++i;
              continue;
            }
            break;
          }
          if (c == '\n') {
            ++line;
            line_start = i;
          }
          field += c;
        }
        const bool at_end = i >= text.size() || text[i] == ',' || text[i] == '\n' ||
                            (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n');
        if (!at_end) throw ParseError(line, column(i), "text after a closing quote");
      } else {
        while (i < text.size() && text[i] != ',' && text[i] != '\n' &&
               !(text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n')) {
          field += text[i++];
        }
      }
      rec.fields.push_back(std::move(field));
      field.clear();
      if (i < text.size() && text[i] == ',') {
        ++i;
        continue;
      }
      break;  // end of the record: LF, CRLF or the end of the text
    }
    if (i < text.size()) {
      i += text[i] == '\r' ? 2 : 1;
      ++line;
      line_start = i;
    }
    records.push_back(std::move(rec));
  }
  return records;
}

}  // namespace auvplan::csv
