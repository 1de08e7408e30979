#include "taut/io/svg_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace taut::io {
namespace {

constexpr const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c",
                                    "#9467bd", "#ff7f0e", "#8c564b"};

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

std::string header(int w, int h) {
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
      "width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" font-family=\"sans-serif\" "
      "font-size=\"13\">\n<rect width=\"{0}\" height=\"{1}\" fill=\"white\"/>\n",
      w, h);
}

}  // namespace

std::string contact_map_svg(const ContactMap& m) {
  constexpr double size = 480, margin = 48;
  auto px = [&](double f) { return margin + f * size; };
  auto py = [&](double f) { return margin + (1 - f) * size; };
  std::string out =
      header(static_cast<int>(size + 2 * margin), static_cast<int>(size + 2 * margin + 24));
  out += fmt::format("<text x=\"{}\" y=\"24\" text-anchor=\"middle\">{}</text>\n",
                     margin + size / 2, escape(m.title));
  out += fmt::format(
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#444\"/>\n",
      margin, margin, size, size);
  // Components as coloured bands along the diagonal.
  out += "<g class=\"components\" fill-opacity=\"0.25\">\n";
  for (std::size_t k = 0; k < m.components.size(); ++k) {
    const auto [a, b] = m.components[k];
    out += fmt::format(
        "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"{}\"/>\n", px(a),
        py(b), (b - a) * size, (b - a) * size, kColours[k % 6]);
  }
  out += "</g>\n<g class=\"struts\" fill=\"black\">\n";
  for (const auto& s : m.struts) {
    out += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"1.5\"/>\n", px(s[0]), py(s[1]));
    out += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"1.5\"/>\n", px(s[1]), py(s[0]));
  }
  out += "</g>\n<g class=\"kinks\" fill=\"#d62728\">\n";
  for (double k : m.kinks)
    out += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"4\" height=\"4\"/>\n", px(k) - 2,
                       py(k) - 2);
  out += "</g>\n";
  // Ticks and labels on both axes at quarters of the length.
  out += "<g class=\"ticks\" font-size=\"11\" stroke=\"#444\">\n";
  for (int q = 0; q <= 4; ++q) {
    const double f = q / 4.0;
    const std::string label = q == 0 ? "0" : q == 4 ? "1" : fmt::format("{:g}", f);
    out += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\"/>\n", px(f), py(0), py(0) + 5);
    out += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\" stroke=\"none\">{}</text>\n", px(f),
                       py(0) + 17, label);
    out += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{2:.2f}\" y2=\"{1:.2f}\"/>\n", px(0) - 5, py(f), px(0));
    out += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"end\" stroke=\"none\">{}</text>\n", px(0) - 8,
                       py(f) + 4, label);
  }
  out += "</g>\n";
  out += fmt::format(
      "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">arc length s (fraction of the "
      "length)</text>\n",
      margin + size / 2, size + 2 * margin + 14);
  out += fmt::format(
      "<text x=\"14\" y=\"{0}\" text-anchor=\"middle\" transform=\"rotate(-90 14 {0})\">arc length t</text>\n",
      margin + size / 2);
  return out + "</svg>\n";
}

namespace {

// The y range of all curves of a plot (log10 of it for a log axis).
std::pair<double, double> y_range(const LinePlot& p) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  auto take = [&](const std::vector<double>& ys) {
    for (double y : ys) {
      if (!std::isfinite(y) || (p.log_y && !(y > 0))) continue;
      const double v = p.log_y ? std::log10(y) : y;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  };
  take(p.y);
  for (const Series& s : p.more) take(s.y);
  if (!std::isfinite(lo)) return {0, 1};
  if (!p.log_y && p.from_zero) lo = std::min(lo, 0.0);
  if (p.log_y) return {std::floor(lo), std::max(std::ceil(hi), std::floor(lo) + 1)};
  if (!(hi > lo)) hi = lo + 1;
  const double pad = 0.05 * (hi - lo);
  return {lo == 0 ? 0 : lo - pad, hi + pad};
}

std::string polyline(const std::vector<double>& x, const std::vector<double>& y, bool log_y,
                     auto px, auto py) {
  std::string path;
  bool pen_down = false;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (!std::isfinite(y[i]) || (log_y && !(y[i] > 0))) {
      pen_down = false;
      continue;
    }
    path += fmt::format("{}{:.2f},{:.2f} ", pen_down ? "L" : "M", px(x[i]),
                        py(log_y ? std::log10(y[i]) : y[i]));
    pen_down = true;
  }
  return path;
}

}  // namespace

std::string line_plot_svg(const LinePlot& p) {
  constexpr double w = 640, h = 320, left = 60, right = 20, top = 40, bottom = 50;
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin;
  for (double x : p.x) {
    xmin = std::min(xmin, x);
    xmax = std::max(xmax, x);
  }
  if (!std::isfinite(xmin)) xmin = 0;
  if (!(xmax > xmin)) xmax = xmin + 1;
  const std::pair<double, double> yr = y_range(p);
  const double ymin = yr.first, ymax = yr.second;  // not a structured binding: clang 14 cannot capture those
  auto px = [&](double x) { return left + (x - xmin) / (xmax - xmin) * (w - left - right); };
  auto py = [&](double y) { return top + (1 - (y - ymin) / (ymax - ymin)) * (h - top - bottom); };
  std::string out = header(static_cast<int>(w), static_cast<int>(h));
  out += fmt::format("<text x=\"{}\" y=\"24\" text-anchor=\"middle\">{}</text>\n", w / 2,
                     escape(p.title));
  out += "<g class=\"highlights\" fill=\"#d62728\" fill-opacity=\"0.2\">\n";
  for (const auto& [a, b] : p.highlights)
    out += fmt::format("<rect x=\"{:.2f}\" y=\"{}\" width=\"{:.2f}\" height=\"{}\"/>\n", px(a), top,
                       std::max(px(b) - px(a), 1.0), h - top - bottom);
  out += "</g>\n";
  out += fmt::format(
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#444\"/>\n", left,
      top, w - left - right, h - top - bottom);
  // Axis ticks: the ends of both axes (every decade of a log axis).
  auto y_tick = [&](double v) {
    const std::string label =
        p.log_y ? fmt::format("1e{}", static_cast<int>(v)) : fmt::format("{:.4g}", v);
    out += fmt::format("<text x=\"{}\" y=\"{:.2f}\" text-anchor=\"end\">{}</text>\n", left - 6,
                       py(v) + 4, label);
  };
  if (p.log_y) {
    const int step = std::max(1, static_cast<int>((ymax - ymin) / 6));
    for (double v = ymin; v <= ymax + 1e-9; v += step) y_tick(v);
  } else {
    y_tick(ymin);
    y_tick(ymax);
  }
  out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{:.3g}</text>\n", px(xmin),
                     h - bottom + 16, xmin);
  out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{:.3g}</text>\n", px(xmax),
                     h - bottom + 16, xmax);
  out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", w / 2, h - 12,
                     escape(p.x_label));
  out += fmt::format(
      "<text x=\"16\" y=\"{}\" transform=\"rotate(-90 16 {})\" text-anchor=\"middle\">{}</text>\n",
      h / 2, h / 2, escape(p.y_label));
  out += fmt::format(
      "<path class=\"curve\" d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\"/>\n",
      polyline(p.x, p.y, p.log_y, px, py), kColours[0]);
  for (std::size_t k = 0; k < p.more.size(); ++k)
    out += fmt::format(
        "<path class=\"curve\" d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\"/>\n",
        polyline(p.x, p.more[k].y, p.log_y, px, py), kColours[(k + 1) % 6]);
  if (!p.more.empty()) {  // legend, top right inside the frame
    for (std::size_t k = 0; k <= p.more.size(); ++k) {
      const double y = top + 16 + 16 * static_cast<double>(k);
      out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"14\" height=\"3\" fill=\"{}\"/>\n",
                         w - right - 150, y - 4, kColours[k % 6]);
      out += fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", w - right - 130, y,
                         escape(k == 0 ? p.y_name : p.more[k - 1].name));
    }
  }
  return out + "</svg>\n";
}

}  // namespace taut::io
