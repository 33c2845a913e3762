// SPDX-License-Identifier: MIT
#include "core/text.h"

#include <fmt/format.h>

namespace auvplan {

std::string excerpt(std::string_view text, std::size_t max_bytes) {
  std::size_t cut = text.size();
  if (text.size() > max_bytes) {
    cut = max_bytes;
    // Cut inside a UTF-8 sequence (the byte after the cut continues it): cut before its start, so
    // the excerpt stays valid UTF-8.
    if ((static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) {
      while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
    }
  }
  std::string out;
  for (const char c : text.substr(0, cut)) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      out += fmt::format("\\x{:02x}", u);
    } else {
      out.push_back(c);
    }
  }
  if (cut < text.size()) out.append("...");
  return out;
}

std::string quoted_excerpt(std::string_view text, std::size_t max_bytes) {
  std::string out(1, '\'');
  out += excerpt(text, max_bytes);
  out += '\'';
  return out;
}

std::string fmt_byte_size(std::uint64_t bytes) {
  if (bytes < 1024) return fmt::format("{} bytes", bytes);
  const char* units[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  double v = static_cast<double>(bytes) / 1024.0;
  int u = 0;
  while (v >= 1024.0 && u < 5) {
    v /= 1024.0;
    ++u;
  }
  return v < 10.0 ? fmt::format("{:.1f} {}", v, units[u]) : fmt::format("{:.0f} {}", v, units[u]);
}

}  // namespace auvplan
