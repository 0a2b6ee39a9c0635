#pragma once
// Small, dependency-free SVG line plots (linear or log axes) for the HTML reports.
#include <string>
#include <vector>

namespace facet {

struct Series {
  std::string name;
  std::vector<double> x, y;  // points with a non-finite or (on a log axis) non-positive value are skipped
};

struct PlotAxes {
  std::string title, xlabel, ylabel;
  bool logx = false, logy = false;
};

// Each series a polyline with a marker at every point (a series of one point shows as its marker),
// in a colour and a marker of its own (svg_plot.cpp: series_color, marker).
std::string svg_plot(const PlotAxes& axes, const std::vector<Series>& series, int width = 640, int height = 400);

}  // namespace facet
