#include "studies/report_svg.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace labrador::studies {
namespace {

constexpr double width = 640, height = 400;
constexpr double left = 78, right = 20, top = 40, bottom = 58;
constexpr const char* ink = "#1f4e79";
// Series told apart by colour (the Tableau 10 order, distinct in grey too).
constexpr const char* palette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                   "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

std::string escaped(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// A tick step of 1, 2 or 5 × 10^n giving about `target` intervals over span.
double nice_step(double span, int target) {
  const double raw = span / target;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0}) {
    if (raw <= m * p) return m * p;
  }
  return 10.0 * p;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double x) {
    if (!std::isfinite(x)) return;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  // Widened to whole ticks; a single value gets a span around it.
  Range nice(int target = 6) const {
    Range r = *this;
    if (!std::isfinite(r.lo)) r = {0.0, 1.0};
    if (r.hi - r.lo <= 0) {
      const double pad = r.lo == 0 ? 1.0 : std::abs(r.lo) * 0.1;
      r = {r.lo - pad, r.hi + pad};
    }
    const double step = nice_step(r.hi - r.lo, target);
    return {std::floor(r.lo / step + 1e-9) * step, std::ceil(r.hi / step - 1e-9) * step};
  }
};

std::string number_label(double x, double step) {
  const int digits = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  return fmt::format("{:.{}f}", std::abs(x) < step * 1e-6 ? 0.0 : x, digits);
}

// A plot frame: data ranges to pixels, axes with ticks and labels.
class Frame {
 public:
  Frame(Range x, Range y, const Axes& axes, bool y_ticks = true) : x_(x.nice()), y_(y_ticks ? y.nice(5) : y) {
    svg_ = fmt::format(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
        "font-family=\"Helvetica, Arial, sans-serif\" font-size=\"12\">\n"
        "<rect width=\"{0}\" height=\"{1}\" fill=\"white\"/>\n"
        "<text x=\"{2}\" y=\"24\" text-anchor=\"middle\" font-size=\"15\" font-weight=\"bold\">{3}</text>\n",
        width, height, width / 2, escaped(axes.title));
    const double ys = nice_step(y_.hi - y_.lo, 5);
    for (double v = y_.lo; y_ticks && v <= y_.hi + ys * 1e-6; v += ys) {
      svg_ += fmt::format(
          "<line x1=\"{0}\" x2=\"{1}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\" stroke=\"#e0e0e0\"/>"
          "<text x=\"{3}\" y=\"{4:.1f}\" text-anchor=\"end\">{5}</text>\n",
          left, width - right, py(v), left - 6, py(v) + 4, number_label(v, ys));
    }
    const double xs = nice_step(x_.hi - x_.lo, 6);
    for (double v = x_.lo; v <= x_.hi + xs * 1e-6; v += xs) {
      svg_ += fmt::format(
          "<line x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"{1}\" y2=\"{2}\" stroke=\"#e0e0e0\"/>"
          "<text x=\"{0:.1f}\" y=\"{3}\" text-anchor=\"middle\">{4}</text>\n",
          px(v), top, height - bottom, height - bottom + 16, number_label(v, xs));
    }
    svg_ += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#444\"/>\n", left,
                        top, width - left - right, height - top - bottom);
    svg_ += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", (left + width - right) / 2,
                        height - 14, escaped(axes.x_label));
    svg_ += fmt::format("<text transform=\"translate(18 {}) rotate(-90)\" text-anchor=\"middle\">{}</text>\n",
                        (top + height - bottom) / 2, escaped(axes.y_label));
  }

  [[nodiscard]] double px(double x) const { return left + (x - x_.lo) / (x_.hi - x_.lo) * (width - left - right); }
  [[nodiscard]] double py(double y) const {
    return height - bottom - (y - y_.lo) / (y_.hi - y_.lo) * (height - top - bottom);
  }

  void add(const std::string& s) { svg_ += s; }
  void marker(std::optional<double> x) {
    if (!x) return;
    svg_ += fmt::format(
        "<line x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"{1}\" y2=\"{2}\" stroke=\"#c0392b\" "
        "stroke-dasharray=\"6 4\" stroke-width=\"1.5\"/>\n",
        px(*x), top, height - bottom);
  }
  std::string done() { return svg_ + "</svg>\n"; }

 private:
  Range x_, y_;
  std::string svg_;
};

std::vector<double> finite(const std::vector<double>& v) {
  std::vector<double> out;
  for (const double x : v) {
    if (std::isfinite(x)) out.push_back(x);
  }
  return out;
}

std::string polyline(const Frame& f, const std::vector<double>& x, const std::vector<double>& y) {
  std::string pts;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (std::isfinite(x[i]) && std::isfinite(y[i])) pts += fmt::format("{:.1f},{:.1f} ", f.px(x[i]), f.py(y[i]));
  }
  return pts;
}

// A legend's line of `colour` and its label, the text's baseline at y.
std::string legend_entry(double x, double y, const char* colour, const std::string& label) {
  return fmt::format(
      "<line x1=\"{0}\" x2=\"{1}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\" stroke=\"{3}\" stroke-width=\"3\"/>"
      "<text x=\"{4}\" y=\"{5:.1f}\" font-size=\"11\">{6}</text>\n",
      x, x + 18, y - 4, colour, x + 23, y, escaped(label));
}

// Where a legend's entries go along the top of the frame, right-aligned,
// in as many rows as they need: per entry its x and its row.
struct LegendSlot {
  double x = 0.0;
  int row = 0;
};
std::vector<LegendSlot> legend_layout(const std::vector<std::string>& labels) {
  const double room = width - left - right - 12;
  std::vector<LegendSlot> slots;
  std::vector<double> row_width{0.0};
  for (const std::string& l : labels) {
    const double w = std::round(30 + 6.5 * static_cast<double>(l.size()));
    if (row_width.back() > 0 && row_width.back() + w > room) row_width.push_back(0.0);
    slots.push_back({row_width.back(), static_cast<int>(row_width.size()) - 1});
    row_width.back() += w;
  }
  // Right-aligned: each row ends at the frame's right edge.
  for (LegendSlot& s : slots) s.x += width - right - 4 - row_width[static_cast<std::size_t>(s.row)];
  return slots;
}
int legend_rows(const std::vector<std::string>& labels) {
  const std::vector<LegendSlot> slots = legend_layout(labels);
  return slots.empty() ? 0 : slots.back().row + 1;
}

// A legend along the top of the frame, on a white ground.
std::string legend_row(const std::vector<std::string>& labels, const std::vector<const char*>& colours) {
  const std::vector<LegendSlot> slots = legend_layout(labels);
  if (slots.empty()) return {};
  double from = width;
  for (const LegendSlot& s : slots) from = std::min(from, s.x);
  std::string out =
      fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"white\" fill-opacity=\"0.85\"/>\n",
                  from - 4, top + 2, width - right - from + 2, 4 + 15 * legend_rows(labels));
  for (std::size_t k = 0; k < labels.size(); ++k) {
    out += legend_entry(slots[k].x, top + 15 + 15 * slots[k].row, colours[k], labels[k]);
  }
  return out;
}

}  // namespace

std::string svg_histogram(const std::vector<double>& values, std::size_t bins, const Axes& axes,
                          std::optional<double> marker) {
  const std::vector<double> v = finite(values);
  Range x;
  for (const double e : v) x.add(e);
  if (marker) x.add(*marker);
  const Range nx = x.nice();
  std::vector<std::size_t> counts(std::max<std::size_t>(1, bins));
  const double w = (nx.hi - nx.lo) / static_cast<double>(counts.size());
  for (const double e : v) {
    counts[std::min(counts.size() - 1, static_cast<std::size_t>((e - nx.lo) / w))]++;
  }
  Range y;
  y.add(0);
  y.add(static_cast<double>(*std::max_element(counts.begin(), counts.end())));
  Frame f(nx, y, axes);
  for (std::size_t b = 0; b < counts.size(); ++b) {
    const double x0 = f.px(nx.lo + w * static_cast<double>(b));
    const double x1 = f.px(nx.lo + w * static_cast<double>(b + 1));
    const double y1 = f.py(static_cast<double>(counts[b]));
    f.add(
        fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"{}\" "
                    "fill-opacity=\"0.8\" stroke=\"white\"/>\n",
                    x0, y1, x1 - x0, f.py(0) - y1, ink));
  }
  f.marker(marker);
  return f.done();
}

std::string svg_cdf(const std::vector<double>& values, const Axes& axes, std::optional<double> marker) {
  return svg_cdfs({{"", values}}, axes, marker);
}

std::string svg_cdfs(const std::vector<Series>& series, const Axes& axes, std::optional<double> marker) {
  Range x;
  std::vector<std::vector<double>> sorted;
  for (const Series& s : series) {
    sorted.push_back(finite(s.values));
    std::sort(sorted.back().begin(), sorted.back().end());
    for (const double e : sorted.back()) x.add(e);
  }
  if (marker) x.add(*marker);
  Frame f(x, {0.0, 1.0}, axes);
  for (std::size_t k = 0; k < sorted.size(); ++k) {
    const std::vector<double>& v = sorted[k];
    std::vector<double> sx, sy;
    for (std::size_t i = 0; i < v.size(); ++i) {
      sx.insert(sx.end(), {v[i], v[i]});
      sy.insert(sy.end(), {static_cast<double>(i) / static_cast<double>(v.size()),
                           static_cast<double>(i + 1) / static_cast<double>(v.size())});
    }
    const char* colour = series.size() == 1 ? ink : palette[k % std::size(palette)];
    f.add(fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"/>\n", polyline(f, sx, sy),
                      colour));
    // The legend, top left inside the frame, one line per series.
    if (!series[k].label.empty())
      f.add(legend_entry(left + 8, top + 14 + 15 * static_cast<double>(k), colour, series[k].label));
  }
  f.marker(marker);
  return f.done();
}

std::string svg_intervals(const std::vector<Interval>& rows, double reference, const Axes& axes, bool bars) {
  Range x;
  x.add(reference);
  for (const Interval& r : rows) {
    for (const double e : {r.estimate, r.low, r.high}) x.add(e);
  }
  const auto n = static_cast<double>(std::max<std::size_t>(1, rows.size()));
  Frame f(x, {0.0, n}, axes, false);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Interval& r = rows[i];
    const double y = f.py(n - static_cast<double>(i) - 0.62);
    const char* colour = palette[i % std::size(palette)];
    if (bars && std::isfinite(r.estimate)) {
      const double a = f.px(std::min(r.estimate, reference));
      const double z = f.px(std::max(r.estimate, reference));
      f.add(
          fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"{}\" "
                      "fill-opacity=\"0.6\"/>\n",
                      a, y - 7, std::max(1.0, z - a), 14.0, colour));
    }
    if (std::isfinite(r.low) && std::isfinite(r.high)) {
      f.add(
          fmt::format("<line x1=\"{0:.1f}\" x2=\"{1:.1f}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\" stroke=\"#222\" "
                      "stroke-width=\"1.5\"/><line x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"{3:.1f}\" y2=\"{4:.1f}\" "
                      "stroke=\"#222\"/><line x1=\"{1:.1f}\" x2=\"{1:.1f}\" y1=\"{3:.1f}\" y2=\"{4:.1f}\" "
                      "stroke=\"#222\"/>\n",
                      f.px(r.low), f.px(r.high), y, y - 5, y + 5));
    }
    if (std::isfinite(r.estimate) && !bars) {
      f.add(fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"{}\"/>\n", f.px(r.estimate), y, colour));
    }
    f.add(fmt::format("<text x=\"{}\" y=\"{:.1f}\" font-size=\"11\">{}</text>\n", left + 4, y - 10, escaped(r.label)));
  }
  f.add(fmt::format("<line x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"{1}\" y2=\"{2}\" stroke=\"#222\"/>\n", f.px(reference),
                    top, height - bottom));
  return f.done();
}

std::string svg_tornado(const std::vector<Bar>& bars, double base, const Axes& axes, bool legend) {
  Range x;
  x.add(base);
  for (const Bar& b : bars) {
    x.add(b.low);
    x.add(b.high);
  }
  const auto n = static_cast<double>(std::max<std::size_t>(1, bars.size()));
  Frame f(x, {0.0, n}, axes, false);
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const Bar& b = bars[i];
    const double y0 = f.py(n - static_cast<double>(i) - 0.3);
    const double y1 = f.py(n - static_cast<double>(i) - 0.9);
    for (const auto& [end, colour] : {std::pair{b.low, "#2e86c1"}, std::pair{b.high, "#e67e22"}}) {
      if (!std::isfinite(end)) continue;
      const double a = f.px(std::min(end, base));
      const double z = f.px(std::max(end, base));
      f.add(fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"{}\"/>\n", a, y0,
                        std::max(1.0, z - a), y1 - y0, colour));
    }
    f.add(fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"11\">{}</text>\n", f.px(base) + 4, y0 - 3,
                      escaped(b.label)));
  }
  f.add(fmt::format("<line x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"{1}\" y2=\"{2}\" stroke=\"#222\"/>\n", f.px(base), top,
                    height - bottom));
  if (!legend) return f.done();
  f.add(
      fmt::format("<rect x=\"{0}\" y=\"{1}\" width=\"10\" height=\"10\" fill=\"#2e86c1\"/>"
                  "<text x=\"{2}\" y=\"{3}\">low</text><rect x=\"{4}\" y=\"{1}\" width=\"10\" height=\"10\" "
                  "fill=\"#e67e22\"/><text x=\"{5}\" y=\"{3}\">high</text>\n",
                  width - 130, top - 16, width - 116, top - 7, width - 80, width - 66));
  return f.done();
}

std::string svg_band(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& lower,
                     const std::vector<double>& upper, const Axes& axes) {
  Range rx, ry;
  for (std::size_t i = 0; i < x.size(); ++i) {
    rx.add(x[i]);
    ry.add(lower[i]);
    ry.add(upper[i]);
  }
  Frame f(rx, ry, axes);
  std::vector<double> bx(x.rbegin(), x.rend());
  std::vector<double> by(lower.rbegin(), lower.rend());
  f.add(fmt::format("<polygon points=\"{}{}\" fill=\"{}\" fill-opacity=\"0.2\"/>\n", polyline(f, x, upper),
                    polyline(f, bx, by), ink));
  f.add(fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"/>\n", polyline(f, x, y),
                    ink));
  for (std::size_t i = 0; i < x.size(); ++i) {
    f.add(fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\" fill=\"{}\"/>\n", f.px(x[i]), f.py(y[i]), ink));
  }
  return f.done();
}

std::string svg_lines(const std::vector<double>& x, const std::vector<Series>& lines, const Axes& axes,
                      std::optional<double> y_floor) {
  Range rx, ry;
  for (const double e : x) rx.add(e);
  for (const Series& s : lines) {
    for (const double e : s.values) ry.add(e);
  }
  // The floor is the axis' bottom, unless the data go clearly below it (a slip a little below 0 stays off).
  if (y_floor && !(ry.lo < *y_floor - 0.05 * (ry.hi - *y_floor))) ry.lo = *y_floor;
  if (y_floor) ry.add(*y_floor);
  std::vector<std::string> labels;
  std::vector<const char*> colours;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    labels.push_back(lines[k].label);
    colours.push_back(lines.size() == 1 ? ink : palette[k % std::size(palette)]);
  }
  // Head room for the legend's rows.
  const int rows = lines.size() > 1 ? legend_rows(labels) : 0;
  if (std::isfinite(ry.hi)) ry.add(ry.hi + 0.1 * rows * (ry.hi - ry.lo));
  Frame f(rx, ry, axes);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    f.add(fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\"/>\n",
                      polyline(f, x, lines[k].values), colours[k]));
  }
  if (rows > 0) f.add(legend_row(labels, colours));
  return f.done();
}

std::string svg_states(const std::vector<double>& x, const std::vector<Series>& rows,
                       const std::vector<std::string>& states, const Axes& axes) {
  // State 0 blank; the last red, the one before amber, … (release; hold, dump).
  constexpr const char* from_last[] = {"#c0392b", "#f0a500", "#7d3c98", "#2e86c1"};
  const std::size_t n_states = std::min(states.size(), std::size(from_last) + 1);
  const auto colour = [&](long state) { return from_last[n_states - 1 - static_cast<std::size_t>(state)]; };
  Range rx;
  for (const double e : x) rx.add(e);
  const auto n = static_cast<double>(std::max<std::size_t>(1, rows.size()));
  // One strip per row and one more for the legend.
  Frame f(rx, {0.0, n + 1.0}, axes, false);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double y0 = f.py(n - static_cast<double>(k) - 0.1);
    const double y1 = f.py(n - static_cast<double>(k) - 0.9);
    const std::vector<double>& v = rows[k].values;
    // Each run of one state from x[i] to the next sample's x.
    for (std::size_t i = 0; i + 1 < x.size() && i < v.size();) {
      const long state = std::isfinite(v[i]) ? std::lround(v[i]) : 0;
      std::size_t j = i + 1;
      while (j + 1 < x.size() && j < v.size() && std::isfinite(v[j]) && std::lround(v[j]) == state) ++j;
      if (state > 0 && static_cast<std::size_t>(state) < n_states) {
        f.add(fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"{}\"/>\n",
                          f.px(x[i]), y0, std::max(0.5, f.px(x[j]) - f.px(x[i])), y1 - y0, colour(state)));
      }
      i = j;
    }
    f.add(fmt::format("<text x=\"{}\" y=\"{:.1f}\" text-anchor=\"end\" font-size=\"11\">{}</text>\n", left - 6,
                      (y0 + y1) / 2 + 4, escaped(rows[k].label)));
  }
  std::vector<std::string> labels;
  std::vector<const char*> swatches;
  for (std::size_t s = 1; s < n_states; ++s) {
    labels.push_back(states[s]);
    swatches.push_back(colour(static_cast<long>(s)));
  }
  f.add(legend_row(labels, swatches));
  return f.done();
}

std::string svg_scatter(const std::vector<double>& x, const std::vector<double>& y, const Axes& axes) {
  Range rx, ry;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) continue;
    rx.add(x[i]);
    ry.add(y[i]);
  }
  Frame f(rx, ry, axes);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) continue;
    f.add(fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"{}\" fill-opacity=\"0.7\"/>\n", f.px(x[i]),
                      f.py(y[i]), ink));
  }
  return f.done();
}

}  // namespace labrador::studies
