#include "apps/plot.hpp"

#include <cairo-svg.h>
#include <cairo.h>
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

// fontconfig, under cairo's text API, keeps its configuration until the process exits by
// design. Tell LeakSanitizer, so that sanitizer builds of every binary that draws text
// (this file is linked wherever a figure is drawn) report only real leaks.
extern "C" const char* __lsan_default_suppressions() { return "leak:libfontconfig.so\n"; }

namespace chainscope::apps::plot {

Line& Axes::add_line(std::string label, std::vector<double> x, std::vector<double> y) {
  Line l;
  l.label = std::move(label);
  l.x = std::move(x);
  l.y = std::move(y);
  l.color = kPalette[lines.size() % std::size(kPalette)];
  lines.push_back(std::move(l));
  return lines.back();
}

Line& Axes::add_hline(std::string label, double yv, Color color) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& l : lines)
    for (double v : l.x)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!(lo <= hi)) lo = 0, hi = 1;
  Line l;
  l.label = std::move(label);
  l.x = {lo, hi};
  l.y = {yv, yv};
  l.color = color;
  l.width = 1.2;
  l.dashed = true;
  lines.push_back(std::move(l));
  return lines.back();
}

Figure::Figure(int r, int c, int w, int h) : rows(r), columns(c), width(w), height(h) {
  panels.resize(static_cast<std::size_t>(r * c));
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  const double step = (f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0) * mag;
  // Ticks as k * step from an integer k, so rounding cannot stall the loop.
  const double k0 = std::ceil(lo / step - 1e-9);
  for (int k = 0; k < 1000; ++k) {
    const double t = (k0 + k) * step;
    if (t > hi + 1e-9 * step) break;
    ticks.push_back(std::fabs(t) < 1e-12 * step ? 0.0 : t);
  }
  return ticks;
}

namespace {

void set_color(cairo_t* cr, const Color& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

std::string tick_label(double v, double step) {
  const double a = std::fabs(v);
  if (v != 0.0 && (a >= 1e5 || a < 1e-3)) return fmt::format("{:.2g}", v);
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  return fmt::format("{:.{}f}", v, decimals);
}

void text(cairo_t* cr, const std::string& s, double x, double y, double ax, double ay, double angle = 0.0) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, angle);
  cairo_move_to(cr, -ax * e.width - e.x_bearing, ay * e.height);
  cairo_show_text(cr, s.c_str());
  cairo_restore(cr);
}

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  void finish(std::optional<double> fixed_lo, std::optional<double> fixed_hi, bool pad) {
    if (!(lo <= hi)) lo = 0.0, hi = 1.0;
    // A flat series (to rounding) gets a range of +-5 % around its value.
    if (hi - lo <= 1e-9 * std::max(std::fabs(lo), std::fabs(hi))) {
      const double d = lo == 0.0 ? 1.0 : 0.05 * std::fabs(lo);
      lo -= d, hi += d;
    } else if (pad) {
      const double d = 0.05 * (hi - lo);
      lo -= d, hi += d;
    }
    if (fixed_lo) lo = *fixed_lo;
    if (fixed_hi) hi = *fixed_hi;
  }
};

}  // namespace

void draw_axes(cairo_t* cr, const Axes& axes, double x, double y, double w, double h) {
  const double font = std::clamp(h / 22.0, 9.0, 14.0);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, font);
  // Plot area inside the panel, leaving room for ticks, labels and the title.
  const double left = x + 4.2 * font, right = x + w - 0.8 * font;
  const double top = y + (axes.title.empty() ? 0.8 : 2.0) * font, bottom = y + h - 3.2 * font;
  if (right <= left || bottom <= top) return;

  Range rx, ry;
  for (const auto& l : axes.lines) {
    for (std::size_t k = 0; k < l.x.size() && k < l.y.size(); ++k)
      if (std::isfinite(l.x[k]) && std::isfinite(l.y[k])) rx.add(l.x[k]), ry.add(l.y[k]);
  }
  rx.finish(axes.xmin, axes.xmax, false);
  ry.finish(axes.ymin, axes.ymax, true);
  auto px = [&](double v) { return left + (v - rx.lo) / (rx.hi - rx.lo) * (right - left); };
  auto py = [&](double v) { return bottom - (v - ry.lo) / (ry.hi - ry.lo) * (bottom - top); };

  cairo_save(cr);
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_clip(cr);
  for (const auto& s : axes.spans) {
    set_color(cr, s.color);
    const double a = std::clamp(px(s.x0), left, right), b = std::clamp(px(s.x1), left, right);
    cairo_rectangle(cr, a, top, std::max(b - a, 1.0), bottom - top);
    cairo_fill(cr);
  }
  // Grid lines at the ticks.
  cairo_set_source_rgba(cr, 0, 0, 0, 0.08);
  cairo_set_line_width(cr, 1.0);
  const auto xt = nice_ticks(rx.lo, rx.hi, std::max(2, static_cast<int>((right - left) / (6 * font))));
  const auto yt = nice_ticks(ry.lo, ry.hi, std::max(2, static_cast<int>((bottom - top) / (3 * font))));
  for (double t : xt) cairo_move_to(cr, px(t), top), cairo_line_to(cr, px(t), bottom);
  for (double t : yt) cairo_move_to(cr, left, py(t)), cairo_line_to(cr, right, py(t));
  cairo_stroke(cr);
  // Lines, broken at NaN.
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const auto& l : axes.lines) {
    set_color(cr, l.color);
    cairo_set_line_width(cr, l.width);
    const double dash[] = {5.0, 3.0};
    cairo_set_dash(cr, dash, l.dashed ? 2 : 0, 0.0);
    if (l.markers != Marker::kNone) {
      for (std::size_t k = 0; k < l.x.size() && k < l.y.size(); ++k) {
        if (!std::isfinite(l.x[k]) || !std::isfinite(l.y[k])) continue;
        if (l.markers == Marker::kCircle)
          cairo_arc(cr, px(l.x[k]), py(l.y[k]), 5.0, 0, 2 * M_PI);
        else
          cairo_rectangle(cr, px(l.x[k]) - 4.5, py(l.y[k]) - 4.5, 9.0, 9.0);
        cairo_fill(cr);
      }
      continue;
    }
    bool pen = false;
    for (std::size_t k = 0; k < l.x.size() && k < l.y.size(); ++k) {
      if (!std::isfinite(l.x[k]) || !std::isfinite(l.y[k])) {
        pen = false;
        continue;
      }
      if (pen) cairo_line_to(cr, px(l.x[k]), py(l.y[k]));
      else cairo_move_to(cr, px(l.x[k]), py(l.y[k]));
      pen = true;
    }
    if (l.x.size() == 1 && std::isfinite(l.y[0])) {  // a single point: a dot
      cairo_arc(cr, px(l.x[0]), py(l.y[0]), 2.0, 0, 2 * M_PI);
      cairo_fill(cr);
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
  cairo_restore(cr);

  // Frame, ticks and labels.
  cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_stroke(cr);
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1.0, ystep = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  for (double t : xt) {
    cairo_move_to(cr, px(t), bottom);
    cairo_line_to(cr, px(t), bottom + 0.3 * font);
    cairo_stroke(cr);
    text(cr, tick_label(t, xstep), px(t), bottom + 1.4 * font, 0.5, 0.0);
  }
  for (double t : yt) {
    cairo_move_to(cr, left, py(t));
    cairo_line_to(cr, left - 0.3 * font, py(t));
    cairo_stroke(cr);
    text(cr, tick_label(t, ystep), left - 0.5 * font, py(t), 1.0, 0.5);
  }
  if (!axes.xlabel.empty()) text(cr, axes.xlabel, 0.5 * (left + right), bottom + 2.7 * font, 0.5, 0.0);
  if (!axes.ylabel.empty()) text(cr, axes.ylabel, x + 0.9 * font, 0.5 * (top + bottom), 0.5, 0.5, -M_PI / 2);
  if (!axes.title.empty()) text(cr, axes.title, 0.5 * (left + right), top - 0.7 * font, 0.5, 0.0);

  // Legend in the top-right corner of the plot area.
  if (axes.legend) {
    std::vector<const Line*> shown;
    for (const auto& l : axes.lines)
      if (!l.label.empty()) shown.push_back(&l);
    if (!shown.empty()) {
      double tw = 0.0;
      for (const auto* l : shown) {
        cairo_text_extents_t e;
        cairo_text_extents(cr, l->label.c_str(), &e);
        tw = std::max(tw, e.x_advance);
      }
      const double lh = 1.3 * font, bw = tw + 3.2 * font, bh = lh * shown.size() + 0.4 * font;
      const double bx = right - bw - 0.4 * font, by = top + 0.4 * font;
      cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
      cairo_rectangle(cr, bx, by, bw, bh);
      cairo_fill(cr);
      for (std::size_t k = 0; k < shown.size(); ++k) {
        const double ly = by + 0.2 * font + (k + 0.5) * lh;
        set_color(cr, shown[k]->color);
        cairo_set_line_width(cr, std::max(2.0, shown[k]->width));
        if (shown[k]->markers == Marker::kCircle) {
          cairo_arc(cr, bx + 1.3 * font, ly, 5.0, 0, 2 * M_PI);
          cairo_fill(cr);
        } else if (shown[k]->markers == Marker::kSquare) {
          cairo_rectangle(cr, bx + 1.3 * font - 4.5, ly - 4.5, 9.0, 9.0);
          cairo_fill(cr);
        } else {
          cairo_move_to(cr, bx + 0.4 * font, ly);
          cairo_line_to(cr, bx + 2.2 * font, ly);
          cairo_stroke(cr);
        }
        cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
        text(cr, shown[k]->label, bx + 2.7 * font, ly, 0.0, 0.5);
      }
    }
  }
}

namespace {

void draw_figure(cairo_t* cr, const Figure& f) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  double top = 0.0;
  if (!f.title.empty()) {
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    cairo_set_font_size(cr, 16.0);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    text(cr, f.title, 0.5 * f.width, 14.0, 0.5, 0.5);
    top = 28.0;
  }
  const double pw = static_cast<double>(f.width) / f.columns, ph = (f.height - top) / f.rows;
  for (int r = 0; r < f.rows; ++r)
    for (int c = 0; c < f.columns; ++c) {
      cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
      draw_axes(cr, f.panels[static_cast<std::size_t>(r * f.columns + c)], c * pw, top + r * ph, pw, ph);
    }
}

}  // namespace

void save(const Figure& figure, const std::filesystem::path& path) {
  const bool svg = path.extension() == ".svg";
  cairo_surface_t* surface = svg ? cairo_svg_surface_create(path.c_str(), figure.width, figure.height)
                                 : cairo_image_surface_create(CAIRO_FORMAT_ARGB32, figure.width, figure.height);
  cairo_t* cr = cairo_create(surface);
  draw_figure(cr, figure);
  cairo_destroy(cr);
  cairo_status_t status = CAIRO_STATUS_SUCCESS;
  if (!svg) status = cairo_surface_write_to_png(surface, path.c_str());
  cairo_surface_finish(surface);
  if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot write figure " + path.string() + ": " + cairo_status_to_string(status));
}

}  // namespace chainscope::apps::plot
