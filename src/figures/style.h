// SPDX-License-Identifier: MIT
// The figures' theme, like matplotlib's rcParams or GMT's defaults: type sizes, line widths,
// marker sizes, the palette, dashes and spacing live here, once. Figure code names what it draws
// ("the featured path", "a muted path", "a callout", "the credit line") and asks the style how.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "render/canvas.h"
#include "render/chart.h"
#include "render/colormap.h"
#include "render/types.h"

namespace auvplan::figures {

/// What a run of text is, which decides its size and colour.
enum class TextRole {
  kTitle,         // the figure's title, top left
  kSubtitle,      // the line(s) under the title: what the figure shows, in grey
  kLegend,        // legend labels
  kCredit,        // the data credit, bottom right
  kCallout,       // a labelled value in the plot (minimum clearance)
  kMapLabel,      // map furniture text (the north arrow's N)
  kContourLabel,  // contour values along their lines
  kLineLabel,     // a reference line's value beside it (straight-line distance)
};

/// How prominent a path is among the paths of a figure.
enum class PathRole {
  kFeatured,  // the one the figure is about: widest, drawn where it is seen best
  kMuted,     // the others, for comparison
};

/// Which end of a path a marker shows.
enum class Endpoint { kStart, kGoal };

/// Where an endpoint marker sits: its size and edge follow the background it sits on.
enum class MarkerPlace {
  kMap,     // on the depth colours of a plan view: large, white edge
  kChart,   // on a chart's white background (the depth profile)
  kLegend,  // a legend swatch
};

/// How one series (an algorithm) looks in every figure: colour, dash pattern (lengths in theme
/// units, empty = solid) and marker shape. Colour, dash and marker together keep the eight series
/// of a report apart for colour-blind readers (tests/figures/style_test.cpp checks every pair).
struct SeriesLook {
  render::Color color;
  std::vector<double> dash{};
  render::MarkerShape marker = render::MarkerShape::kCircle;
};

/// The looks of the series.
struct Palette {
  // Okabe–Ito vermillion, blue, bluish green, reddish purple for our four optimizers; Okabe–Ito
  // orange and sky blue, Tol's wine and a brown for the OMPL peers. No black (the start marker
  // is black). Every pair is ΔE*ab (CIE76) ≥ 13.9 apart under normal vision and simulated
  // protanopia and deuteranopia (closest: AMFA and BIT* under protanopia); style_test.cpp checks
  // ΔE ≥ 10 or a different dash or marker (docs/figures.md).
  SeriesLook amfa{render::Color::hex(0xD55E00), {}, render::MarkerShape::kCircle};
  SeriesLook fa{render::Color::hex(0x0072B2), {8.0, 3.0}, render::MarkerShape::kSquare};
  SeriesLook pso{render::Color::hex(0x009E73), {2.0, 2.5}, render::MarkerShape::kDiamond};
  SeriesLook ga{
      render::Color::hex(0xCC79A7), {10.0, 3.0, 2.0, 3.0}, render::MarkerShape::kTriangleUp};
  SeriesLook ompl_rrtconnect{
      render::Color::hex(0xE69F00), {5.0, 2.5}, render::MarkerShape::kTriangleDown};
  SeriesLook ompl_rrtstar{render::Color::hex(0x56B4E9), {12.0, 3.0}, render::MarkerShape::kSquare};
  SeriesLook ompl_informedrrtstar{
      render::Color::hex(0x882255), {6.0, 2.0, 2.0, 2.0}, render::MarkerShape::kDiamond};
  SeriesLook ompl_bitstar{
      render::Color::hex(0x8C510A), {2.0, 4.0}, render::MarkerShape::kTriangleUp};
  /// Other labels (ablation variants) by index, cycling through colours, dashes and markers.
  std::vector<render::Color> extra = {render::Color::hex(0xE69F00), render::Color::hex(0x56B4E9),
                                      render::Color::hex(0x882255), render::Color::hex(0x8C510A),
                                      render::Color::hex(0x332288), render::Color::hex(0x999933),
                                      render::Color::hex(0x808080), render::Color::hex(0x44AA99)};
  std::vector<std::vector<double>> extra_dash = {{8.0, 3.0}, {2.0, 2.5},  {10.0, 3.0, 2.0, 3.0},
                                                 {5.0, 2.5}, {12.0, 3.0}, {6.0, 2.0, 2.0, 2.0}};
  std::vector<render::MarkerShape> extra_marker = {
      render::MarkerShape::kSquare,     render::MarkerShape::kDiamond,
      render::MarkerShape::kTriangleUp, render::MarkerShape::kTriangleDown,
      render::MarkerShape::kPlus,       render::MarkerShape::kCross};

  /// The look of algorithm `id` ("amfa" … "ompl-bitstar"); other ids get the extras by `index`.
  SeriesLook look(std::string_view id, std::size_t index) const;
  /// look(id, index).color.
  render::Color of(std::string_view id, std::size_t index) const { return look(id, index).color; }
};

/// The theme. Lengths are pixels of a 1000 × 750 figure, multiplied by `scale` (see scaled()),
/// so text and strokes keep their share of the image at any size; colours are sRGB.
struct FigureStyle {
  double scale = 1.0;  // multiplies every length below; figure_scale() of the canvas
  Palette palette;

  /// Type sizes (em size, px at scale 1).
  struct Fonts {
    double title = 18.0;
    double subtitle = 13.0;
    double tick = 13.0;         // 2D chart tick labels
    double axis_label = 14.0;   // 2D chart axis titles
    double chart_title = 17.0;  // a chart's own title (unused by the figures, which have a header)
    double legend = 13.0;
    double credit = 11.0;
    double callout = 13.0;
    double map_label = 13.0;
    double contour_label = 11.0;
    double line_label = 12.0;
    double scale_bar = 12.0;
    double axis3d_tick = 12.5;  // 3D axes and the 3D view's colour bar
    double axis3d_label = 14.0;
  } font;

  /// Ink of text and furniture.
  struct Ink {
    render::Color title = render::Color::hex(0x111111);
    render::Color subtitle = render::Color::hex(0x555555);
    render::Color text = render::Color::hex(0x222222);  // legends, callouts, map labels
    render::Color credit = render::Color::hex(0x777777);
    render::Color contour_label = render::Color::hex(0x1A1A26);
    render::Color line_label = render::Color::hex(0x333333);
    render::Color reference = render::Color::hex(0x444444);  // reference lines (straight line)
    render::Color zero_line = render::Color::hex(0x555555);
    render::Color outline = render::Color::hex(0x555555);  // a region's outline, 3D axes
    render::Color swatch_edge = render::Color::hex(0x666666);
  } ink;

  /// Page layout (px at scale 1).
  struct Page {
    double margin = 14.0;        // from the image edge to the header, legend and 3D view
    double chart_margin = 10.0;  // from the image edge to a chart's area
    double header_line_gap = 4.0;
    double legend_offset = 2.0;  // from the header to the legend row
    double credit_gap = 4.0;     // above the credit line
    double below_legend = 4.0;   // from the legend row to a chart
    double below_legend_map = 6.0;
    double below_legend_3d = 8.0;
  } page;

  /// Legend rows.
  struct Legend {
    double row_gap = 6.0;
    double item_gap = 18.0;
    double swatch = 28.0;  // line, box and ramp swatches
    double min_marker_swatch = 12.0;
    double label_gap = 6.0;      // swatch to text
    double ramp_edge_px = 1.0;   // outline of a colour-ramp swatch, px at any scale
    double featured_line = 4.0;  // line swatch of the featured path
    double muted_line = 3.0;
  } legend;

  /// Paths on a map: a line on a white casing.
  struct MapPaths {
    double featured = 5.5;
    double featured_casing = 8.0;
    double depth_coded = 3.6;  // a single path coloured by its depth
    double depth_coded_casing = 6.5;
    double muted = 2.0;
    double muted_casing = 3.0;
    float muted_alpha = 0.85f;      // muted paths let the seabed show through a little
    double collision_marker = 9.0;  // a cross where the path is too close to the seabed
    double collision_marker_edge = 2.2;
    render::Color collision = render::Color::hex(0xD00000);
    render::Color casing = render::Color{1.0f, 1.0f, 1.0f, 0.9f};
    /// The path's own depth scale: warm hues the seabed maps do not use.
    std::vector<render::Color> depth_ramp = {
        render::Color::hex(0xFFB000), render::Color::hex(0xE8451E), render::Color::hex(0xA3005C),
        render::Color::hex(0x4B0055)};
  } map_path;

  /// Paths in the 3D view.
  struct ScenePaths {
    double tube_radius = 3.2;
    int tube_sides = 14;
    double trace_width = 1.6;  // the faint always-on-top trace through ridges
    float trace_alpha = 0.45f;
    double drop_line_width = 1.0;
    double route_point_radius = 3.5;  // white spheres on a trajectory's route points
    render::Color drop_line = render::Color{0.15f, 0.15f, 0.15f, 0.55f};
    double endpoint_radius = 7.0;
    double muted_width = 2.0;  // the other paths: thin lines, not tubes
    float muted_alpha = 0.8f;
    float curtain_alpha = 0.28f;  // the featured path's curtain down to the seabed
    render::Color shadow = render::Color{0.05f, 0.05f, 0.08f, 0.55f};  // its trace on the seabed
    double shadow_width = 1.6;
    render::Color sea = render::Color::hex(0x9ECAE1);  // the translucent sea surface at 0 m
    float sea_alpha = 0.18f;
    double collision_radius = 4.5;
  } scene_path;

  /// Endpoint markers (start black, goal red).
  struct Endpoints {
    render::Color start = render::colors::kBlack;
    render::Color goal = render::colors::kRed;
    double map_size = 13.0;
    double map_edge = 1.8;
    double chart_size = 11.0;
    double chart_edge = 1.2;
    double legend_size = 11.0;
    double legend_edge = 0.8;
  } endpoint;

  /// Map furniture of the plan view.
  struct Map {
    render::Color background = render::Color::hex(0xD9D9D9);  // outside the region
    render::Color contour = render::Color{0.1f, 0.1f, 0.15f, 0.5f};
    double contour_width = 0.9;
    double outline_width = 1.0;
    std::vector<double> outline_dash = {4.0, 3.0};
    double color_bar_width = 16.0;
    double contour_label_pad = 1.5;          // backing around a contour label
    double contour_label_room = 2.0;         // a label's box for spacing: text plus this
    double contour_label_gap = 4.0;          // between a label and anything else
    double contour_label_inset = 12.0;       // from the plot frame
    double contour_label_min_line = 140.0;   // shortest line that carries a label
    double contour_label_long_line = 700.0;  // lines longer than this carry two
    render::Color contour_label_backing = render::Color{1.0f, 1.0f, 1.0f, 0.6f};
    render::Color furniture_backing = render::Color{1.0f, 1.0f, 1.0f, 0.75f};
    double north_arrow_height = 34.0;
    double north_arrow_half_width = 9.0;
    double north_arrow_notch = 0.72;    // where the two halves meet, fraction of the height
    double north_arrow_inset_x = 28.0;  // tip from the plot's top-left corner
    double north_arrow_inset_y = 16.0;
    double north_arrow_box_half_width = 16.0;  // its backing: around the tip
    double north_arrow_box_top = 6.0;
    double north_arrow_box_below = 26.0;  // below the arrow, holding the N
    double north_arrow_label_gap = 2.0;
    render::Color north_arrow_dark = render::Color::hex(0x222222);
    render::Color north_arrow_light = render::Color::hex(0x888888);
    double scale_bar_inset_x = 18.0;  // its left end from the plot's bottom-left corner
    double scale_bar_inset_y = 16.0;
    double scale_bar_max = 170.0;
    double scale_bar_max_fraction = 0.45;  // of the plot width
    double path_keepout = 5.0;             // half side of the boxes labels keep off paths
    double path_keepout_step = 6.0;        // their spacing along a path
    double endpoint_keepout = 12.0;        // half side of the box around an endpoint
  } map;

  /// Land above the sea surface: a colour scale of its own (as GMT's relief maps) and a heavy
  /// coastline at 0 m.
  struct Land {
    std::vector<render::Color> ramp = {render::Color::hex(0x4E8F3A), render::Color::hex(0xA9C46C),
                                       render::Color::hex(0xE3D28F), render::Color::hex(0xB0814F),
                                       render::Color::hex(0x7A5535), render::Color::hex(0xF4F1EC)};
    render::Color coastline = render::Color::hex(0x111111);
    double coastline_width = 1.8;
    render::Color sea_level = render::Color::hex(0x2B8CBE);  // the 0 m line of a profile
    double sea_level_width = 1.2;
  } land;

  /// The 3D view's block and axes.
  struct Block {
    render::Color wall = render::Color::hex(0xD9D1C1);
    double contour_width = 1.0;
    render::Color contour = render::Color{0.0f, 0.0f, 0.0f, 0.33f};
    double axis_width = 1.1;
    double color_bar_width = 16.0;
    double color_bar_gap = 10.0;     // between the view and the colour bar's column
    double color_bar_offset = 30.0;  // from what the scene covers to the colour bar
    double color_bar_max_height = 520.0;
    double fit_inset = 2.0;        // the drawn extent stays this far inside the viewport
    double label_clearance = 3.0;  // corner tick labels closer than this clash
  } block;

  /// Charts (profile, convergence, timing).
  struct Charts {
    double profile_line = 2.4;  // the path in the depth profile
    double series_line = 2.2;   // a convergence median
    float band_alpha = 0.22f;   // interquartile bands
    double route_point = 5.0;   // route-point markers (profile, plan view, legend)
    double route_point_edge = 1.3;
    render::Color seabed = render::Color::hex(0x9C8A6E);
    render::Color clearance_band = render::Color::hex(0xE69F00, 0.45f);
    double scatter_size = 11.0;  // run markers
    double scatter_edge = 1.0;
    double hollow_edge = 2.0;  // infeasible runs: hollow markers
    double reference_width = 1.5;
    std::vector<double> reference_dash = {7.0, 5.0};
    double zero_line_width = 1.2;
    std::vector<double> zero_line_dash = {6.0, 4.0};
    double legend_column_gap = 14.0;           // between the plot and a legend column
    double legend_column_slack = 40.0;         // a column must leave this much of the height free
    double legend_column_max_fraction = 0.35;  // of the width
    double line_label_pad = 6.0;               // a reference line's label from the frame
    double line_label_rise = 3.0;              // and from the line
    double line_label_clearance = 2.0;         // around it, free of markers
  } chart;

  /// Callouts: a boxed label joined to what it names by a leader (and a bracket).
  struct Callouts {
    double bracket_width = 1.4;
    double bracket_tick = 5.0;
    render::Color bracket = render::Color::hex(0x222222);
    double leader_width = 1.0;
    render::Color leader = render::Color::hex(0x555555);
    render::Color fill = render::Color::hex(0xFFFFFF, 0.9f);
    double edge_width = 0.8;
    render::Color edge = render::Color::hex(0x888888);
    double pad_x = 4.0;
    double pad_y = 3.0;
    double clearance = 4.0;   // from the plot frame
    double ring_step = 16.0;  // the search for a free spot: rings this far apart
  } callout;

  /// This theme with `scale` set (figure_scale() of a canvas).
  FigureStyle scaled(double figure_scale) const;
  /// A length of the theme at this figure's scale: `base_px` × scale.
  double px(double base_px) const { return base_px * scale; }

  /// Em size of text of `role`, px at this scale.
  double font_px(TextRole role) const;
  /// Text of `role` with the given anchor.
  render::TextStyle text(TextRole role, render::HAlign h = render::HAlign::kLeft,
                         render::VAlign v = render::VAlign::kBaseline) const;
  /// A chart's base options: its fonts in this theme (axes, series and colour bar left to the
  /// figure).
  render::ChartOptions chart_options() const;

  /// The line of a path on a map (over its casing(): map_path_casing()).
  render::LineStyle map_path_line(PathRole role, render::Color color,
                                  bool depth_coded = false) const;
  /// The white casing under a map path, so it reads on any depth colour.
  render::LineStyle map_path_casing(PathRole role, bool depth_coded = false) const;
  /// A path's line swatch in a legend (muted ones with their series' dash).
  render::LineStyle legend_path_line(PathRole role, render::Color color,
                                     const std::vector<double>& dash = {}) const;
  /// A dash pattern of the theme at this scale (each length × scale).
  std::vector<double> dash_px(const std::vector<double>& dash) const;
  /// A cross marking where a path collides (closer to the seabed than required).
  render::MarkerStyle collision_marker() const;
  /// An invalid endpoint: hollow, in its colour, with a heavy edge.
  render::MarkerStyle invalid_endpoint_marker(Endpoint end, MarkerPlace place) const;
  /// The start or goal marker at `place`.
  render::MarkerStyle endpoint_marker(Endpoint end, MarkerPlace place) const;
  /// A route point (the optimizer's decision variable) on the featured path, in its colour.
  render::MarkerStyle route_point_marker(render::Color color) const;
  /// The path's depth colour scale (shallow first).
  render::Colormap path_depth_colormap() const;
};

/// The house style (FigureStyle{} at scale 1).
const FigureStyle& default_style();

}  // namespace auvplan::figures
