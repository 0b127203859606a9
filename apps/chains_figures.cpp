#include "apps/chains_figures.hpp"

#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <stdexcept>

#include "apps/network_drawing.hpp"
#include "apps/plot.hpp"

namespace chainscope::apps {

std::shared_ptr<const NetworkSnapshot> NetworkSnapshot::capture(const sim::Frame& frame,
                                                                const graph::ContactGraph& graph) {
  auto s = std::make_shared<NetworkSnapshot>();
  s->frame = frame.index;
  s->time = frame.time;
  s->threshold = graph.threshold();
  s->position = frame.position;
  const auto& g = graph.graph();
  s->links.resize(frame.contacts.size());
  for (auto [it, end] = boost::edges(g); it != end; ++it) {
    const auto& e = g[*it];
    const auto& c = frame.contacts[e.contact];
    auto& l = s->links[e.contact];
    l.a = c.body_a;
    l.b = c.body_b;
    l.force = e.force;
    l.point[0] = c.point[0];
    l.point[1] = c.point[1];
    l.bearing = e.bearing;
  }
  return s;
}

namespace {

void set_rgb(cairo_t* cr, double r, double g, double b, double a = 1.0) { cairo_set_source_rgba(cr, r, g, b, a); }

void write_png(cairo_surface_t* surface, const std::filesystem::path& png) {
  const cairo_status_t st = cairo_surface_write_to_png(surface, png.c_str());
  cairo_surface_destroy(surface);
  if (st != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot write figure " + png.string() + ": " + cairo_status_to_string(st));
}

}  // namespace

void draw_chain_on_network(const sim::RunInfo& info, const NetworkSnapshot& snap, const tracking::ChainRecord& chain,
                           std::string_view instant, const std::filesystem::path& png, std::string& csv) {
  const auto& pos = snap.position;
  const std::size_t bodies = info.bodies.size();
  const std::int64_t intruder = info.bodies.intruder_index();
  const double d_g = info.geometry.mean_grain_diameter();
  auto px = [&](std::size_t b) { return static_cast<double>(pos[2 * b]); };
  auto py = [&](std::size_t b) { return static_cast<double>(pos[2 * b + 1]); };

  // View: the chain's grains and the intruder, padded by 3 d_g, square, at least 10 d_g wide.
  double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
  auto grow = [&](double x, double y) {
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  };
  for (const auto b : chain.bodies) grow(px(b), py(b));
  if (intruder >= 0) grow(px(intruder), py(intruder));
  const double side = std::max({x1 - x0, y1 - y0, 4.0 * d_g}) + 6.0 * d_g;
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  x0 = cx - side / 2, x1 = cx + side / 2, y0 = cy - side / 2, y1 = cy + side / 2;
  auto in_view = [&](double x, double y, double r) {
    return x + r >= x0 && x - r <= x1 && y + r >= y0 && y - r <= y1;
  };

  const int width = 900, caption = 48, height = width + caption;
  const double scale = width / side;  // px per m
  const PictureView view{.xmin = x0, .ymax = y1, .scale = scale, .left = 0.0, .top = static_cast<double>(caption)};
  auto X = [&](double x) { return view.x(x); };
  auto Y = [&](double y) { return view.y(y); };

  std::vector<std::uint32_t> label(bodies, 0);
  for (std::size_t k = 0; k < chain.size(); ++k) label[chain.bodies[k]] = static_cast<std::uint32_t>(k + 1);
  // Link k of the chain joins label k and k+1 (k = 0: the intruder link).
  auto chain_link = [&](std::uint32_t a, std::int32_t b) -> int {
    if (b < 0) return -1;
    const auto ub = static_cast<std::uint32_t>(b);
    const auto la = a < bodies ? label[a] : 0, lb = ub < bodies ? label[ub] : 0;
    const bool a_int = static_cast<std::int64_t>(a) == intruder, b_int = static_cast<std::int64_t>(ub) == intruder;
    if ((a_int && lb == 1) || (b_int && la == 1)) return 0;
    if (la && lb && (la + 1 == lb || lb + 1 == la)) return static_cast<int>(std::min(la, lb));
    return -1;
  };

  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
  cairo_t* cr = cairo_create(surface);
  set_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_rectangle(cr, 0, caption, width, width);
  cairo_clip(cr);

  auto out = std::back_inserter(csv);
  // Grains in the view, the chain's highlighted.
  std::vector<Disk> disks;
  for (std::size_t b = 0; b < bodies; ++b) {
    if (static_cast<std::int64_t>(b) == intruder) continue;
    const double r = info.bodies.radius[b];
    if (!in_view(px(b), py(b), r)) continue;
    disks.push_back({px(b), py(b), r, label[b] != 0});
    fmt::format_to(out, "{},{},grain,{},,{},{},,,{},,,{}\n", instant, snap.time, b, pos[2 * b], pos[2 * b + 1], r,
                   label[b]);
  }
  draw_disks(cr, view, disks, grain_outline_px(d_g, scale));
  // Contacts with an end in the view: centre to centre (contact point for walls and the
  // intruder), dissipative first, then bearing; f_max is taken over the view.
  auto end_point = [&](std::int64_t body, const NetworkSnapshot::Link& l, double& x, double& y) {
    if (body >= 0 && body != intruder) {
      x = px(static_cast<std::size_t>(body));
      y = py(static_cast<std::size_t>(body));
    } else {
      x = l.point[0];
      y = l.point[1];
    }
  };
  double fmax = 0.0;
  std::vector<ContactStroke> contacts;
  std::vector<const NetworkSnapshot::Link*> drawn;
  for (const auto& l : snap.links) {
    ContactStroke c{.force = l.force, .bearing = l.bearing};
    end_point(l.a, l, c.xa, c.ya);
    end_point(l.b, l, c.xb, c.yb);
    if (!in_view(c.xa, c.ya, 0) && !in_view(c.xb, c.yb, 0)) continue;
    fmax = std::max(fmax, c.force);
    contacts.push_back(c);
    drawn.push_back(&l);
  }
  draw_contacts(cr, view, contacts, fmax, contact_width_px(d_g, scale), 0.5);
  for (const bool bearing : {false, true})
    for (std::size_t k = 0; k < contacts.size(); ++k) {
      const ContactStroke& c = contacts[k];
      const auto& l = *drawn[k];
      if (c.bearing != bearing) continue;
      const int link = chain_link(l.a, l.b);
      fmt::format_to(out, "{},{},contact,{},{},{},{},{},{},,{},{},{}\n", instant, snap.time, l.a, l.b, c.xa, c.ya,
                     c.xb, c.yb, l.force, l.bearing ? 1 : 0, link >= 0 ? fmt::format("{}", link) : std::string());
    }
  // The chain: its links as a dark red polyline from the intruder's centre, dashed where
  // the link is no longer bearing; labels on the grains.
  std::vector<char> link_ok(chain.size(), 0);
  for (const auto& l : snap.links) {
    const int k = chain_link(l.a, l.b);
    if (k >= 0 && l.bearing) link_ok[static_cast<std::size_t>(k)] = 1;
  }
  for (std::size_t k = 0; k < chain.size(); ++k) {
    const std::size_t from = k == 0 ? static_cast<std::size_t>(intruder) : chain.bodies[k - 1];
    if (k == 0 && intruder < 0) continue;
    set_rgb(cr, 0.70, 0.0, 0.0, 0.85);
    cairo_set_line_width(cr, link_ok[k] ? 3.0 : 2.0);
    if (!link_ok[k]) {
      const double dash[] = {8.0, 6.0};
      cairo_set_dash(cr, dash, 2, 0);
    }
    cairo_move_to(cr, X(px(from)), Y(py(from)));
    cairo_line_to(cr, X(px(chain.bodies[k])), Y(py(chain.bodies[k])));
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
  if (intruder >= 0) {
    const auto k = static_cast<std::size_t>(intruder);
    draw_intruder(cr, view, px(k), py(k), info.bodies.radius[k]);
  }
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(cr, std::clamp(0.3 * d_g * scale, 9.0, 18.0));
  for (std::size_t k = 0; k < chain.size(); ++k) {
    const auto b = chain.bodies[k];
    const std::string s = fmt::format("{}", k + 1);
    cairo_text_extents_t ext;
    cairo_text_extents(cr, s.c_str(), &ext);
    set_rgb(cr, 0.35, 0.0, 0.0);
    cairo_move_to(cr, X(px(b)) - ext.width / 2 - ext.x_bearing, Y(py(b)) - ext.height / 2 - ext.y_bearing);
    cairo_show_text(cr, s.c_str());
  }
  cairo_reset_clip(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 15.0);
  set_rgb(cr, 0.1, 0.1, 0.1);
  cairo_move_to(cr, 10, 20);
  const std::string title =
      instant == "formed"
          ? fmt::format("chain {} just after formation: t = {:.4f} s (frame {}), {} grains, {}", chain.id, snap.time,
                        snap.frame, chain.size(), tracking::to_string(chain.orientation))
          : fmt::format("chain {} just after the break: t = {:.4f} s (frame {}), broken link {}", chain.id, snap.time,
                        snap.frame, chain.broken_link() ? fmt::format("{}", *chain.broken_link()) : "?");
  cairo_show_text(cr, title.c_str());
  cairo_move_to(cr, 10, 40);
  const std::string legend = fmt::format(
      "bearing contacts orange (f > {:.3g} N), dissipative navy; chain links dark red (dashed: not bearing); "
      "view {:.1f} mm",
      snap.threshold, side * 1e3);
  cairo_set_font_size(cr, 12.0);
  cairo_show_text(cr, legend.c_str());
  cairo_destroy(cr);
  write_png(surface, png);
}

void plot_chain_creep(const tracking::ChainRecord& chain, std::span<const tracking::CreepPoint> points,
                      const std::filesystem::path& png) {
  plot::Figure fig(1, 1, 900, 560);
  fig.title = fmt::format("creep of chain {}: {} grains, {}, lifetime {:.4g} s, broken link {}", chain.id,
                          chain.size(), tracking::to_string(chain.orientation), chain.lifetime(),
                          chain.broken_link() ? fmt::format("{}", *chain.broken_link()) : "-");
  auto& ax = fig.panel(0, 0);
  ax.xlabel = "label (1 = touching the intruder)";
  ax.ylabel = "ΔS / d_g";
  ax.xmin = 0.5;
  ax.xmax = static_cast<double>(chain.size()) + 0.5;
  ax.ymin = 0.0;
  std::map<double, std::pair<std::vector<double>, std::vector<double>>> by_fraction;
  std::map<double, double> time_of;
  for (const auto& p : points) {
    if (p.chain != chain.id) continue;
    by_fraction[p.fraction].first.push_back(p.label);
    by_fraction[p.fraction].second.push_back(p.ds);
    time_of[p.fraction] = p.time;
  }
  for (auto& [f, xy] : by_fraction)
    ax.add_line(fmt::format("{:g} of lifetime (t = {:.4g} s)", f, time_of[f]), xy.first, xy.second);
  plot::save(fig, png);
}

void plot_creep_mean(std::span<const tracking::CreepMean> means, double threshold, const std::filesystem::path& png) {
  plot::Figure fig(1, 2, 1300, 560);
  fig.title = "ensemble mean creep by label (dashed: ± standard error at the end of the lifetime)";
  for (int o = 0; o < 2; ++o) {
    const auto orientation = o == 0 ? tracking::ChainOrientation::kParallel : tracking::ChainOrientation::kTransverse;
    auto& ax = fig.panel(0, o);
    std::size_t chains = 0;
    std::map<double, std::vector<const tracking::CreepMean*>> by_fraction;
    for (const auto& m : means)
      if (m.orientation == orientation) {
        by_fraction[m.fraction].push_back(&m);
        if (m.label == 1) chains = std::max(chains, m.chains);
      }
    ax.title = fmt::format("{} chains ({})", tracking::to_string(orientation), chains);
    ax.xlabel = "label";
    ax.ylabel = "ΔS / d_g";
    ax.ymin = 0.0;
    std::uint32_t last = 1;
    for (const auto& m : means)
      if (m.orientation == orientation) last = std::max(last, m.label);
    ax.xmin = 0.5;
    ax.xmax = last + 0.5;
    std::size_t i = 0;
    for (auto& [f, rows] : by_fraction) {
      std::vector<double> x, y, lo, hi;
      for (const auto* m : rows) {
        x.push_back(m->label);
        y.push_back(m->ds_mean);
        lo.push_back(m->ds_mean - m->ds_stderr);
        hi.push_back(m->ds_mean + m->ds_stderr);
      }
      auto& line = ax.add_line(fmt::format("{:g} of lifetime", f), x, y);
      const plot::Color c = line.color;
      if (++i == by_fraction.size()) {
        auto& l1 = ax.add_line("", x, lo);
        auto& l2 = ax.add_line("", x, hi);
        l1.color = l2.color = c;
        l1.dashed = l2.dashed = true;
        l1.width = l2.width = 1.0;
      }
    }
    if (!by_fraction.empty()) ax.add_hline(fmt::format("threshold {:g} d_g", threshold), threshold, {0.4, 0.4, 0.4});
  }
  plot::save(fig, png);
}

void plot_drag_breaks(std::span<const tracking::BreakDrag> breaks, std::uint64_t chosen,
                      const std::filesystem::path& png) {
  plot::Figure fig(1, 2, 1300, 560);
  fig.title = "drag F_D around chain breaks";
  auto& left = fig.panel(0, 0);
  left.xlabel = "t (s)";
  left.ylabel = "|F_D| (N)";
  auto& right = fig.panel(0, 1);
  right.title = fmt::format("{} breaks aligned at the last-present instant (grey: up to 40 of them)", breaks.size());
  right.xlabel = "t - t_last (s)";
  right.ylabel = "|F_D| (N)";
  // The mean is binned on the drag sample spacing h: breaks happen at frame times, samples
  // at step times, so raw offsets hardly ever coincide (and a line of ~10^5 wiggling
  // points takes cairo minutes to stroke).
  double h = 0.0;
  for (const auto& b : breaks)
    if (b.samples.size() >= 2) {
      h = (b.samples.back().time - b.samples.front().time) / static_cast<double>(b.samples.size() - 1);
      break;
    }
  if (!(h > 0.0)) h = 1e-3;
  std::map<long long, std::pair<double, std::size_t>> mean;  // offset bin -> sum, count
  // Thin traces of at most 40 breaks (evenly spread; drawing hundreds of wiggly lines costs
  // cairo seconds), the mean over all of them.
  const std::size_t every = std::max<std::size_t>(1, (breaks.size() + 39) / 40);
  std::size_t index = 0;
  for (const auto& b : breaks) {
    std::vector<double> t, f, dt;
    for (const auto& s : b.samples) {
      t.push_back(s.time);
      dt.push_back(s.time - b.last_time);
      f.push_back(tracking::drag_magnitude(s));
      auto& m = mean[std::llround((s.time - b.last_time) / h)];
      m.first += f.back();
      ++m.second;
    }
    if (index++ % every == 0) {
      auto& thin = right.add_line("", dt, f);
      thin.color = {0.75, 0.75, 0.75};
      thin.width = 0.8;
    }
    if (b.chain != chosen || t.empty()) continue;
    left.title = fmt::format("chain {}: last present {:.4g} s, first missing {:.4g} s", b.chain, b.last_time,
                             b.broken_time);
    left.add_line("|F_D|", t, f);
    left.spans.push_back({b.last_time, b.broken_time, plot::kWindowShade, "break"});
    const auto [lo, hi] = std::minmax_element(f.begin(), f.end());
    auto& mark = left.add_line("last present", {b.last_time, b.last_time}, {*lo, *hi});
    mark.dashed = true;
    mark.color = {0.8, 0.0, 0.0};
    auto& gone = left.add_line("first missing", {b.broken_time, b.broken_time}, {*lo, *hi});
    gone.dashed = true;
    gone.color = {0.4, 0.4, 0.4};
  }
  if (!mean.empty()) {
    std::vector<double> x, y;
    for (const auto& [k, v] : mean) {
      x.push_back(static_cast<double>(k) * h);
      y.push_back(v.first / static_cast<double>(v.second));
    }
    auto& m = right.add_line("mean", x, y);
    m.color = plot::kPalette[0];
    m.width = 2.5;
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (const double v : y) lo = std::min(lo, v), hi = std::max(hi, v);
    for (const auto& l : right.lines)
      for (const double v : l.y) lo = std::min(lo, v), hi = std::max(hi, v);
    auto& mark = right.add_line("last present", {0.0, 0.0}, {lo, hi});
    mark.dashed = true;
    mark.color = {0.8, 0.0, 0.0};
  }
  plot::save(fig, png);
}

}  // namespace chainscope::apps
