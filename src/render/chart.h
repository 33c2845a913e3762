// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/canvas.h"
#include "render/colormap.h"
#include "render/ticks.h"

namespace auvplan::render {

/// One axis of a chart.
struct AxisOptions {
  std::string label{};  ///< axis title with units, e.g. "Depth (m)"
  /// Said instead of `label` along a y axis too short for it even at 60 % size (small renders);
  /// empty = `label`, shrunk.
  std::string short_label{};
  AxisScale scale = AxisScale::kLinear;
  std::optional<double> min{};  ///< data range; unset = from the data
  std::optional<double> max{};
  bool nice = true;       ///< widen an automatic linear range to whole ticks
  double padding = 0.0;   ///< automatic ranges grow by this fraction on each side
  bool reversed = false;  ///< values grow right-to-left / top-to-bottom (depth)
  int target_ticks = 6;   ///< about this many labelled ticks, >= 2
  std::function<std::string(double)> format{};  ///< tick label text; null = automatic
  /// Tick label text from the value and the tick step, so labels get the decimals that step
  /// needs ("16.5°N" at 0.5° steps, "16°N" at 1°). When labels do not fit, the chart asks for
  /// fewer, coarser ticks, and each set is labelled with its own step; on log axes the step is
  /// the tick's own decade, 10^floor(log10 v). Takes precedence over `format`; null = `format`
  /// or automatic.
  std::function<std::string(double value, double step)> step_format{};
  bool grid = true;  ///< light grid lines at major ticks
};

/// Where the legend goes; kAuto picks the corner inside the plot that covers the least data.
enum class LegendPlacement { kAuto, kUpperRight, kUpperLeft, kLowerLeft, kLowerRight, kNone };

/// A polyline series in data coordinates. Non-finite points (and non-positive ones on log axes)
/// break the line.
struct LineSeries {
  std::string label{};  ///< legend text; empty = not in the legend
  std::vector<double> x{};
  std::vector<double> y{};
  LineStyle style{};
  std::vector<Color> colors{};           ///< per point (e.g. path coloured by depth); empty = style
  std::optional<MarkerStyle> markers{};  ///< markers at the points
};

/// A shaded band between two curves over the same x (e.g. the interquartile range).
struct BandSeries {
  std::string label{};
  std::vector<double> x{};
  std::vector<double> lower{};
  std::vector<double> upper{};
  Color color = Color::hex(0x0072B2, 0.25f);
};

/// Markers at data points.
struct ScatterSeries {
  std::string label{};
  std::vector<double> x{};
  std::vector<double> y{};
  MarkerStyle style{};
};

/// A filled polygon in data coordinates (e.g. the seabed under a depth profile).
struct PolygonSeries {
  std::string label{};
  std::vector<double> x{};
  std::vector<double> y{};
  Color color = Color::hex(0xBBBBBB);
};

/// A raster stretched over a data rectangle (e.g. a pre-coloured plan-view depth map; row 0 of
/// the image is at y_max, the top).
struct RasterSeries {
  std::shared_ptr<const Image> image{};
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;
  ImageFilter filter = ImageFilter::kLinear;
};

/// Text at a data point.
struct Annotation {
  double x = 0.0, y = 0.0;
  std::string text{};
  TextStyle style{};
  Vec2 offset_px{};
};

/// A vertical colour bar: gradient, ticks, tick labels and a label (e.g. "Depth (m)").
struct ColorBarOptions {
  std::string colormap = "deep";  ///< Colormap::named id
  double min = 0.0;               ///< value at the bottom (or top if min_at_top)
  double max = 1.0;
  std::optional<double> hinge{};  ///< for hinged maps (topo): Colormap::map_hinged
  bool min_at_top = false;        ///< true for depth: shallow at the top, deep at the bottom
  std::string label{};
  int target_ticks = 6;
  std::function<std::string(double)> format{};
  double width_px = 14.0;
  /// The colour of a value, instead of the colormap (e.g. one scale for land and another for the
  /// sea); null = the colormap.
  std::function<Color(double)> color_of{};
};

/// Look of a chart and its text.
struct ChartOptions {
  std::string title{};
  AxisOptions x{};
  AxisOptions y{};
  double tick_font_px = 13.0;
  double label_font_px = 15.0;
  double title_font_px = 17.0;
  double legend_font_px = 13.0;
  LegendPlacement legend = LegendPlacement::kAuto;
  std::optional<ColorBarOptions> color_bar{};  ///< drawn right of the plot
  /// > 0: the plot rectangle is shrunk so one data unit of y is `aspect` times as long on screen
  /// as one unit of x (plan views: 1 / cos(latitude)); 0 = fill the area.
  double aspect = 0.0;
  Color text_color = Color::hex(0x222222);
  Color axis_color = Color::hex(0x444444);
  Color grid_color = Color::hex(0xE4E4E4);
  Color plot_background = colors::kWhite;
};

/// Where a chart put things: the plot rectangle, axis ranges, and the boxes of every text it drew
/// (for tests and for callers adding their own marks at data coordinates).
struct ChartLayout {
  Rect area{};
  Rect plot{};
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;
  AxisScale x_scale = AxisScale::kLinear, y_scale = AxisScale::kLinear;
  bool x_reversed = false, y_reversed = false;
  std::vector<Tick> x_ticks{}, y_ticks{};
  std::vector<Rect> x_label_boxes{}, y_label_boxes{};  ///< drawn tick labels
  std::optional<Rect> legend_box{};
  std::optional<Rect> color_bar_box{};
  std::vector<Rect> text_boxes{};  ///< title, axis labels, colour bar text

  /// Pixel position of a data point (NaN for non-positive values on log axes).
  Vec2 to_px(double x, double y) const;
  double x_to_px(double x) const;
  double y_to_px(double y) const;
};

/// A 2D chart: line, band, scatter, polygon and raster series on linear or log10 axes, with nice
/// ticks whose labels never overlap, axis labels, a title, a legend and an optional colour bar.
/// GL-free: draws onto a Canvas.
class Chart {
 public:
  explicit Chart(ChartOptions options = {});

  /// Add series; each throws std::invalid_argument when its arrays differ in length.
  void add_line(LineSeries series);
  void add_band(BandSeries series);
  void add_scatter(ScatterSeries series);
  void add_polygon(PolygonSeries series);
  void add_raster(RasterSeries series);
  void add_annotation(Annotation annotation);

  const ChartOptions& options() const { return options_; }
  ChartOptions& options() { return options_; }

  /// Computes ranges, ticks and the plot rectangle inside `area`. Throws std::invalid_argument
  /// when an axis has no usable range (e.g. a log axis without positive data and no min/max).
  ChartLayout layout(const Canvas& canvas, const Rect& area) const;
  /// Draws the chart into `area` and returns its layout.
  ChartLayout draw(Canvas& canvas, const Rect& area) const;

 private:
  ChartOptions options_;
  std::vector<LineSeries> lines_;
  std::vector<BandSeries> bands_;
  std::vector<ScatterSeries> scatters_;
  std::vector<PolygonSeries> polygons_;
  std::vector<RasterSeries> rasters_;
  std::vector<Annotation> annotations_;
};

/// Width in pixels a colour bar with these options needs (bar, ticks, labels, rotated label).
double color_bar_width(const Canvas& canvas, const ColorBarOptions& options, double tick_font_px,
                       double label_font_px);

/// Draws a vertical colour bar whose gradient fills `bar` (ticks and labels go to its right).
/// Returns the boxes of the text it drew.
std::vector<Rect> draw_color_bar(Canvas& canvas, const Rect& bar, const ColorBarOptions& options,
                                 double tick_font_px = 12.0, double label_font_px = 13.0,
                                 Color text_color = Color::hex(0x222222));

/// Draws a scale bar whose left end is at `origin` (on the bar's baseline): a nice length (1-2-5)
/// of at most `max_length_px`, given `px_per_unit` pixels per `unit` (e.g. per km), labelled
/// "20 km" above it, on a translucent white backing. Returns the box it covered.
Rect draw_scale_bar(Canvas& canvas, Vec2 origin, double px_per_unit, const std::string& unit,
                    double max_length_px = 120.0, double font_px = 12.0);

}  // namespace auvplan::render
