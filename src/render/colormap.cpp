// SPDX-License-Identifier: MIT
#include "render/colormap.h"

#include <array>
#include <charconv>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/csv.h"
#include "render/color_space.h"
#include "render/resources.h"

namespace auvplan::render {
namespace {

constexpr std::array<std::string_view, 10> kEmbedded = {
    "deep",    "topo",   "viridis", "cividis",   "batlow",
    "thermal", "haline", "ice",     "okabe_ito", "tab10"};

bool is_categorical(std::string_view id) { return id == "okabe_ito" || id == "tab10"; }

// Blue (59, 76, 192) – light grey (221, 221, 221) – red (180, 4, 38): the end and middle colours
// of Moreland's "cool to warm" map, joined by straight lines in CIELAB (not his Msh path).
std::vector<Color> build_diverging() {
  const std::array<std::array<double, 3>, 3> anchors = {to_lab(Color::rgb8(59, 76, 192)),
                                                        to_lab(Color::rgb8(221, 221, 221)),
                                                        to_lab(Color::rgb8(180, 4, 38))};
  std::vector<Color> out;
  constexpr int kN = 256;
  for (int i = 0; i < kN; ++i) {
    const double t = static_cast<double>(i) / (kN - 1) * 2.0;
    const int seg = t < 1.0 ? 0 : 1;
    const double u = t - seg;
    std::array<double, 3> lab{};
    for (int k = 0; k < 3; ++k)
      lab[k] = anchors[seg][k] + u * (anchors[seg + 1][k] - anchors[seg][k]);
    out.push_back(from_lab(lab));
  }
  return out;
}

// W. F. Haxby's palette as GMT 6.4 ships it (share/cpt/gmt/haxby.cpt, LGPL-3+): a continuous table
// of 31 equal intervals whose 32 node colours (0–255 sRGB) are these, from deep (dark blue) to
// high (near white); evenly spaced control points reproduce the table exactly.
std::vector<Color> build_haxby() {
  static constexpr unsigned char kSlices[32][3] = {
      {10, 0, 121},    {40, 0, 150},    {20, 5, 175},    {0, 10, 200},    {0, 25, 212},
      {0, 40, 224},    {26, 102, 240},  {13, 129, 248},  {25, 175, 255},  {50, 190, 255},
      {68, 202, 255},  {97, 225, 240},  {106, 235, 225}, {124, 235, 200}, {138, 236, 174},
      {172, 245, 168}, {205, 255, 162}, {223, 245, 141}, {240, 236, 121}, {247, 215, 104},
      {255, 189, 87},  {255, 160, 69},  {244, 117, 75},  {238, 80, 78},   {255, 90, 90},
      {255, 124, 124}, {255, 158, 158}, {245, 179, 174}, {255, 196, 196}, {255, 215, 215},
      {255, 235, 235}, {255, 254, 253}};
  std::vector<Color> out;
  for (const auto& c : kSlices) out.push_back(Color::rgb8(c[0], c[1], c[2]));
  return out;
}

// A linear grey ramp in sRGB. The ends stop short of black and white (0.12 and 0.95) so black
// marks, dark contour lines and white casings stay visible on either end of a depth map.
std::vector<Color> build_gray() {
  std::vector<Color> out;
  constexpr int kN = 64;
  for (int i = 0; i < kN; ++i) {
    const auto v = static_cast<float>(0.12 + (0.95 - 0.12) * i / (kN - 1));
    out.push_back({v, v, v, 1.0f});
  }
  return out;
}

Colormap load_base(std::string_view id) {
  if (id == "diverging") return Colormap("diverging", build_diverging());
  if (id == "haxby") return Colormap("haxby", build_haxby());
  if (id == "gray") return Colormap("gray", build_gray());
  for (std::string_view known : kEmbedded) {
    if (known == id) {
      const std::string path = fmt::format("data/colormaps/{}.csv", id);
      const std::string_view text = detail::embedded_resource(path);
      if (text.empty()) throw std::logic_error("colormap " + path + " is not embedded");
      return Colormap(
          std::string(id), parse_colormap_csv(text, path),
          is_categorical(id) ? Colormap::Kind::kCategorical : Colormap::Kind::kContinuous);
    }
  }
  std::string known_list;
  for (const std::string& n : Colormap::names()) known_list += (known_list.empty() ? "" : ", ") + n;
  throw std::invalid_argument(
      fmt::format("unknown colormap '{}' (expected one of: {}; '_r' reverses)", id, known_list));
}

}  // namespace

Colormap::Colormap(std::string name, std::vector<Color> entries, Kind kind)
    : name_(std::move(name)), entries_(std::move(entries)), kind_(kind) {
  const std::size_t min_entries = kind == Kind::kContinuous ? 2 : 1;
  if (entries_.size() < min_entries) {
    throw std::invalid_argument(fmt::format("colormap '{}' needs at least {} entries, got {}",
                                            name_, min_entries, entries_.size()));
  }
}

const Colormap& Colormap::named(std::string_view id) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<Colormap>, std::less<>> cache;
  std::lock_guard lock(mutex);
  if (auto it = cache.find(id); it != cache.end()) return *it->second;
  std::unique_ptr<Colormap> map;
  if (id.size() > 2 && id.substr(id.size() - 2) == "_r") {
    map = std::make_unique<Colormap>(load_base(id.substr(0, id.size() - 2)).reversed());
  } else {
    map = std::make_unique<Colormap>(load_base(id));
  }
  const Colormap& ref = *map;
  cache.emplace(std::string(id), std::move(map));
  return ref;
}

std::vector<std::string> Colormap::names() {
  std::vector<std::string> out(kEmbedded.begin(), kEmbedded.end());
  out.emplace_back("diverging");
  out.emplace_back("haxby");
  out.emplace_back("gray");
  return out;
}

Color Colormap::at(double t) const {
  if (!(t > 0.0)) return entries_.front();  // also NaN
  if (t >= 1.0) return entries_.back();
  if (kind_ == Kind::kCategorical) {
    return entries_[std::min(entries_.size() - 1,
                             static_cast<std::size_t>(t * static_cast<double>(entries_.size())))];
  }
  const double pos = t * static_cast<double>(entries_.size() - 1);
  const auto i = static_cast<std::size_t>(pos);
  const float u = static_cast<float>(pos - static_cast<double>(i));
  const Color& a = entries_[i];
  const Color& b = entries_[std::min(i + 1, entries_.size() - 1)];
  return {a.r + u * (b.r - a.r), a.g + u * (b.g - a.g), a.b + u * (b.b - a.b),
          a.a + u * (b.a - a.a)};
}

Color Colormap::map(double value, double lo, double hi) const {
  if (lo == hi) return at(0.5);
  return at((value - lo) / (hi - lo));
}

Color Colormap::map_hinged(double value, double lo, double hinge, double hi) const {
  // Row index N/2 − 1 is the top of the low side, N/2 the bottom of the high side.
  const double half = 0.5 * static_cast<double>(entries_.size() - 1);
  const double n1 = static_cast<double>(entries_.size() - 1);
  const double low_top = (std::floor(half)) / n1;
  const double high_bottom = (std::floor(half) + 1.0) / n1;
  if (value < hinge) {
    const double u = hinge > lo ? std::clamp((value - lo) / (hinge - lo), 0.0, 1.0) : 1.0;
    return at(u * low_top);
  }
  const double u = hi > hinge ? std::clamp((value - hinge) / (hi - hinge), 0.0, 1.0) : 0.0;
  return at(high_bottom + u * (1.0 - high_bottom));
}

Colormap Colormap::reversed() const {
  return Colormap(name_ + "_r", std::vector<Color>(entries_.rbegin(), entries_.rend()), kind_);
}

std::vector<Color> parse_colormap_csv(std::string_view text, std::string_view label) {
  std::vector<csv::Record> records;
  try {
    records = csv::parse(text);
  } catch (const csv::ParseError& e) {
    throw std::invalid_argument(fmt::format("{}:{}: {}", label, e.line(), e.what()));
  }
  std::vector<Color> out;
  for (const csv::Record& r : records) {
    const std::string line = fmt::format("{}", fmt::join(r.fields, ","));
    if (&r == &records.front()) {
      if (line != "r,g,b") {
        throw std::invalid_argument(
            fmt::format("{}:{}: expected header 'r,g,b', got '{}'", label, r.line, line));
      }
      continue;
    }
    std::array<float, 3> v{};
    for (std::size_t k = 0; k < 3; ++k) {
      double d = 0;
      const std::string* field = k < r.fields.size() ? &r.fields[k] : nullptr;
      const bool ok = field != nullptr && r.fields.size() == 3 && [&] {
        const auto [ptr, ec] = std::from_chars(field->data(), field->data() + field->size(), d);
        return ec == std::errc() && ptr == field->data() + field->size() && d >= 0.0 && d <= 1.0;
      }();
      if (!ok) {
        throw std::invalid_argument(
            fmt::format("{}:{}: expected three numbers in [0, 1], got '{}'", label, r.line, line));
      }
      v[k] = static_cast<float>(d);
    }
    out.push_back({v[0], v[1], v[2], 1.0f});
  }
  return out;
}

}  // namespace auvplan::render
