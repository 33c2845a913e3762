// SPDX-License-Identifier: MIT
#include "figures/figure_files.h"

#include <algorithm>
#include <stdexcept>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/version.h"
#include "render/svg.h"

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

PendingFigure render_figure(const std::string& stem, const render::Canvas& canvas,
                            const FigureSpec& spec, std::vector<render::PngText> text,
                            const std::string& caption, render::Renderer& renderer) {
  PendingFigure f{
      .stem = stem, .image = std::nullopt, .svg = {}, .text = std::move(text), .dpi = spec.dpi};
  if (!caption.empty()) f.text.emplace_back("Description", ascii(caption));
  const auto has = [&](const char* format) {
    return std::find(spec.formats.begin(), spec.formats.end(), format) != spec.formats.end();
  };
  if (has("png")) f.image = renderer.render(canvas);
  if (has("svg")) {
    const std::string title = f.text.empty() ? std::string() : f.text.front().second;
    f.svg =
        render::svg_document(canvas, [&](const render::Canvas& c) { return renderer.render(c); },
                             {.title = title, .description = caption, .dpi = spec.dpi});
  }
  return f;
}

std::vector<std::string> write_all(const std::filesystem::path& dir,
                                   std::vector<PendingFigure>& pending) {
  std::vector<std::string> names;
  for (PendingFigure& p : pending) {
    if (p.image) {
      render::PngOptions png;
      png.text = std::move(p.text);
      png.dpi = p.dpi;
      render::write_png(dir / (p.stem + ".png"), *p.image, png);
      names.push_back(p.stem + ".png");
    }
    if (!p.svg.empty()) {
      write_file_atomically(dir / (p.stem + ".svg"), p.svg);
      names.push_back(p.stem + ".svg");
    }
  }
  return names;
}

std::vector<render::PngText> common_text(const std::string& title) {
  return {{"Title", ascii(title)},
          {"Software", ascii(fmt::format("auvplan {} ({})", version(), git_commit()))}};
}

}  // namespace auvplan::figures::detail
