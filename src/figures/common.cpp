// SPDX-License-Identifier: MIT
#include "figures/common.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "figures/style.h"
#include "peers/peer_ids.h"
#include "render/ticks.h"

namespace auvplan::figures {
namespace {

using render::Color;

std::string hemisphere_label(double value, double step, const char* positive,
                             const char* negative) {
  // format_number prints the sign with U+2212; a hemisphere letter replaces it.
  const double shown = std::abs(value) <= std::abs(step) * 1e-9 ? 0.0 : value;
  std::string number = render::format_number(std::abs(shown), step);
  // The equator, the prime meridian and the antimeridian have no hemisphere.
  if (shown == 0.0 || (std::string_view(positive) == "E" && std::abs(shown) == 180.0)) {
    return number + "\u00B0";
  }
  return number + "\u00B0" + (shown > 0 ? positive : negative);
}

}  // namespace

Color algorithm_color(std::string_view id, std::size_t index) {
  return default_style().palette.of(id, index);
}

std::string algorithm_label(std::string_view id) {
  // The names the report's tables use (OMPL planners included), so legend and table match;
  // variants keep their label.
  return peers::algorithm_display_name(id);
}

render::Colormap depth_colormap(std::string_view id) {
  return render::Colormap::named(depth_colormap_render_id(id));
}

std::string depth_colormap_render_id(std::string_view id) {
  // Index 0 is the shallow end. viridis, cividis and gray run dark → light and haxby deep →
  // high, so they are reversed: shallow water is drawn light (warm for haxby), as on charts.
  if (id == "deep") return "deep";
  if (id == "viridis") return "viridis_r";
  if (id == "cividis") return "cividis_r";
  if (id == "haxby") return "haxby_r";
  if (id == "gray") return "gray_r";
  throw std::invalid_argument(fmt::format(
      "unknown colormap '{}' (expected one of: deep, viridis, cividis, haxby, gray)", id));
}

std::string format_longitude(double lon_deg, double step_deg) {
  // Longitudes beyond 180 (0–360 rasters) are shown as the usual east/west value.
  double lon = lon_deg;
  if (lon > 180.0) lon -= 360.0;
  return hemisphere_label(lon, step_deg, "E", "W");
}

std::string format_latitude(double lat_deg, double step_deg) {
  return hemisphere_label(lat_deg, step_deg, "N", "S");
}

double figure_scale(int width_px, int height_px) {
  // Never below 0.8: small figures (tests, thumbnails) still need legible 10 px text.
  return std::max(0.8, std::sqrt(static_cast<double>(width_px) * height_px / (1000.0 * 750.0)));
}

SeabedRaster resample_seabed(const terrain::Terrain& terrain, int max_nodes) {
  const terrain::Rect region = terrain.region();
  const auto [nx, ny] =
      terrain::sample_size(region.x_max - region.x_min, region.y_max - region.y_min, max_nodes);
  SeabedRaster out{.grid = terrain::resample(terrain, region, nx, ny)};
  // One depth range for the region in every output: at the default size this raster is the
  // sample region_depth_range() takes, so it is not taken twice.
  const terrain::DepthRange range =
      max_nodes == terrain::kRegionSampleNodes && terrain.frame().axis_aligned()
          ? terrain::depth_range(out.grid)
          : terrain::region_depth_range(terrain);
  out.shoalest_m = range.shoalest_m;
  out.deepest_m = range.deepest_m;
  return out;
}

std::vector<LocalPoint> collision_points(const terrain::Terrain& terrain,
                                         const std::vector<LocalPoint>& path,
                                         double min_clearance_m, double step) {
  std::vector<LocalPoint> out;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const LocalPoint& a = path[k];
    const LocalPoint& b = path[k + 1];
    const double len = std::hypot(b.x - a.x, b.y - a.y, b.z - a.z);
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int i = 0; i < n; ++i) {
      const double t = static_cast<double>(i) / n;
      const LocalPoint q{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)};
      if (q.z - terrain.elevation(q.x, q.y) < min_clearance_m) out.push_back(q);
    }
  }
  return out;
}

void require_drawable_paths(const std::vector<FigurePath>& paths, const std::string& figure) {
  for (const FigurePath& p : paths) {
    if (p.points.size() < 2) {
      throw std::invalid_argument(
          fmt::format("{}: path '{}' has {} points, needs >= 2", figure, p.label, p.points.size()));
    }
  }
}

std::vector<AlgorithmRuns> runs_by_algorithm(const std::vector<std::string>& algorithms,
                                             const planning::PlanResult& result) {
  std::vector<AlgorithmRuns> out;
  for (std::size_t a = 0; a < algorithms.size(); ++a) {
    const SeriesLook look = default_style().palette.look(algorithms[a], a);
    AlgorithmRuns g{algorithms[a], algorithm_label(algorithms[a]), look.color, {}, look.dash,
                    look.marker};
    for (const planning::RunPlan& run : result.runs) {
      if (run.algorithm == algorithms[a]) g.runs.push_back(&run);
    }
    out.push_back(std::move(g));
  }
  return out;
}

void chunk_band(const std::vector<double>& x, const std::vector<double>& lower,
                const std::vector<double>& upper, std::size_t chunk, std::vector<double>* out_x,
                std::vector<double>* out_lower, std::vector<double>* out_upper) {
  out_x->clear();
  out_lower->clear();
  out_upper->clear();
  const std::size_t step = std::max<std::size_t>(chunk, 2) - 1;
  for (std::size_t start = 0; start + 1 < x.size(); start += step) {
    if (start > 0) {
      out_x->push_back(std::nan(""));
      out_lower->push_back(std::nan(""));
      out_upper->push_back(std::nan(""));
    }
    const std::size_t end = std::min(x.size() - 1, start + step);
    for (std::size_t i = start; i <= end; ++i) {
      out_x->push_back(x[i]);
      out_lower->push_back(lower[i]);
      out_upper->push_back(upper[i]);
    }
  }
}

void chunk_fill_to(const std::vector<double>& x, const std::vector<double>& y, double base,
                   std::size_t chunk, std::vector<double>* out_x, std::vector<double>* out_y) {
  out_x->clear();
  out_y->clear();
  const std::size_t step = std::max<std::size_t>(chunk, 2) - 1;
  for (std::size_t start = 0; start + 1 < x.size(); start += step) {
    if (start > 0) {
      out_x->push_back(std::nan(""));
      out_y->push_back(std::nan(""));
    }
    const std::size_t end = std::min(x.size() - 1, start + step);
    for (std::size_t i = start; i <= end; ++i) {
      out_x->push_back(x[i]);
      out_y->push_back(y[i]);
    }
    out_x->push_back(x[end]);
    out_y->push_back(base);
    out_x->push_back(x[start]);
    out_y->push_back(base);
  }
}

std::string format_clearance(double value_m, double required_m) {
  for (int decimals = 1; decimals < 4; ++decimals) {
    std::string text = fmt::format("{:.{}f}", value_m, decimals);
    if (!(value_m < required_m) || std::stod(text) < required_m) return text;
  }
  return fmt::format("{:.4f}", value_m);
}

double nice_contour_interval(double lo, double hi, int target_lines) {
  const double span = hi - lo;
  if (!(span > 0.0) || !std::isfinite(span)) return 0.0;
  const double raw = span / std::max(1, target_lines);
  const double base = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * base >= raw * (1.0 - 1e-9)) return m * base;
  }
  return 10.0 * base;
}

}  // namespace auvplan::figures
