// SPDX-License-Identifier: MIT
#include "render/chart.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace auvplan::render {
namespace {

constexpr double kPad = 8.0;      // around the chart area
constexpr double kTickLen = 5.0;  // major tick, outward
constexpr double kMinorLen = 3.0;
constexpr double kTickGap = 3.0;  // tick to label

void check_sizes(const char* what, std::size_t a, std::size_t b) {
  if (a != b) throw std::invalid_argument(fmt::format("{}: x has {} values, y has {}", what, a, b));
}

bool usable(double v, AxisScale scale) {
  return std::isfinite(v) && (scale == AxisScale::kLinear || v > 0.0);
}

struct Range {
  double lo, hi;
};

Range axis_range(const AxisOptions& axis, const std::vector<double>& values, const char* name) {
  double lo = 1e300, hi = -1e300;
  for (double v : values) {
    if (!usable(v, axis.scale)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  const bool have_data = lo <= hi;
  if (axis.scale == AxisScale::kLog10) {
    if ((axis.min && !(*axis.min > 0.0)) || (axis.max && !(*axis.max > 0.0))) {
      throw std::invalid_argument(fmt::format("chart {} axis: log10 limits must be > 0", name));
    }
    if (!have_data && (!axis.min || !axis.max)) {
      throw std::invalid_argument(
          fmt::format("chart {} axis: log10 scale needs positive data or min and max", name));
    }
    double l = axis.min ? std::log10(*axis.min) : std::log10(lo);
    double h = axis.max ? std::log10(*axis.max) : std::log10(hi);
    const double span = h - l;
    if (!axis.min) l -= axis.padding * span;
    if (!axis.max) h += axis.padding * span;
    if (axis.nice) {
      if (!axis.min) l = std::floor(l + 1e-9);
      if (!axis.max) h = std::ceil(h - 1e-9);
    }
    if (h <= l) {
      if (!axis.max)
        h = l + 1.0;
      else
        l = h - 1.0;
    }
    return {std::pow(10.0, l), std::pow(10.0, h)};
  }
  double l = axis.min.value_or(have_data ? lo : 0.0);
  double h = axis.max.value_or(have_data ? hi : 1.0);
  if (l > h) std::swap(l, h);
  if (h == l) {
    const double pad = l == 0.0 ? 1.0 : std::abs(l) * 0.1;
    if (!axis.min) l -= pad;
    if (!axis.max) h += pad;
    if (h == l) h = l + 1.0;
  }
  const double span = h - l;
  if (!axis.min) l -= axis.padding * span;
  if (!axis.max) h += axis.padding * span;
  if (axis.nice) {
    const auto [nl, nh] = nice_bounds(l, h, axis.target_ticks);
    if (!axis.min) l = nl;
    if (!axis.max) h = nh;
  }
  return {l, h};
}

std::vector<Tick> make_ticks(const AxisOptions& axis, double lo, double hi, int target) {
  std::vector<Tick> ticks =
      axis.scale == AxisScale::kLog10 ? log_ticks(lo, hi, target) : linear_ticks(lo, hi, target);
  if (axis.step_format) {
    const double step = axis.scale == AxisScale::kLog10 ? 0.0 : linear_tick_step(lo, hi, target);
    for (Tick& t : ticks) {
      if (t.label.empty()) continue;
      const double s = step > 0.0 ? step : std::pow(10.0, std::floor(std::log10(t.value) + 1e-9));
      t.label = axis.step_format(t.value, s);
    }
  } else if (axis.format) {
    for (Tick& t : ticks) {
      if (!t.label.empty()) t.label = axis.format(t.value);
    }
  }
  return ticks;
}

// Runs of consecutive usable points, in pixels.
std::vector<std::vector<Vec2>> runs(const ChartLayout& l, const std::vector<double>& x,
                                    const std::vector<double>& y,
                                    std::vector<std::vector<std::size_t>>* indices = nullptr) {
  std::vector<std::vector<Vec2>> out(1);
  if (indices != nullptr) indices->assign(1, {});
  for (std::size_t i = 0; i < x.size(); ++i) {
    const bool ok = usable(x[i], l.x_scale) && usable(y[i], l.y_scale);
    if (!ok) {
      if (!out.back().empty()) {
        out.emplace_back();
        if (indices != nullptr) indices->emplace_back();
      }
      continue;
    }
    out.back().push_back(l.to_px(x[i], y[i]));
    if (indices != nullptr) indices->back().push_back(i);
  }
  if (out.back().empty()) {
    out.pop_back();
    if (indices != nullptr) indices->pop_back();
  }
  return out;
}

double snap(double v) { return std::floor(v) + 0.5; }

struct LegendEntry {
  std::string label;
  std::optional<LineStyle> line;
  std::optional<MarkerStyle> marker;
  std::optional<Color> swatch;
};

}  // namespace

double ChartLayout::x_to_px(double x) const {
  double t;
  if (x_scale == AxisScale::kLog10) {
    t = x > 0.0 ? (std::log10(x) - std::log10(x_min)) / (std::log10(x_max) - std::log10(x_min))
                : std::nan("");
  } else {
    t = (x - x_min) / (x_max - x_min);
  }
  if (x_reversed) t = 1.0 - t;
  return plot.left() + t * plot.width;
}

double ChartLayout::y_to_px(double y) const {
  double t;
  if (y_scale == AxisScale::kLog10) {
    t = y > 0.0 ? (std::log10(y) - std::log10(y_min)) / (std::log10(y_max) - std::log10(y_min))
                : std::nan("");
  } else {
    t = (y - y_min) / (y_max - y_min);
  }
  if (y_reversed) t = 1.0 - t;
  return plot.bottom() - t * plot.height;
}

Vec2 ChartLayout::to_px(double x, double y) const { return {x_to_px(x), y_to_px(y)}; }

Chart::Chart(ChartOptions options) : options_(std::move(options)) {
  for (const AxisOptions* a : {&options_.x, &options_.y}) {
    if (a->target_ticks < 2) {
      throw std::invalid_argument(
          fmt::format("chart axis target_ticks must be >= 2, got {}", a->target_ticks));
    }
  }
}

void Chart::add_line(LineSeries s) {
  check_sizes("line series", s.x.size(), s.y.size());
  if (!s.colors.empty() && s.colors.size() != s.x.size()) {
    throw std::invalid_argument("line series: colors must match the points");
  }
  lines_.push_back(std::move(s));
}

void Chart::add_band(BandSeries s) {
  check_sizes("band series", s.x.size(), s.lower.size());
  check_sizes("band series", s.x.size(), s.upper.size());
  bands_.push_back(std::move(s));
}

void Chart::add_scatter(ScatterSeries s) {
  check_sizes("scatter series", s.x.size(), s.y.size());
  scatters_.push_back(std::move(s));
}

void Chart::add_polygon(PolygonSeries s) {
  check_sizes("polygon series", s.x.size(), s.y.size());
  polygons_.push_back(std::move(s));
}

void Chart::add_raster(RasterSeries s) {
  if (!s.image || s.image->empty()) throw std::invalid_argument("raster series: empty image");
  rasters_.push_back(std::move(s));
}

void Chart::add_annotation(Annotation a) { annotations_.push_back(std::move(a)); }

ChartLayout Chart::layout(const Canvas& canvas, const Rect& area) const {
  const ChartOptions& o = options_;
  std::vector<double> xs, ys;
  for (const auto& s : lines_) {
    xs.insert(xs.end(), s.x.begin(), s.x.end());
    ys.insert(ys.end(), s.y.begin(), s.y.end());
  }
  for (const auto& s : bands_) {
    xs.insert(xs.end(), s.x.begin(), s.x.end());
    ys.insert(ys.end(), s.lower.begin(), s.lower.end());
    ys.insert(ys.end(), s.upper.begin(), s.upper.end());
  }
  for (const auto& s : scatters_) {
    xs.insert(xs.end(), s.x.begin(), s.x.end());
    ys.insert(ys.end(), s.y.begin(), s.y.end());
  }
  for (const auto& s : polygons_) {
    xs.insert(xs.end(), s.x.begin(), s.x.end());
    ys.insert(ys.end(), s.y.begin(), s.y.end());
  }
  for (const auto& r : rasters_) {
    xs.insert(xs.end(), {r.x_min, r.x_max});
    ys.insert(ys.end(), {r.y_min, r.y_max});
  }
  ChartLayout l;
  l.area = area;
  const Range xr = axis_range(o.x, xs, "x");
  const Range yr = axis_range(o.y, ys, "y");
  l.x_min = xr.lo;
  l.x_max = xr.hi;
  l.y_min = yr.lo;
  l.y_max = yr.hi;
  l.x_scale = o.x.scale;
  l.y_scale = o.y.scale;
  l.x_reversed = o.x.reversed;
  l.y_reversed = o.y.reversed;

  const TextMetrics tick_m = canvas.measure_text("0", o.tick_font_px);
  const double tick_h = tick_m.height();
  std::vector<Tick> yt = make_ticks(o.y, l.y_min, l.y_max, o.y.target_ticks);
  std::vector<Tick> xt = make_ticks(o.x, l.x_min, l.x_max, o.x.target_ticks);
  double ytick_w = 0.0;
  for (const Tick& t : yt)
    ytick_w = std::max(ytick_w, canvas.measure_text(t.label, o.tick_font_px).width);
  double xtick_half = 0.0;
  for (const Tick& t : xt)
    xtick_half = std::max(xtick_half, 0.5 * canvas.measure_text(t.label, o.tick_font_px).width);

  const double label_h = canvas.measure_text("Ag", o.label_font_px).height();
  const double title_h =
      o.title.empty() ? 0.0 : canvas.measure_text(o.title, o.title_font_px).height() + 8.0;
  double left = area.left() + kPad + (o.y.label.empty() ? 0.0 : label_h + 6.0) + ytick_w +
                kTickLen + kTickGap;
  double right = area.right() - kPad - std::max(0.0, xtick_half - 2.0);
  double top = area.top() + kPad + title_h + 0.5 * tick_h;
  double bottom = area.bottom() - kPad - (o.x.label.empty() ? 0.0 : label_h + 4.0) - tick_h -
                  kTickLen - kTickGap;
  if (o.color_bar) {
    right = area.right() - kPad - 14.0 -
            color_bar_width(canvas, *o.color_bar, o.tick_font_px, o.label_font_px);
  }
  left = std::round(left);
  right = std::round(right);
  top = std::round(top);
  bottom = std::round(bottom);
  if (right - left < 10.0 || bottom - top < 10.0) {
    throw std::invalid_argument(
        fmt::format("chart area {}x{} px is too small for its labels", area.width, area.height));
  }
  l.plot = {left, top, right - left, bottom - top};
  if (o.aspect > 0.0) {
    auto span = [](double a, double b, AxisScale s) {
      return s == AxisScale::kLog10 ? std::log10(b) - std::log10(a) : b - a;
    };
    const double ratio =
        o.aspect * span(l.y_min, l.y_max, l.y_scale) / span(l.x_min, l.x_max, l.x_scale);
    if (l.plot.height > l.plot.width * ratio) {
      const double h = std::round(l.plot.width * ratio);
      l.plot.y += std::round(0.5 * (l.plot.height - h));
      l.plot.height = h;
    } else {
      const double w = std::round(l.plot.height / ratio);
      l.plot.x += std::round(0.5 * (l.plot.width - w));
      l.plot.width = w;
    }
  }

  // Tick labels: fewer (still nice) ticks for linear axes until the labels fit, then thinning
  // at a regular stride as a guarantee.
  auto fit_ticks = [&](const AxisOptions& axis, double lo, double hi, bool horizontal,
                       std::vector<Tick>& ticks, std::vector<Rect>& boxes) {
    auto extents_of = [&](const std::vector<Tick>& tk, std::vector<std::size_t>& labelled,
                          std::vector<std::pair<double, double>>& ext) {
      labelled.clear();
      ext.clear();
      for (std::size_t i = 0; i < tk.size(); ++i) {
        if (tk[i].label.empty()) continue;
        const double p = horizontal ? l.x_to_px(tk[i].value) : l.y_to_px(tk[i].value);
        const double half = horizontal
                                ? 0.5 * canvas.measure_text(tk[i].label, o.tick_font_px).width
                                : 0.5 * tick_h;
        labelled.push_back(i);
        ext.emplace_back(p - half, p + half);
      }
      if (!ext.empty() && ext.front().first > ext.back().first) {
        std::reverse(ext.begin(), ext.end());
        std::reverse(labelled.begin(), labelled.end());
      }
    };
    const double gap = horizontal ? 10.0 : 4.0;
    std::vector<std::size_t> labelled;
    std::vector<std::pair<double, double>> ext;
    if (axis.scale == AxisScale::kLinear) {
      for (int target = axis.target_ticks; target >= 2; --target) {
        std::vector<Tick> candidate = make_ticks(axis, lo, hi, target);
        extents_of(candidate, labelled, ext);
        ticks = std::move(candidate);
        if (thin_labels(ext, gap).size() == ext.size()) break;
      }
    }
    extents_of(ticks, labelled, ext);
    const std::vector<std::size_t> keep = thin_labels(ext, gap);
    std::vector<bool> kept(ticks.size(), false);
    for (std::size_t k : keep) kept[labelled[k]] = true;
    boxes.clear();
    for (std::size_t i = 0; i < ticks.size(); ++i) {
      if (ticks[i].label.empty()) continue;
      if (!kept[i]) {
        ticks[i].label.clear();
        continue;
      }
      TextStyle st{.size_px = o.tick_font_px};
      Vec2 anchor;
      if (horizontal) {
        st.halign = HAlign::kCenter;
        st.valign = VAlign::kTop;
        anchor = {l.x_to_px(ticks[i].value), l.plot.bottom() + kTickLen + kTickGap};
      } else {
        st.halign = HAlign::kRight;
        st.valign = VAlign::kMiddle;
        anchor = {l.plot.left() - kTickLen - kTickGap, l.y_to_px(ticks[i].value)};
      }
      boxes.push_back(canvas.text_bounds(anchor, ticks[i].label, st));
    }
  };
  fit_ticks(o.x, l.x_min, l.x_max, true, xt, l.x_label_boxes);
  fit_ticks(o.y, l.y_min, l.y_max, false, yt, l.y_label_boxes);
  l.x_ticks = std::move(xt);
  l.y_ticks = std::move(yt);
  if (o.color_bar) {
    l.color_bar_box =
        Rect{l.plot.right() + 14.0, l.plot.top(), o.color_bar->width_px, l.plot.height};
  }
  return l;
}

ChartLayout Chart::draw(Canvas& canvas, const Rect& area) const {
  const ChartOptions& o = options_;
  ChartLayout l = layout(canvas, area);
  const Rect& p = l.plot;
  canvas.fill_rect(p, o.plot_background);

  canvas.push_clip(p);
  for (const RasterSeries& r : rasters_) {
    const Vec2 a = l.to_px(r.x_min, r.y_max), b = l.to_px(r.x_max, r.y_min);
    canvas.image({std::min(a.x, b.x), std::min(a.y, b.y), std::abs(b.x - a.x), std::abs(b.y - a.y)},
                 r.image, r.filter);
  }
  const LineStyle grid{.color = o.grid_color, .width_px = 1.0};
  if (o.x.grid) {
    for (const Tick& t : l.x_ticks) {
      if (!t.major) continue;
      const double x = snap(l.x_to_px(t.value));
      canvas.line({x, p.top()}, {x, p.bottom()}, grid);
    }
  }
  if (o.y.grid) {
    for (const Tick& t : l.y_ticks) {
      if (!t.major) continue;
      const double y = snap(l.y_to_px(t.value));
      canvas.line({p.left(), y}, {p.right(), y}, grid);
    }
  }
  for (const PolygonSeries& s : polygons_) {
    for (const auto& run : runs(l, s.x, s.y)) canvas.fill_polygon(run, s.color);
  }
  for (const BandSeries& s : bands_) {
    std::vector<std::vector<std::size_t>> idx;
    std::vector<double> mid(s.x.size());
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const bool ok = usable(s.lower[i], l.y_scale) && usable(s.upper[i], l.y_scale);
      mid[i] = ok ? s.lower[i] : std::nan("");
    }
    runs(l, s.x, mid, &idx);
    for (const auto& run : idx) {
      if (run.size() < 2) continue;
      std::vector<Vec2> poly;
      poly.reserve(2 * run.size());
      for (std::size_t i : run) poly.push_back(l.to_px(s.x[i], s.upper[i]));
      for (auto it = run.rbegin(); it != run.rend(); ++it)
        poly.push_back(l.to_px(s.x[*it], s.lower[*it]));
      canvas.fill_polygon(poly, s.color);
    }
  }
  for (const LineSeries& s : lines_) {
    std::vector<std::vector<std::size_t>> idx;
    const auto rs = runs(l, s.x, s.y, &idx);
    for (std::size_t r = 0; r < rs.size(); ++r) {
      std::vector<Color> cols;
      for (std::size_t i : idx[r]) {
        if (!s.colors.empty()) cols.push_back(s.colors[i]);
      }
      canvas.polyline(rs[r], s.style, cols);
      if (s.markers) canvas.markers(rs[r], *s.markers);
    }
  }
  for (const ScatterSeries& s : scatters_) {
    for (const auto& run : runs(l, s.x, s.y)) canvas.markers(run, s.style);
  }
  for (const Annotation& a : annotations_) {
    const Vec2 at = l.to_px(a.x, a.y);
    canvas.text({at.x + a.offset_px.x, at.y + a.offset_px.y}, a.text, a.style);
  }
  canvas.pop_clip();

  // Frame, ticks, labels.
  const LineStyle axis{.color = o.axis_color, .width_px = 1.0};
  canvas.stroke_rect({p.x - 0.5, p.y - 0.5, p.width + 1.0, p.height + 1.0}, axis);
  for (const Tick& t : l.x_ticks) {
    const double x = snap(l.x_to_px(t.value));
    if (x < p.left() - 1 || x > p.right() + 1) continue;
    canvas.line({x, p.bottom()}, {x, p.bottom() + (t.major ? kTickLen : kMinorLen)}, axis);
  }
  for (const Tick& t : l.y_ticks) {
    const double y = snap(l.y_to_px(t.value));
    if (y < p.top() - 1 || y > p.bottom() + 1) continue;
    canvas.line({p.left() - (t.major ? kTickLen : kMinorLen), y}, {p.left(), y}, axis);
  }
  for (const Tick& t : l.x_ticks) {
    if (t.label.empty()) continue;
    canvas.text({l.x_to_px(t.value), p.bottom() + kTickLen + kTickGap}, t.label,
                {.size_px = o.tick_font_px,
                 .color = o.text_color,
                 .halign = HAlign::kCenter,
                 .valign = VAlign::kTop});
  }
  for (const Tick& t : l.y_ticks) {
    if (t.label.empty()) continue;
    canvas.text({p.left() - kTickLen - kTickGap, l.y_to_px(t.value)}, t.label,
                {.size_px = o.tick_font_px,
                 .color = o.text_color,
                 .halign = HAlign::kRight,
                 .valign = VAlign::kMiddle});
  }
  const double tick_h = canvas.measure_text("0", o.tick_font_px).height();
  if (!o.x.label.empty()) {
    const TextStyle st{.size_px = o.label_font_px,
                       .color = o.text_color,
                       .halign = HAlign::kCenter,
                       .valign = VAlign::kTop};
    const Vec2 at{p.center().x, p.bottom() + kTickLen + kTickGap + tick_h + 4.0};
    canvas.text(at, o.x.label, st);
    l.text_boxes.push_back(canvas.text_bounds(at, o.x.label, st));
  }
  if (!o.y.label.empty()) {
    double ytick_w = 0.0;
    for (const Rect& b : l.y_label_boxes) ytick_w = std::max(ytick_w, b.width);
    // A label longer than the plot is tall would reach past it (into a legend or title above):
    // it gets a smaller font instead, down to 60 %, then the short label when there is one.
    constexpr double kMinFit = 0.6;
    std::string label = o.y.label;
    double natural = canvas.measure_text(label, o.label_font_px).width;
    if (kMinFit * natural > p.height && !o.y.short_label.empty()) {
      label = o.y.short_label;
      natural = canvas.measure_text(label, o.label_font_px).width;
    }
    const double fit = natural > p.height ? std::max(kMinFit, p.height / natural) : 1.0;
    const TextStyle st{.size_px = o.label_font_px * fit,
                       .color = o.text_color,
                       .halign = HAlign::kCenter,
                       .valign = VAlign::kBottom,
                       .rotation_deg = 90.0};
    const Vec2 at{p.left() - kTickLen - kTickGap - ytick_w - 6.0, p.center().y};
    canvas.text(at, label, st);
    l.text_boxes.push_back(canvas.text_bounds(at, label, st));
  }
  if (!o.title.empty()) {
    const TextStyle st{.size_px = o.title_font_px,
                       .color = o.text_color,
                       .halign = HAlign::kCenter,
                       .valign = VAlign::kBottom};
    const Vec2 at{p.center().x, p.top() - 0.5 * tick_h - 6.0};
    canvas.text(at, o.title, st);
    l.text_boxes.push_back(canvas.text_bounds(at, o.title, st));
  }

  // Legend: one entry per label; a line and a band with the same label share an entry.
  std::vector<LegendEntry> entries;
  auto entry = [&](const std::string& label) -> LegendEntry& {
    for (LegendEntry& e : entries) {
      if (e.label == label) return e;
    }
    entries.push_back({label, {}, {}, {}});
    return entries.back();
  };
  for (const auto& s : polygons_)
    if (!s.label.empty()) entry(s.label).swatch = s.color;
  for (const auto& s : bands_)
    if (!s.label.empty()) entry(s.label).swatch = s.color;
  for (const auto& s : lines_) {
    if (s.label.empty()) continue;
    LegendEntry& e = entry(s.label);
    e.line = s.style;
    e.line->dash = s.style.dash;
    if (!s.colors.empty()) e.line->color = s.colors[s.colors.size() / 2];
    e.marker = s.markers;
  }
  for (const auto& s : scatters_)
    if (!s.label.empty()) entry(s.label).marker = s.style;
  if (!entries.empty() && o.legend != LegendPlacement::kNone) {
    const double fs = o.legend_font_px;
    const double row_h = std::round(fs * 1.5);
    const double sw = 26.0, pad = 7.0;
    double text_w = 0.0;
    for (const LegendEntry& e : entries)
      text_w = std::max(text_w, canvas.measure_text(e.label, fs).width);
    const double w = std::ceil(pad + sw + 6.0 + text_w + pad);
    const double h =
        std::ceil(2 * pad + row_h * static_cast<double>(entries.size()) - (row_h - fs * 1.2));
    const double inset = 8.0;
    const Rect candidates[] = {
        {p.right() - inset - w, p.top() + inset, w, h},
        {p.left() + inset, p.top() + inset, w, h},
        {p.left() + inset, p.bottom() - inset - h, w, h},
        {p.right() - inset - w, p.bottom() - inset - h, w, h},
        {p.center().x - 0.5 * w, p.top() + inset, w, h},
        {p.center().x - 0.5 * w, p.bottom() - inset - h, w, h},
        {p.right() - inset - w, p.center().y - 0.5 * h, w, h},
        {p.left() + inset, p.center().y - 0.5 * h, w, h},
    };
    Rect box = candidates[0];
    switch (o.legend) {
      case LegendPlacement::kUpperLeft:
        box = candidates[1];
        break;
      case LegendPlacement::kLowerLeft:
        box = candidates[2];
        break;
      case LegendPlacement::kLowerRight:
        box = candidates[3];
        break;
      case LegendPlacement::kUpperRight:
        box = candidates[0];
        break;
      default: {
        // Score each candidate by the data it would hide: line, marker and outline samples
        // (points plus every ~3 px along segments) count 10 each, and a grid of points inside the
        // candidate counts 1 per point lying inside a filled polygon or band. The first
        // candidate with the lowest score wins.
        std::vector<Vec2> samples;
        auto sample_run = [&](const std::vector<Vec2>& run) {
          for (std::size_t i = 0; i < run.size(); ++i) {
            samples.push_back(run[i]);
            if (i + 1 == run.size()) break;
            const double dx = run[i + 1].x - run[i].x, dy = run[i + 1].y - run[i].y;
            const int n = std::min(200, static_cast<int>(std::hypot(dx, dy) / 3.0));
            for (int k = 1; k < n; ++k) {
              samples.push_back({run[i].x + dx * k / n, run[i].y + dy * k / n});
            }
          }
        };
        std::vector<std::vector<Vec2>> fills;
        for (const auto& s : lines_)
          for (const auto& r : runs(l, s.x, s.y)) sample_run(r);
        for (const auto& s : scatters_)
          for (const auto& r : runs(l, s.x, s.y)) sample_run(r);
        for (const auto& s : polygons_) {
          for (const auto& r : runs(l, s.x, s.y)) fills.push_back(r);
        }
        for (const auto& s : bands_) {
          std::vector<Vec2> poly;
          for (std::size_t i = 0; i < s.x.size(); ++i) {
            const Vec2 q = l.to_px(s.x[i], s.upper[i]);
            if (std::isfinite(q.x) && std::isfinite(q.y)) poly.push_back(q);
          }
          for (std::size_t i = s.x.size(); i-- > 0;) {
            const Vec2 q = l.to_px(s.x[i], s.lower[i]);
            if (std::isfinite(q.x) && std::isfinite(q.y)) poly.push_back(q);
          }
          if (poly.size() >= 3) fills.push_back(std::move(poly));
        }
        auto inside = [](const std::vector<Vec2>& poly, Vec2 q) {  // even-odd rule
          bool in = false;
          for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
            if ((poly[i].y > q.y) != (poly[j].y > q.y) &&
                q.x < poly[j].x +
                          (poly[i].x - poly[j].x) * (q.y - poly[j].y) / (poly[i].y - poly[j].y)) {
              in = !in;
            }
          }
          return in;
        };
        std::size_t best = 0;
        double best_score = 1e300;
        for (std::size_t c = 0; c < std::size(candidates); ++c) {
          const Rect grown = candidates[c].inset(-3.0);
          double score = 0.0;
          for (const Vec2& s : samples) score += grown.contains(s) ? 10.0 : 0.0;
          for (double gy = grown.top(); gy <= grown.bottom(); gy += 6.0) {
            for (double gx = grown.left(); gx <= grown.right(); gx += 6.0) {
              for (const auto& f : fills) {
                if (inside(f, {gx, gy})) {
                  score += 1.0;
                  break;
                }
              }
            }
          }
          if (score < best_score) {
            best_score = score;
            best = c;
          }
        }
        box = candidates[best];
      }
    }
    box.x = std::round(box.x);
    box.y = std::round(box.y);
    canvas.fill_rect(box, Color{1.0f, 1.0f, 1.0f, 0.88f});
    canvas.stroke_rect({box.x + 0.5, box.y + 0.5, box.width - 1.0, box.height - 1.0},
                       {.color = Color::hex(0xBBBBBB), .width_px = 1.0});
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const LegendEntry& e = entries[i];
      const double cy = box.y + pad + 0.6 * fs + row_h * static_cast<double>(i);
      const double x0 = box.x + pad, x1 = x0 + sw;
      if (e.swatch)
        canvas.fill_rect({x0, std::round(cy - 0.45 * fs), sw, std::round(0.9 * fs)}, *e.swatch);
      if (e.line) canvas.line({x0, cy}, {x1, cy}, *e.line);
      if (e.marker) canvas.marker({0.5 * (x0 + x1), cy}, *e.marker);
      canvas.text({x1 + 6.0, cy}, e.label,
                  {.size_px = fs, .color = o.text_color, .valign = VAlign::kMiddle});
    }
    l.legend_box = box;
  }

  if (o.color_bar) {
    const std::vector<Rect> boxes = draw_color_bar(canvas, *l.color_bar_box, *o.color_bar,
                                                   o.tick_font_px, o.label_font_px, o.text_color);
    l.text_boxes.insert(l.text_boxes.end(), boxes.begin(), boxes.end());
  }
  return l;
}

namespace {

// Colour-bar ticks that fit the bar's height, and their label width.
std::vector<Tick> color_bar_ticks(const ColorBarOptions& o, double bar_height, double tick_h) {
  const double lo = std::min(o.min, o.max), hi = std::max(o.min, o.max);
  if (!(hi > lo)) return {};
  std::vector<Tick> ticks;
  for (int target = o.target_ticks; target >= 2; --target) {
    ticks = linear_ticks(lo, hi, target);
    if (ticks.size() < 2) break;
    const double spacing = bar_height * (ticks[1].value - ticks[0].value) / (hi - lo);
    if (spacing >= tick_h + 4.0 || bar_height <= 0.0) break;
  }
  if (o.format) {
    for (Tick& t : ticks) t.label = o.format(t.value);
  }
  return ticks;
}

}  // namespace

double color_bar_width(const Canvas& canvas, const ColorBarOptions& o, double tick_font_px,
                       double label_font_px) {
  double label_w = 0.0;
  for (const Tick& t : color_bar_ticks(o, 0.0, 0.0)) {
    label_w = std::max(label_w, canvas.measure_text(t.label, tick_font_px).width);
  }
  const double title =
      o.label.empty() ? 0.0 : canvas.measure_text("Ag", label_font_px).height() + 6.0;
  return o.width_px + kTickLen + kTickGap + label_w + title;
}

std::vector<Rect> draw_color_bar(Canvas& canvas, const Rect& bar, const ColorBarOptions& o,
                                 double tick_font_px, double label_font_px, Color text_color) {
  const Colormap& map = Colormap::named(o.colormap);
  const int n = std::max(2, static_cast<int>(std::lround(bar.height)));
  auto img = std::make_shared<Image>(1, n);
  const double lo = std::min(o.min, o.max), hi = std::max(o.min, o.max);
  auto frac_of = [&](double v) {  // 0 at the top of the bar, 1 at the bottom
    const double t = hi > lo ? (v - lo) / (hi - lo) : 0.5;
    return o.min_at_top ? t : 1.0 - t;
  };
  for (int r = 0; r < n; ++r) {
    const double f = (r + 0.5) / n;
    const double v = o.min_at_top ? lo + f * (hi - lo) : hi - f * (hi - lo);
    img->set(0, r,
             o.color_of ? o.color_of(v)
             : o.hinge  ? map.map_hinged(v, lo, *o.hinge, hi)
                        : map.map(v, lo, hi));
  }
  canvas.image(bar, img, ImageFilter::kNearest);
  const LineStyle axis{.color = Color::hex(0x444444), .width_px = 1.0};
  canvas.stroke_rect({bar.x - 0.5, bar.y - 0.5, bar.width + 1.0, bar.height + 1.0}, axis);
  const double tick_h = canvas.measure_text("0", tick_font_px).height();
  std::vector<Rect> boxes;
  double label_w = 0.0;
  for (const Tick& t : color_bar_ticks(o, bar.height, tick_h)) {
    const double y = snap(bar.top() + frac_of(t.value) * bar.height);
    canvas.line({bar.right(), y}, {bar.right() + kTickLen, y}, axis);
    const TextStyle st{.size_px = tick_font_px, .color = text_color, .valign = VAlign::kMiddle};
    const Vec2 at{bar.right() + kTickLen + kTickGap, y};
    canvas.text(at, t.label, st);
    const Rect b = canvas.text_bounds(at, t.label, st);
    label_w = std::max(label_w, b.width);
    boxes.push_back(b);
  }
  if (!o.label.empty()) {
    const TextStyle st{.size_px = label_font_px,
                       .color = text_color,
                       .halign = HAlign::kCenter,
                       .valign = VAlign::kTop,
                       .rotation_deg = 90.0};
    const Vec2 at{bar.right() + kTickLen + kTickGap + label_w + 6.0, bar.center().y};
    canvas.text(at, o.label, st);
    boxes.push_back(canvas.text_bounds(at, o.label, st));
  }
  return boxes;
}

Rect draw_scale_bar(Canvas& canvas, Vec2 origin, double px_per_unit, const std::string& unit,
                    double max_length_px, double font_px) {
  if (!(px_per_unit > 0.0) || !(max_length_px > 0.0)) {
    throw std::invalid_argument("scale bar: px_per_unit and max_length_px must be > 0");
  }
  // Largest 1-2-5 length that fits.
  double length = nice_step(max_length_px / px_per_unit);
  while (length * px_per_unit > max_length_px) {
    const double mant = length / std::pow(10.0, std::floor(std::log10(length) + 1e-12));
    length *= mant > 4.5 ? 0.4 : 0.5;  // 5 → 2, 2 → 1 and 1 → 0.5: the 1-2-5 steps down
  }
  const double len_px = length * px_per_unit;
  const std::string label = format_number(length, length) + " " + unit;
  const TextMetrics m = canvas.measure_text(label, font_px);
  const double h = m.height() + 10.0;
  const Rect box{origin.x - 6.0, origin.y - h - 2.0, std::max(len_px, m.width) + 12.0, h + 8.0};
  canvas.fill_rect(box, Color{1.0f, 1.0f, 1.0f, 0.75f});
  const LineStyle bar{.color = colors::kBlack, .width_px = 2.0};
  const double y = origin.y;
  canvas.line({origin.x, y}, {origin.x + len_px, y}, bar);
  canvas.line({origin.x, y + 1.0}, {origin.x, y - 6.0}, {.color = colors::kBlack, .width_px = 1.5});
  canvas.line({origin.x + len_px, y + 1.0}, {origin.x + len_px, y - 6.0},
              {.color = colors::kBlack, .width_px = 1.5});
  canvas.text({origin.x + 0.5 * len_px, y - 8.0}, label,
              {.size_px = font_px,
               .color = colors::kBlack,
               .halign = HAlign::kCenter,
               .valign = VAlign::kBottom});
  return box;
}

}  // namespace auvplan::render
