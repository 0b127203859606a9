// Small plotting helper on cairo for the report figures: panels of line plots with nice
// ticks, axis labels, a legend and shaded x-intervals, laid out in a grid; saved as PNG or
// SVG by the file's extension. Every report figure is drawn with it.
//
//   plot::Figure fig(1, 2, 1200, 450);          // rows, columns, pixels
//   auto& ax = fig.panel(0, 0);
//   ax.title = "drag"; ax.xlabel = "t (s)"; ax.ylabel = "F_D (N)";
//   ax.add_line("F_D", t, f);                    // colour from the palette
//   ax.spans.push_back({t0, t1, plot::kWindowShade, "window"});
//   plot::save(fig, "drag/drag.png");
//
// NaN values break a line (no segment is drawn to or from them).
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

typedef struct _cairo cairo_t;

namespace chainscope::apps::plot {

struct Color {
  double r = 0.0, g = 0.0, b = 0.0, a = 1.0;
};
// Colour-blind-safe palette (Okabe-Ito), used in order by add_line.
inline constexpr Color kPalette[] = {{0.000, 0.447, 0.698}, {0.835, 0.369, 0.000}, {0.000, 0.620, 0.451},
                                     {0.800, 0.475, 0.655}, {0.337, 0.706, 0.914}, {0.902, 0.624, 0.000},
                                     {0.941, 0.894, 0.259}, {0.0, 0.0, 0.0}};
inline constexpr Color kWindowShade{0.5, 0.5, 0.5, 0.15};

enum class Marker { kNone, kCircle, kSquare };

struct Line {
  std::string label;  // empty: not in the legend
  std::vector<double> x, y;
  Color color;
  double width = 1.5;  // px
  bool dashed = false;
  Marker markers = Marker::kNone;  // a marker at every point, and no connecting line
};

struct Span {  // shaded x-interval, e.g. the averaging window
  double x0 = 0.0, x1 = 0.0;
  Color color = kWindowShade;
  std::string label;
};

struct Axes {
  std::string title, xlabel, ylabel;
  std::vector<Line> lines;
  std::vector<Span> spans;
  std::optional<double> xmin, xmax, ymin, ymax;  // default: the data range
  bool legend = true;
  // Adds a line with the next palette colour.
  Line& add_line(std::string label, std::vector<double> x, std::vector<double> y);
  // Adds a horizontal dashed line at y over the data's x-range (e.g. a mean).
  Line& add_hline(std::string label, double y, Color color);
};

struct Figure {
  Figure(int rows = 1, int columns = 1, int width = 900, int height = 560);
  int rows, columns;
  int width, height;  // px
  std::string title;
  std::vector<Axes> panels;  // row-major
  Axes& panel(int row, int column) { return panels[static_cast<std::size_t>(row * columns + column)]; }
};

// Writes the figure; ".svg" gives SVG, anything else PNG. Throws std::runtime_error if the
// file cannot be written.
void save(const Figure& figure, const std::filesystem::path& path);

// Draws one panel into the rectangle (x, y, w, h) of a cairo context (for custom layouts).
void draw_axes(cairo_t* cr, const Axes& axes, double x, double y, double w, double h);

// About `target` round tick values covering [lo, hi] (1, 2, 5 times a power of ten).
std::vector<double> nice_ticks(double lo, double hi, int target = 5);

}  // namespace chainscope::apps::plot
