// PNG line plots through gnuplot (Debian's gnuplot-nox, pngcairo terminal). Laid out for reading: the
// legend goes below each panel (or inside a corner that a caller knows to be free), never beside the data
// where it would take the plot's width; axis labels carry their units, "time (s)", "PPV (mm/s)".
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace roadvib {

struct PlotSeries {
  std::string title;
  std::vector<double> x, y;
  bool dashed = false;  ///< a dashed line (e.g. a limit or guideline beside the results)
};

/// Where a panel's legend goes: below the plot area (entries side by side, the default), inside one of its
/// corners (boxed, for a corner the data leaves free), or nowhere.
enum class PlotKey { below, top_right, top_left, bottom_right, bottom_left, none };

struct PlotPanel {
  std::string title, xlabel, ylabel;  ///< labels with units: "distance from the wheel path (m)"
  std::vector<PlotSeries> series;
  bool logx = false, logy = false;
  PlotKey key = PlotKey::below;
  int key_rows = 0;      ///< a legend below the plot in columns of this many entries (0: side by side, rows as needed)
  bool markers = false;  ///< a marker on each data point (few points, e.g. one per receiver)
};

/// Writes a PNG with the panels stacked vertically (a '\n' in a title starts a second line). Returns false (and prints a warning) if
/// gnuplot is missing or fails: plots are a convenience, never a reason to lose the CSV results.
bool plot_png(const std::filesystem::path& png, const std::string& title, const std::vector<PlotPanel>& panels,
              int width_px = 1000, int height_px_per_panel = 350);

}  // namespace roadvib
