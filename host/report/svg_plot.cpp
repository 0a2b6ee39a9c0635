#include "report/svg_plot.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace facet {

namespace {
const char* const kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                               "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};
constexpr int kPalette = sizeof kColors / sizeof *kColors;

// Series k's colour: the palette's while it lasts; for more series than it holds, n hues evenly
// spaced around the colour wheel, alternately darker, so that no two series share a colour.
std::string series_color(size_t k, size_t n) {
  if (n <= size_t(kPalette)) return kColors[k];
  return fmt::format("hsl({:.0f},70%,{}%)", 360.0 * double(k) / double(n), k % 2 ? 35 : 50);
}

// Series k's marker at (x, y): six shapes, filled for the first six series and hollow for the next
// six, so that twelve series differ by marker alone (a reader who cannot tell the colours apart)
// and a series of one point still shows.
constexpr int kShapes = 6;
std::string marker(size_t k, double x, double y, const std::string& color) {
  const bool hollow = (k / kShapes) % 2 == 1;
  const std::string paint =
      fmt::format("class=\"marker-{}\" ", k % (2 * kShapes)) +
      (hollow ? fmt::format("fill=\"white\" stroke=\"{}\" stroke-width=\"1.2\"", color)
              : fmt::format("fill=\"{}\" stroke=\"none\"", color));
  const double r = 3.5;
  switch (k % kShapes) {
    case 0: return fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{}\" {}/>", x, y, r, paint);
    case 1: return fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{}\" height=\"{}\" {}/>", x - r, y - r, 2 * r, 2 * r, paint);
    case 2: return fmt::format("<polygon points=\"{:.1f},{:.1f} {:.1f},{:.1f} {:.1f},{:.1f}\" {}/>", x, y - r - 1, x - r - 0.5,
                               y + r, x + r + 0.5, y + r, paint);
    case 3: return fmt::format("<polygon points=\"{:.1f},{:.1f} {:.1f},{:.1f} {:.1f},{:.1f} {:.1f},{:.1f}\" {}/>", x, y - r - 1,
                               x + r + 1, y, x, y + r + 1, x - r - 1, y, paint);
    case 4: return fmt::format("<polygon points=\"{:.1f},{:.1f} {:.1f},{:.1f} {:.1f},{:.1f}\" {}/>", x, y + r + 1, x - r - 0.5,
                               y - r, x + r + 0.5, y - r, paint);
    default: {  // a hexagon
      std::string pts;
      for (int i = 0; i < 6; ++i)
        pts += fmt::format("{:.1f},{:.1f} ", x + (r + 0.5) * std::cos(M_PI / 3 * i), y + (r + 0.5) * std::sin(M_PI / 3 * i));
      return fmt::format("<polygon points=\"{}\" {}/>", pts, paint);
    }
  }
}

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
    const std::string color = series_color(k, series.size());
    std::string pts, marks;
    for (size_t i = 0; i < se.x.size() && i < se.y.size(); ++i) {
      const double x = se.x[i], y = se.y[i];
      if (!std::isfinite(x) || !std::isfinite(y) || (ax.log && x <= 0) || (ay.log && y <= 0)) continue;
      const double px = ax.map(x, left, right), py = ay.map(y, bottom, top);
      pts += fmt::format("{:.1f},{:.1f} ", px, py);
      marks += marker(k, px, py, color);
    }
    s += fmt::format("<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\" points=\"{}\"/>\n", color, pts);
    s += marks + "\n";
    const double ly = top + 10 + 15 * double(k);
    s += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"{3}\" stroke-width=\"2\"/>{4}"
                     "<text x=\"{5}\" y=\"{6}\">{7}</text>\n",
                     right + 10, ly, right + 30, color, marker(k, right + 20, ly, color), right + 34, ly + 4,
                     escape(se.name));
  }
  return s + "</svg>\n";
}

}  // namespace facet
