#include "apps/figure_network.hpp"

#include <cairo-svg.h>
#include <cairo.h>
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "apps/network_drawing.hpp"
#include "graph/contact_graph.hpp"
#include "graph/regions.hpp"
#include "sim/model/errors.hpp"

namespace chainscope::apps {

void draw_network(const sim::RunInfo& info, const sim::Frame& frame, const NetworkPictureOptions& options,
                  const std::filesystem::path& path) {
  const auto ext = path.extension();
  if (ext != ".png" && ext != ".svg")
    throw sim::InputError(fmt::format("{}: the picture must be a .png or .svg file", path.string()));
  const graph::Box box = graph::cell_box(info);
  const double lx = box.xmax - box.xmin, ly = box.ymax - box.ymin;
  const double margin = 10.0, caption = 34.0;  // px
  const double scale = (options.width_px - 2 * margin) / lx;  // px per m
  const int width = options.width_px;
  const int height = static_cast<int>(std::ceil(ly * scale + 2 * margin + caption));
  const PictureView view{.xmin = box.xmin, .ymax = box.ymax, .scale = scale, .left = margin, .top = margin + caption};
  auto X = [&](double x) { return view.x(x); };
  auto Y = [&](double y) { return view.y(y); };

  graph::ContactGraph cg;
  cg.build(frame, info.bodies, options.network);
  const float* p = frame.position.data();
  const std::size_t bodies = info.bodies.size();

  cairo_surface_t* surface = ext == ".svg" ? cairo_svg_surface_create(path.c_str(), width, height)
                                           : cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);

  // Walls.
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_set_line_width(cr, 2.0);
  cairo_rectangle(cr, X(box.xmin), Y(box.ymax), lx * scale, ly * scale);
  cairo_stroke(cr);

  const double d_g = info.geometry.mean_grain_diameter();
  std::vector<Disk> disks;
  disks.reserve(bodies);
  for (std::size_t i = 0; i < bodies; ++i)
    if (static_cast<std::int64_t>(i) != cg.intruder()) disks.push_back({p[2 * i], p[2 * i + 1], info.bodies.radius[i]});
  draw_disks(cr, view, disks, grain_outline_px(d_g, scale));

  // Contacts: from a grain's centre to the other's, or to the contact point of a wall or the
  // intruder.
  const auto& g = cg.graph();
  auto end_point = [&](graph::Vertex v, const graph::ContactEdge& e, double& x, double& y) {
    if (cg.is_grain(v)) {
      x = p[2 * v];
      y = p[2 * v + 1];
    } else {
      x = e.point[0];
      y = e.point[1];
    }
  };
  double fmax = 0.0;
  std::vector<ContactStroke> contacts;
  contacts.reserve(frame.contacts.size());
  for (auto [it, end] = boost::edges(g); it != end; ++it) {
    const auto& e = g[*it];
    fmax = std::max(fmax, double(e.force));
    ContactStroke c{.force = e.force, .bearing = e.bearing};
    end_point(boost::source(*it, g), e, c.xa, c.ya);
    end_point(boost::target(*it, g), e, c.xb, c.yb);
    contacts.push_back(c);
  }
  draw_contacts(cr, view, contacts, fmax, contact_width_px(d_g, scale), 0.3);

  // Cavity outline: the edges between cavity cells and the rest.
  if (options.show_cavity && cg.intruder() >= 0) {
    graph::CavityFinder finder(info, options.cavity);
    finder.find(frame);
    const double h = finder.spacing();
    const auto& b = finder.box();
    auto in = [&](int i, int j) {
      return i >= 0 && j >= 0 && i < finder.columns() && j < finder.rows() && finder.in_cavity(i, j);
    };
    cairo_set_source_rgba(cr, 0.15, 0.45, 0.95, 0.18);
    for (int j = 0; j < finder.rows(); ++j)
      for (int i = 0; i < finder.columns(); ++i)
        if (in(i, j)) cairo_rectangle(cr, X(b.xmin + i * h), Y(b.ymin + (j + 1) * h), h * scale, h * scale);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.15, 0.45, 0.95);
    cairo_set_line_width(cr, 2.0);
    for (int j = 0; j < finder.rows(); ++j)
      for (int i = 0; i < finder.columns(); ++i) {
        if (!in(i, j)) continue;
        const double x0 = b.xmin + i * h, x1 = x0 + h, y0 = b.ymin + j * h, y1 = y0 + h;
        if (!in(i - 1, j)) cairo_move_to(cr, X(x0), Y(y0)), cairo_line_to(cr, X(x0), Y(y1));
        if (!in(i + 1, j)) cairo_move_to(cr, X(x1), Y(y0)), cairo_line_to(cr, X(x1), Y(y1));
        if (!in(i, j - 1)) cairo_move_to(cr, X(x0), Y(y0)), cairo_line_to(cr, X(x1), Y(y0));
        if (!in(i, j + 1)) cairo_move_to(cr, X(x0), Y(y1)), cairo_line_to(cr, X(x1), Y(y1));
      }
    cairo_stroke(cr);
  }

  // Intruder outline.
  if (cg.intruder() >= 0) {
    const auto k = static_cast<std::size_t>(cg.intruder());
    draw_intruder(cr, view, p[2 * k], p[2 * k + 1], info.bodies.radius[k]);
  }

  // Caption.
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, std::clamp(options.width_px / 110.0, 8.0, 15.0));
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_move_to(cr, margin, 22.0);
  const std::string text = fmt::format(
      "t = {:.4f} s (frame {}) | {} contacts: bearing (orange) f > {:.3g} N{}: {}, dissipative (navy): {} | "
      "red intruder, blue cavity",
      frame.time, frame.index, cg.contact_count(graph::Network::kAll), cg.threshold(),
      options.network.threshold ? "" : " = mean", cg.contact_count(graph::Network::kBearing),
      cg.contact_count(graph::Network::kDissipative));
  cairo_show_text(cr, text.c_str());

  cairo_destroy(cr);
  cairo_status_t status = CAIRO_STATUS_SUCCESS;
  if (ext == ".png") status = cairo_surface_write_to_png(surface, path.c_str());
  cairo_surface_finish(surface);
  if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS)
    throw sim::InputError(fmt::format("cannot write {}: {}", path.string(), cairo_status_to_string(status)));
}

}  // namespace chainscope::apps
