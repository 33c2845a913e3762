// SPDX-License-Identifier: MIT
#include "figures/figure_files.h"

#include <algorithm>
#include <stdexcept>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include "core/version.h"

namespace auvplan::figures::detail {

bool wanted(const FigureWriteOptions& o, const std::string& stem) {
  return o.only.empty() || std::find(o.only.begin(), o.only.end(), stem) != o.only.end();
}

void check_only(const FigureWriteOptions& o, const std::vector<std::string>& names) {
  for (const std::string& n : o.only) {
    if (std::find(names.begin(), names.end(), n) == names.end()) {
      std::string list;
      for (const std::string& k : names) list += (list.empty() ? "" : ", ") + k;
      throw std::invalid_argument(
          fmt::format("unknown figure '{}' (expected one of: {})", n, list));
    }
  }
}

std::string ascii(std::string s) {
  static const std::pair<const char*, const char*> kPlain[] = {
      {"\u2212", "-"}, {"\u2013", "-"}, {"\u2014", "-"}, {"\u00D7", "x"}, {"\u00B0", " deg"}};
  for (const auto& [from, to] : kPlain) {
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at)) {
      s.replace(at, std::string_view(from).size(), to);
      at += std::string_view(to).size();
    }
  }
  std::string out;
  for (unsigned char c : s) out.push_back(c >= 0x20 && c < 0x7F ? static_cast<char>(c) : '?');
  return out;
}

std::vector<std::string> write_all(const std::filesystem::path& dir,
                                   std::vector<PendingPng>& pending) {
  std::vector<std::string> names;
  for (PendingPng& p : pending) {
    render::PngOptions png;
    png.text = std::move(p.text);
    render::write_png(dir / p.name, p.image, png);
    names.push_back(p.name);
  }
  return names;
}

std::vector<render::PngText> common_text(const std::string& title) {
  return {{"Title", ascii(title)},
          {"Software", ascii(fmt::format("auvplan {} ({})", version(), git_commit()))}};
}

}  // namespace auvplan::figures::detail
