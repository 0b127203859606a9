// The drawing of a force network, shared by `chainscope render` (apps/figure_network.hpp)
// and the chain figures (apps/chains_figures.hpp): grains as pale disks (highlighted ones
// pink), contacts as segments from end to end whose width grows as sqrt(f / f_max), bearing
// contacts orange drawn over dissipative ones navy, and the intruder outlined in red. The
// square root keeps the chains near the intruder, 10^3 times the mean force, from swamping
// the picture while weak contacts stay visible.
#pragma once
#include <cairo.h>

#include <span>

namespace chainscope::apps {

// Maps the plane (m; y up) to the picture (px; y down): the point (xmin, ymax) lands on
// (left, top).
struct PictureView {
  double xmin = 0.0, ymax = 0.0;  // m
  double scale = 1.0;             // px per m
  double left = 0.0, top = 0.0;   // px
  double x(double plane_x) const { return left + (plane_x - xmin) * scale; }
  double y(double plane_y) const { return top + (ymax - plane_y) * scale; }
};

struct Disk {
  double x = 0.0, y = 0.0, r = 0.0;  // m
  bool highlighted = false;
};

// A contact as drawn: between a grain's centre and the other grain's centre, or the contact
// point for a wall or the intruder (m).
struct ContactStroke {
  double xa = 0.0, ya = 0.0, xb = 0.0, yb = 0.0;
  double force = 0.0;  // N, by the report's measure
  bool bearing = false;
};

// Widths on the picture for grains of mean diameter d_g (m): the outline of a grain, and a
// contact at f = f_max.
double grain_outline_px(double d_g, double scale);
double contact_width_px(double d_g, double scale);

// The disks, the plain ones first, each group filled and then outlined.
void draw_disks(cairo_t* cr, const PictureView& view, std::span<const Disk> disks, double outline_px);

// The contacts in order, the dissipative ones first, then the bearing ones over them; a
// contact of force f is max(min_px, width_at_max_px sqrt(f / f_max)) wide (min_px when
// f_max is 0).
void draw_contacts(cairo_t* cr, const PictureView& view, std::span<const ContactStroke> contacts, double f_max,
                   double width_at_max_px, double min_px);

// The intruder: a faint red disk with a red outline.
void draw_intruder(cairo_t* cr, const PictureView& view, double x, double y, double r);

}  // namespace chainscope::apps
