#pragma once
// A small self-contained SVG line plot (the experiment's Fig. 3): one polyline with markers
// per series over x = 1..n, axes with ticks at round values, a title, axis labels and a
// legend. Plain SVG 1.1, no scripts or external resources.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace graspdb::cli {

/// One line of the plot: its legend name and its y value at x = 1, 2, ...
struct PlotSeries {
  std::string name;
  std::vector<double> y;
};

namespace svg_detail {

inline std::string svg_escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

inline std::string svg_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", v);
  return buffer;
}

/// A round tick step giving about `count` ticks over [0, top].
inline double tick_step(double top, int count) {
  const double raw = top / count;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * power >= raw) return m * power;
  }
  return 10.0 * power;
}

}  // namespace svg_detail

/// The SVG document of `series` plotted against x = 1..n (n the longest series), y from 0.
inline std::string line_plot_svg(const std::string& title, const std::string& x_label,
                                 const std::string& y_label, const std::vector<PlotSeries>& series) {
  constexpr double width = 720, height = 480, left = 80, right = 170, top = 50, bottom = 60;
  constexpr const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
  std::size_t n = 1;
  double y_max = 0.0;
  for (const PlotSeries& s : series) {
    n = std::max(n, s.y.size());
    for (const double v : s.y) {
      if (std::isfinite(v)) y_max = std::max(y_max, v);
    }
  }
  if (!(y_max > 0.0)) y_max = 1.0;
  const double step = svg_detail::tick_step(y_max, 5);
  y_max = std::ceil(y_max / step - 1e-9) * step;
  const double plot_w = width - left - right, plot_h = height - top - bottom;
  const auto px = [&](double x) { return left + (n > 1 ? (x - 1.0) / static_cast<double>(n - 1) : 0.5) * plot_w; };
  const auto py = [&](double y) { return top + plot_h - y / y_max * plot_h; };
  using svg_detail::svg_number;
  std::string svg;
  svg += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + svg_number(width) + "\" height=\"" +
         svg_number(height) + "\" viewBox=\"0 0 " + svg_number(width) + " " + svg_number(height) +
         "\" font-family=\"sans-serif\" font-size=\"13\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += "<text x=\"" + svg_number(left + plot_w / 2) + "\" y=\"28\" text-anchor=\"middle\" font-size=\"16\">" +
         svg_detail::svg_escape(title) + "</text>\n";
  // Grid and y ticks.
  for (double y = 0.0; y <= y_max + 1e-12; y += step) {
    svg += "<line x1=\"" + svg_number(left) + "\" y1=\"" + svg_number(py(y)) + "\" x2=\"" +
           svg_number(left + plot_w) + "\" y2=\"" + svg_number(py(y)) + "\" stroke=\"#dddddd\"/>\n";
    char label[32];
    std::snprintf(label, sizeof label, "%g", std::round(y / step) * step);
    svg += "<text x=\"" + svg_number(left - 8) + "\" y=\"" + svg_number(py(y) + 4) +
           "\" text-anchor=\"end\">" + label + "</text>\n";
  }
  // x ticks at every integer (every other beyond 20).
  const std::size_t x_step = n > 20 ? (n + 19) / 20 : 1;
  for (std::size_t x = 1; x <= n; x += x_step) {
    svg += "<text x=\"" + svg_number(px(static_cast<double>(x))) + "\" y=\"" + svg_number(top + plot_h + 20) +
           "\" text-anchor=\"middle\">" + std::to_string(x) + "</text>\n";
  }
  svg += "<rect x=\"" + svg_number(left) + "\" y=\"" + svg_number(top) + "\" width=\"" + svg_number(plot_w) +
         "\" height=\"" + svg_number(plot_h) + "\" fill=\"none\" stroke=\"black\"/>\n";
  svg += "<text x=\"" + svg_number(left + plot_w / 2) + "\" y=\"" + svg_number(height - 15) +
         "\" text-anchor=\"middle\">" + svg_detail::svg_escape(x_label) + "</text>\n";
  svg += "<text transform=\"translate(22 " + svg_number(top + plot_h / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">" + svg_detail::svg_escape(y_label) + "</text>\n";
  // Series and legend.
  for (std::size_t s = 0; s < series.size(); ++s) {
    const std::string colour = colours[s % (sizeof colours / sizeof colours[0])];
    std::string points;
    for (std::size_t i = 0; i < series[s].y.size(); ++i) {
      if (!std::isfinite(series[s].y[i])) continue;
      points += svg_number(px(static_cast<double>(i + 1))) + "," + svg_number(py(series[s].y[i])) + " ";
    }
    svg += "<polyline fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"2\" points=\"" + points + "\"/>\n";
    for (std::size_t i = 0; i < series[s].y.size(); ++i) {
      if (!std::isfinite(series[s].y[i])) continue;
      svg += "<circle cx=\"" + svg_number(px(static_cast<double>(i + 1))) + "\" cy=\"" +
             svg_number(py(series[s].y[i])) + "\" r=\"3\" fill=\"" + colour + "\"/>\n";
    }
    const double ly = top + 20 + 22 * static_cast<double>(s);
    svg += "<line x1=\"" + svg_number(left + plot_w + 15) + "\" y1=\"" + svg_number(ly) + "\" x2=\"" +
           svg_number(left + plot_w + 40) + "\" y2=\"" + svg_number(ly) + "\" stroke=\"" + colour +
           "\" stroke-width=\"2\"/>\n";
    svg += "<text x=\"" + svg_number(left + plot_w + 46) + "\" y=\"" + svg_number(ly + 4) + "\">" +
           svg_detail::svg_escape(series[s].name) + "</text>\n";
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace graspdb::cli
