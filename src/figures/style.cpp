// SPDX-License-Identifier: MIT
#include "figures/style.h"

namespace auvplan::figures {

using render::Color;

SeriesLook Palette::look(std::string_view id, std::size_t index) const {
  if (id == "amfa") return amfa;
  if (id == "fa") return fa;
  if (id == "pso") return pso;
  if (id == "ga") return ga;
  if (id == "ompl-rrtconnect") return ompl_rrtconnect;
  if (id == "ompl-rrtstar") return ompl_rrtstar;
  if (id == "ompl-informedrrtstar") return ompl_informedrrtstar;
  if (id == "ompl-bitstar") return ompl_bitstar;
  return {extra[index % extra.size()], extra_dash[index % extra_dash.size()],
          extra_marker[index % extra_marker.size()]};
}

FigureStyle FigureStyle::scaled(double figure_scale) const {
  FigureStyle s = *this;
  s.scale = figure_scale;
  return s;
}

double FigureStyle::font_px(TextRole role) const {
  switch (role) {
    case TextRole::kTitle:
      return px(font.title);
    case TextRole::kSubtitle:
      return px(font.subtitle);
    case TextRole::kLegend:
      return px(font.legend);
    case TextRole::kCredit:
      return px(font.credit);
    case TextRole::kCallout:
      return px(font.callout);
    case TextRole::kMapLabel:
      return px(font.map_label);
    case TextRole::kContourLabel:
      return px(font.contour_label);
    case TextRole::kLineLabel:
      return px(font.line_label);
  }
  return px(font.legend);
}

render::TextStyle FigureStyle::text(TextRole role, render::HAlign h, render::VAlign v) const {
  Color color = ink.text;
  switch (role) {
    case TextRole::kTitle:
      color = ink.title;
      break;
    case TextRole::kSubtitle:
      color = ink.subtitle;
      break;
    case TextRole::kCredit:
      color = ink.credit;
      break;
    case TextRole::kContourLabel:
      color = ink.contour_label;
      break;
    case TextRole::kLineLabel:
      color = ink.line_label;
      break;
    case TextRole::kLegend:
    case TextRole::kCallout:
    case TextRole::kMapLabel:
      break;
  }
  return {.size_px = font_px(role), .color = color, .halign = h, .valign = v};
}

render::ChartOptions FigureStyle::chart_options() const {
  render::ChartOptions co;
  co.tick_font_px = px(font.tick);
  co.label_font_px = px(font.axis_label);
  co.title_font_px = px(font.chart_title);
  co.legend_font_px = px(font.legend);
  return co;
}

render::LineStyle FigureStyle::map_path_line(PathRole role, Color color, bool depth_coded) const {
  const double w = role == PathRole::kMuted ? map_path.muted
                   : depth_coded            ? map_path.depth_coded
                                            : map_path.featured;
  return {.color = color, .width_px = px(w), .cap = render::LineCap::kRound};
}

render::LineStyle FigureStyle::map_path_casing(PathRole role, bool depth_coded) const {
  const double w = role == PathRole::kMuted ? map_path.muted_casing
                   : depth_coded            ? map_path.depth_coded_casing
                                            : map_path.featured_casing;
  return {.color = map_path.casing, .width_px = px(w), .cap = render::LineCap::kRound};
}

render::LineStyle FigureStyle::legend_path_line(PathRole role, Color color,
                                                const std::vector<double>& dash) const {
  const double w = role == PathRole::kFeatured ? legend.featured_line : legend.muted_line;
  return {.color = color,
          .width_px = px(w),
          .dash = role == PathRole::kMuted ? dash_px(dash) : std::vector<double>{},
          .cap = dash.empty() || role == PathRole::kFeatured ? render::LineCap::kRound
                                                             : render::LineCap::kButt};
}

std::vector<double> FigureStyle::dash_px(const std::vector<double>& dash) const {
  std::vector<double> out;
  out.reserve(dash.size());
  for (double d : dash) out.push_back(px(d));
  return out;
}

render::MarkerStyle FigureStyle::collision_marker() const {
  return {.shape = render::MarkerShape::kCross,
          .size_px = px(map_path.collision_marker),
          .fill = map_path.collision,
          .edge = map_path.collision,
          .edge_width_px = px(map_path.collision_marker_edge)};
}

render::MarkerStyle FigureStyle::invalid_endpoint_marker(Endpoint end, MarkerPlace place) const {
  render::MarkerStyle m = endpoint_marker(end, place);
  m.edge = m.fill;
  m.fill = render::colors::kWhite;
  m.edge_width_px = px(0.25 * endpoint.map_size);
  return m;
}

render::MarkerStyle FigureStyle::route_point_marker(Color color) const {
  return {.shape = render::MarkerShape::kCircle,
          .size_px = px(chart.route_point),
          .fill = render::colors::kWhite,
          .edge = color,
          .edge_width_px = px(chart.route_point_edge)};
}

render::MarkerStyle FigureStyle::endpoint_marker(Endpoint end, MarkerPlace place) const {
  const Color fill = end == Endpoint::kStart ? endpoint.start : endpoint.goal;
  switch (place) {
    case MarkerPlace::kMap:
      return {.shape = render::MarkerShape::kCircle,
              .size_px = px(endpoint.map_size),
              .fill = fill,
              .edge = render::colors::kWhite,
              .edge_width_px = px(endpoint.map_edge)};
    case MarkerPlace::kChart:
      return {.shape = render::MarkerShape::kCircle,
              .size_px = px(endpoint.chart_size),
              .fill = fill,
              .edge = render::colors::kWhite,
              .edge_width_px = px(endpoint.chart_edge)};
    case MarkerPlace::kLegend:
      break;
  }
  return {.shape = render::MarkerShape::kCircle,
          .size_px = px(endpoint.legend_size),
          .fill = fill,
          .edge = ink.swatch_edge,
          .edge_width_px = px(endpoint.legend_edge)};
}

render::Colormap FigureStyle::path_depth_colormap() const {
  return render::Colormap("path_depth", map_path.depth_ramp);
}

const FigureStyle& default_style() {
  static const FigureStyle kStyle{};
  return kStyle;
}

}  // namespace auvplan::figures
