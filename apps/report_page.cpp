#include "apps/report_page.hpp"

#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/transform_width.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <vector>

#include "sim/io/csv_table.hpp"
#include "sim/model/errors.hpp"
#include "sim/io/whole_file.hpp"
#include "sim/io/xml_escape.hpp"

namespace chainscope::apps {

namespace {

namespace fs = std::filesystem;

using sim::xml_escaped;

std::string base64(const std::string& bytes) {
  using namespace boost::archive::iterators;
  using Encoder = base64_from_binary<transform_width<std::string::const_iterator, 6, 8>>;
  std::string out(Encoder(bytes.begin()), Encoder(bytes.end()));
  out.append((3 - bytes.size() % 3) % 3, '=');
  return out;
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw sim::InputError(fmt::format("report: cannot read {}", path.string()));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A number for a table: 4 significant digits; "-" for NaN (no value).
std::string num(double v, int digits = 4) {
  if (std::isnan(v)) return "-";
  return fmt::format("{:.{}g}", v, digits);
}
std::string mean_pm(double mean, double se) { return std::isnan(mean) ? "-" : num(mean) + " &plusmn; " + num(se, 2); }

// A PNG embedded in the page, if the command that draws it made it (some figures need
// data a short run may lack, e.g. a broken chain).
std::string figure(const fs::path& png, std::string_view caption) {
  if (!fs::exists(png)) return {};
  return fmt::format("<figure><img src=\"data:image/png;base64,{}\" alt=\"{}\"><figcaption>{}</figcaption></figure>\n",
                     base64(read_bytes(png)), xml_escaped(caption), xml_escaped(caption));
}

// Links to the CSV files of a section, relative to the page.
std::string links(const fs::path& folder, std::string_view sub, const std::vector<std::string>& files) {
  std::string s = "<p class=\"files\">Files:";
  for (const auto& f : files)
    if (fs::exists(folder / sub / f)) s += fmt::format(" <a href=\"{}/{}\">{}</a>", sub, xml_escaped(f), xml_escaped(f));
  return s + "</p>\n";
}

// A report's CSV file, read back (sim/io/csv_table.hpp), by row number and column name.
class Csv {
 public:
  explicit Csv(fs::path path) : path_(std::move(path)), table_(sim::read_csv_table(path_)) {}
  std::size_t rows() const { return table_.rows.size(); }
  std::string text(std::size_t row, const std::string& column) const {
    const auto it = table_.rows[row].find(column);
    return it == table_.rows[row].end() ? std::string() : it->second;
  }
  // NaN for an empty field; InputError naming the file for one that is not a number.
  double number(std::size_t row, const std::string& column) const {
    return sim::csv_number(table_.rows[row], column, path_, row + 2);
  }

 private:
  fs::path path_;
  sim::CsvTable table_;
};

struct Table {
  std::vector<std::string> head;
  std::vector<std::vector<std::string>> rows;  // cells are HTML already
  std::string html() const {
    std::string s = "<table><thead><tr>";
    for (const auto& h : head) s += "<th>" + xml_escaped(h) + "</th>";
    s += "</tr></thead><tbody>\n";
    for (const auto& r : rows) {
      s += "<tr>";
      for (const auto& c : r) s += "<td>" + c + "</td>";
      s += "</tr>\n";
    }
    return s + "</tbody></table>\n";
  }
};

// Two columns: what, value.
Table key_values(std::initializer_list<std::pair<std::string, std::string>> items) {
  Table t{{"", ""}, {}};
  for (const auto& [k, v] : items) t.rows.push_back({xml_escaped(k), v});
  return t;
}

std::string section(std::string_view id, std::string_view title, const std::string& body) {
  return fmt::format("<section id=\"{}\"><h2>{}</h2>\n{}</section>\n", id, xml_escaped(title), body);
}

std::string scene_section(const ReportPageInput& in) {
  const sim::Scene& s = in.scene;
  const auto vec = [](const Eigen::Vector2d& v) { return fmt::format("({:.4g}, {:.4g}) m", v.x(), v.y()); };
  std::string body =
      key_values({{"cell", fmt::format("{:.4g} &times; {:.4g} m", s.cell.width, s.cell.height)},
                  {"grains", s.grains.file.empty()
                                 ? fmt::format("packing fraction {:.4g}; diameters {:.4g} and {:.4g} m, number ratio "
                                               "{:.4g} : {:.4g}; {}, seed {}",
                                               s.grains.packing_fraction, s.grains.diameters[0], s.grains.diameters[1],
                                               s.grains.number_ratio[0], s.grains.number_ratio[1],
                                               xml_escaped(s.grains.material), s.grains.seed)
                                 : "from " + xml_escaped(s.grains.file)},
                  {"intruder", s.intruder.enabled
                                   ? fmt::format("diameter {:.4g} m, {}, from {} to {} at V0 = {:.4g} m/s",
                                                 s.intruder.diameter, xml_escaped(s.intruder.material),
                                                 vec(s.intruder.start), vec(s.intruder.end), s.intruder.speed)
                                   : "none"},
                  {"basal friction", fmt::format("mu_s {:.3g}, mu_d {:.3g}, mu_iw {:.3g}, scale {:.3g}",
                                                 s.basal.grain_static, s.basal.grain_dynamic,
                                                 s.basal.intruder_dynamic, s.basal.scale)},
                  {"contacts (e, mu)", fmt::format("grain-grain {:.3g}, {:.3g}; grain-intruder {:.3g}, {:.3g}; "
                                                   "grain-wall {:.3g}, {:.3g}",
                                                   s.contacts.grain_grain.restitution, s.contacts.grain_grain.friction,
                                                   s.contacts.grain_intruder.restitution,
                                                   s.contacts.grain_intruder.friction,
                                                   s.contacts.grain_wall.restitution, s.contacts.grain_wall.friction)},
                  {"time step", fmt::format("{:.4g} s", in.info.dt)}})
          .html();
  body += figure(in.network_picture,
                 fmt::format("The force network at t = {:.4g} s: bearing contacts light over dissipative ones, the "
                             "intruder in red, the cavity in blue",
                             in.network_time));
  body += "<details><summary>The scene as stored in the run file (every key)</summary><pre>" +
          xml_escaped(in.info.scene_toml) + "</pre></details>\n";
  return section("scene", "Scene", body);
}

std::string summary_section(const ReportPageInput& in) {
  const sim::Bodies& b = in.info.bodies;
  return section(
      "run", "Run summary",
      key_values({{"run file", xml_escaped(in.run_file.string()) + (in.complete ? "" : " (unfinished: its completed frames)")},
                  {"written", xml_escaped(in.info.created) + " by chainscope " + xml_escaped(in.info.chainscope_version)},
                  {"bodies", fmt::format("{} grains{}", b.grain_count(), b.intruder_index() >= 0 ? " and the intruder" : "")},
                  {"frames", fmt::format("{}, t = {:.4g} .. {:.4g} s", in.frames, in.first_time, in.last_time)},
                  {"contacts", fmt::format("{:.1f} a frame on average", in.mean_contacts)},
                  {"intruder floor friction", fmt::format("{:.4g} N (mu_iw m_int g, not part of F_D)",
                                                          in.info.intruder_floor_friction)}})
          .html());
}

std::string drag_section(const fs::path& dir) {
  const Csv s(dir / "drag" / "drag_summary.csv");
  std::string body = figure(dir / "drag" / "drag.png", "F_D(t), the averaging window shaded, its mean dashed");
  if (s.rows() > 0)
    body += key_values({{"averaging window", fmt::format("t = {} .. {} s, {} samples", num(s.number(0, "window_start")),
                                                         num(s.number(0, "window_end")), s.text(0, "samples"))},
                        {"mean F_D", mean_pm(s.number(0, "mean"), s.number(0, "stderr")) + " N (block-averaged standard error)"},
                        {"standard deviation", num(s.number(0, "std")) + " N"},
                        {"largest", num(s.number(0, "max")) + " N"}})
                .html();
  body += links(dir, "drag", {"drag.csv", "drag_summary.csv"});
  return section("drag", "Drag on the intruder", body);
}

std::string fabric_section(const fs::path& dir) {
  const Csv s(dir / "fabric" / "fabric_summary.csv");
  std::string body = figure(dir / "fabric" / "fabric_networks.png",
                            "Anisotropy rho and coordination Z of the three networks, whole cell and ROI");
  Table t{{"network", "region", "frames", "non-rattlers", "Z", "rho"}, {}};
  for (std::size_t r = 0; r < s.rows(); ++r)
    t.rows.push_back({xml_escaped(s.text(r, "network")), xml_escaped(s.text(r, "region")), xml_escaped(s.text(r, "frames")),
                      num(s.number(r, "n_mean"), 4), mean_pm(s.number(r, "z_mean"), s.number(r, "z_stderr")),
                      mean_pm(s.number(r, "rho_mean"), s.number(r, "rho_stderr"))});
  if (s.rows() > 0)
    body += fmt::format("<p>Means over the window t = {} .. {} s, with block-averaged standard errors.</p>\n",
                        num(s.number(0, "window_start")), num(s.number(0, "window_end")));
  body += t.html();
  body += figure(dir / "fabric" / "fabric_regions_rho.png", "rho(t) per region, laid out like the cell");
  body += figure(dir / "fabric" / "fabric_regions_z.png", "Z(t) per region, laid out like the cell");
  body += links(dir, "fabric", {"fabric.csv", "fabric_summary.csv"});
  return section("fabric", "Fabric per network and region", body);
}

std::string chains_section(const fs::path& dir, const std::optional<std::uint64_t>& drawn) {
  const fs::path c = dir / "chains";
  const Csv chains(c / "chains.csv");
  std::map<std::string, std::pair<std::size_t, std::size_t>> by_orientation;  // found, broken
  std::vector<double> lifetimes;
  for (std::size_t r = 0; r < chains.rows(); ++r) {
    const bool broken = !chains.text(r, "broken_time").empty();
    auto& n = by_orientation[chains.text(r, "orientation")];
    ++n.first;
    n.second += broken ? 1 : 0;
    if (broken) lifetimes.push_back(chains.number(r, "lifetime_over_tc"));
  }
  Table counts{{"orientation", "chains", "broken"}, {}};
  for (const auto& [o, n] : by_orientation)
    counts.rows.push_back({xml_escaped(o), std::to_string(n.first), std::to_string(n.second)});
  std::string body = counts.html();
  if (!lifetimes.empty()) {
    std::sort(lifetimes.begin(), lifetimes.end());
    double mean = 0.0;
    for (const double v : lifetimes) mean += v;
    body += fmt::format("<p>Lifetime of the broken chains: mean {} t_c, median {} t_c, longest {} t_c "
                        "(t_c = d_g / V0).</p>\n",
                        num(mean / static_cast<double>(lifetimes.size())), num(lifetimes[lifetimes.size() / 2]),
                        num(lifetimes.back()));
  }
  if (drawn) {
    const std::string id = std::to_string(*drawn);
    body += "<h3>Chain " + id + "</h3>\n";
    body += figure(c / ("chain_" + id + "_formed.png"), "Chain " + id + " just after it formed");
    body += figure(c / ("chain_" + id + "_broken.png"), "Chain " + id + " just after it broke");
    body += figure(c / ("creep_chain_" + id + ".png"), "Creep of chain " + id + "'s labelled grains");
  }
  body += figure(c / "drag_breaks.png", "F_D around the breaks");
  body += "<h3>Creep</h3>\n";
  body += figure(c / "creep_mean.png", "Mean creep of the broken chains by label, parallel and transverse");
  const Csv extent(c / "creep_extent.csv");
  Table e{{"orientation", "fraction of the lifetime", "still from label", "labels", "chains"}, {}};
  for (std::size_t r = 0; r < extent.rows(); ++r)
    e.rows.push_back({xml_escaped(extent.text(r, "orientation")), xml_escaped(extent.text(r, "fraction")),
                      extent.text(r, "still_from_label").empty() ? "none" : xml_escaped(extent.text(r, "still_from_label")),
                      xml_escaped(extent.text(r, "last_label")), xml_escaped(extent.text(r, "chains"))});
  if (extent.rows() > 0) {
    body += fmt::format("<p>The first label from which the mean creep stays under {} d_g:</p>\n",
                        xml_escaped(extent.text(0, "threshold")));
    body += e.html();
  }
  std::vector<std::string> files{"chains.csv", "breaks.csv", "drag_breaks.csv", "creep.csv", "creep_mean.csv",
                                 "creep_extent.csv"};
  if (drawn) files.push_back("chain_" + std::to_string(*drawn) + "_network.csv");
  body += links(dir, "chains", files);
  return section("chains", "Chains and creep", body);
}

std::string cavity_section(const fs::path& dir) {
  const Csv cavity(dir / "fabric" / "cavity.csv");
  const Csv length(dir / "fabric" / "chain_length.csv");
  const Csv s(dir / "fabric" / "fabric_summary.csv");
  const double t0 = s.rows() ? s.number(0, "window_start") : std::nan(""), t1 = s.rows() ? s.number(0, "window_end") : t0;
  const auto mean_in_window = [&](const Csv& t, const std::string& column) {
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t r = 0; r < t.rows(); ++r)
      if (t.number(r, "time") >= t0 && t.number(r, "time") <= t1) sum += t.number(r, column), ++n;
    return n ? sum / static_cast<double>(n) : std::nan("");
  };
  std::string body = figure(dir / "fabric" / "cavity.png", "Area of the cavity behind the intruder over its own area");
  body += key_values({{"cavity area / intruder area", num(mean_in_window(cavity, "area_over_intruder")) + " (mean over the fabric window)"},
                      {"chain length L / d_g", num(mean_in_window(length, "length_over_dg")) + " (same window)"}})
              .html();
  body += figure(dir / "fabric" / "chain_length.png", "Chain length: the farthest grain of the intruder's bearing component");
  body += links(dir, "fabric", {"cavity.csv", "chain_length.csv"});
  return section("cavity", "The cavity and the chain length", body);
}

constexpr const char* kStyle = R"(
body { font-family: sans-serif; max-width: 1100px; margin: 1em auto; padding: 0 1em; color: #222; }
h1 { font-size: 1.5em; } h2 { border-bottom: 1px solid #ccc; margin-top: 2em; }
table { border-collapse: collapse; margin: 0.5em 0; } td, th { border: 1px solid #ddd; padding: 2px 8px; text-align: left; }
figure { margin: 1em 0; } figure img { max-width: 100%; border: 1px solid #eee; } figcaption { font-size: 0.9em; color: #555; }
nav a { margin-right: 1em; } .files a { margin-left: 0.6em; } pre { background: #f6f6f6; padding: 0.5em; overflow-x: auto; }
)";

}  // namespace

fs::path write_report_page(const ReportPageInput& in) {
  std::string page = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n";
  page += "<title>chainscope report: " + xml_escaped(in.run_file.filename().string()) + "</title>\n";
  page += "<style>" + std::string(kStyle) + "</style></head><body>\n";
  page += "<h1>chainscope report: " + xml_escaped(in.run_file.filename().string()) + "</h1>\n";
  page += "<nav><a href=\"#scene\">Scene</a><a href=\"#run\">Run</a><a href=\"#drag\">Drag</a><a href=\"#fabric\">Fabric</a>"
          "<a href=\"#chains\">Chains and creep</a><a href=\"#cavity\">Cavity</a></nav>\n";
  page += scene_section(in);
  page += summary_section(in);
  page += drag_section(in.folder);
  page += fabric_section(in.folder);
  page += chains_section(in.folder, in.drawn_chain);
  page += cavity_section(in.folder);
  page += "</body></html>\n";

  const fs::path out = in.folder / "report.html";
  if (!sim::write_whole_file(out, page))
    throw sim::InputError(fmt::format("cannot write the report page {}", out.string()));
  return out;
}

}  // namespace chainscope::apps
