#include "apps/network_drawing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace chainscope::apps {

double grain_outline_px(double d_g, double scale) { return std::clamp(0.03 * d_g * scale, 0.2, 1.0); }

double contact_width_px(double d_g, double scale) { return 0.45 * d_g * scale; }

void draw_disks(cairo_t* cr, const PictureView& view, std::span<const Disk> disks, double outline_px) {
  for (const bool highlighted : {false, true}) {
    bool any = false;
    for (const Disk& d : disks) {
      if (d.highlighted != highlighted) continue;
      cairo_new_sub_path(cr);
      cairo_arc(cr, view.x(d.x), view.y(d.y), d.r * view.scale, 0, 2 * std::numbers::pi);
      any = true;
    }
    if (!any) continue;
    if (highlighted) cairo_set_source_rgb(cr, 0.98, 0.80, 0.80);
    else cairo_set_source_rgb(cr, 0.90, 0.90, 0.90);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.62, 0.62, 0.62);
    cairo_set_line_width(cr, outline_px);
    cairo_stroke(cr);
  }
}

void draw_contacts(cairo_t* cr, const PictureView& view, std::span<const ContactStroke> contacts, double f_max,
                   double width_at_max_px, double min_px) {
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (const bool bearing : {false, true}) {
    if (bearing) cairo_set_source_rgb(cr, 1.0, 0.62, 0.10);
    else cairo_set_source_rgb(cr, 0.10, 0.12, 0.32);
    for (const ContactStroke& c : contacts) {
      if (c.bearing != bearing) continue;
      cairo_set_line_width(cr, std::max(min_px, f_max > 0.0 ? width_at_max_px * std::sqrt(c.force / f_max) : min_px));
      cairo_move_to(cr, view.x(c.xa), view.y(c.ya));
      cairo_line_to(cr, view.x(c.xb), view.y(c.yb));
      cairo_stroke(cr);
    }
  }
}

void draw_intruder(cairo_t* cr, const PictureView& view, double x, double y, double r) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, view.x(x), view.y(y), r * view.scale, 0, 2 * std::numbers::pi);
  cairo_set_source_rgba(cr, 0.85, 0.1, 0.1, 0.12);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.85, 0.1, 0.1);
  cairo_set_line_width(cr, 3.0);
  cairo_stroke(cr);
}

}  // namespace chainscope::apps
