#include "report/svg_plot.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace facet {

namespace {
const char* const kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                               "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return o;
}

struct Axis {
  double lo = 0, hi = 1;
  bool log = false;
  double map(double v, double a, double b) const {
    const double t = log ? (std::log10(v) - lo) / (hi - lo) : (v - lo) / (hi - lo);
    return a + t * (b - a);
  }
  std::vector<double> ticks() const {  // positions in data units
    std::vector<double> t;
    if (log) {
      for (double e = std::ceil(lo); e <= hi + 1e-9; e += std::max(1.0, std::floor((hi - lo) / 8))) t.push_back(std::pow(10, e));
    } else {
      const double step = std::pow(10, std::floor(std::log10((hi - lo) / 5)));
      const double s = (hi - lo) / step > 10 ? step * 2 : step;
      for (double v = std::ceil(lo / s) * s; v <= hi + 1e-12; v += s) t.push_back(v);
    }
    return t;
  }
};

Axis fit(const std::vector<Series>& series, bool log, bool use_x) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& s : series)
    for (double v : use_x ? s.x : s.y)
      if (std::isfinite(v) && (!log || v > 0)) lo = std::min(lo, log ? std::log10(v) : v), hi = std::max(hi, log ? std::log10(v) : v);
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  if (hi - lo < 1e-12) lo -= 0.5, hi += 0.5;
  Axis a;
  a.log = log;
  a.lo = log ? std::floor(lo) : lo - 0.05 * (hi - lo);
  a.hi = log ? std::ceil(hi) : hi + 0.05 * (hi - lo);
  return a;
}
}  // namespace

std::string svg_plot(const PlotAxes& axes, const std::vector<Series>& series, int width, int height) {
  const double left = 70, right = width - 170, top = 30, bottom = height - 45;
  const Axis ax = fit(series, axes.logx, true), ay = fit(series, axes.logy, false);
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" font-family=\"sans-serif\" "
      "font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{}\" y=\"18\" font-size=\"13\">{}</text>\n",
      width, height, left, escape(axes.title));
  s += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#444\"/>\n", left, top,
                   right - left, bottom - top);
  auto label = [](double v, bool log) {
    return log ? fmt::format("1e{}", int(std::lround(std::log10(v)))) : fmt::format("{:.3g}", v);
  };
  for (double t : ax.ticks()) {
    const double x = ax.map(t, left, right);
    s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" stroke=\"#ddd\"/>"
                     "<text x=\"{0:.1f}\" y=\"{3}\" text-anchor=\"middle\">{4}</text>\n",
                     x, top, bottom, bottom + 14, label(t, ax.log));
  }
  for (double t : ay.ticks()) {
    const double y = ay.map(t, bottom, top);
    s += fmt::format("<line x1=\"{1}\" y1=\"{0:.1f}\" x2=\"{2}\" y2=\"{0:.1f}\" stroke=\"#ddd\"/>"
                     "<text x=\"{3}\" y=\"{4:.1f}\" text-anchor=\"end\">{5}</text>\n",
                     y, left, right, left - 4, y + 4, label(t, ay.log));
  }
  s += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", (left + right) / 2, height - 8,
                   escape(axes.xlabel));
  s += fmt::format("<text transform=\"translate(14,{}) rotate(-90)\" text-anchor=\"middle\">{}</text>\n",
                   (top + bottom) / 2, escape(axes.ylabel));
  for (size_t k = 0; k < series.size(); ++k) {
    const auto& se = series[k];
    const char* color = kColors[k % (sizeof kColors / sizeof *kColors)];
    std::string pts;
    for (size_t i = 0; i < se.x.size() && i < se.y.size(); ++i) {
      const double x = se.x[i], y = se.y[i];
      if (!std::isfinite(x) || !std::isfinite(y) || (ax.log && x <= 0) || (ay.log && y <= 0)) continue;
      pts += fmt::format("{:.1f},{:.1f} ", ax.map(x, left, right), ay.map(y, bottom, top));
    }
    s += fmt::format("<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\" points=\"{}\"/>\n", color, pts);
    s += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"{3}\" stroke-width=\"2\"/>"
                     "<text x=\"{4}\" y=\"{5}\">{6}</text>\n",
                     right + 10, top + 10 + 15 * k, right + 30, color, right + 34, top + 14 + 15 * k, escape(se.name));
  }
  return s + "</svg>\n";
}

}  // namespace facet
